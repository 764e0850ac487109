// SPDX-License-Identifier: GPL-3.0-or-later
// The host side of the wheelchair DSP protocol: request/answer with retries, push with read-back, commit and hash check.
#include "core/device/dsp_session.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>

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
} // namespace

DspSession::DspSession(QObject *parent)
    : QObject(parent)
{
    connect(&m_link, &SerialLink::bytesReceived, this, &DspSession::onBytes);
    connect(&m_link, &SerialLink::errorOccurred, this, [this](const QString &m) {
        m_linkError = m;
        emit linkFailed(m);
    });
}

std::optional<QString> DspSession::open(const QString &portName)
{
    close();
    m_linkError.clear();
    SerialSettings s;
    // QSerialPort reads a bare name as /dev/NAME; a relative path that exists here (a virtual chair's link) is meant.
    const QFileInfo local(portName);
    s.portName = local.isRelative() && local.exists() ? local.absoluteFilePath() : portName;
    s.baudRate = BaudRate;
    if (!m_link.open(s))
        return m_link.lastError();
    const Reply r = transact(MsgType::Hello, QByteArray{1, char(ProtocolMajor)} + char(ProtocolMinor), MsgType::Identity);
    if (!r.frame) {
        close();
        return tr("No identity from the chair on %1: %2").arg(portName, r.error);
    }
    const auto id = decodeIdentity(r.frame->payload);
    if (!id) {
        close();
        return tr("The chair's IDENTITY answer is malformed (%1 bytes); is this a wheelchair DSP?").arg(r.frame->payload.size());
    }
    if (id->protocolMajor != ProtocolMajor) {
        close();
        return tr("The chair speaks protocol %1.%2; this workbench speaks %3.%4. Update the firmware or the workbench.")
            .arg(id->protocolMajor)
            .arg(id->protocolMinor)
            .arg(ProtocolMajor)
            .arg(ProtocolMinor);
    }
    if (id->paramCount != paramTable().size()) {
        close();
        return tr("The chair has %1 parameters; this workbench knows %2. Update the firmware or the workbench.")
            .arg(id->paramCount)
            .arg(paramTable().size());
    }
    m_identity = *id;
    return std::nullopt;
}

void DspSession::close()
{
    m_link.close();
    m_decoder = FrameDecoder{};
    m_inbox.clear();
}

void DspSession::onBytes(const QByteArray &bytes)
{
    emit exchanged(bytes, false);
    for (const auto &ev : m_decoder.feed(bytes)) {
        if (!ev.frame)
            continue; // a damaged answer: the request is retried on its timeout
        if (ev.frame->type == std::uint8_t(MsgType::TelemetryData)) {
            if (const auto s = decodeTelemetry(ev.frame->payload))
                emit telemetryReceived(*s);
            continue;
        }
        m_inbox.push_back(*ev.frame);
    }
}

void DspSession::pump(int ms)
{
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

DspSession::Reply DspSession::transact(MsgType type, const QByteArray &payload, MsgType expected)
{
    if (!m_link.isOpen())
        return {std::nullopt, m_linkError.isEmpty() ? tr("the port is not open") : m_linkError};
    const std::uint8_t seq = ++m_seq;
    const QByteArray wire = encodeFrame(Frame{std::uint8_t(type), seq, payload});
    QString lastProblem = tr("no answer");
    for (int attempt = 0; attempt <= MaxRetries; ++attempt) {
        if (attempt > 0)
            ++m_retries;
        m_inbox.clear();
        emit exchanged(wire, true);
        if (!m_link.write(wire))
            return {std::nullopt, tr("writing to the port failed: %1").arg(m_link.lastError())};
        QElapsedTimer clock;
        clock.start();
        QEventLoop loop;
        QTimer tick;
        connect(&tick, &QTimer::timeout, &loop, &QEventLoop::quit);
        tick.start(2);
        while (clock.elapsed() < ReplyTimeoutMs) {
            loop.exec();
            if (!m_linkError.isEmpty() || !m_link.isOpen())
                return {std::nullopt, tr("the link failed: %1").arg(m_linkError.isEmpty() ? tr("the port closed") : m_linkError)};
            for (const Frame &f : m_inbox)
                if (f.seq == seq && f.type == std::uint8_t(expected))
                    return {f, QString()};
            for (const Frame &f : m_inbox) {
                if (f.seq != seq)
                    continue; // a late answer to an earlier try
                if (f.type == std::uint8_t(MsgType::Nack) && f.payload.size() == 2) {
                    const std::uint8_t code = std::uint8_t(f.payload[1]);
                    if (code == std::uint8_t(NackCode::BadCrc) || code == std::uint8_t(NackCode::BadLength)) {
                        lastProblem = tr("the chair reported a damaged frame (%1)").arg(nackCodeText(code));
                        goto retry; // a line error: send again
                    }
                    return {std::nullopt, tr("the chair refused the request: %1").arg(nackCodeText(code))};
                }
            }
            // A NACK for a frame whose sequence was destroyed on the line answers with the byte it saw.
            for (const Frame &f : m_inbox)
                if (f.type == std::uint8_t(MsgType::Nack) && f.payload.size() == 2
                    && (std::uint8_t(f.payload[1]) == std::uint8_t(NackCode::BadCrc) || std::uint8_t(f.payload[1]) == std::uint8_t(NackCode::BadLength))) {
                    lastProblem = tr("the chair reported a damaged frame (%1)").arg(nackCodeText(std::uint8_t(f.payload[1])));
                    goto retry;
                }
        }
        lastProblem = tr("no answer within %1 ms").arg(ReplyTimeoutMs);
    retry:;
    }
    return {std::nullopt, tr("%1 after %2 tries; check the cable and that the chair is powered, then try again.")
                              .arg(lastProblem)
                              .arg(MaxRetries + 1)};
}

DspSession::ValueResult DspSession::readParam(std::uint8_t id)
{
    const Reply r = transact(MsgType::Read, QByteArray(1, char(id)), MsgType::Value);
    if (!r.frame)
        return {std::nullopt, r.error};
    const auto v = decodeValueReply(r.frame->payload);
    if (!v || v->id != id)
        return {std::nullopt, tr("the chair's answer for parameter %1 is malformed").arg(id)};
    return {v, QString()};
}

DspSession::ValueResult DspSession::writeParam(std::uint8_t id, double value)
{
    const ParamSpec *spec = findParam(id);
    if (!spec)
        return {std::nullopt, tr("there is no parameter %1").arg(id)};
    const Reply r = transact(MsgType::Write, QByteArray(1, char(id)) + encodeValue(spec->type, value), MsgType::Value);
    if (!r.frame)
        return {std::nullopt, r.error};
    const auto v = decodeValueReply(r.frame->payload);
    if (!v || v->id != id)
        return {std::nullopt, tr("the chair's answer for parameter %1 is malformed").arg(id)};
    return {v, QString()};
}

std::optional<ParamValues> DspSession::readAll(QString *error)
{
    ParamValues values;
    for (const ParamSpec &p : paramTable()) {
        const ValueResult r = readParam(p.id);
        if (!r.value) {
            if (error)
                *error = tr("Reading %1: %2").arg(QLatin1String(p.key), r.error);
            return std::nullopt;
        }
        values.push_back(r.value->value);
    }
    return values;
}

std::optional<std::uint32_t> DspSession::commit(QString *error)
{
    const Reply r = transact(MsgType::Commit, {}, MsgType::Committed);
    if (!r.frame || r.frame->payload.size() != 4) {
        if (error)
            *error = r.frame ? tr("the COMMITTED answer is malformed") : r.error;
        return std::nullopt;
    }
    return u32At(r.frame->payload, 0);
}

std::optional<DspSession::HashInfo> DspSession::hashes(QString *error)
{
    const Reply r = transact(MsgType::GetHash, {}, MsgType::Hash);
    if (!r.frame || r.frame->payload.size() != 9) {
        if (error)
            *error = r.frame ? tr("the HASH answer is malformed") : r.error;
        return std::nullopt;
    }
    return HashInfo{u32At(r.frame->payload, 0), u32At(r.frame->payload, 4), r.frame->payload[8] != 0};
}

std::optional<QString> DspSession::setTelemetry(bool enabled)
{
    const Reply r = transact(MsgType::Telemetry, QByteArray(1, char(enabled ? 1 : 0)), MsgType::Ack);
    if (!r.frame)
        return r.error;
    return std::nullopt;
}

DspPushResult DspSession::push(const ParamValues &values)
{
    DspPushResult res;
    const int retriesBefore = m_retries;
    const auto &table = paramTable();
    if (values.size() != table.size()) {
        res.error = tr("The configuration has %1 values; the chair has %2 parameters.").arg(values.size()).arg(table.size());
        return res;
    }
    ParamValues intended;
    for (std::size_t i = 0; i < table.size(); ++i)
        intended.push_back(representable(table[i].type, values[i]));
    res.expectedHash = paramSetHash(intended);
    QStringList mismatches;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const ParamSpec &p = table[i];
        const ValueResult w = writeParam(p.id, intended[i]);
        if (!w.value) {
            res.error = tr("Writing %1 failed: %2 Nothing was committed: the chair's flash still holds its previous set.")
                            .arg(QLatin1String(p.key), w.error);
            res.retries = m_retries - retriesBefore;
            return res;
        }
        DspParamCheck c{p.id, QLatin1String(p.key), intended[i], w.value->value, w.value->status,
                        w.value->status == std::uint8_t(WriteStatus::Ok) && w.value->value == intended[i]};
        if (!c.ok)
            mismatches << tr("%1: sent %2, the chair holds %3 (%4)")
                              .arg(c.key)
                              .arg(c.sent, 0, 'g', 9)
                              .arg(c.held, 0, 'g', 9)
                              .arg(writeStatusText(c.status));
        res.checks.push_back(c);
    }
    if (!mismatches.isEmpty()) {
        res.error = tr("The chair did not take every value, so nothing was committed: %1. Fix the configuration and push again.")
                        .arg(mismatches.join(QStringLiteral("; ")));
        res.retries = m_retries - retriesBefore;
        return res;
    }
    QString error;
    const auto flash = commit(&error);
    if (!flash) {
        res.error = tr("Commit failed: %1 The values are in the chair's RAM only and are lost at power-off.").arg(error);
        res.retries = m_retries - retriesBefore;
        return res;
    }
    res.committed = true;
    res.flashHash = *flash;
    const auto back = readAll(&error);
    const auto h = back ? hashes(&error) : std::nullopt;
    res.retries = m_retries - retriesBefore;
    if (!back || !h) {
        res.error = tr("Committed, but the re-read failed: %1 Read the chair again to verify.").arg(error);
        return res;
    }
    if (*back != intended || paramSetHash(*back) != res.expectedHash || h->flash != res.expectedHash || h->dirty
        || res.flashHash != res.expectedHash) {
        res.error = tr("Committed, but the chair's set does not match what was sent: expected hash %1, flash %2, RAM %3. Push again.")
                        .arg(hex8(res.expectedHash), hex8(h->flash), hex8(h->ram));
        return res;
    }
    res.verified = true;
    return res;
}

} // namespace rehab::device
