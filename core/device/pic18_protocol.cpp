// SPDX-License-Identifier: GPL-3.0-or-later
// The PIC18F4520 configuration dialogue as a state machine that needs no port: bytes and time in, bytes out.
#include "core/device/pic18_protocol.h"

#include "core/i18n.h"
#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>

namespace rehab::device {

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::device::Pic18PushEngine", "rehab::device::Pic18ReadEngine", "rehab::device"}, s);
}

constexpr QByteArrayView PromptAnchor{"Digite 'C'"};
constexpr QByteArrayView ConfirmAnchor{"Iniciando configura"};
constexpr QByteArrayView CancelledAnchor{"cancelada"};

/// The firmware's question before each field, matched on its ASCII tail.
QByteArrayView fieldPromptAnchor(Pic18Field f)
{
    switch (f) {
    case Pic18Field::Ts: return "(TS): ";
    case Pic18Field::Kp: return "(Kp): ";
    case Pic18Field::Ki: return "(Ki): ";
    case Pic18Field::Kd: return "(Kd): ";
    case Pic18Field::Y: return "(Y): ";
    case Pic18Field::N: return "(N): ";
    case Pic18Field::T0con: return "256\r\r"; // end of the T0CON menu
    }
    return "";
}

/// "why" without its final period, to be embedded in a sentence.
QString clause(QString why)
{
    why = why.trimmed();
    while (why.endsWith(QLatin1Char('.')))
        why.chop(1);
    return why;
}

QString normalModeError()
{
    return tr("The board started its boot readout instead of the configuration prompt: SW1 is in normal mode. "
              "Set SW1 (RE0) to config (0) and reset the board.");
}
} // namespace

Pic18ProtocolOptions Pic18ProtocolOptions::scaled(double factor) const
{
    Pic18ProtocolOptions o = *this;
    // Host latency does not scale with a faster virtual board: keep at least MinScaledTimeoutMs.
    const auto s = [factor](int ms) { return std::max(std::min(ms, Pic18Timeouts::MinScaledTimeoutMs), int(ms * factor)); };
    o.promptWaitMs = s(promptWaitMs);
    o.missedPromptMs = std::max(1, int(missedPromptMs * factor));
    o.confirmMs = s(confirmMs);
    o.retryAfterPromptMs = s(retryAfterPromptMs);
    o.fieldPromptMs = s(fieldPromptMs);
    o.echoMs = s(echoMs);
    o.readoutMs = s(readoutMs);
    return o;
}

QString portOpenError(const QString &portName, const QString &linkError)
{
    if (!portName.isEmpty() && !QFileInfo::exists(portName))
        return tr("Cannot open %1: no such port. Check the cable and the port name (rehabctl device ports, or ls "
                  "/dev/ttyUSB*).")
            .arg(portName);
    return linkError.isEmpty() ? tr("Cannot open %1.").arg(portName) : clause(linkError) + QLatin1Char('.');
}

QString outcomeKey(Pic18PushResult::Outcome o)
{
    switch (o) {
    case Pic18PushResult::Outcome::Verified: return QStringLiteral("verified");
    case Pic18PushResult::Outcome::NotVerified: return QStringLiteral("not-verified");
    case Pic18PushResult::Outcome::Failed: return QStringLiteral("failed");
    case Pic18PushResult::Outcome::Cancelled: return QStringLiteral("cancelled");
    }
    return {};
}

Pic18PushEngine::Pic18PushEngine(Pic18ProtocolOptions options)
    : m_opt(options)
{
}

void Pic18PushEngine::start(const Pic18Config &config, qint64 nowMs)
{
    m_config = config;
    m_result = Pic18PushResult{};
    m_result.sent = config;
    m_push = config.pushBytes();
    m_buffer.clear();
    m_out.clear();
    m_confirmed = 0;
    m_charInFlight = m_cSent = m_blindC = m_configStarted = false;
    m_mismatchAt = -1;
    m_mismatchGot = 0;
    m_field = Pic18Field::Ts;
    m_lastByteMs = nowMs;
    m_promptSeenMs = -1;
    m_startMs = m_nowMs = nowMs;
    m_result.timing = {};
    if (auto e = validatePic18Config(config)) {
        m_state = State::Finished;
        m_result.outcome = Pic18PushResult::Outcome::Failed;
        m_result.error = *e;
        m_result.boardState = boardStateText();
        m_result.message = *e;
        return;
    }
    enter(State::WaitPrompt, nowMs);
}

void Pic18PushEngine::enter(State s, qint64 nowMs)
{
    m_state = s;
    m_stateSinceMs = nowMs;
}

void Pic18PushEngine::send(char c, qint64 nowMs)
{
    if (c == 'C' && m_state == State::WaitConfirm && m_result.timing.cSentMs < 0)
        m_result.timing.cSentMs = nowMs - m_startMs;
    if (m_state == State::WaitEcho && m_confirmed == 0)
        m_result.timing.firstCharMs = nowMs - m_startMs;
    if (m_state == State::WaitEcho)
        m_charSentMs = nowMs;
    m_out.append(c);
    m_stateSinceMs = nowMs;
}

void Pic18PushEngine::sendNextChar(qint64 nowMs)
{
    m_charInFlight = true;
    enter(State::WaitEcho, nowMs);
    send(m_push[m_confirmed], nowMs);
}

QByteArray Pic18PushEngine::takeOutgoing()
{
    QByteArray out;
    out.swap(m_out);
    return out;
}

void Pic18PushEngine::finish(qint64 nowMs)
{
    m_state = State::Finished;
    m_result.timing.finishedMs = nowMs - m_startMs;
}

void Pic18PushEngine::fail(const QString &error)
{
    m_state = State::Finished;
    m_result.timing.finishedMs = m_nowMs - m_startMs;
    m_result.outcome = Pic18PushResult::Outcome::Failed;
    m_result.error = error;
    m_result.confirmedChars = m_confirmed;
    m_result.boardTouched = m_cSent;
    m_result.boardState = boardStateText();
    m_result.message = error + QLatin1Char(' ') + m_result.boardState;
}

void Pic18PushEngine::onBytes(QByteArrayView bytes, qint64 nowMs)
{
    m_nowMs = nowMs;
    if (m_state == State::Finished || m_state == State::Idle || bytes.isEmpty())
        return;
    m_lastByteMs = nowMs;
    m_buffer.append(bytes.data(), bytes.size());
    if (m_buffer.size() > Pic18Timeouts::MaxBufferBytes) {
        fail(tr("The board sent more than %1 bytes without the expected answer; it is not running the configuration "
                "dialogue of the thesis's firmware.")
                 .arg(Pic18Timeouts::MaxBufferBytes));
        return;
    }
    process(nowMs);
}

void Pic18PushEngine::process(qint64 nowMs)
{
    for (;;) {
        switch (m_state) {
        case State::WaitPrompt:
            if (m_buffer.contains(PromptAnchor)) {
                m_cSent = true;
                m_promptSeenMs = nowMs;
                enter(State::WaitConfirm, nowMs);
                send('C', nowMs);
                m_buffer.remove(0, m_buffer.indexOf(PromptAnchor) + PromptAnchor.size());
                continue;
            }
            if (containsReadoutStart(m_buffer))
                return fail(normalModeError());
            return;
        case State::WaitConfirm: {
            const qsizetype c = m_buffer.indexOf(ConfirmAnchor);
            if (c >= 0) {
                m_configStarted = true;
                m_buffer.remove(0, c + ConfirmAnchor.size());
                m_field = Pic18Field::Ts;
                enter(State::WaitFieldPrompt, nowMs);
                continue;
            }
            if (m_buffer.contains(CancelledAnchor))
                return fail(tr("The board cancelled the configuration (it did not receive a `C`). Reset the board "
                               "with SW1 at config and push again."));
            if (m_blindC && m_promptSeenMs < 0 && m_buffer.contains(PromptAnchor))
                m_promptSeenMs = nowMs; // the board booted after the blind `C`: it may have been lost
            if (containsReadoutStart(m_buffer))
                return fail(normalModeError());
            return;
        }
        case State::WaitFieldPrompt: {
            const QByteArrayView anchor = fieldPromptAnchor(m_field);
            qsizetype a = m_buffer.indexOf(anchor);
            qsizetype len = anchor.size();
            if (a < 0 && m_field == Pic18Field::T0con) {
                a = m_buffer.indexOf("256\n\n");
                len = 5;
            }
            if (a < 0)
                return;
            m_buffer.remove(0, a + len);
            sendNextChar(nowMs);
            continue;
        }
        case State::WaitEcho: {
            if (m_buffer.isEmpty())
                return;
            const char got = m_buffer.at(0);
            const char want = m_push.at(m_confirmed);
            m_buffer.remove(0, 1);
            if (got != want) {
                const int inField = m_confirmed - fieldPushOffset(m_field);
                m_charInFlight = false; // its echo came: the board stored what it echoed
                m_mismatchAt = m_confirmed;
                m_mismatchGot = got;
                return fail(tr("Echo mismatch at %1 character %2 of %3: sent '%4', the board echoed '%5', which is what "
                               "it stored in EEPROM; the push stopped there.")
                                .arg(fieldName(m_field))
                                .arg(inField + 1)
                                .arg(fieldWidth(m_field))
                                .arg(QLatin1Char(want))
                                .arg(printableValue(QByteArray(1, got))));
            }
            m_charInFlight = false;
            ++m_confirmed;
            m_result.timing.lastEchoMs = nowMs - m_startMs;
            m_result.timing.echoWaitTotalMs += nowMs - m_charSentMs;
            m_result.timing.echoWaitMaxMs = std::max(m_result.timing.echoWaitMaxMs, nowMs - m_charSentMs);
            if (m_confirmed == Pic18TotalChars) {
                enter(State::WaitReadout, nowMs);
                continue;
            }
            if (m_confirmed == fieldPushOffset(m_field) + fieldWidth(m_field)) { // T0CON ends at 62, handled above
                m_field = Pic18Fields[static_cast<int>(m_field) + 1];
                enter(State::WaitFieldPrompt, nowMs);
                continue;
            }
            sendNextChar(nowMs);
            continue;
        }
        case State::WaitReadout: {
            const ReadoutParseResult p = parseBootReadout(m_buffer);
            if (p.status == ReadoutParseResult::Status::Malformed)
                return fail(tr("All 62 characters were echoed, but the board's readout cannot be read: %1").arg(p.error));
            if (!p.complete())
                return;
            finish(nowMs);
            m_result.confirmedChars = m_confirmed;
            m_result.readout = p.readout;
            m_result.verification = verifyReadout(m_config, *p.readout);
            m_result.outcome = m_result.verification->verified ? Pic18PushResult::Outcome::Verified
                                                               : Pic18PushResult::Outcome::NotVerified;
            m_result.boardState = m_result.verification->verified
                                      ? tr("The board holds the configuration sent and runs it.")
                                      : tr("The board holds a partial or different configuration, completed with the "
                                           "firmware's defaults.");
            m_result.message = m_result.verification->message;
            return;
        }
        case State::Idle:
        case State::Finished:
            return;
        }
    }
}

void Pic18PushEngine::onTick(qint64 nowMs)
{
    m_nowMs = nowMs;
    const qint64 inState = nowMs - m_stateSinceMs;
    switch (m_state) {
    case State::WaitPrompt:
        if (!m_cSent && m_opt.sendCWhenPromptMissed && nowMs - std::max(m_stateSinceMs, m_lastByteMs) >= m_opt.missedPromptMs) {
            m_cSent = m_blindC = true;
            m_promptSeenMs = -1;
            m_buffer.clear();
            enter(State::WaitConfirm, nowMs);
            send('C', nowMs);
            return;
        }
        if (inState > m_opt.promptWaitMs)
            fail(tr("No configuration prompt from the board within %1 s. Check the cable and the port, set SW1 to "
                    "config and reset the board.")
                     .arg(m_opt.promptWaitMs / 1000.0));
        return;
    case State::WaitConfirm:
        if (m_blindC) {
            if (m_buffer == "C" && nowMs - m_lastByteMs > 200)
                return fail(tr("The board echoed the `C` as a character: it was in the middle of an earlier "
                               "configuration and stored it as part of a value."));
            if (m_promptSeenMs >= 0 && nowMs - m_promptSeenMs > m_opt.retryAfterPromptMs) {
                m_blindC = false; // the blind `C` was lost before the board booted; answer the prompt now
                m_promptSeenMs = nowMs;
                enter(State::WaitConfirm, nowMs);
                m_buffer.remove(0, m_buffer.indexOf(PromptAnchor) + PromptAnchor.size());
                send('C', nowMs);
                return;
            }
            if (inState > m_opt.promptWaitMs)
                fail(tr("No configuration prompt from the board within %1 s, and no answer to `C`. Check the cable "
                        "and the port, set SW1 to config and reset the board.")
                         .arg(m_opt.promptWaitMs / 1000.0));
            return;
        }
        if (inState > m_opt.confirmMs)
            fail(tr("The board did not answer the `C` within %1 s.").arg(m_opt.confirmMs / 1000.0));
        return;
    case State::WaitFieldPrompt: // the prompt streams in (the T0CON menu takes 0.5 s): time the silence
        if (nowMs - std::max(m_stateSinceMs, m_lastByteMs) > m_opt.fieldPromptMs)
            fail(tr("The board did not ask for %1 within %2 s: it stopped answering.")
                     .arg(fieldName(m_field))
                     .arg(m_opt.fieldPromptMs / 1000.0));
        return;
    case State::WaitEcho:
        if (inState > m_opt.echoMs)
            fail(tr("No echo for %1 character %2 of %3 within %4 ms: the character or its echo was lost, or the "
                    "board stopped answering.")
                     .arg(fieldName(m_field))
                     .arg(m_confirmed - fieldPushOffset(m_field) + 1)
                     .arg(fieldWidth(m_field))
                     .arg(m_opt.echoMs));
        return;
    case State::WaitReadout: // about 2 s of text with pauses of 0.25 s at most: time the silence
        if (nowMs - std::max(m_stateSinceMs, m_lastByteMs) > m_opt.readoutMs)
            fail(tr("All 62 characters were echoed, but the board's readout stopped or did not come (silent for %1 s).")
                     .arg(m_opt.readoutMs / 1000.0));
        return;
    case State::Idle:
    case State::Finished:
        return;
    }
}

void Pic18PushEngine::cancel(qint64 nowMs)
{
    m_nowMs = nowMs;
    if (m_state == State::Finished)
        return;
    finish(nowMs);
    m_out.clear();
    m_result.outcome = Pic18PushResult::Outcome::Cancelled;
    m_result.confirmedChars = m_confirmed;
    m_result.boardState = boardStateText();
    m_result.message = tr("Cancelled.") + QLatin1Char(' ') + m_result.boardState;
}

void Pic18PushEngine::onLinkLost(const QString &why, qint64 nowMs)
{
    m_nowMs = nowMs;
    if (m_state == State::Finished || m_state == State::Idle)
        return;
    fail(tr("The connection to the board was lost: %1.").arg(clause(why)));
}

void Pic18PushEngine::onOpenFailed(const QString &portName, const QString &linkError, qint64 nowMs)
{
    m_nowMs = nowMs;
    if (m_state == State::Finished || m_state == State::Idle)
        return;
    fail(portOpenError(portName, linkError));
}

QString Pic18PushEngine::boardStateText() const
{
    const QString redo = tr("Set SW1 to config, reset the board and push again before using it.");
    if (!m_cSent)
        return tr("Nothing was sent: the board keeps the configuration it had.");
    if (!m_configStarted && m_confirmed == 0)
        return tr("Only the `C` was sent. If the board received it, it has written the TS marker, waits for TS and "
                  "otherwise keeps the configuration it had; if its EEPROM held no TS before, it now reads garbage "
                  "for TS. %1")
            .arg(redo);
    if (m_confirmed == Pic18TotalChars)
        return tr("All 62 characters were stored and echoed, but the readout was not checked: reset the board with "
                  "SW1 at normal and read its configuration (rehabctl device read) to verify it.");
    QStringList complete, untouched;
    QString partial;
    const int written = m_confirmed + (m_charInFlight ? 1 : 0);
    for (Pic18Field f : Pic18Fields) {
        const int begin = fieldPushOffset(f);
        const int end = begin + fieldWidth(f);
        if (m_confirmed >= end)
            complete << fieldName(f);
        else if (m_mismatchAt >= begin && m_mismatchAt < end)
            partial = tr("%1 is partly written (%2 of %3 characters confirmed, then character %4 stored as '%5' "
                         "instead of '%6'; the rest of it is what the EEPROM held before)")
                          .arg(fieldName(f))
                          .arg(m_confirmed - begin)
                          .arg(fieldWidth(f))
                          .arg(m_mismatchAt - begin + 1)
                          .arg(printableValue(QByteArray(1, m_mismatchGot)))
                          .arg(QLatin1Char(m_push.at(m_mismatchAt)));
        else if (written > begin || (f == m_field && m_configStarted))
            partial = tr("%1 is partly written (%2 of %3 characters confirmed%4; the rest of it is what the EEPROM held "
                         "before)")
                          .arg(fieldName(f))
                          .arg(std::max(0, m_confirmed - begin))
                          .arg(fieldWidth(f))
                          .arg(m_charInFlight ? tr(", one more sent without its echo: it may or may not be stored") : QString());
        else
            untouched << fieldName(f);
    }
    QStringList parts;
    parts << tr("The board holds a PARTIAL configuration: %1 of 62 characters confirmed.").arg(m_confirmed);
    if (!complete.isEmpty())
        parts << tr("Stored as sent: %1.").arg(complete.join(QStringLiteral(", ")));
    if (!partial.isEmpty())
        parts << partial + QLatin1Char('.');
    if (!untouched.isEmpty())
        parts << tr("Not written: %1 (the board keeps what its EEPROM held there, or runs the firmware's defaults "
                    "where nothing was stored).")
                     .arg(untouched.join(QStringLiteral(", ")));
    parts << tr("The board waits for the remaining characters; after a reset it runs this partial configuration "
                "completed with old values or defaults.")
          << redo;
    return parts.join(QLatin1Char(' '));
}

Pic18ReadEngine::Pic18ReadEngine(int timeoutMs)
    : m_timeoutMs(timeoutMs)
{
}

void Pic18ReadEngine::start(qint64 nowMs)
{
    m_startMs = m_lastByteMs = nowMs;
    m_finished = false;
    m_buffer.clear();
    m_result = {};
}

void Pic18ReadEngine::onBytes(QByteArrayView bytes, qint64 nowMs)
{
    if (m_finished)
        return;
    m_lastByteMs = nowMs;
    m_buffer.append(bytes.data(), bytes.size());
    const ReadoutParseResult p = parseBootReadout(m_buffer);
    if (p.complete()) {
        m_result.readout = p.readout;
        m_finished = true;
    } else if (p.status == ReadoutParseResult::Status::Malformed) {
        m_result.error = p.error;
        m_finished = true;
    } else if (m_buffer.size() > Pic18Timeouts::MaxBufferBytes) {
        m_result.error = tr("The board sent more than %1 bytes without a boot readout.").arg(Pic18Timeouts::MaxBufferBytes);
        m_finished = true;
    }
}

void Pic18ReadEngine::onTick(qint64 nowMs)
{
    if (m_finished)
        return;
    const bool started = containsReadoutStart(m_buffer);
    if (nowMs - m_startMs > m_timeoutMs && (!started || nowMs - m_lastByteMs > Pic18Timeouts::ReadoutMs)) {
        m_result.error = started ? tr("The board's boot readout stopped before its end.")
                                 : tr("No boot readout from the board within %1 s. Reset the board (SW1 at normal) "
                                      "after starting the read.")
                                       .arg(m_timeoutMs / 1000.0);
        m_finished = true;
    }
}

void Pic18ReadEngine::onLinkLost(const QString &why, qint64 nowMs)
{
    Q_UNUSED(nowMs)
    if (m_finished)
        return;
    m_result.error = tr("The connection to the board was lost: %1.").arg(clause(why));
    m_result.linkFailed = true;
    m_finished = true;
}

void Pic18ReadEngine::onOpenFailed(const QString &portName, const QString &linkError, qint64 nowMs)
{
    Q_UNUSED(nowMs)
    if (m_finished)
        return;
    m_result.error = portOpenError(portName, linkError);
    m_result.linkFailed = true;
    m_finished = true;
}

} // namespace rehab::device
