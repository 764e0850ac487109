// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair DSP dialogue as a state machine that needs no port: bytes and time in, frames and results out.
#include "core/device/dsp_engine.h"

#include <QStringList>

namespace rehab::device {

using namespace rehab::device::dsp;

namespace {
std::uint32_t u32At(const QByteArray &b, int at)
{
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= std::uint32_t(std::uint8_t(b[at + i])) << (8 * i);
    return v;
}

QString hex8(std::uint32_t v)
{
    return QStringLiteral("%1").arg(v, 8, 16, QLatin1Char('0'));
}

bool isLineError(std::uint8_t code)
{
    return code == std::uint8_t(NackCode::BadCrc) || code == std::uint8_t(NackCode::BadLength);
}
} // namespace

DspEngine::DspEngine(DspEngineOptions options)
    : m_opt(options)
{
}

int DspEngine::pushTotal()
{
    return int(2 * paramTable().size() + 3); // the hard level off, every write, COMMIT, every read, GET_HASH
}

namespace {
const ParamSpec *hardThresholdParam()
{
    return findParam(QStringLiteral("sp_hard_threshold"));
}
} // namespace

bool DspEngine::start(const DspRequest &request, qint64 nowMs)
{
    if (m_active)
        return false;
    const auto &table = paramTable();
    m_request = request;
    m_result = DspOpResult{};
    m_result.op = request.op;
    m_retriesAtStart = m_retries;
    m_active = true;
    m_index = 0;
    m_pushDone = 0;
    m_pushCommitSent = false;
    m_hardOffPending = false;
    m_read.clear();
    m_intended.clear();
    switch (request.op) {
    case DspRequest::Op::Hello:
        m_stage = Stage::Hello;
        sendRequest(MsgType::Hello, QByteArray{1, char(ProtocolMajor)} + char(ProtocolMinor), MsgType::Identity, nowMs);
        break;
    case DspRequest::Op::ReadParam:
        m_stage = Stage::Read;
        sendRequest(MsgType::Read, QByteArray(1, char(request.id)), MsgType::Value, nowMs);
        break;
    case DspRequest::Op::WriteParam: {
        const ParamSpec *spec = findParam(request.id);
        m_stage = Stage::Write;
        if (!spec) {
            m_result.error = tr("there is no parameter %1").arg(request.id);
            finish();
            break;
        }
        sendRequest(MsgType::Write, QByteArray(1, char(request.id)) + encodeValue(spec->type, request.value), MsgType::Value, nowMs);
        break;
    }
    case DspRequest::Op::ReadAll:
        m_stage = Stage::Read;
        sendRequest(MsgType::Read, QByteArray(1, char(table[0].id)), MsgType::Value, nowMs);
        break;
    case DspRequest::Op::Commit:
        m_stage = Stage::Commit;
        sendRequest(MsgType::Commit, {}, MsgType::Committed, nowMs);
        break;
    case DspRequest::Op::Hashes:
        m_stage = Stage::Hash;
        sendRequest(MsgType::GetHash, {}, MsgType::Hash, nowMs);
        break;
    case DspRequest::Op::Telemetry:
        m_stage = Stage::Telemetry;
        sendRequest(MsgType::Telemetry, QByteArray(1, char(request.enable ? 1 : 0)), MsgType::Ack, nowMs);
        break;
    case DspRequest::Op::Push:
        m_stage = Stage::Write;
        if (request.values.size() != table.size()) {
            m_result.error = tr("The configuration has %1 values; the chair has %2 parameters.").arg(request.values.size()).arg(table.size());
            m_result.push.error = m_result.error;
            finish();
            break;
        }
        for (std::size_t i = 0; i < table.size(); ++i)
            m_intended.push_back(representable(table[i].type, request.values[i]));
        m_result.push.expectedHash = paramSetHash(m_intended);
        m_hardOffPending = hardThresholdParam() != nullptr;
        nextPushStep(nowMs);
        break;
    }
    return true;
}

void DspEngine::sendRequest(MsgType type, const QByteArray &payload, MsgType expected, qint64 nowMs)
{
    m_wire = encodeFrame(Frame{std::uint8_t(type), ++m_seq, payload});
    m_expected = expected;
    m_attempt = 0;
    m_lastProblem = tr("no answer");
    sendAttempt(nowMs);
}

void DspEngine::sendAttempt(qint64 nowMs)
{
    if (m_attempt > 0)
        ++m_retries;
    m_out += m_wire;
    m_deadlineMs = nowMs + m_opt.replyMs;
    m_waiting = true;
}

void DspEngine::retryOrFail(const QString &problem, qint64 nowMs)
{
    m_lastProblem = problem;
    ++m_attempt;
    if (m_attempt > m_opt.maxRetries) {
        m_waiting = false;
        onRequestFailed(tr("%1 after %2 tries; check the cable and that the chair is powered, then try again.")
                            .arg(problem)
                            .arg(m_opt.maxRetries + 1));
        return;
    }
    sendAttempt(nowMs);
}

void DspEngine::onBytes(QByteArrayView bytes, qint64 nowMs)
{
    for (const auto &ev : m_decoder.feed(bytes))
        if (ev.frame) // a damaged answer: the request is sent again on its timeout
            onFrame(*ev.frame, nowMs);
}

void DspEngine::onTick(qint64 nowMs)
{
    // No inter-byte discard on the host: a starved process may tick before it has read the rest of a frame that is
    // already waiting in the port; the decoder resynchronises on the next start byte anyway.
    if (m_waiting && nowMs >= m_deadlineMs)
        retryOrFail(tr("no answer within %1 ms").arg(m_opt.replyMs), nowMs);
}

void DspEngine::onFrame(const Frame &f, qint64 nowMs)
{
    if (f.type == std::uint8_t(MsgType::TelemetryData)) {
        if (const auto s = decodeTelemetry(f.payload))
            m_telemetry.push_back(*s);
        return;
    }
    if (!m_waiting)
        return; // a late answer to a finished request
    if (f.seq == m_seq && f.type == std::uint8_t(m_expected)) {
        m_waiting = false;
        onAnswer(f, nowMs);
        return;
    }
    if (f.type != std::uint8_t(MsgType::Nack) || f.payload.size() != 2)
        return; // a late answer to an earlier try
    const std::uint8_t code = std::uint8_t(f.payload[1]);
    if (isLineError(code)) {
        // Also when the sequence differs: a NACK for a frame whose sequence was destroyed on the line answers with the
        // byte it saw.
        retryOrFail(tr("the chair reported a damaged frame (%1)").arg(nackCodeText(code)), nowMs);
        return;
    }
    if (f.seq == m_seq) {
        m_waiting = false;
        if (m_stage == Stage::Hello && code == std::uint8_t(NackCode::VersionMismatch)) {
            // HELLO negotiation (docs/dsp-protocol.md section 4): the chair speaks another major version.
            m_result.error = tr("The chair's firmware speaks an older or newer protocol than this workbench's %1.%2 (it "
                                "refused HELLO %1.%2). Protocol 2.0 carries the driving profile (deceleration, tremor "
                                "damping, hard threshold, turning while moving); a 1.x chair cannot hold it. Update the "
                                "chair's firmware to protocol %1.x, or use a workbench that speaks the chair's version.")
                                 .arg(ProtocolMajor)
                                 .arg(ProtocolMinor);
            onRequestFailed(m_result.error);
            return;
        }
        onRequestFailed(tr("the chair refused the request: %1").arg(nackCodeText(code)));
    }
}

void DspEngine::onAnswer(const Frame &f, qint64 nowMs)
{
    const auto &table = paramTable();
    switch (m_stage) {
    case Stage::Idle:
        return;
    case Stage::Hello: {
        const auto id = decodeIdentity(f.payload);
        if (!id)
            m_result.error = tr("The chair's IDENTITY answer is malformed (%1 bytes); is this a wheelchair DSP?").arg(f.payload.size());
        else if (id->protocolMajor != ProtocolMajor)
            m_result.error = tr("The chair speaks protocol %1.%2; this workbench speaks %3.%4. Update the firmware or the workbench.")
                                 .arg(id->protocolMajor)
                                 .arg(id->protocolMinor)
                                 .arg(ProtocolMajor)
                                 .arg(ProtocolMinor);
        else if (id->paramCount != table.size())
            m_result.error = tr("The chair has %1 parameters; this workbench knows %2. Update the firmware or the workbench.")
                                 .arg(id->paramCount)
                                 .arg(table.size());
        else
            m_result.identity = *id;
        finish();
        return;
    }
    case Stage::Read:
    case Stage::Write: {
        const std::uint8_t want = (m_request.op == DspRequest::Op::ReadParam || m_request.op == DspRequest::Op::WriteParam)
                                      ? m_request.id
                                      : (m_stage == Stage::Write && m_hardOffPending) ? hardThresholdParam()->id
                                                                                      : table[m_index].id;
        const auto v = decodeValueReply(f.payload);
        if (!v || v->id != want) {
            onRequestFailed(tr("the chair's answer for parameter %1 is malformed").arg(want));
            return;
        }
        if (m_request.op == DspRequest::Op::ReadParam || m_request.op == DspRequest::Op::WriteParam) {
            m_result.value = *v;
            finish();
            return;
        }
        if (m_stage == Stage::Write && m_hardOffPending) { // the push's first write: the hard level off
            m_hardOffPending = false;
            ++m_pushDone;
            if (v->status != std::uint8_t(WriteStatus::Ok) || v->value != 0.0) {
                m_result.push.error = tr("The chair did not turn its hard sip-and-puff level off before the push (it holds %1, "
                                         "%2), so nothing was written: check the link and push again.")
                                          .arg(v->value, 0, 'g', 9)
                                          .arg(writeStatusText(v->status));
                m_result.error = m_result.push.error;
                finish();
                return;
            }
            nextPushStep(nowMs);
            return;
        }
        if (m_stage == Stage::Write) { // a push
            const ParamSpec &p = table[m_index];
            DspParamCheck c{p.id, QLatin1String(p.key), m_intended[m_index], v->value, v->status,
                            v->status == std::uint8_t(WriteStatus::Ok) && v->value == m_intended[m_index]};
            m_result.push.checks.push_back(c);
        } else {
            m_read.push_back(v->value);
        }
        ++m_index;
        ++m_pushDone;
        if (m_request.op == DspRequest::Op::ReadAll) {
            if (m_index < table.size()) {
                sendRequest(MsgType::Read, QByteArray(1, char(table[m_index].id)), MsgType::Value, nowMs);
            } else {
                m_result.values = m_read;
                if (!m_request.withHashes) {
                    finish();
                    return;
                }
                m_stage = Stage::Hash;
                sendRequest(MsgType::GetHash, {}, MsgType::Hash, nowMs);
            }
            return;
        }
        nextPushStep(nowMs);
        return;
    }
    case Stage::Commit:
        if (f.payload.size() != 4) {
            onRequestFailed(tr("the COMMITTED answer is malformed"));
            return;
        }
        if (m_request.op == DspRequest::Op::Commit) {
            m_result.flashHash = u32At(f.payload, 0);
            finish();
            return;
        }
        m_result.push.committed = true;
        m_result.push.flashHash = u32At(f.payload, 0);
        ++m_pushDone;
        m_stage = Stage::Read;
        m_index = 0;
        m_read.clear();
        nextPushStep(nowMs);
        return;
    case Stage::Hash: {
        if (f.payload.size() != 9) {
            onRequestFailed(tr("the HASH answer is malformed"));
            return;
        }
        const DspHashInfo h{u32At(f.payload, 0), u32At(f.payload, 4), f.payload[8] != 0};
        m_result.hashes = h;
        if (m_request.op == DspRequest::Op::Push) {
            ++m_pushDone;
            pushCheckReread();
        }
        finish();
        return;
    }
    case Stage::Telemetry:
        m_result.telemetryOn = m_request.enable;
        finish();
        return;
    }
}

void DspEngine::nextPushStep(qint64 nowMs)
{
    const auto &table = paramTable();
    if (m_stage == Stage::Write) {
        if (m_hardOffPending) {
            const ParamSpec &hard = *hardThresholdParam();
            sendRequest(MsgType::Write, QByteArray(1, char(hard.id)) + encodeValue(hard.type, 0.0), MsgType::Value, nowMs);
            return;
        }
        if (m_index < table.size()) {
            const ParamSpec &p = table[m_index];
            sendRequest(MsgType::Write, QByteArray(1, char(p.id)) + encodeValue(p.type, m_intended[m_index]), MsgType::Value, nowMs);
            return;
        }
        QStringList mismatches;
        for (const DspParamCheck &c : m_result.push.checks)
            if (!c.ok)
                mismatches << tr("%1: sent %2, the chair holds %3 (%4)")
                                  .arg(c.key)
                                  .arg(c.sent, 0, 'g', 9)
                                  .arg(c.held, 0, 'g', 9)
                                  .arg(writeStatusText(c.status));
        if (!mismatches.isEmpty()) {
            m_result.push.error = tr("The chair did not take every value, so nothing was committed: %1. Fix the configuration and push again.")
                                      .arg(mismatches.join(QStringLiteral("; ")));
            m_result.error = m_result.push.error;
            finish();
            return;
        }
        m_stage = Stage::Commit;
        m_pushCommitSent = true;
        sendRequest(MsgType::Commit, {}, MsgType::Committed, nowMs);
        return;
    }
    if (m_stage == Stage::Read) {
        if (m_index < table.size()) {
            sendRequest(MsgType::Read, QByteArray(1, char(table[m_index].id)), MsgType::Value, nowMs);
            return;
        }
        m_stage = Stage::Hash;
        sendRequest(MsgType::GetHash, {}, MsgType::Hash, nowMs);
    }
}

void DspEngine::pushCheckReread()
{
    DspPushResult &r = m_result.push;
    const DspHashInfo h = *m_result.hashes;
    if (m_read != m_intended || paramSetHash(m_read) != r.expectedHash || h.flash != r.expectedHash || h.dirty
        || r.flashHash != r.expectedHash) {
        r.error = tr("Committed, but the chair's set does not match what was sent: expected hash %1, flash %2, RAM %3. Push again.")
                      .arg(hex8(r.expectedHash), hex8(h.flash), hex8(h.ram));
        m_result.error = r.error;
        return;
    }
    r.verified = true;
}

void DspEngine::onRequestFailed(const QString &error)
{
    QString e = error;
    const auto &table = paramTable();
    const QString key = m_index < table.size() ? QLatin1String(table[m_index].key) : QString();
    switch (m_request.op) {
    case DspRequest::Op::Hello:
        e = tr("No identity from the chair on %1: %2").arg(m_request.portLabel, error);
        break;
    case DspRequest::Op::ReadAll:
        if (m_stage == Stage::Read)
            e = tr("Reading %1: %2").arg(key, error);
        break;
    case DspRequest::Op::Push:
        if (m_stage == Stage::Write)
            e = tr("Writing %1 failed: %2 Nothing was committed: the chair's flash still holds its previous set.").arg(key, error);
        else if (m_stage == Stage::Commit)
            e = tr("Commit failed: %1 The values are in the chair's RAM only and are lost at power-off.").arg(error);
        else
            e = tr("Committed, but the re-read failed: %1 Read the chair again to verify.")
                    .arg(m_stage == Stage::Read ? tr("Reading %1: %2").arg(key, error) : error);
        m_result.push.error = e;
        break;
    default:
        break;
    }
    m_result.error = e;
    finish();
}

void DspEngine::onLinkLost(const QString &why, qint64 nowMs)
{
    Q_UNUSED(nowMs)
    if (!m_active)
        return;
    m_waiting = false;
    onRequestFailed(tr("the link failed: %1").arg(why.isEmpty() ? tr("the port closed") : why));
}

void DspEngine::cancel(qint64 nowMs)
{
    Q_UNUSED(nowMs)
    if (!m_active)
        return;
    m_waiting = false;
    m_result.cancelled = true;
    m_result.error = tr("Cancelled. %1").arg(deviceStateText());
    if (m_request.op == DspRequest::Op::Push)
        m_result.push.error = m_result.error;
    finish();
}

void DspEngine::finish()
{
    m_lastState = deviceStateText();
    m_result.retries = m_retries - m_retriesAtStart;
    m_result.push.retries = m_result.retries;
    m_result.ok = m_result.error.isEmpty() && (m_request.op != DspRequest::Op::Push || m_result.push.verified);
    m_active = false;
    m_waiting = false;
    m_stage = Stage::Idle;
    m_done = m_result;
}

QString DspEngine::deviceStateText() const
{
    if (!m_active)
        return m_lastState.isEmpty() ? tr("Nothing was changed on the chair.") : m_lastState;
    const int n = int(paramTable().size());
    switch (m_request.op) {
    case DspRequest::Op::Push:
        if (m_result.push.verified)
            return tr("The chair holds the pushed set in RAM and in flash (hash %1): verified.").arg(hex8(m_result.push.expectedHash));
        if (m_result.push.committed)
            return tr("Committed to flash (hash %1), but not verified: read the chair to check what it holds.").arg(hex8(m_result.push.flashHash));
        if (m_stage == Stage::Commit)
            return tr("All %1 values are in the chair's RAM; the commit was sent but not confirmed, so its flash holds either "
                      "the previous set or the new one: read the chair before driving it.")
                .arg(n);
        return tr("%1 of %2 values confirmed in the chair's RAM (the next one may have been taken too); nothing was committed: "
                  "its flash still holds its previous set, which it loads again at power-off.")
            .arg(m_result.push.checks.size())
            .arg(n);
    case DspRequest::Op::WriteParam:
        return tr("One parameter may have changed in the chair's RAM; nothing was committed.");
    case DspRequest::Op::Commit:
        return tr("A commit was sent: its flash holds either the previous set or the one in RAM; read the chair.");
    default:
        return tr("Nothing was changed on the chair.");
    }
}

QString DspEngine::stageKey() const
{
    switch (m_stage) {
    case Stage::Idle: return QStringLiteral("idle");
    case Stage::Hello: return QStringLiteral("hello");
    case Stage::Read: return m_request.op == DspRequest::Op::Push ? QStringLiteral("re-reading") : QStringLiteral("reading");
    case Stage::Write: return QStringLiteral("writing");
    case Stage::Commit: return QStringLiteral("committing");
    case Stage::Hash: return QStringLiteral("hashing");
    case Stage::Telemetry: return QStringLiteral("telemetry");
    }
    return QString();
}

QByteArray DspEngine::takeOutgoing()
{
    QByteArray out;
    out.swap(m_out);
    return out;
}

std::vector<TelemetrySample> DspEngine::takeTelemetry()
{
    std::vector<TelemetrySample> t;
    t.swap(m_telemetry);
    return t;
}

std::optional<DspOpResult> DspEngine::takeResult()
{
    std::optional<DspOpResult> r;
    r.swap(m_done);
    return r;
}

} // namespace rehab::device
