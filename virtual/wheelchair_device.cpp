// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual wheelchair DSP: protocol, parameters in RAM and flash, PID speed loops on the motor models, sip-and-puff.
#include "virtual/wheelchair_device.h"

#include "virtual/chair_drive.h"
#include "virtual/chair_flash.h"

#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/flow_synthesis.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>

#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace rehab::device {

using namespace rehab::device::dsp;

namespace {
using Clock = std::chrono::steady_clock;

QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::device::WheelchairVirtualDevice", s);
}

constexpr double FlowSampleS = 0.01;       ///< the flow sensor's ADC rate (100 Hz)
constexpr double DecodeEveryS = 0.05;
constexpr double DecodeHistoryS = 12.0;
constexpr double PulseAmplitude = FlowScriptPulseAmplitude;
constexpr double PulseEdgeS = wheelchair::FlowSynthesisParams{}.edgeS;
} // namespace

std::optional<WheelchairDeviceFault> parseWheelchairDeviceFault(const QString &text, QString *error)
{
    static const QRegularExpression re(QStringLiteral("^(drop|corrupt|stop|disconnect):(\\d{1,6})$"));
    const auto m = re.match(text.trimmed());
    if (!m.hasMatch()) {
        if (error)
            *error = tr("\"%1\" is not a fault; use drop:N, corrupt:N, stop:N or disconnect:N (N counts received frames from 0)")
                         .arg(text);
        return std::nullopt;
    }
    WheelchairDeviceFault f;
    const QString k = m.captured(1);
    f.kind = k == QLatin1String("drop")      ? WheelchairDeviceFault::Kind::DropByte
             : k == QLatin1String("corrupt") ? WheelchairDeviceFault::Kind::CorruptByte
             : k == QLatin1String("stop")    ? WheelchairDeviceFault::Kind::StopAnswering
                                             : WheelchairDeviceFault::Kind::Disconnect;
    f.atFrame = m.captured(2).toInt();
    return f;
}

std::optional<ParamValues> WheelchairVirtualDevice::readFlashFile(const QString &path, QString *error)
{
    const ChairFlashContent c = readChairFlash(path);
    if (!c.values && error)
        *error = c.error;
    return c.values;
}

struct WheelchairVirtualDevice::Shared : BoardLine {
    WheelchairDeviceParams params;
    BoardStatus<WheelchairDeviceStatus> status;
    std::mutex mutex;
    std::optional<double> liveFlow;   ///< under mutex
    std::optional<int> pendingPulse;  ///< under mutex: a command whose pulse starts at the next flow sample
    template <class F> void update(F f) { status.update(f); }
    void log(const QString &s) const
    {
        if (params.log)
            params.log(s);
    }
};

namespace {

class Firmware {
public:
    explicit Firmware(WheelchairVirtualDevice::Shared &s)
        : m_s(s)
        , m_drive(defaultParamValues())
    {
        // Boot: the newer valid flash sector, checked like a write; defaults for what fails.
        const ChairFlashContent flash = s.params.flashPath.isEmpty() ? ChairFlashContent{} : readChairFlash(s.params.flashPath);
        if (flash.values) {
            const BootCheck check = checkBootSet(*flash.values);
            m_ram = check.values;
            // A 1.x record: the flash hash is the record's (its 27 values); RAM holds more, so HASH says dirty
            // until a COMMIT writes the 2.0 record.
            const bool old = flash.format == ChairFlashFormat1;
            m_flashHash = paramSetHash(old ? firstOfProtocol1(*flash.values) : visible(*flash.values));
            m_bootRepaired = check.replacedIds;
            if (old)
                s.log(QStringLiteral("the flash holds a protocol-1.x record (format %1): decel_m_s2 = its max_accel_m_s2, "
                                     "ids 29-31 at their defaults; COMMIT to store the 2.0 set")
                          .arg(ChairFlashFormat1));
            s.log(QStringLiteral("parameters loaded from flash %1, sector %2, generation %3 (hash %4)")
                      .arg(s.params.flashPath, QString(QLatin1Char(char('A' + flash.sector))))
                      .arg(flash.generation)
                      .arg(m_flashHash, 8, 16, QLatin1Char('0')));
            if (!m_bootRepaired.empty()) {
                QStringList keys;
                for (std::uint8_t id : m_bootRepaired)
                    keys << QLatin1String(findParam(id)->key);
                s.log(QStringLiteral("boot check: the flash holds invalid values for %1; running their defaults (HASH flag 0x02)")
                          .arg(keys.join(QStringLiteral(", "))));
            }
            s.update([&](WheelchairDeviceStatus &st) {
                st.flashGeneration = flash.generation;
                st.bootRepaired = check.replacedIds;
            });
        } else {
            m_ram = defaultParamValues();
            m_flashHash = 0;
            s.log(QStringLiteral("defaults in RAM (%1)").arg(s.params.flashPath.isEmpty() ? QStringLiteral("no flash file given") : flash.error));
        }
        m_drive.setParams(driveParams());
        m_start = Clock::now();
        publish();
    }

    void run()
    {
        while (!m_s.stop.load()) {
            pollfd p{m_s.masterFd, POLLIN, 0};
            const int n = ::poll(&p, 1, 1);
            const double now = std::chrono::duration<double>(Clock::now() - m_start).count();
            if (n > 0 && (p.revents & POLLIN))
                receive(now);
            else if (n > 0 && (p.revents & POLLHUP)) {
                // No client on the line: nothing to read; don't spin.
                ::usleep(2000);
            }
            if (m_disconnected)
                return;
            simulate(now);
            if (m_decoder.buffered() > 0 && now - m_lastByteS > InterByteTimeoutMs / 1000.0) {
                // A stray start byte must not swallow the request behind it: resynchronise after it.
                m_lastByteS = now;
                handleEvents(m_decoder.expirePartial());
            }
        }
    }

private:
    void receive(double now)
    {
        char buf[512];
        for (;;) {
            const ssize_t n = ::read(m_s.masterFd, buf, sizeof buf);
            if (n <= 0)
                break;
            m_lastByteS = now;
            if (m_hung)
                continue;
            if (!handleEvents(m_decoder.feed(QByteArrayView(buf, n))))
                return;
        }
    }

    /// False when the board stopped answering or lost its line.
    bool handleEvents(const std::vector<FrameDecoder::Event> &events)
    {
        for (const auto &ev : events) {
            if (ev.error) {
                m_s.update([](WheelchairDeviceStatus &st) { ++st.badFrames; });
                nack(ev.error->typeByte, ev.error->seq, ev.error->code);
            } else if (ev.frame) {
                onFrame(*ev.frame);
            }
            if (m_hung || m_disconnected)
                return false;
        }
        return true;
    }

    void onFrame(const Frame &f)
    {
        const int index = m_framesSeen++;
        m_s.update([](WheelchairDeviceStatus &st) { ++st.framesReceived; });
        const WheelchairDeviceFault &fault = m_s.params.fault;
        if (fault.kind != WheelchairDeviceFault::Kind::None && index == fault.atFrame) {
            QByteArray wire = encodeFrame(f);
            switch (fault.kind) {
            case WheelchairDeviceFault::Kind::DropByte:
                m_s.log(QStringLiteral("fault: the last byte of frame %1 is lost").arg(index));
                m_decoder.feed(QByteArrayView(wire).first(wire.size() - 1));
                return;
            case WheelchairDeviceFault::Kind::CorruptByte: {
                m_s.log(QStringLiteral("fault: a byte of frame %1 is corrupted").arg(index));
                wire[wire.size() / 2] = char(wire[wire.size() / 2] ^ 0x01);
                for (const auto &ev : m_decoder.feed(wire))
                    if (ev.error) {
                        m_s.update([](WheelchairDeviceStatus &st) { ++st.badFrames; });
                        nack(ev.error->typeByte, ev.error->seq, ev.error->code);
                    }
                m_decoder.discardPartial();
                return;
            }
            case WheelchairDeviceFault::Kind::StopAnswering:
                m_s.log(QStringLiteral("fault: the DSP stops answering at frame %1").arg(index));
                m_hung = true;
                return;
            case WheelchairDeviceFault::Kind::Disconnect:
                m_s.log(QStringLiteral("fault: the link disappears at frame %1").arg(index));
                m_disconnected = true;
                return;
            case WheelchairDeviceFault::Kind::None:
                break;
            }
        }
        handle(f);
    }

    void send(MsgType type, std::uint8_t seq, const QByteArray &payload)
    {
        const QByteArray wire = encodeFrame(Frame{std::uint8_t(type), seq, payload});
        qsizetype done = 0;
        int spins = 0;
        while (done < wire.size() && spins < 200) {
            const ssize_t n = ::write(m_s.masterFd, wire.constData() + done, size_t(wire.size() - done));
            if (n > 0)
                done += n;
            else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)
                return; // nobody on the line: the bytes are lost, as on a real UART
            else {
                ++spins;
                ::usleep(500);
            }
        }
    }

    void nack(std::uint8_t type, std::uint8_t seq, NackCode code)
    {
        m_s.update([](WheelchairDeviceStatus &st) { ++st.nacksSent; });
        send(MsgType::Nack, seq, QByteArray{1, char(type)} + char(code));
    }

    void handle(const Frame &f)
    {
        auto expect = [&](qsizetype n) {
            if (f.payload.size() == n)
                return true;
            nack(f.type, f.seq, NackCode::BadPayload);
            return false;
        };
        const auto &table = paramTable();
        switch (MsgType(f.type)) {
        case MsgType::Hello: {
            if (!expect(2))
                return;
            if (std::uint8_t(f.payload[0]) != protocolMajor()) {
                nack(f.type, f.seq, NackCode::VersionMismatch);
                return;
            }
            IdentityInfo id;
            id.firmwareMajor = 1;
            id.serial = m_s.params.serial;
            id.capabilities = CapTelemetry | CapSipPuff | (m_s.params.flashPath.isEmpty() ? 0u : CapFlash);
            id.paramCount = std::uint8_t(legacy() ? Protocol1ParamCount : int(table.size()));
            id.protocolMajor = protocolMajor();
            id.protocolMinor = 0;
            send(MsgType::Identity, f.seq, encodeIdentity(id));
            return;
        }
        case MsgType::Read:
        case MsgType::Write: {
            if (!expect(MsgType(f.type) == MsgType::Read ? 1 : 5))
                return;
            const ParamSpec *spec = findParam(std::uint8_t(f.payload[0]));
            if (!spec || (legacy() && spec->id > Protocol1ParamCount)) {
                nack(f.type, f.seq, NackCode::UnknownParam);
                return;
            }
            const std::size_t i = std::size_t(spec - table.data());
            std::uint8_t status = 0;
            if (MsgType(f.type) == MsgType::Write) {
                const WriteOutcome o = applyWriteRule(m_ram, i, decodeValue(spec->type, QByteArrayView(f.payload).sliced(1, 4)));
                m_ram[i] = o.value;
                status = std::uint8_t(o.status);
                m_drive.setParams(driveParams());
                publish();
            }
            send(MsgType::Value, f.seq, encodeValueReply({spec->id, status, spec->type, m_ram[i]}));
            return;
        }
        case MsgType::Commit: {
            if (!expect(0))
                return;
            if (m_s.params.flashPath.isEmpty()) {
                nack(f.type, f.seq, NackCode::FlashError);
                return;
            }
            const ChairFlashCommit c = commitChairFlash(m_s.params.flashPath, m_ram);
            if (!c.current) {
                m_s.log(c.error);
                nack(f.type, f.seq, NackCode::FlashError);
                return;
            }
            // The hash of what the flash now holds, read back; the boot flag clears with a good record.
            m_flashHash = paramSetHash(visible(*c.current->values));
            m_bootRepaired.clear();
            m_s.update([&](WheelchairDeviceStatus &st) {
                ++st.commits;
                st.flashGeneration = c.current->generation;
                st.bootRepaired.clear();
            });
            m_s.log(QStringLiteral("committed to flash sector %1, generation %2 (hash %3)")
                        .arg(QString(QLatin1Char(char('A' + c.current->sector))))
                        .arg(c.current->generation)
                        .arg(m_flashHash, 8, 16, QLatin1Char('0')));
            QByteArray b;
            for (int k = 0; k < 4; ++k)
                b.append(char((m_flashHash >> (8 * k)) & 0xFF));
            send(MsgType::Committed, f.seq, b);
            publish();
            return;
        }
        case MsgType::GetHash: {
            if (!expect(0))
                return;
            const std::uint32_t ram = paramSetHash(visible(m_ram));
            QByteArray b;
            for (std::uint32_t h : {ram, m_flashHash})
                for (int k = 0; k < 4; ++k)
                    b.append(char((h >> (8 * k)) & 0xFF));
            b.append(char((ram != m_flashHash ? HashFlagDirty : 0) | (m_bootRepaired.empty() ? 0 : HashFlagBootRepaired)));
            send(MsgType::Hash, f.seq, b);
            return;
        }
        case MsgType::Telemetry: {
            if (!expect(1))
                return;
            // 0 or 1 only: TELEMETRY(2) is a malformed request, nothing changes.
            if (std::uint8_t(f.payload[0]) > 1) {
                nack(f.type, f.seq, NackCode::BadPayload);
                return;
            }
            m_telemetry = f.payload[0] != 0;
            send(MsgType::Ack, f.seq, QByteArray(1, char(f.type)));
            return;
        }
        default:
            nack(f.type, f.seq, NackCode::UnknownType);
            return;
        }
    }

    void publish()
    {
        const std::uint32_t ram = paramSetHash(visible(m_ram));
        const double pulse = PulseAmplitude * param("sp_full_scale");
        m_s.update([&](WheelchairDeviceStatus &st) {
            st.ramHash = ram;
            st.flashHash = m_flashHash;
            st.pulseFlow = pulse;
        });
    }

    double param(const char *key) const { return paramValue(m_ram, key); }

    /// `--protocol 1.0`: the firmware before driving profiles (HELLO 1.0, 27 parameters, their hash; it brakes on
    /// max_accel_m_s2 and has no tremor damping, hard threshold or turning option).
    bool legacy() const { return m_s.params.protocolMajor == 1; }
    std::uint8_t protocolMajor() const { return std::uint8_t(m_s.params.protocolMajor); }
    static ParamValues firstOfProtocol1(const ParamValues &v) ///< ids 1-27, the set of a 1.x chair
    {
        return ParamValues(v.begin(), v.begin() + std::min<std::ptrdiff_t>(Protocol1ParamCount, std::ptrdiff_t(v.size())));
    }
    ParamValues visible(const ParamValues &v) const { return legacy() ? firstOfProtocol1(v) : v; }
    ParamValues driveParams() const
    {
        if (!legacy())
            return m_ram;
        ParamValues v = defaultParamValues();
        std::copy(m_ram.begin(), m_ram.begin() + Protocol1ParamCount, v.begin());
        v[std::size_t(findParam(QStringLiteral("decel_m_s2")) - paramTable().data())] = paramValue(m_ram, "max_accel_m_s2");
        return v;
    }

    /// The sensor at time t: an injected pulse (sendPulse), else the live flow, else the script.
    double sensorAt(double t)
    {
        std::optional<double> live;
        {
            std::lock_guard lock(m_s.mutex);
            if (m_s.pendingPulse) {
                m_pulse = wheelchair::commandPulse(wheelchair::DriveCommand(*m_s.pendingPulse), t, sipPuffParams(m_ram),
                                                   PulseAmplitude);
                m_s.pendingPulse.reset();
            }
            live = m_s.liveFlow;
        }
        if (m_pulse && t < m_pulse->startS + m_pulse->durationS + PulseEdgeS)
            return wheelchair::flowPulseAt(*m_pulse, PulseEdgeS, t);
        m_pulse.reset();
        return live ? *live : flowAt(t);
    }

    /// sp_hard_threshold: a pulse whose |flow| passes it stops the chair at that sample, and is not decoded again.
    void hardLevel(double t, double flow)
    {
        const double hard = param("sp_hard_threshold") * param("sp_full_scale");
        if (legacy() || hard <= 0.0)
            return;
        const bool above = std::abs(flow) > hard;
        const bool inPulse = std::abs(flow) > param("sp_threshold") * param("sp_full_scale");
        if (above && !m_hardActive) {
            m_hardActive = true;
            m_hardStartS = t;
            m_command = int(wheelchair::DriveCommand::Stop);
            ++m_commandCount;
            m_s.update([](WheelchairDeviceStatus &st) { ++st.commandsDecoded; });
            m_drive.command(wheelchair::DriveCommand::Stop);
            m_s.log(QStringLiteral("hard %1 at %2 s: stop").arg(flow > 0 ? QStringLiteral("puff") : QStringLiteral("sip")).arg(t, 0, 'f', 2));
        }
        if (m_hardActive)
            m_hardEndS = t;
        if (m_hardActive && !inPulse)
            m_hardActive = false;
    }

    double flowAt(double t) const { return flowScriptValueAt(m_s.params.flowScript, t, sipPuffParams(m_ram)); }

    void simulate(double now)
    {
        // The flow sensor and the decoder.
        while (m_nextFlowS <= now) {
            m_flowT.push_back(m_nextFlowS);
            m_flow.push_back(sensorAt(m_nextFlowS));
            hardLevel(m_nextFlowS, m_flow.back());
            m_nextFlowS += FlowSampleS;
            while (!m_flowT.empty() && m_flowT.front() < m_nextFlowS - DecodeHistoryS) {
                m_flowT.pop_front();
                m_flow.pop_front();
            }
        }
        if (now >= m_nextDecodeS && !m_flowT.empty()) {
            m_nextDecodeS = now + DecodeEveryS;
            const std::vector<double> t(m_flowT.begin(), m_flowT.end()), f(m_flow.begin(), m_flow.end());
            const auto r = wheelchair::decodeSipPuff(t, f, sipPuffParams(m_ram));
            for (const auto &c : r.commands) {
                // Each decode sees the whole history again: a pulse is new when it starts after the last one ended.
                const bool hard = m_hardStartS >= 0.0 && c.startS <= m_hardEndS + FlowSampleS && c.startS + c.durationS >= m_hardStartS - FlowSampleS;
                if (hard && c.startS > m_lastPulseEndS + FlowSampleS * 1.5)
                    m_lastPulseEndS = c.startS + c.durationS; // the hard pulse already stopped the chair
                else if (c.startS > m_lastPulseEndS + FlowSampleS * 1.5 && c.startS > m_flowT.front() + 0.1) {
                    m_lastPulseEndS = c.startS + c.durationS;
                    m_command = int(c.command);
                    ++m_commandCount;
                    m_s.update([](WheelchairDeviceStatus &st) { ++st.commandsDecoded; });
                    m_drive.command(c.command);
                    m_s.log(QStringLiteral("decoded %1 at %2 s").arg(wheelchair::driveCommandKey(c.command)).arg(c.tS, 0, 'f', 2));
                }
            }
        }
        // The control interrupt and the telemetry timer: every 20 ms tick since power-up is a sample (sent while
        // telemetry is on), taken when the loops have run up to it, however late this thread got here.
        for (;;) {
            const double tick = double(m_tick) * TelemetryPeriodMs / 1000.0;
            if (tick > now)
                break;
            m_drive.advanceTo(tick);
            if (m_telemetry && !m_hung)
                sendTelemetry(m_tick);
            ++m_tick;
        }
        m_drive.advanceTo(now);
    }

    void sendTelemetry(std::uint32_t tick)
    {
        const VirtualChairDrive::State d = m_drive.state();
        TelemetrySample s;
        s.counter = tick;
        s.timeMs = tick * std::uint32_t(TelemetryPeriodMs);
        s.wheelLeftRadS = float(d.wheelLeftRadS);
        s.wheelRightRadS = float(d.wheelRightRadS);
        s.refLeftRadS = float(d.refLeftRadS);
        s.refRightRadS = float(d.refRightRadS);
        s.dutyLeft = float(d.dutyLeft);
        s.dutyRight = float(d.dutyRight);
        s.flow = float(m_flow.empty() ? 0.0 : m_flow.back());
        s.command = std::uint8_t(m_command);
        s.commandCount = std::uint16_t(m_commandCount);
        send(MsgType::TelemetryData, std::uint8_t(s.counter & 0xFF), encodeTelemetry(s));
        m_s.update([](WheelchairDeviceStatus &st) { ++st.telemetrySent; });
    }

    WheelchairVirtualDevice::Shared &m_s;
    Clock::time_point m_start;
    FrameDecoder m_decoder;
    ParamValues m_ram;
    std::uint32_t m_flashHash = 0;
    int m_framesSeen = 0;
    bool m_hung = false;
    bool m_disconnected = false;
    bool m_telemetry = false;
    std::uint32_t m_tick = 0;            ///< 20 ms ticks since power-up: the telemetry counter
    double m_lastByteS = 0.0;
    VirtualChairDrive m_drive;
    std::vector<std::uint8_t> m_bootRepaired;
    std::deque<double> m_flowT, m_flow;
    double m_nextFlowS = 0.0;
    double m_nextDecodeS = 0.0;
    double m_lastPulseEndS = -1.0;
    bool m_hardActive = false;           ///< a hard pulse (sp_hard_threshold) is under way
    double m_hardStartS = -1.0, m_hardEndS = -1.0; ///< the last hard pulse's samples
    std::optional<wheelchair::FlowPulse> m_pulse; ///< an injected pulse (sendPulse) in progress
    int m_command = 0;
    int m_commandCount = 0;
};

} // namespace

WheelchairVirtualDevice::WheelchairVirtualDevice() = default;

WheelchairVirtualDevice::~WheelchairVirtualDevice()
{
    stop();
}

std::optional<QString> WheelchairVirtualDevice::start(const WheelchairDeviceParams &params)
{
    stop();
    if (params.linkPath.isEmpty())
        return tr("Give the path where the virtual chair's link is created.");
    if (!params.flowScript.error.isEmpty())
        return params.flowScript.error;
    auto shared = std::make_shared<Shared>();
    shared->params = params;
    shared->update([](WheelchairDeviceStatus &st) { st.running = true; });
    const PtyLink pty = m_runner.start(params.linkPath, B115200, shared, [shared] {
        {
            Firmware fw(*shared);
            fw.run();
        }
        // A disconnect fault closes the line: the client's reads fail from now on.
        if (!shared->stop.load())
            shared->cut();
        shared->update([](WheelchairDeviceStatus &st) { st.running = false; });
    });
    switch (pty.failure) {
    case PtyLink::Failure::None: break;
    case PtyLink::Failure::PathIsNotALink:
        return tr("%1 exists and is not a link; choose another path for the virtual chair.").arg(params.linkPath);
    case PtyLink::Failure::CreateLink:
        return tr("Cannot create the link %1: %2.").arg(params.linkPath, pty.systemError);
    case PtyLink::Failure::CreatePty:
        return tr("Cannot create a pseudo-terminal: %1.").arg(pty.systemError);
    }
    m_shared = shared;
    return std::nullopt;
}

void WheelchairVirtualDevice::stop()
{
    m_runner.stop();
    m_shared.reset();
}

void WheelchairVirtualDevice::setLiveFlow(std::optional<double> rawFlow)
{
    if (!m_shared)
        return;
    std::lock_guard lock(m_shared->mutex);
    m_shared->liveFlow = rawFlow;
}

void WheelchairVirtualDevice::sendPulse(wheelchair::DriveCommand command)
{
    if (!m_shared)
        return;
    std::lock_guard lock(m_shared->mutex);
    m_shared->pendingPulse = int(command);
}

WheelchairDeviceStatus WheelchairVirtualDevice::status() const
{
    if (!m_shared)
        return {};
    return m_shared->status.snapshot();
}

} // namespace rehab::device
