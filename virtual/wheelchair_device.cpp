// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual wheelchair DSP: protocol, parameters in RAM and flash, PID speed loops on the motor models, sip-and-puff.
#include "virtual/wheelchair_device.h"

#include "virtual/pty_link.h"

#include "core/device/crc16.h"
#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/flow_synthesis.h"
#include "core/wheelchair/kinematics.h"
#include "core/wheelchair/motor_model.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <numbers>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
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

constexpr char FlashMagic[] = "RWCF";
constexpr std::uint8_t FlashFormat = 1;
constexpr int EncoderCountsPerRev = 4096;  ///< 1024-line quadrature encoder on the motor shaft
constexpr double FlowSampleS = 0.01;       ///< the flow sensor's ADC rate (100 Hz)
constexpr double DecodeEveryS = 0.05;
constexpr double DecodeHistoryS = 12.0;
constexpr double PulseAmplitude = 0.6;     ///< scripted commands: pulse height, fraction of the full scale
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

FlowScript parseFlowScript(const QString &text)
{
    FlowScript s;
    const QStringList lines = text.split(QLatin1Char('\n'));
    static const QRegularExpression sep(QStringLiteral("[\\s,;]+"));
    double lastT = 0.0;
    for (int i = 0; i < lines.size(); ++i) {
        QString line = lines[i];
        const qsizetype hash = line.indexOf(QLatin1Char('#'));
        if (hash >= 0)
            line.truncate(hash);
        const QStringList parts = line.trimmed().split(sep, Qt::SkipEmptyParts);
        if (parts.isEmpty())
            continue;
        bool ok = false;
        FlowScriptPoint p;
        p.tS = parts[0].toDouble(&ok);
        if (!ok || !std::isfinite(p.tS) || p.tS < 0.0 || parts.size() != 2) {
            s.error = tr("Line %1 of the flow script: write \"time_s flow\" or \"time_s command\" (e.g. \"1.5 0.4\" or \"2 forward\").")
                          .arg(i + 1);
            return s;
        }
        if (p.tS < lastT) {
            s.error = tr("Line %1 of the flow script: the times must not decrease.").arg(i + 1);
            return s;
        }
        lastT = p.tS;
        const double flow = parts[1].toDouble(&ok);
        if (ok && std::isfinite(flow)) {
            p.flow = flow;
        } else if (const auto c = wheelchair::driveCommandFromKey(parts[1])) {
            p.command = int(*c);
        } else {
            s.error = tr("Line %1 of the flow script: \"%2\" is neither a number nor a command (stop, forward, backward, left, right).")
                          .arg(i + 1)
                          .arg(parts[1]);
            return s;
        }
        s.points.push_back(p);
    }
    return s;
}

FlowScript readFlowScriptFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        FlowScript s;
        s.error = tr("Cannot read the flow script %1: %2.").arg(path, f.errorString());
        return s;
    }
    return parseFlowScript(QString::fromUtf8(f.readAll()));
}

std::optional<ParamValues> WheelchairVirtualDevice::readFlashFile(const QString &path, QString *error)
{
    auto fail = [&](const QString &e) -> std::optional<ParamValues> {
        if (error)
            *error = e;
        return std::nullopt;
    };
    QFile f(path);
    if (!f.exists())
        return fail(tr("no flash file yet"));
    if (!f.open(QIODevice::ReadOnly))
        return fail(f.errorString());
    const QByteArray b = f.readAll();
    const auto &table = paramTable();
    const qsizetype want = 4 + 2 + qsizetype(table.size()) * 6 + 4;
    if (b.size() != want || !b.startsWith(FlashMagic) || std::uint8_t(b[4]) != FlashFormat || std::uint8_t(b[5]) != table.size())
        return fail(tr("the flash file is not a format-%1 image of %2 parameters").arg(FlashFormat).arg(table.size()));
    std::uint32_t stored = 0;
    for (int i = 0; i < 4; ++i)
        stored |= std::uint32_t(std::uint8_t(b[want - 4 + i])) << (8 * i);
    if (crc32IsoHdlc(QByteArrayView(b).first(want - 4)) != stored)
        return fail(tr("the flash file's CRC-32 does not match"));
    ParamValues v;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const qsizetype at = 6 + qsizetype(i) * 6;
        if (std::uint8_t(b[at]) != table[i].id || std::uint8_t(b[at + 1]) != std::uint8_t(table[i].type))
            return fail(tr("the flash file's entry %1 is not parameter %2").arg(i).arg(table[i].id));
        v.push_back(decodeValue(table[i].type, QByteArrayView(b).sliced(at + 2, 4)));
    }
    return v;
}

std::optional<QString> WheelchairVirtualDevice::writeFlashFile(const QString &path, const ParamValues &values)
{
    const auto &table = paramTable();
    QByteArray b(FlashMagic, 4);
    b.append(char(FlashFormat));
    b.append(char(table.size()));
    for (std::size_t i = 0; i < table.size(); ++i) {
        b.append(char(table[i].id));
        b.append(char(table[i].type));
        b.append(encodeValue(table[i].type, values.at(i)));
    }
    const std::uint32_t crc = crc32IsoHdlc(b);
    for (int i = 0; i < 4; ++i)
        b.append(char((crc >> (8 * i)) & 0xFF));
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(b) != b.size() || !f.commit())
        return tr("Cannot write the flash file %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

struct WheelchairVirtualDevice::Shared {
    WheelchairDeviceParams params;
    int masterFd = -1;
    std::atomic<bool> stop{false};
    mutable std::mutex mutex;
    WheelchairDeviceStatus status;
    std::optional<double> liveFlow;   ///< under mutex
    std::optional<int> pendingPulse;  ///< under mutex: a command whose pulse starts at the next flow sample
    template <class F> void update(F f)
    {
        std::lock_guard lock(mutex);
        f(status);
    }
    void log(const QString &s) const
    {
        if (params.log)
            params.log(s);
    }
};

namespace {

/// One speed loop: the firmware's PID on the shaft speed, its motor and its encoder.
struct Loop {
    double ts = 1e-3;
    double nextS = 0.0;
    std::optional<wheelchair::MotorStepper> motor;
    wheelchair::MotorModel model;
    double integral = 0.0;
    double measured = 0.0;     ///< shaft rad/s from the encoder
    double prevMeasured = 0.0;
    double angleRad = 0.0;
    long long counts = 0;
    double voltage = 0.0;
};

class Firmware {
public:
    explicit Firmware(WheelchairVirtualDevice::Shared &s)
        : m_s(s)
    {
        m_left.model = wheelchair::paperLeftMotor();
        m_right.model = wheelchair::paperRightMotor();
        QString why;
        const auto flash = s.params.flashPath.isEmpty() ? std::nullopt
                                                        : WheelchairVirtualDevice::readFlashFile(s.params.flashPath, &why);
        if (flash) {
            m_ram = *flash;
            m_flashHash = paramSetHash(*flash);
            s.log(QStringLiteral("parameters loaded from flash %1 (hash %2)").arg(s.params.flashPath).arg(m_flashHash, 8, 16, QLatin1Char('0')));
        } else {
            m_ram = defaultParamValues();
            m_flashHash = 0;
            s.log(QStringLiteral("defaults in RAM (%1)").arg(s.params.flashPath.isEmpty() ? QStringLiteral("no flash file given") : why));
        }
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
            if (!m_hung && m_telemetry && now >= m_nextTelemetryS) {
                sendTelemetry(now);
                m_nextTelemetryS += TelemetryPeriodMs / 1000.0;
                if (m_nextTelemetryS < now)
                    m_nextTelemetryS = now + TelemetryPeriodMs / 1000.0;
            }
            if (m_decoder.buffered() > 0 && now - m_lastByteS > InterByteTimeoutMs / 1000.0)
                m_decoder.discardPartial();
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
            for (const auto &ev : m_decoder.feed(QByteArrayView(buf, n))) {
                if (ev.error) {
                    m_s.update([](WheelchairDeviceStatus &st) { ++st.badFrames; });
                    nack(ev.error->typeByte, ev.error->seq, ev.error->code);
                } else if (ev.frame) {
                    onFrame(*ev.frame);
                }
                if (m_hung || m_disconnected)
                    return;
            }
        }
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
            if (std::uint8_t(f.payload[0]) != ProtocolMajor) {
                nack(f.type, f.seq, NackCode::VersionMismatch);
                return;
            }
            IdentityInfo id;
            id.firmwareMajor = 1;
            id.serial = m_s.params.serial;
            id.capabilities = CapTelemetry | CapSipPuff | (m_s.params.flashPath.isEmpty() ? 0u : CapFlash);
            id.paramCount = std::uint8_t(table.size());
            send(MsgType::Identity, f.seq, encodeIdentity(id));
            return;
        }
        case MsgType::Read:
        case MsgType::Write: {
            if (!expect(MsgType(f.type) == MsgType::Read ? 1 : 5))
                return;
            const ParamSpec *spec = findParam(std::uint8_t(f.payload[0]));
            if (!spec) {
                nack(f.type, f.seq, NackCode::UnknownParam);
                return;
            }
            const std::size_t i = std::size_t(spec - table.data());
            std::uint8_t status = 0;
            if (MsgType(f.type) == MsgType::Write) {
                const WriteOutcome o = applyWriteRule(m_ram, i, decodeValue(spec->type, QByteArrayView(f.payload).sliced(1, 4)));
                m_ram[i] = o.value;
                status = std::uint8_t(o.status);
                applyParams();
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
            if (auto e = WheelchairVirtualDevice::writeFlashFile(m_s.params.flashPath, m_ram)) {
                m_s.log(*e);
                nack(f.type, f.seq, NackCode::FlashError);
                return;
            }
            m_flashHash = paramSetHash(m_ram);
            m_s.update([](WheelchairDeviceStatus &st) { ++st.commits; });
            m_s.log(QStringLiteral("committed to flash (hash %1)").arg(m_flashHash, 8, 16, QLatin1Char('0')));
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
            const std::uint32_t ram = paramSetHash(m_ram);
            QByteArray b;
            for (std::uint32_t h : {ram, m_flashHash})
                for (int k = 0; k < 4; ++k)
                    b.append(char((h >> (8 * k)) & 0xFF));
            b.append(char(ram != m_flashHash ? 1 : 0));
            send(MsgType::Hash, f.seq, b);
            return;
        }
        case MsgType::Telemetry: {
            if (!expect(1))
                return;
            m_telemetry = f.payload[0] != 0;
            m_nextTelemetryS = std::chrono::duration<double>(Clock::now() - m_start).count();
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
        const std::uint32_t ram = paramSetHash(m_ram);
        const double pulse = PulseAmplitude * param("sp_full_scale");
        m_s.update([&](WheelchairDeviceStatus &st) {
            st.ramHash = ram;
            st.flashHash = m_flashHash;
            st.pulseFlow = pulse;
        });
    }

    void applyParams() { publish(); }

    double param(const char *key) const { return paramValue(m_ram, key); }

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

    double flowAt(double t) const
    {
        const auto &pts = m_s.params.flowScript.points;
        double value = 0.0;
        const FlowScriptPoint *prev = nullptr;
        const wheelchair::SipPuffParams decoder = sipPuffParams(m_ram);
        for (const FlowScriptPoint &p : pts) {
            if (p.command) {
                // The pulse a user makes for the command, as the sip-and-puff view synthesizes it.
                const auto pulse = wheelchair::commandPulse(wheelchair::DriveCommand(*p.command), p.tS, decoder, PulseAmplitude);
                if (t >= pulse.startS && t < pulse.startS + pulse.durationS + PulseEdgeS)
                    return wheelchair::flowPulseAt(pulse, PulseEdgeS, t);
                continue;
            }
            if (p.tS > t) {
                if (prev && p.tS > prev->tS)
                    return *prev->flow + (*p.flow - *prev->flow) * (t - prev->tS) / (p.tS - prev->tS);
                return prev ? *prev->flow : value;
            }
            prev = &p;
            value = *p.flow;
        }
        return value;
    }

    void stepLoop(Loop &l, double tsParam, double kp, double ki, double kd, double refShaft, double pwmLimit)
    {
        if (!l.motor || std::abs(l.ts - tsParam) > 1e-12) {
            l.ts = tsParam;
            const double speed = l.motor ? l.motor->speed() : 0.0;
            l.motor.emplace(l.model, l.ts);
            l.motor->reset(speed);
        }
        const double e = refShaft - l.measured;
        const double p = kp * e;
        const double d = kd / l.ts * (l.prevMeasured - l.measured);
        double u = p + l.integral + d;
        const bool saturated = std::abs(u) >= pwmLimit;
        if (!saturated || (u > 0) != (e > 0))
            l.integral += ki * l.ts * e;
        u = std::clamp(p + l.integral + d, -pwmLimit, pwmLimit);
        l.voltage = u;
        l.prevMeasured = l.measured;
        const double before = l.motor->speed();
        l.motor->step(u);
        l.angleRad += 0.5 * (before + l.motor->speed()) * l.ts;
        const long long counts = (long long)std::floor(l.angleRad / (2.0 * std::numbers::pi) * EncoderCountsPerRev);
        l.measured = double(counts - l.counts) * 2.0 * std::numbers::pi / EncoderCountsPerRev / l.ts;
        l.counts = counts;
    }

    void simulate(double now)
    {
        // The flow sensor and the decoder.
        while (m_nextFlowS <= now) {
            m_flowT.push_back(m_nextFlowS);
            m_flow.push_back(sensorAt(m_nextFlowS));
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
                if (c.startS > m_lastPulseEndS + FlowSampleS * 1.5 && c.startS > m_flowT.front() + 0.1) {
                    m_lastPulseEndS = c.startS + c.durationS;
                    m_command = int(c.command);
                    ++m_commandCount;
                    m_s.update([](WheelchairDeviceStatus &st) { ++st.commandsDecoded; });
                    wheelchair::CommandSpeeds cs;
                    cs.cruiseSpeedMS = param("cruise_speed_m_s");
                    cs.reverseSpeedMS = param("reverse_speed_m_s");
                    cs.turnRateRadS = param("turn_rate_rad_s");
                    m_target = wheelchair::setPointFor(c.command, cs, m_target);
                    m_target.vMS = std::clamp(m_target.vMS, -param("max_speed_m_s"), param("max_speed_m_s"));
                    m_target.wRadS = std::clamp(m_target.wRadS, -param("max_turn_rate_rad_s"), param("max_turn_rate_rad_s"));
                    m_s.log(QStringLiteral("decoded %1 at %2 s").arg(wheelchair::driveCommandKey(c.command)).arg(c.tS, 0, 'f', 2));
                }
            }
        }
        // The speed loops, each at its own period; at most 0.2 s of catch-up after a stall.
        const double gear = param("gear_ratio");
        const wheelchair::ChairGeometry g{param("wheel_radius_m"), param("track_width_m")};
        for (int k = 0; k < 2; ++k) {
            Loop &l = k == 0 ? m_left : m_right;
            const char *ts = k == 0 ? "left_ts_s" : "right_ts_s";
            if (l.nextS < now - 0.2)
                l.nextS = now - 0.2;
            while (l.nextS <= now) {
                const double dt = param(ts);
                if (k == 0) {
                    // The reference ramps run with the left loop.
                    auto ramp = [&](double &x, double target, double rate) {
                        x += std::clamp(target - x, -rate * dt, rate * dt);
                    };
                    ramp(m_ref.vMS, m_target.vMS, param("max_accel_m_s2"));
                    ramp(m_ref.wRadS, m_target.wRadS, param("max_ang_accel_rad_s2"));
                    m_wheelRef = wheelchair::inverseKinematics(g, m_ref);
                }
                const double ref = (k == 0 ? m_wheelRef.leftRadS : m_wheelRef.rightRadS) * gear;
                const char *kp = k == 0 ? "left_kp" : "right_kp";
                const char *ki = k == 0 ? "left_ki" : "right_ki";
                const char *kd = k == 0 ? "left_kd" : "right_kd";
                stepLoop(l, dt, param(kp), param(ki), param(kd), ref, param("pwm_limit_v"));
                l.nextS += dt;
            }
        }
    }

    void sendTelemetry(double now)
    {
        const double gear = param("gear_ratio");
        const double pwm = param("pwm_limit_v");
        TelemetrySample s;
        s.counter = m_telemetryCounter++;
        s.timeMs = std::uint32_t(now * 1000.0);
        s.wheelLeftRadS = float(m_left.measured / gear);
        s.wheelRightRadS = float(m_right.measured / gear);
        s.refLeftRadS = float(m_wheelRef.leftRadS);
        s.refRightRadS = float(m_wheelRef.rightRadS);
        s.dutyLeft = float(m_left.voltage / pwm);
        s.dutyRight = float(m_right.voltage / pwm);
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
    double m_nextTelemetryS = 0.0;
    std::uint32_t m_telemetryCounter = 0;
    double m_lastByteS = 0.0;
    Loop m_left, m_right;
    wheelchair::BodySpeed m_target, m_ref;
    wheelchair::WheelSpeeds m_wheelRef;
    std::deque<double> m_flowT, m_flow;
    double m_nextFlowS = 0.0;
    double m_nextDecodeS = 0.0;
    double m_lastPulseEndS = -1.0;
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
    const PtyLink pty = openPtyLink(params.linkPath, B115200);
    switch (pty.failure) {
    case PtyLink::Failure::None: break;
    case PtyLink::Failure::PathIsNotALink:
        return tr("%1 exists and is not a link; choose another path for the virtual chair.").arg(params.linkPath);
    case PtyLink::Failure::CreateLink:
        return tr("Cannot create the link %1: %2.").arg(params.linkPath, pty.systemError);
    case PtyLink::Failure::CreatePty:
        return tr("Cannot create a pseudo-terminal: %1.").arg(pty.systemError);
    }
    shared->masterFd = pty.masterFd;
    m_slaveName = pty.slaveName;
    m_linkPath = params.linkPath;
    m_shared = shared;
    shared->status.running = true;
    m_thread = std::thread([shared] {
        {
            Firmware fw(*shared);
            fw.run();
        }
        // A disconnect fault closes the line: the client's reads fail from now on.
        if (!shared->stop.load()) {
            std::lock_guard lock(shared->mutex);
            if (shared->masterFd >= 0) {
                ::close(shared->masterFd);
                shared->masterFd = -1;
            }
        }
        shared->update([](WheelchairDeviceStatus &st) { st.running = false; });
    });
    return std::nullopt;
}

void WheelchairVirtualDevice::stop()
{
    if (!m_shared)
        return;
    m_shared->stop = true;
    if (m_thread.joinable())
        m_thread.join();
    if (m_shared->masterFd >= 0)
        ::close(m_shared->masterFd);
    m_shared->masterFd = -1;
    removePtyLink(m_linkPath, m_slaveName);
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
    std::lock_guard lock(m_shared->mutex);
    return m_shared->status;
}

} // namespace rehab::device
