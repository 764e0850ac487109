// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl devsim pic18f4520`: the virtual stimulator on a pseudo-terminal, until interrupted.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "wheelchair_device_command.h"

#include "core/device/devsim_registry.h"
#include "virtual/pic18_device.h"
#include "core/eenm/patient.h"

#include <QCoreApplication>
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>

namespace rehab::cli {

using namespace rehab::device;

namespace {
std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_resetPressed{false};

extern "C" void onSignal(int)
{
    g_interrupted = true;
}

extern "C" void onReset(int)
{
    g_resetPressed = true;
}

Options pic18Options()
{
    return {
        opt("link", "Path of the link to the pseudo-terminal, to give as --port to the client.", "path").unit("path").def("required").range("a path the user may create"),
        opt("eeprom", "File holding the board's EEPROM (256 bytes; created erased).", "file").unit("path").def("required").range("a writable file"),
        opt("mode", "Switch SW1 at power-up: config or normal.", "config|normal", "normal").unit("none").range("config|normal"),
        opt("fault", "Inject a fault at configuration character N: drop:N, corrupt:N, stop:N, disconnect:N.", "kind:N").unit("characters").def("none").range("drop|corrupt|stop|disconnect : N from 0 to 61"),
        opt("time-scale", "1 for real time; 0.1 runs every delay and the baud rate 10 times faster.", "factor", "1").unit("none").range("above 0"),
        opt("power-up-delay-ms", "Delay before the firmware starts, so that a client can open the link first.", "ms", "1000").unit("ms").range("0 to 600000"),
        flag("boot-on-open", "Count the power-up delay from the moment a client opens the link."),
        flag("reset-on-open", "Every new open of the link resets the board, as its reset button (SIGUSR1 does the same)."),
        flag("once", "Exit after the boot readout (config mode: after the configuration and its readout)."),
        opt("preset", "Patient preset for the plant in normal mode.", "name", "avg").unit("none").range("avg|p1|p2|p3|p4"),
        opt("beta", "Plant static gain beta; give --xi and --wn with it.", "B").unit("N.s").def("the preset's").range("above 0"),
        opt("xi", "Plant damping ratio xi.", "X").unit("none").def("the preset's").range("above 0"),
        opt("wn", "Plant natural frequency wn.", "W").unit("rad/s").def("the preset's").range("above 0"),
        opt("clock-mhz", "Board clock (Timer 0 period).", "MHz", "40").unit("MHz").range("above 0"),
        opt("duration", "Response computed when the control loop starts.", "seconds", "10").unit("s").range("above 0"),
        opt("trace", "Write the response (t, r, y, u, e) to this CSV file.", "file").unit("path").def("none").range("a writable file"),
    };
}

int runPic18(const QCommandLineParser &p)
{
    Pic18DeviceParams params;
    params.linkPath = p.value(QStringLiteral("link"));
    params.eepromPath = p.value(QStringLiteral("eeprom"));
    if (params.linkPath.isEmpty() || params.eepromPath.isEmpty())
        throw UsageError(QStringLiteral("--link PATH and --eeprom FILE are required"));
    const QString mode = optionalChoice(p, QStringLiteral("mode"), {QStringLiteral("config"), QStringLiteral("normal")})
                             .value_or(QStringLiteral("normal"));
    params.mode = mode == QLatin1String("config") ? Pic18DeviceParams::Mode::Config : Pic18DeviceParams::Mode::Normal;
    if (p.isSet(QStringLiteral("fault"))) {
        QString error;
        const auto fault = parsePic18DeviceFault(p.value(QStringLiteral("fault")), &error);
        if (!fault)
            throw UsageError(QStringLiteral("--fault: %1").arg(error));
        params.fault = *fault;
    }
    params.timeScale = doubleOption(p, QStringLiteral("time-scale"), 1.0);
    params.powerUpDelayMs = optionalInt(p, QStringLiteral("power-up-delay-ms"), 0, 600000).value_or(1000);
    params.powerUpWhenOpened = p.isSet(QStringLiteral("boot-on-open"));
    params.resetOnOpen = p.isSet(QStringLiteral("reset-on-open"));
    const bool explicitPlant = p.isSet(QStringLiteral("beta")) || p.isSet(QStringLiteral("xi")) || p.isSet(QStringLiteral("wn"));
    if (explicitPlant) {
        if (!(p.isSet(QStringLiteral("beta")) && p.isSet(QStringLiteral("xi")) && p.isSet(QStringLiteral("wn"))))
            throw UsageError(QStringLiteral("--beta, --xi and --wn go together; give all three"));
        params.patient.id = QStringLiteral("custom");
        params.patient.name = QStringLiteral("Custom patient");
        params.patient.beta = *optionalDouble(p, QStringLiteral("beta"));
        params.patient.xi = *optionalDouble(p, QStringLiteral("xi"));
        params.patient.wnRadS = *optionalDouble(p, QStringLiteral("wn"));
    } else {
        const auto preset = eenm::presetPatient(p.value(QStringLiteral("preset")));
        if (!preset)
            throw UsageError(QStringLiteral("--preset: unknown preset \"%1\"; use avg, p1, p2, p3 or p4").arg(p.value(QStringLiteral("preset"))));
        params.patient = *preset;
    }
    if (auto e = eenm::validatePatient(params.patient))
        throw UsageError(*e);
    params.clockMHz = doubleOption(p, QStringLiteral("clock-mhz"), 40.0);
    params.simulateS = doubleOption(p, QStringLiteral("duration"), 10.0);
    if (!(params.clockMHz > 0.0) || !(params.simulateS > 0.0))
        throw UsageError(QStringLiteral("--clock-mhz and --duration must be above 0"));
    params.tracePath = p.value(QStringLiteral("trace"));
    static std::mutex outMutex;
    params.log = [](const QString &s) {
        std::lock_guard lock(outMutex);
        std::fprintf(stdout, "[board] %s\n", qPrintable(s));
        std::fflush(stdout);
    };

    Pic18VirtualDevice device;
    if (auto e = device.start(params)) {
        std::fprintf(stderr, "rehabctl: %s\n", qPrintable(*e));
        return ExitFailure;
    }
    // The handlers first: the line below tells a script it may send SIGUSR1 now.
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGUSR1, onReset);
    std::fprintf(stdout, "Virtual PIC18F4520 on %s (%s), EEPROM %s, SW1 at %s, time scale %g; power-up in %d ms%s%s; "
                         "kill -USR1 %lld resets it.\n",
                 qPrintable(params.linkPath), qPrintable(device.slaveName()), qPrintable(params.eepromPath), qPrintable(mode),
                 params.timeScale, params.powerUpDelayMs,
                 params.powerUpWhenOpened || params.resetOnOpen ? " after a client opens the link" : "",
                 params.resetOnOpen ? ", and again at every new open" : "", qint64(QCoreApplication::applicationPid()));
    std::fflush(stdout);
    // The window's port list shows the links of running devsims (removed again on exit).
    const auto announced = announceDevsimLink({QStringLiteral("pic18f4520"), params.linkPath, device.slaveName(), QCoreApplication::applicationPid()});
    const bool once = p.isSet(QStringLiteral("once"));
    QTimer poll;
    int rc = ExitOk;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (g_resetPressed.exchange(false))
            device.reset();
        const Pic18DeviceStatus st = device.status();
        if (g_interrupted || !st.running || (once && st.readoutDone))
            QCoreApplication::quit();
    });
    poll.start(20);
    QCoreApplication::exec();
    if (announced)
        withdrawDevsimLink(*announced);
    const Pic18DeviceStatus st = device.status();
    device.stop();
    std::fprintf(stdout, "Virtual PIC18F4520 off (%d configuration characters stored%s).\n", st.configCharsStored,
                 st.overrun ? QStringLiteral(", UART overrun: %1 bytes lost").arg(st.bytesLost).toLatin1().constData() : "");
    return rc;
}
} // namespace

std::vector<Command> devsimCommands()
{
    const QString g = QStringLiteral("devsim");
    return {
        {g, QStringLiteral("pic18f4520"), QStringLiteral("Run a virtual PIC18F4520 stimulator (thesis appendix F) on a pseudo-terminal."),
         pic18Options(), QStringLiteral("rehabctl devsim pic18f4520 --link /tmp/pic --eeprom /tmp/pic.eeprom --mode config --time-scale 0.1"),
         runPic18},
        {g, QStringLiteral("wheelchair"), QStringLiteral("Run a virtual wheelchair DSP (docs/dsp-protocol.md) on a pseudo-terminal."),
         wheelchairDevsimOptions(), QStringLiteral("rehabctl devsim wheelchair --link /tmp/chair --flash /tmp/chair.flash --run-for 60"),
         runWheelchairDevsim},
    };
}

} // namespace rehab::cli
