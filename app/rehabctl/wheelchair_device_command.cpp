// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl devsim wheelchair`, `rehabctl device push|read --device wheelchair`: the virtual chair and the DSP protocol.
#include "wheelchair_device_command.h"

#include "cli_common.h"

#include "core/device/devsim_registry.h"
#include "core/device/dsp_session.h"
#include "virtual/wheelchair_device.h"
#include "core/io/chair_file.h"
#include "core/wheelchair/chair_study.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <QSocketNotifier>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <csignal>
#include <memory>
#include <optional>
#include <cstdio>
#include <mutex>

#include <termios.h>
#include <unistd.h>

namespace rehab::cli {

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {
std::atomic<bool> g_stop{false};
termios g_savedTerminal{};
std::atomic<bool> g_terminalRaw{false};

extern "C" void onStopSignal(int)
{
    // tcsetattr is async-signal-safe: the terminal is whole again even if the process dies before the loop ends.
    if (g_terminalRaw.exchange(false))
        ::tcsetattr(STDIN_FILENO, TCSANOW, &g_savedTerminal);
    g_stop = true;
}

/// Keys one by one without echo (signals still work: Ctrl-C stops); the terminal as it was on destruction.
class RawTerminal {
public:
    RawTerminal()
    {
        if (::tcgetattr(STDIN_FILENO, &g_savedTerminal) != 0)
            return;
        termios raw = g_savedTerminal;
        raw.c_lflag &= ~tcflag_t(ICANON | ECHO);
        raw.c_cc[VMIN] = 0;
        raw.c_cc[VTIME] = 0;
        g_terminalRaw = ::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
    }
    ~RawTerminal()
    {
        if (g_terminalRaw.exchange(false))
            ::tcsetattr(STDIN_FILENO, TCSANOW, &g_savedTerminal);
    }
    RawTerminal(const RawTerminal &) = delete;
    RawTerminal &operator=(const RawTerminal &) = delete;
};

/// The keyboard as the flow sensor: p/s hold a puff/sip until pressed again, f/b/l/r/x send a command's exact pulse.
class KeyFlow {
public:
    explicit KeyFlow(WheelchairVirtualDevice &device)
        : m_device(device)
    {
    }
    static const char *help()
    {
        return "Keys: p puff on/off, s sip on/off (a terminal cannot see a key's release: press again to let go), "
               "f forward, b backward, l left, r right, x stop (the exact pulse), q or Ctrl-C quit.";
    }
    /// False when the key asks to quit.
    bool key(char c)
    {
        using wheelchair::DriveCommand;
        switch (c) {
        case 'p': toggle(+1); return true;
        case 's': toggle(-1); return true;
        case 'f': pulse(DriveCommand::Forward); return true;
        case 'b': pulse(DriveCommand::Backward); return true;
        case 'l': pulse(DriveCommand::Left); return true;
        case 'r': pulse(DriveCommand::Right); return true;
        case 'x': pulse(DriveCommand::Stop); return true;
        case 'q': return false;
        default: return true;
        }
    }
    /// Rewrites the status line with the running duration of a held puff or sip.
    void tick()
    {
        if (m_held != 0)
            print("\r\033[K%s held %.2f s", m_held > 0 ? "puff" : "sip", m_clock.elapsed() / 1000.0);
    }

private:
    void toggle(int sign)
    {
        if (m_held != 0) {
            const int was = m_held;
            release();
            if (was == sign)
                return;
        }
        m_held = sign;
        m_device.setLiveFlow(sign * m_device.status().pulseFlow);
        m_clock.start();
        tick();
    }
    void release()
    {
        m_device.setLiveFlow(std::nullopt);
        print("\r\033[K%s released after %.2f s\n", m_held > 0 ? "puff" : "sip", m_clock.elapsed() / 1000.0);
        m_held = 0;
    }
    void pulse(wheelchair::DriveCommand c)
    {
        if (m_held != 0)
            release();
        m_device.sendPulse(c);
        print("\r\033[Kpulse: %s\n", qPrintable(wheelchair::driveCommandKey(c)));
    }
    template <class... A> static void print(const char *format, A... args)
    {
        std::fprintf(stdout, format, args...);
        std::fflush(stdout);
    }

    WheelchairVirtualDevice &m_device;
    int m_held = 0; ///< +1 puff, -1 sip
    QElapsedTimer m_clock;
};

QString hex8(std::uint32_t v)
{
    return QStringLiteral("%1").arg(v, 8, 16, QLatin1Char('0'));
}

QString portOrThrow(const QCommandLineParser &p)
{
    const QString port = p.value(QStringLiteral("port"));
    if (port.isEmpty())
        throw UsageError(QStringLiteral("--port is required: the chair's serial port (e.g. /dev/ttyUSB0) or the link of "
                                        "`rehabctl devsim wheelchair`"));
    return port;
}

QJsonObject identityJson(const IdentityInfo &i)
{
    return QJsonObject{{QStringLiteral("protocol"), QStringLiteral("%1.%2").arg(i.protocolMajor).arg(i.protocolMinor)},
                       {QStringLiteral("firmware"), QStringLiteral("%1.%2.%3").arg(i.firmwareMajor).arg(i.firmwareMinor).arg(i.firmwarePatch)},
                       {QStringLiteral("serial"), QString::fromLatin1(i.serial)},
                       {QStringLiteral("capabilities"), double(i.capabilities)},
                       {QStringLiteral("parameterCount"), i.paramCount}};
}
} // namespace

Options wheelchairDevsimOptions()
{
    return {
        opt("link", "Path of the link to the pseudo-terminal, to give as --port to the client.", "path").unit("path").def("required").range("a path the user may create"),
        opt("flash", "File holding the DSP's parameter flash (written only by COMMIT).", "file").unit("path").def("none (the flash lives in memory)").range("a writable file"),
        opt("flow-script", "Flow sensor script: lines \"time_s flow\" or \"time_s command\".", "file").unit("path").def("none").range("a readable script"),
        opt("fault", "Inject a fault at received frame N (from 0): drop:N, corrupt:N, stop:N, disconnect:N.", "kind:N").unit("frames").def("none").range("drop|corrupt|stop|disconnect : N >= 0"),
        opt("serial", "Serial number the chair reports.", "text").unit("text").def("VWC-0001").range("up to 16 characters"),
        opt("protocol", "Protocol version the firmware speaks: 1.0 acts as the firmware before driving profiles (27 "
                        "parameters; a 2.0 host's HELLO is refused).", "version").unit("-").def("2.0").range("1.0 or 2.0"),
        opt("run-for", "Exit after this many seconds.", "seconds").unit("s").def("0 (until interrupted)").range("0 or above"),
        flag("keys", "Drive the flow sensor from the keyboard (needs a terminal on standard input): p puff and s sip "
                     "on/off, f/b/l/r/x the exact pulse of forward/backward/left/right/stop; it overrides the flow script "
                     "while a key holds it."),
    };
}

int runWheelchairDevsim(const QCommandLineParser &p)
{
    const bool keys = p.isSet(QStringLiteral("keys"));
    if (keys && !::isatty(STDIN_FILENO))
        throw UsageError(QStringLiteral("--keys needs a terminal on standard input (run it in a terminal, not through a pipe "
                                        "or a script); to drive the sensor without one, use --flow-script FILE"));
    WheelchairDeviceParams params;
    params.linkPath = p.value(QStringLiteral("link"));
    if (params.linkPath.isEmpty())
        throw UsageError(QStringLiteral("--link PATH is required"));
    params.flashPath = p.value(QStringLiteral("flash"));
    if (p.isSet(QStringLiteral("flow-script"))) {
        params.flowScript = readFlowScriptFile(p.value(QStringLiteral("flow-script")));
        if (!params.flowScript.error.isEmpty())
            throw UsageError(QStringLiteral("--flow-script: %1").arg(params.flowScript.error));
    }
    if (p.isSet(QStringLiteral("fault"))) {
        QString error;
        const auto fault = parseWheelchairDeviceFault(p.value(QStringLiteral("fault")), &error);
        if (!fault)
            throw UsageError(QStringLiteral("--fault: %1").arg(error));
        params.fault = *fault;
    }
    if (p.isSet(QStringLiteral("serial")))
        params.serial = p.value(QStringLiteral("serial")).toLatin1().left(16);
    if (p.isSet(QStringLiteral("protocol"))) {
        const QString v = p.value(QStringLiteral("protocol"));
        if (v == QStringLiteral("1.0"))
            params.protocolMajor = 1;
        else if (v != QStringLiteral("%1.%2").arg(ProtocolMajor).arg(ProtocolMinor))
            throw UsageError(QStringLiteral("--protocol must be 1.0 (the firmware before driving profiles) or %1.%2").arg(ProtocolMajor).arg(ProtocolMinor));
    }
    const double runFor = doubleOption(p, QStringLiteral("run-for"), 0.0);
    static std::mutex outMutex;
    params.log = [keys](const QString &s) {
        std::lock_guard lock(outMutex);
        std::fprintf(stdout, "%s[chair] %s\n", keys ? "\r\033[K" : "", qPrintable(s));
        std::fflush(stdout);
    };
    WheelchairVirtualDevice device;
    if (auto e = device.start(params)) {
        std::fprintf(stderr, "rehabctl: %s\n", qPrintable(*e));
        return ExitFailure;
    }
    std::fprintf(stdout, "Virtual wheelchair DSP on %s (%s), flash %s, protocol %d.%d, 115200 8N1.\n", qPrintable(params.linkPath),
                 qPrintable(device.slaveName()), params.flashPath.isEmpty() ? "(none)" : qPrintable(params.flashPath), params.protocolMajor,
                 params.protocolMajor == ProtocolMajor ? int(ProtocolMinor) : 0);
    std::fflush(stdout);
    // The window's port list shows the links of running devsims (removed again on exit).
    const auto announced = announceDevsimLink({QStringLiteral("wheelchair"), params.linkPath, device.slaveName(), QCoreApplication::applicationPid()});
    std::optional<RawTerminal> raw;
    KeyFlow keyFlow(device);
    std::unique_ptr<QSocketNotifier> keyNotifier;
    if (keys) {
        raw.emplace();
        std::fprintf(stdout, "%s\n", KeyFlow::help());
        std::fflush(stdout);
        keyNotifier = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(keyNotifier.get(), &QSocketNotifier::activated, [&] {
            char buf[64];
            const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
            if (n <= 0) { // the terminal went away
                keyNotifier->setEnabled(false);
                return;
            }
            for (ssize_t i = 0; i < n; ++i)
                if (!keyFlow.key(buf[i]))
                    g_stop = true;
        });
    }
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    QElapsedTimer clock;
    clock.start();
    QTimer poll;
    int ticks = 0;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (g_stop || !device.status().running || (runFor > 0.0 && clock.elapsed() >= runFor * 1000.0))
            QCoreApplication::quit();
        if (keys && ++ticks % 5 == 0)
            keyFlow.tick();
    });
    poll.start(20);
    QCoreApplication::exec();
    keyNotifier.reset();
    raw.reset();
    if (keys)
        std::fprintf(stdout, "\n");
    if (announced)
        withdrawDevsimLink(*announced);
    const WheelchairDeviceStatus st = device.status();
    device.stop();
    std::fprintf(stdout, "Virtual wheelchair off (%d frames, %d bad, %d commits, %d telemetry samples, %d commands decoded).\n",
                 st.framesReceived, st.badFrames, st.commits, st.telemetrySent, st.commandsDecoded);
    return ExitOk;
}

/// A diagnostic: one line on stderr, as every rehabctl error.
static void printError(const QString &s)
{
    std::fprintf(stderr, "rehabctl: %s\n", qPrintable(s));
}

static Option deviceOption()
{
    return opt("device", "The device: wheelchair here (pic18f4520 is the default of the command).", "name", "pic18f4520")
        .unit("none")
        .range("pic18f4520|wheelchair");
}

static Option chairPortOption()
{
    return opt("port", "Serial port of the chair, or the link of a virtual chair.", "path").unit("path").def("required").range("a serial port or a devsim link");
}

Options wheelchairDevicePushOptions()
{
    return {deviceOption(), chairPortOption(),
            opt("config", "Chair configuration file (rehab-workbench/chair JSON).", "file").unit("path").def("required").range("a chair file"),
            flag("accept-over-braking-limit", "Push even when the active driving profile stops farther than its braking "
                                              "limit (refused otherwise, naming the distance)."),
            flag("json", "Print JSON instead of text.")};
}

Options wheelchairDeviceReadOptions()
{
    return {deviceOption(), chairPortOption(), flag("json", "Print JSON instead of text.")};
}

int runWheelchairDevicePush(const QCommandLineParser &p)
{
    const QString port = portOrThrow(p);
    if (p.value(QStringLiteral("config")).isEmpty())
        throw UsageError(QStringLiteral("--config FILE is required: a chair configuration (rehab-workbench/chair JSON)"));
    const io::ChairFileResult file = io::readChairFile(p.value(QStringLiteral("config")));
    if (!file.config)
        throw UsageError(file.error);
    // The active profile's braking check, as the window's push asks it: over the limit only when told so.
    {
        const wheelchair::ChairSetup setup = io::chairSetupOf(*file.config);
        const wheelchair::DrivingProfile &profile = setup.profiles.activeProfile();
        const wheelchair::BrakingCheckResult braking = wheelchair::profileBrakingCheck(setup, profile);
        if (!braking.ok())
            throw UsageError(QStringLiteral("the braking check of profile \"%1\" failed: %2; nothing was sent")
                                 .arg(profile.name, braking.error));
        if (braking.overLimit() && !p.isSet(QStringLiteral("accept-over-braking-limit"))) {
            const bool forward = braking.forwardOverLimit
                                 && (!braking.reverseOverLimit || braking.forward.stoppingDistanceM >= braking.reverse.stoppingDistanceM);
            const wheelchair::StopDistance &d = forward ? braking.forward : braking.reverse;
            throw UsageError(QStringLiteral("driving profile \"%1\" needs %2 m to stop from its top %3 speed of %4 m/s, more "
                                            "than its braking limit of %5 m. Nothing was sent; fix the profile, or pass "
                                            "--accept-over-braking-limit to push it anyway.")
                                 .arg(profile.name)
                                 .arg(d.stoppingDistanceM, 0, 'f', 2)
                                 .arg(forward ? QStringLiteral("forward") : QStringLiteral("reverse"))
                                 .arg(std::abs(d.speedAtCommandMS), 0, 'f', 2)
                                 .arg(braking.limitM, 0, 'f', 2));
        }
    }
    const bool json = p.isSet(QStringLiteral("json"));
    QElapsedTimer clock;
    clock.start();
    DspSession session;
    QJsonObject out{{QStringLiteral("port"), port}, {QStringLiteral("config"), p.value(QStringLiteral("config"))}};
    if (auto e = session.open(port)) {
        out.insert(QStringLiteral("verified"), false);
        out.insert(QStringLiteral("error"), *e);
        json ? printJson(out) : printError(*e);
        return ExitFailure;
    }
    if (!json)
        printLine(QStringLiteral("Chair %1, firmware %2.%3.%4, protocol %5.%6; writing %7 parameters.")
                      .arg(QString::fromLatin1(session.identity().serial))
                      .arg(session.identity().firmwareMajor)
                      .arg(session.identity().firmwareMinor)
                      .arg(session.identity().firmwarePatch)
                      .arg(session.identity().protocolMajor)
                      .arg(session.identity().protocolMinor)
                      .arg(paramTable().size()));
    const DspPushResult r = session.push(file.config->values);
    const qint64 ms = clock.elapsed();
    out.insert(QStringLiteral("identity"), identityJson(session.identity()));
    out.insert(QStringLiteral("verified"), r.verified);
    out.insert(QStringLiteral("committed"), r.committed);
    out.insert(QStringLiteral("expectedHash"), hex8(r.expectedHash));
    out.insert(QStringLiteral("flashHash"), hex8(r.flashHash));
    out.insert(QStringLiteral("retries"), r.retries);
    out.insert(QStringLiteral("elapsedMs"), double(ms));
    QJsonArray checks;
    for (const DspParamCheck &c : r.checks)
        checks.append(QJsonObject{{QStringLiteral("key"), c.key}, {QStringLiteral("sent"), c.sent}, {QStringLiteral("held"), c.held},
                                  {QStringLiteral("status"), c.status}, {QStringLiteral("ok"), c.ok}});
    out.insert(QStringLiteral("checks"), checks);
    if (!r.error.isEmpty())
        out.insert(QStringLiteral("error"), r.error);
    if (json) {
        printJson(out);
    } else if (r.verified) {
        printLine(QStringLiteral("Verified: %1 parameters read back, committed, flash hash %2 matches (%3 s, %4 retries).")
                      .arg(r.checks.size())
                      .arg(hex8(r.flashHash))
                      .arg(ms / 1000.0, 0, 'f', 2)
                      .arg(r.retries));
    } else {
        printError(r.error);
    }
    return r.verified ? ExitOk : ExitFailure;
}

int runWheelchairDeviceRead(const QCommandLineParser &p)
{
    const QString port = portOrThrow(p);
    const bool json = p.isSet(QStringLiteral("json"));
    DspSession session;
    QJsonObject out{{QStringLiteral("port"), port}};
    QString error;
    std::optional<ParamValues> values;
    std::optional<DspSession::HashInfo> h;
    if (auto e = session.open(port))
        error = *e;
    else if (!(values = session.readAll(&error)))
        ;
    else
        h = session.hashes(&error);
    out.insert(QStringLiteral("ok"), bool(h));
    if (!h) {
        out.insert(QStringLiteral("error"), error);
        json ? printJson(out) : printError(error);
        return ExitFailure;
    }
    out.insert(QStringLiteral("identity"), identityJson(session.identity()));
    QJsonObject params;
    const auto &table = paramTable();
    for (std::size_t i = 0; i < table.size(); ++i)
        params.insert(QLatin1String(table[i].key), (*values)[i]);
    out.insert(QStringLiteral("parameters"), params);
    out.insert(QStringLiteral("ramHash"), hex8(h->ram));
    out.insert(QStringLiteral("flashHash"), hex8(h->flash));
    out.insert(QStringLiteral("uncommitted"), h->dirty);
    if (json) {
        printJson(out);
    } else {
        printLine(QStringLiteral("Chair %1, firmware %2").arg(QString::fromLatin1(session.identity().serial),
                                                              out[QStringLiteral("identity")].toObject()[QStringLiteral("firmware")].toString()));
        for (std::size_t i = 0; i < table.size(); ++i)
            printLine(QStringLiteral("%1 = %2 %3").arg(QLatin1String(table[i].key)).arg((*values)[i], 0, 'g', 9).arg(QLatin1String(table[i].unit)));
        printLine(QStringLiteral("RAM hash %1, flash hash %2%3").arg(hex8(h->ram), hex8(h->flash), h->dirty ? QStringLiteral(" (uncommitted changes)") : QString()));
    }
    return ExitOk;
}

} // namespace rehab::cli
