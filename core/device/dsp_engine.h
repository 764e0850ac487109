// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP dialogue as a state machine that needs no port: bytes and time in, frames and results out.
#pragma once

#include "core/device/dsp_protocol.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace rehab::device {

/// Named timeouts of the DSP dialogue [ms] (docs/dsp-protocol.md).
struct DspTimeouts {
    static constexpr int ReplyMs = dsp::ReplyTimeoutMs;         ///< a request without its answer this long is sent again
    static constexpr int MaxRetries = dsp::MaxRetries;          ///< tries after the first, same sequence number
};

struct DspEngineOptions {
    int replyMs = DspTimeouts::ReplyMs;
    int maxRetries = DspTimeouts::MaxRetries;
};

/// One parameter of a push: what was sent, what the device now holds, and whether that is what was meant.
struct DspParamCheck {
    std::uint8_t id = 0;
    QString key;
    double sent = 0.0;
    double held = 0.0;
    std::uint8_t status = 0;
    bool ok = false;
};

struct DspPushResult {
    bool verified = false;          ///< every read-back matched, committed, re-read and hashes equal
    QString error;                  ///< what went wrong and what to do, when not verified
    std::vector<DspParamCheck> checks;
    bool committed = false;
    std::uint32_t expectedHash = 0; ///< computed on the host from the values sent
    std::uint32_t flashHash = 0;    ///< reported by the device after the commit
    int retries = 0;
};

struct DspHashInfo {
    std::uint32_t ram = 0;
    std::uint32_t flash = 0;
    bool dirty = false;
};

/// What one operation asks the chair.
struct DspRequest {
    enum class Op { Hello, ReadParam, WriteParam, ReadAll, Commit, Hashes, Telemetry, Push };
    Op op = Op::Hello;
    QString portLabel;        ///< Hello: the port, for the error text
    std::uint8_t id = 0;      ///< ReadParam, WriteParam
    double value = 0.0;       ///< WriteParam
    dsp::ParamValues values;  ///< Push
    bool withHashes = true;   ///< ReadAll: also GET_HASH after the values
    bool enable = false;      ///< Telemetry
};

/// What one operation found; `error` is empty when it succeeded.
struct DspOpResult {
    DspRequest::Op op = DspRequest::Op::Hello;
    bool ok = false;
    QString error;
    std::optional<dsp::IdentityInfo> identity; ///< Hello
    std::optional<dsp::ValueReply> value;      ///< ReadParam, WriteParam
    std::optional<dsp::ParamValues> values;    ///< ReadAll
    std::optional<DspHashInfo> hashes;         ///< ReadAll (withHashes), Hashes
    std::optional<std::uint32_t> flashHash;    ///< Commit
    DspPushResult push;                        ///< Push
    bool telemetryOn = false;                  ///< Telemetry: what was asked, when ok
    bool cancelled = false;
    int retries = 0;                           ///< of this operation
};

/// Runs one operation at a time: request, answer with the same sequence number, retries on silence or a line error.
/// Telemetry frames are collected whenever they arrive.
class DspEngine {
    Q_DECLARE_TR_FUNCTIONS(rehab::device::DspEngine)
public:
    explicit DspEngine(DspEngineOptions options = {});

    /// Starts an operation; false (and nothing sent) when one is under way or the request is malformed.
    bool start(const DspRequest &request, qint64 nowMs);
    void onBytes(QByteArrayView bytes, qint64 nowMs);
    void onTick(qint64 nowMs);
    /// The port is gone: the operation under way fails with `why`.
    void onLinkLost(const QString &why, qint64 nowMs);
    /// Stops sending; the result (cancelled) says what the chair holds.
    void cancel(qint64 nowMs);

    QByteArray takeOutgoing();
    std::vector<dsp::TelemetrySample> takeTelemetry();
    /// The finished operation's result, once.
    std::optional<DspOpResult> takeResult();

    bool busy() const { return m_active; }
    DspRequest::Op op() const { return m_request.op; }
    /// Push: requests answered so far and in all (writes, commit, re-reads, hash).
    int pushDone() const { return m_pushDone; }
    static int pushTotal();
    int retries() const { return m_retries; }
    /// What the chair holds now as far as this engine knows, in plain words (for the audit log).
    QString deviceStateText() const;
    /// "idle", "writing", "committing", "re-reading", "hashing", "reading", ...
    QString stageKey() const;

private:
    enum class Stage { Idle, Hello, Read, Write, Commit, Hash, Telemetry };
    void sendRequest(dsp::MsgType type, const QByteArray &payload, dsp::MsgType expected, qint64 nowMs);
    void sendAttempt(qint64 nowMs);
    void retryOrFail(const QString &problem, qint64 nowMs);
    void onFrame(const dsp::Frame &f, qint64 nowMs);
    void onAnswer(const dsp::Frame &f, qint64 nowMs);
    void onRequestFailed(const QString &error);
    void finish();
    void nextPushStep(qint64 nowMs);
    void pushAfterWrites(qint64 nowMs);
    void pushCheckReread();

    DspEngineOptions m_opt;
    dsp::FrameDecoder m_decoder;
    QByteArray m_out;
    std::vector<dsp::TelemetrySample> m_telemetry;
    std::optional<DspOpResult> m_done;

    // the request in flight
    bool m_waiting = false;
    dsp::MsgType m_expected = dsp::MsgType::Ack;
    QByteArray m_wire;
    std::uint8_t m_seq = 0;
    int m_attempt = 0;
    qint64 m_deadlineMs = 0;
    QString m_lastProblem;
    int m_retries = 0;

    // the operation
    bool m_active = false;
    DspRequest m_request;
    Stage m_stage = Stage::Idle;
    std::size_t m_index = 0;
    int m_retriesAtStart = 0;
    DspOpResult m_result;
    dsp::ParamValues m_intended;
    dsp::ParamValues m_read;
    bool m_pushCommitSent = false;
    /// A push's first write: sp_hard_threshold = 0 (always consistent), so that the ascending writes can raise
    /// sp_threshold to or above the chair's current hard level; id 30 then takes its value in its turn.
    bool m_hardOffPending = false;
    int m_pushDone = 0;
    QString m_lastState; ///< deviceStateText() when the last operation ended
};

} // namespace rehab::device
