// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP's serial protocol (docs/dsp-protocol.md): frames, message types, the parameter table, payload codecs.
#pragma once

#include "core/wheelchair/sip_puff_decoder.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::device::dsp {

constexpr int BaudRate = 115200;
constexpr std::uint8_t StartByte = 0xA5;
constexpr int HeaderBytes = 4;                 ///< start, length, type, sequence
constexpr int CrcBytes = 2;
constexpr int MaxPayload = 200;                ///< a length byte above it is a bad frame
constexpr int MaxFrameBytes = HeaderBytes + MaxPayload + CrcBytes;
constexpr int InterByteTimeoutMs = 50;         ///< a partial frame older than this is discarded
constexpr int ReplyTimeoutMs = 250;            ///< the host's wait for an answer before a retry
constexpr int MaxRetries = 3;                  ///< retries after the first try (same sequence number)
/// 2.0: the driving profile's parameters 28-31 (a new parameter count and hash: a major version, section 4).
constexpr std::uint8_t ProtocolMajor = 2;
constexpr std::uint8_t ProtocolMinor = 0;
constexpr int Protocol1ParamCount = 27; ///< the parameters of protocol 1.x (ids 1-27), for the virtual 1.0 chair
constexpr int TelemetryPeriodMs = 20;          ///< 50 Hz

enum class MsgType : std::uint8_t {
    Hello = 0x01,          ///< host: u8 major, u8 minor
    Read = 0x02,           ///< host: u8 id
    Write = 0x03,          ///< host: u8 id, 4-byte value
    Commit = 0x04,         ///< host: empty
    GetHash = 0x05,        ///< host: empty
    Telemetry = 0x06,      ///< host: u8 enable (0/1)
    Ack = 0x80,            ///< device: u8 acknowledged type
    Identity = 0x81,       ///< device: see IdentityInfo
    Value = 0x82,          ///< device: u8 id, u8 status, u8 type, 4-byte value
    Committed = 0x84,      ///< device: u32 hash of the set now in flash
    Hash = 0x85,           ///< device: u32 RAM hash, u32 flash hash, u8 dirty
    TelemetryData = 0x90,  ///< device, unsolicited: see TelemetrySample
    Nack = 0x7F,           ///< device: u8 offending type, u8 code
};
bool isKnownHostType(std::uint8_t t);

enum class NackCode : std::uint8_t {
    BadCrc = 0x01,
    BadLength = 0x02,      ///< length byte above MaxPayload
    UnknownType = 0x03,
    BadPayload = 0x04,     ///< the payload's size does not fit the type
    UnknownParam = 0x05,
    FlashError = 0x06,
    VersionMismatch = 0x07,
};
QString nackCodeText(std::uint8_t code);

enum class WriteStatus : std::uint8_t {
    Ok = 0x00,
    Clamped = 0x01,        ///< the value was outside the range; the device holds the nearest limit
    RefusedNotFinite = 0x02,
    RefusedInconsistent = 0x03, ///< it would break short < medium < long, or hysteresis < threshold
    Rounded = 0x04,        ///< an integer parameter got a value with a fraction; it holds the nearest integer
};
QString writeStatusText(std::uint8_t status);

struct Frame {
    std::uint8_t type = 0;
    std::uint8_t seq = 0;
    QByteArray payload;
};

/// A complete frame on the wire: A5 len type seq payload crc_hi crc_lo (CRC over len..payload).
QByteArray encodeFrame(const Frame &f);

/// What the decoder found that was not a good frame. typeByte/seq are as received (may be garbage).
struct FrameError {
    NackCode code = NackCode::BadCrc;
    std::uint8_t typeByte = 0;
    std::uint8_t seq = 0;
};

/// Turns a byte stream into frames: split reads, several frames per read, garbage between frames. The buffer
/// never holds more than MaxFrameBytes; a bad frame drops only its start byte and the search resumes after it.
class FrameDecoder {
public:
    struct Event {
        std::optional<Frame> frame;
        std::optional<FrameError> error;
    };
    /// Feeds bytes; returns frames and errors in the order they complete.
    std::vector<Event> feed(QByteArrayView bytes);
    /// Drops a partial frame (after InterByteTimeoutMs of silence); true if there was one.
    bool discardPartial();
    /// The device's inter-byte timeout: drops only the start byte of the partial frame and searches the bytes
    /// after it again, so that a request behind a stray 0xA5 is found (its frames and errors); an unfinished frame
    /// found there stays buffered.
    std::vector<Event> expirePartial();
    int buffered() const { return int(m_buf.size()); }
    int garbageBytes() const { return m_garbage; }

private:
    QByteArray m_buf;
    int m_garbage = 0;
};

// --- parameters -----------------------------------------------------------------------------------------

enum class ParamType : std::uint8_t { F32 = 1, U32 = 2 };

struct ParamSpec {
    std::uint8_t id;
    const char *key;
    ParamType type;
    const char *unit;
    double minValue;
    double maxValue;
    double defaultValue;
    const char *description;
};

const std::vector<ParamSpec> &paramTable();
/// The range limits as the device holds them: float32 for F32 (the float nearest the table's decimal), exact for U32.
double paramMin(const ParamSpec &p);
double paramMax(const ParamSpec &p);
const ParamSpec *findParam(std::uint8_t id);
const ParamSpec *findParam(const QString &key);

/// Every parameter's value in table order, as the device holds them (floats as float32, integers exact).
using ParamValues = std::vector<double>;
ParamValues defaultParamValues();

/// The value of the parameter `key` in a set (0 when there is no such key).
double paramValue(const ParamValues &values, const char *key);
/// True when the sip-and-puff parameters together break the rules of section 5 (the decoder's, and a hard threshold
/// that is neither 0 nor above sp_threshold).
bool sipPuffProblem(const ParamValues &values);
/// The decoder's parameters held in a set (the DSP runs the same decoder as the workbench).
wheelchair::SipPuffParams sipPuffParams(const ParamValues &values);

/// The 4 value bytes of a parameter, little-endian (float32 IEEE 754 or u32).
QByteArray encodeValue(ParamType type, double value);
double decodeValue(ParamType type, QByteArrayView fourBytes);
/// The value as the device will hold it (float32 rounding for F32).
double representable(ParamType type, double value);

/// Parameter-set hash: CRC-32/ISO-HDLC over, for every parameter in ascending id, id (1 byte), type (1 byte)
/// and the 4 value bytes.
std::uint32_t paramSetHash(const ParamValues &values);

/// The device's write rule: the value it will hold and the status; `current` is the whole set before the write.
struct WriteOutcome {
    double value = 0.0;
    WriteStatus status = WriteStatus::Ok;
};
WriteOutcome applyWriteRule(const ParamValues &current, std::size_t index, double requested);

/// The boot check of a set loaded from flash, by the same rules as a write: a value that is not finite, outside its
/// range or (U32) not an integer takes its default; when the sip-and-puff parameters together break the rules,
/// all of them (ids 20 .. 27 and 30, every sp_ key) take their defaults. `replacedIds` lists what was replaced, ascending.
struct BootCheck {
    ParamValues values;
    std::vector<std::uint8_t> replacedIds;
};
BootCheck checkBootSet(const ParamValues &fromFlash);

/// HASH's last byte: bit 0 RAM differs from flash (dirty); bit 1 the flash set failed the boot check and the
/// device runs defaults for some parameters (until the next COMMIT).
constexpr std::uint8_t HashFlagDirty = 0x01;
constexpr std::uint8_t HashFlagBootRepaired = 0x02;

// --- payloads -------------------------------------------------------------------------------------------

struct IdentityInfo {
    std::uint8_t protocolMajor = ProtocolMajor;
    std::uint8_t protocolMinor = ProtocolMinor;
    std::uint8_t firmwareMajor = 0;
    std::uint8_t firmwareMinor = 0;
    std::uint8_t firmwarePatch = 0;
    QByteArray serial;               ///< up to 16 ASCII characters
    std::uint32_t capabilities = 0;
    std::uint8_t paramCount = 0;
};
constexpr std::uint32_t CapTelemetry = 1u << 0;
constexpr std::uint32_t CapFlash = 1u << 1;
constexpr std::uint32_t CapSipPuff = 1u << 2;
constexpr int IdentityPayloadBytes = 5 + 16 + 4 + 1;
QByteArray encodeIdentity(const IdentityInfo &i);
std::optional<IdentityInfo> decodeIdentity(QByteArrayView payload);

struct ValueReply {
    std::uint8_t id = 0;
    std::uint8_t status = 0;
    ParamType type = ParamType::F32;
    double value = 0.0;
};
constexpr int ValuePayloadBytes = 7;
QByteArray encodeValueReply(const ValueReply &v);
std::optional<ValueReply> decodeValueReply(QByteArrayView payload);

struct TelemetrySample {
    std::uint32_t counter = 0;
    std::uint32_t timeMs = 0;
    float wheelLeftRadS = 0, wheelRightRadS = 0;   ///< measured by the encoders, at the wheel
    float refLeftRadS = 0, refRightRadS = 0;       ///< after the ramps, at the wheel
    float dutyLeft = 0, dutyRight = 0;             ///< PWM duty, -1 .. 1
    float flow = 0;                                ///< flow sensor, raw units (full scale = sp_full_scale)
    std::uint8_t command = 0;                      ///< 0 stop, 1 forward, 2 backward, 3 left, 4 right
    std::uint16_t commandCount = 0;                ///< commands decoded since power-up
};
constexpr int TelemetryPayloadBytes = 4 + 4 + 7 * 4 + 1 + 2;
QByteArray encodeTelemetry(const TelemetrySample &s);
std::optional<TelemetrySample> decodeTelemetry(QByteArrayView payload);

QString commandName(std::uint8_t command);

} // namespace rehab::device::dsp
