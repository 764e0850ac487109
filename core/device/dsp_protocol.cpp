// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP's serial protocol: frame codec with resynchronisation, parameter table and write rule, payloads.
#include "core/device/dsp_protocol.h"

#include "core/device/crc16.h"
#include "core/wheelchair/drive_simulator.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rehab::device::dsp {

namespace {
QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::device::dsp", s);
}

void putU32(QByteArray &b, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b.append(char((v >> (8 * i)) & 0xFF));
}
void putU16(QByteArray &b, std::uint16_t v)
{
    b.append(char(v & 0xFF));
    b.append(char(v >> 8));
}
std::uint32_t getU32(QByteArrayView b, qsizetype at)
{
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= std::uint32_t(std::uint8_t(b[at + i])) << (8 * i);
    return v;
}
std::uint16_t getU16(QByteArrayView b, qsizetype at)
{
    return std::uint16_t(std::uint8_t(b[at]) | (std::uint16_t(std::uint8_t(b[at + 1])) << 8));
}
void putF32(QByteArray &b, float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    putU32(b, u);
}
float getF32(QByteArrayView b, qsizetype at)
{
    const std::uint32_t u = getU32(b, at);
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}
} // namespace

bool isKnownHostType(std::uint8_t t)
{
    return t >= std::uint8_t(MsgType::Hello) && t <= std::uint8_t(MsgType::Telemetry);
}

QString nackCodeText(std::uint8_t code)
{
    switch (NackCode(code)) {
    case NackCode::BadCrc: return tr("the frame's CRC did not match (the line corrupted it)");
    case NackCode::BadLength: return tr("the frame's length byte is above the largest payload");
    case NackCode::UnknownType: return tr("the device does not know the message type");
    case NackCode::BadPayload: return tr("the payload's size does not fit the message type");
    case NackCode::UnknownParam: return tr("the device has no parameter with that id");
    case NackCode::FlashError: return tr("writing the flash failed; the previous set is still in flash");
    case NackCode::VersionMismatch: return tr("the device speaks another major protocol version");
    }
    return tr("unknown error code %1").arg(code);
}

QString writeStatusText(std::uint8_t status)
{
    switch (WriteStatus(status)) {
    case WriteStatus::Ok: return tr("stored as sent");
    case WriteStatus::Clamped: return tr("outside the range: the device holds the nearest limit");
    case WriteStatus::RefusedNotFinite: return tr("refused: not a finite number");
    case WriteStatus::RefusedInconsistent: return tr("refused: inconsistent with the other sip-and-puff parameters");
    case WriteStatus::Rounded: return tr("rounded to an integer");
    }
    return tr("unknown status %1").arg(status);
}

QByteArray encodeFrame(const Frame &f)
{
    QByteArray b;
    b.reserve(HeaderBytes + f.payload.size() + CrcBytes);
    b.append(char(StartByte));
    b.append(char(std::uint8_t(std::min<qsizetype>(f.payload.size(), MaxPayload))));
    b.append(char(f.type));
    b.append(char(f.seq));
    b.append(f.payload.left(MaxPayload));
    const std::uint16_t crc = crc16CcittFalse(QByteArrayView(b).sliced(1));
    b.append(char(crc >> 8));
    b.append(char(crc & 0xFF));
    return b;
}

std::vector<FrameDecoder::Event> FrameDecoder::feed(QByteArrayView bytes)
{
    std::vector<Event> out;
    qsizetype pos = 0;
    while (pos < bytes.size() || !m_buf.isEmpty()) {
        // Top the buffer up to what the frame in it needs (never beyond MaxFrameBytes).
        if (m_buf.isEmpty()) {
            while (pos < bytes.size() && std::uint8_t(bytes[pos]) != StartByte) {
                ++pos;
                ++m_garbage;
            }
            if (pos >= bytes.size())
                break;
        }
        qsizetype need = HeaderBytes;
        if (m_buf.size() >= 2)
            need = std::uint8_t(m_buf[1]) > MaxPayload ? 2 : HeaderBytes + std::uint8_t(m_buf[1]) + CrcBytes;
        const qsizetype take = std::min(need - m_buf.size(), bytes.size() - pos);
        if (take > 0) {
            m_buf.append(bytes.sliced(pos, take).data(), take);
            pos += take;
        }
        if (m_buf.size() >= 2 && std::uint8_t(m_buf[1]) > MaxPayload) {
            out.push_back({std::nullopt, FrameError{NackCode::BadLength, 0, 0}});
            m_buf.remove(0, 1);
            ++m_garbage;
        } else if (m_buf.size() >= 2 && m_buf.size() >= HeaderBytes + std::uint8_t(m_buf[1]) + CrcBytes) {
            // After a resync the buffer may hold more than this frame: the rest stays for the next round.
            const int len = std::uint8_t(m_buf[1]);
            const std::uint16_t want = crc16CcittFalse(QByteArrayView(m_buf).sliced(1, 3 + len));
            const std::uint16_t got = std::uint16_t((std::uint8_t(m_buf[4 + len]) << 8) | std::uint8_t(m_buf[5 + len]));
            if (want == got) {
                out.push_back({Frame{std::uint8_t(m_buf[2]), std::uint8_t(m_buf[3]), m_buf.mid(4, len)}, std::nullopt});
                m_buf.remove(0, HeaderBytes + len + CrcBytes);
            } else {
                out.push_back({std::nullopt, FrameError{NackCode::BadCrc, std::uint8_t(m_buf[2]), std::uint8_t(m_buf[3])}});
                m_buf.remove(0, 1);
                ++m_garbage;
            }
        } else if (take <= 0 && pos >= bytes.size()) {
            break; // waiting for more bytes
        }
        // After dropping a start byte, look for the next start byte inside what was buffered.
        if (!m_buf.isEmpty() && std::uint8_t(m_buf[0]) != StartByte) {
            const qsizetype next = m_buf.indexOf(char(StartByte));
            const qsizetype drop = next < 0 ? m_buf.size() : next;
            m_garbage += int(drop);
            m_buf.remove(0, drop);
        }
        if (m_buf.isEmpty() && pos >= bytes.size())
            break;
    }
    return out;
}

std::vector<FrameDecoder::Event> FrameDecoder::expirePartial()
{
    if (m_buf.isEmpty())
        return {};
    const QByteArray rest = m_buf.mid(1);
    m_buf.clear();
    ++m_garbage;
    return feed(rest);
}

bool FrameDecoder::discardPartial()
{
    if (m_buf.isEmpty())
        return false;
    m_garbage += int(m_buf.size());
    m_buf.clear();
    return true;
}

const std::vector<ParamSpec> &paramTable()
{
    static const std::vector<ParamSpec> table = [] {
        const wheelchair::ChairParams chair = wheelchair::defaultChair();
        const control::PidGains l = wheelchair::defaultSpeedGains(chair.left, 1e-3);
        const control::PidGains r = wheelchair::defaultSpeedGains(chair.right, 1e-3);
        const wheelchair::SipPuffParams sp;
        const wheelchair::CommandSpeeds cs;
        auto f = [](float x) { return double(x); };
        return std::vector<ParamSpec>{
            {1, "wheel_radius_m", ParamType::F32, "m", 0.05, 0.5, f(float(chair.geometry.wheelRadiusM)), "R, drive wheel radius"},
            {2, "track_width_m", ParamType::F32, "m", 0.2, 1.2, f(float(chair.geometry.trackWidthM)), "D, distance between the drive wheels"},
            {3, "gear_ratio", ParamType::F32, "-", 1.0, 200.0, f(float(chair.gearRatio)), "m, motor (encoder) turns per wheel turn"},
            {4, "left_kp", ParamType::F32, "V/(rad/s)", 0.0, 100.0, f(float(l.kp)), "left speed loop Kp (shaft speed in, volts out)"},
            {5, "left_ki", ParamType::F32, "V/rad", 0.0, 1000.0, f(float(l.ki)), "left speed loop Ki"},
            {6, "left_kd", ParamType::F32, "V.s/rad", 0.0, 10.0, f(float(l.kd)), "left speed loop Kd (on the measurement)"},
            {7, "left_ts_s", ParamType::F32, "s", 0.0005, 0.02, f(float(1e-3)), "left speed loop sampling period"},
            {8, "right_kp", ParamType::F32, "V/(rad/s)", 0.0, 100.0, f(float(r.kp)), "right speed loop Kp"},
            {9, "right_ki", ParamType::F32, "V/rad", 0.0, 1000.0, f(float(r.ki)), "right speed loop Ki"},
            {10, "right_kd", ParamType::F32, "V.s/rad", 0.0, 10.0, f(float(r.kd)), "right speed loop Kd (on the measurement)"},
            {11, "right_ts_s", ParamType::F32, "s", 0.0005, 0.02, f(float(1e-3)), "right speed loop sampling period"},
            {12, "max_speed_m_s", ParamType::F32, "m/s", 0.1, 3.0, f(float(chair.maxSpeedMS)), "limit on V"},
            {13, "max_turn_rate_rad_s", ParamType::F32, "rad/s", 0.1, 3.0, f(float(chair.maxTurnRateRadS)), "limit on W"},
            {14, "max_accel_m_s2", ParamType::F32, "m/s^2", 0.05, 3.0, f(float(chair.maxAccelerationMS2)), "ramp on the V reference"},
            {15, "max_ang_accel_rad_s2", ParamType::F32, "rad/s^2", 0.1, 10.0, f(float(chair.maxAngularAccelerationRadS2)), "ramp on the W reference"},
            {16, "pwm_limit_v", ParamType::F32, "V", 1.0, 48.0, f(float(chair.pwmLimitV)), "largest armature voltage (duty 1 = this)"},
            {17, "cruise_speed_m_s", ParamType::F32, "m/s", 0.05, 3.0, f(float(cs.cruiseSpeedMS)), "V after 'forward'"},
            {18, "reverse_speed_m_s", ParamType::F32, "m/s", 0.05, 3.0, f(float(cs.reverseSpeedMS)), "|V| after 'backward'"},
            {19, "turn_rate_rad_s", ParamType::F32, "rad/s", 0.05, 3.0, f(float(cs.turnRateRadS)), "|W| after 'left'/'right'"},
            {20, "sp_full_scale", ParamType::F32, "sensor units", 0.001, 100000.0, f(float(sp.fullScale)), "flow sensor full scale"},
            {21, "sp_threshold", ParamType::F32, "fraction", 0.01, 0.95, f(float(sp.threshold)), "pulse threshold, fraction of full scale"},
            {22, "sp_hysteresis", ParamType::F32, "fraction", 0.0, 0.5, f(float(sp.hysteresis)), "hysteresis, fraction of full scale (< threshold)"},
            {23, "sp_short_ms", ParamType::U32, "ms", 100, 5000, sp.shortS * 1000.0, "short window centre (stop)"},
            {24, "sp_medium_ms", ParamType::U32, "ms", 100, 5000, sp.mediumS * 1000.0, "medium window centre (forward / left)"},
            {25, "sp_long_ms", ParamType::U32, "ms", 100, 5000, sp.longS * 1000.0, "long window centre (backward / right)"},
            {26, "sp_tolerance_ms", ParamType::U32, "ms", 10, 1000, sp.toleranceS * 1000.0, "half width of each window"},
            {27, "sp_min_gap_ms", ParamType::U32, "ms", 0, 1000, sp.minGapS * 1000.0, "dips shorter than this belong to the pulse"},
            // Protocol 2.0: the rest of the active driving profile (docs/dsp-protocol.md section 5).
            {28, "decel_m_s2", ParamType::F32, "m/s^2", 0.05, 3.0, f(float(chair.maxAccelerationMS2)), "ramp on the V reference while |V| shrinks (braking)"},
            {29, "tremor_damping_pct", ParamType::F32, "%", 0.0, 100.0, 0.0, "low-pass on the command, time constant pct/100 x 1 s (0: off)"},
            {30, "sp_hard_threshold", ParamType::F32, "fraction", 0.0, 1.0, 0.0, "hard puff/sip: stop at once above it (0: none; else > sp_threshold)"},
            {31, "turn_while_moving", ParamType::U32, "-", 0, 1, 0.0, "1: 'left'/'right' keep V; 0: stop first, then turn on the spot"},
        };
    }();
    return table;
}

double paramMin(const ParamSpec &p)
{
    return representable(p.type, p.minValue);
}

double paramMax(const ParamSpec &p)
{
    return representable(p.type, p.maxValue);
}

const ParamSpec *findParam(std::uint8_t id)
{
    for (const ParamSpec &p : paramTable())
        if (p.id == id)
            return &p;
    return nullptr;
}

const ParamSpec *findParam(const QString &key)
{
    for (const ParamSpec &p : paramTable())
        if (key == QLatin1String(p.key))
            return &p;
    return nullptr;
}

ParamValues defaultParamValues()
{
    ParamValues v;
    for (const ParamSpec &p : paramTable())
        v.push_back(representable(p.type, p.defaultValue));
    return v;
}

double representable(ParamType type, double value)
{
    if (type == ParamType::U32)
        return std::round(std::clamp(value, 0.0, 4294967295.0));
    return double(float(value));
}

QByteArray encodeValue(ParamType type, double value)
{
    QByteArray b;
    if (type == ParamType::U32)
        putU32(b, std::uint32_t(representable(type, value)));
    else
        putF32(b, float(value));
    return b;
}

double decodeValue(ParamType type, QByteArrayView four)
{
    return type == ParamType::U32 ? double(getU32(four, 0)) : double(getF32(four, 0));
}

std::uint32_t paramSetHash(const ParamValues &values)
{
    QByteArray bytes;
    const auto &table = paramTable();
    for (std::size_t i = 0; i < table.size() && i < values.size(); ++i) {
        bytes.append(char(table[i].id));
        bytes.append(char(table[i].type));
        bytes.append(encodeValue(table[i].type, values[i]));
    }
    return crc32IsoHdlc(bytes);
}

WriteOutcome applyWriteRule(const ParamValues &current, std::size_t index, double requested)
{
    const ParamSpec &p = paramTable().at(index);
    if (!std::isfinite(requested))
        return {current[index], WriteStatus::RefusedNotFinite};
    WriteOutcome o{requested, WriteStatus::Ok};
    // The limits are float32 values, as the device holds them: f32(1.2) is inside 0.2 .. 1.2.
    const double lo = paramMin(p), hi = paramMax(p);
    if (requested < lo || requested > hi) {
        o.value = std::clamp(requested, lo, hi);
        o.status = WriteStatus::Clamped;
    }
    if (p.type == ParamType::U32 && o.value != std::round(o.value)) {
        o.value = std::round(o.value);
        if (o.status == WriteStatus::Ok)
            o.status = WriteStatus::Rounded;
    }
    o.value = representable(p.type, o.value);
    // Cross-parameter rules: the windows stay ordered and apart, the hysteresis stays below the threshold.
    ParamValues next = current;
    next[index] = o.value;
    if (sipPuffProblem(next))
        return {current[index], WriteStatus::RefusedInconsistent};
    return o;
}

BootCheck checkBootSet(const ParamValues &fromFlash)
{
    const auto &table = paramTable();
    const ParamValues defaults = defaultParamValues();
    BootCheck c;
    c.values = fromFlash;
    c.values.resize(table.size(), 0.0);
    std::vector<bool> replaced(table.size(), false);
    for (std::size_t i = 0; i < table.size(); ++i) {
        const ParamSpec &p = table[i];
        const double v = c.values[i];
        const bool ok = std::isfinite(v) && v >= paramMin(p) && v <= paramMax(p) && (p.type != ParamType::U32 || v == std::round(v));
        if (!ok) {
            c.values[i] = defaults[i];
            replaced[i] = true;
        }
    }
    if (sipPuffProblem(c.values)) {
        for (std::size_t i = 0; i < table.size(); ++i)
            if (QByteArrayView(table[i].key).startsWith("sp_")) {
                replaced[i] = replaced[i] || c.values[i] != defaults[i];
                c.values[i] = defaults[i];
            }
    }
    for (std::size_t i = 0; i < table.size(); ++i)
        if (replaced[i])
            c.replacedIds.push_back(table[i].id);
    return c;
}

bool sipPuffProblem(const ParamValues &values)
{
    const double hard = paramValue(values, "sp_hard_threshold");
    return validateSipPuffParams(sipPuffParams(values)).has_value()
           || (hard != 0.0 && !(hard > paramValue(values, "sp_threshold")));
}

double paramValue(const ParamValues &values, const char *key)
{
    const ParamSpec *s = findParam(QString::fromLatin1(key));
    return s ? values.at(std::size_t(s - paramTable().data())) : 0.0;
}

wheelchair::SipPuffParams sipPuffParams(const ParamValues &v)
{
    wheelchair::SipPuffParams p;
    p.fullScale = paramValue(v, "sp_full_scale");
    p.threshold = paramValue(v, "sp_threshold");
    p.hysteresis = paramValue(v, "sp_hysteresis");
    p.shortS = paramValue(v, "sp_short_ms") / 1000.0;
    p.mediumS = paramValue(v, "sp_medium_ms") / 1000.0;
    p.longS = paramValue(v, "sp_long_ms") / 1000.0;
    p.toleranceS = paramValue(v, "sp_tolerance_ms") / 1000.0;
    p.minGapS = paramValue(v, "sp_min_gap_ms") / 1000.0;
    return p;
}

QByteArray encodeIdentity(const IdentityInfo &i)
{
    QByteArray b;
    b.append(char(i.protocolMajor));
    b.append(char(i.protocolMinor));
    b.append(char(i.firmwareMajor));
    b.append(char(i.firmwareMinor));
    b.append(char(i.firmwarePatch));
    QByteArray serial = i.serial.left(16);
    serial.append(QByteArray(16 - serial.size(), '\0'));
    b.append(serial);
    putU32(b, i.capabilities);
    b.append(char(i.paramCount));
    return b;
}

std::optional<IdentityInfo> decodeIdentity(QByteArrayView p)
{
    if (p.size() != IdentityPayloadBytes)
        return std::nullopt;
    IdentityInfo i;
    i.protocolMajor = std::uint8_t(p[0]);
    i.protocolMinor = std::uint8_t(p[1]);
    i.firmwareMajor = std::uint8_t(p[2]);
    i.firmwareMinor = std::uint8_t(p[3]);
    i.firmwarePatch = std::uint8_t(p[4]);
    QByteArray serial = p.sliced(5, 16).toByteArray();
    const qsizetype nul = serial.indexOf('\0');
    i.serial = nul < 0 ? serial : serial.left(nul);
    i.capabilities = getU32(p, 21);
    i.paramCount = std::uint8_t(p[25]);
    return i;
}

QByteArray encodeValueReply(const ValueReply &v)
{
    QByteArray b;
    b.append(char(v.id));
    b.append(char(v.status));
    b.append(char(v.type));
    b.append(encodeValue(v.type, v.value));
    return b;
}

std::optional<ValueReply> decodeValueReply(QByteArrayView p)
{
    if (p.size() != ValuePayloadBytes)
        return std::nullopt;
    const std::uint8_t type = std::uint8_t(p[2]);
    if (type != std::uint8_t(ParamType::F32) && type != std::uint8_t(ParamType::U32))
        return std::nullopt;
    ValueReply v{std::uint8_t(p[0]), std::uint8_t(p[1]), ParamType(type), 0.0};
    v.value = decodeValue(v.type, p.sliced(3, 4));
    return v;
}

QByteArray encodeTelemetry(const TelemetrySample &s)
{
    QByteArray b;
    putU32(b, s.counter);
    putU32(b, s.timeMs);
    for (float f : {s.wheelLeftRadS, s.wheelRightRadS, s.refLeftRadS, s.refRightRadS, s.dutyLeft, s.dutyRight, s.flow})
        putF32(b, f);
    b.append(char(s.command));
    putU16(b, s.commandCount);
    return b;
}

std::optional<TelemetrySample> decodeTelemetry(QByteArrayView p)
{
    if (p.size() != TelemetryPayloadBytes)
        return std::nullopt;
    TelemetrySample s;
    s.counter = getU32(p, 0);
    s.timeMs = getU32(p, 4);
    float *fields[] = {&s.wheelLeftRadS, &s.wheelRightRadS, &s.refLeftRadS, &s.refRightRadS, &s.dutyLeft, &s.dutyRight, &s.flow};
    for (int i = 0; i < 7; ++i)
        *fields[i] = getF32(p, 8 + 4 * i);
    s.command = std::uint8_t(p[36]);
    s.commandCount = getU16(p, 37);
    return s;
}

QString commandName(std::uint8_t command)
{
    static const char *names[] = {"stop", "forward", "backward", "left", "right"};
    return command < 5 ? QString::fromLatin1(names[command]) : QStringLiteral("?");
}

} // namespace rehab::device::dsp
