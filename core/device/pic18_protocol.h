// SPDX-License-Identifier: GPL-3.0-or-later
// The PIC18F4520 configuration dialogue as a state machine that needs no port: bytes and time in, bytes out.
#pragma once

#include "core/device/pic18_config.h"
#include "core/device/readout_parser.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace rehab::device {

/// Named timeouts of the dialogue [ms]. The firmware needs about 41 ms per character (delay_ms(20) twice and
/// 1.04 ms on the line at 9600 baud), 0.5 s for the T0CON menu and about 2 s for its boot readout.
struct Pic18Timeouts {
    static constexpr int PromptWaitMs = 60000;   ///< until the user sets SW1 to config and resets the board
    static constexpr int MissedPromptMs = 3000;  ///< silence after which `C` is sent once, in case the prompt was missed
    static constexpr int ConfirmMs = 2000;       ///< `C` -> "Iniciando configuração"
    static constexpr int RetryAfterPromptMs = 500; ///< a blind `C` not confirmed this long after the prompt: send it again
    static constexpr int FieldPromptMs = 3000;   ///< silence while waiting for the next field's prompt
    static constexpr int EchoMs = 500;           ///< character -> its echo
    static constexpr int ReadoutMs = 8000;       ///< silence while waiting for the end of the boot readout
    static constexpr int MaxBufferBytes = 64 * 1024;
    static constexpr int MinScaledTimeoutMs = 300; ///< floor of a scaled timeout (host latency)
};

struct Pic18ProtocolOptions {
    int promptWaitMs = Pic18Timeouts::PromptWaitMs;
    int missedPromptMs = Pic18Timeouts::MissedPromptMs;
    bool sendCWhenPromptMissed = true;
    int confirmMs = Pic18Timeouts::ConfirmMs;
    int retryAfterPromptMs = Pic18Timeouts::RetryAfterPromptMs;
    int fieldPromptMs = Pic18Timeouts::FieldPromptMs;
    int echoMs = Pic18Timeouts::EchoMs;
    int readoutMs = Pic18Timeouts::ReadoutMs;

    /// Every timeout multiplied by the factor (for a virtual board running faster than real time).
    Pic18ProtocolOptions scaled(double factor) const;
};

struct Pic18PushResult {
    enum class Outcome {
        Verified,    ///< every character echoed and the readout shows exactly what was sent
        NotVerified, ///< the readout differs (see verification)
        Failed,      ///< the dialogue broke off (see error)
        Cancelled,   ///< the user cancelled (see boardState)
    };
    Outcome outcome = Outcome::Failed;
    /// Failed after the `C` went out: the board may hold something else than before; read it back (boot readout).
    bool boardTouched = false;
    QString error;      ///< what went wrong, when Failed
    QString boardState; ///< what the board holds now, in plain words
    QString message;    ///< the whole text for the user
    int confirmedChars = 0;
    Pic18Config sent;
    std::optional<Pic18Readout> readout;
    std::optional<VerificationResult> verification;
    /// Milliseconds from start(): when `C` went out, the first character, the last echo, the end (-1: never).
    struct Timing {
        qint64 cSentMs = -1;
        qint64 firstCharMs = -1;
        qint64 lastEchoMs = -1;
        qint64 finishedMs = -1;
        qint64 echoWaitTotalMs = 0; ///< sum over the confirmed characters of (echo time - send time)
        qint64 echoWaitMaxMs = 0;
    } timing;

    bool verified() const { return outcome == Outcome::Verified; }
};

QString outcomeKey(Pic18PushResult::Outcome o); ///< "verified", "not-verified", "failed", "cancelled"

/// The push: wait for the prompt, `C`, then 62 characters each confirmed by its echo, then the boot readout.
class Pic18PushEngine {
public:
    enum class State { Idle, WaitPrompt, WaitConfirm, WaitFieldPrompt, WaitEcho, WaitReadout, Finished };

    explicit Pic18PushEngine(Pic18ProtocolOptions options = {});

    /// Refuses (Finished with Failed) a configuration that does not validate; nothing is sent then.
    void start(const Pic18Config &config, qint64 nowMs);
    void onBytes(QByteArrayView bytes, qint64 nowMs);
    void onTick(qint64 nowMs);
    /// Safe in every state: stops sending and says what the board holds.
    void cancel(qint64 nowMs);
    /// The port is gone (unplugged, device closed).
    void onLinkLost(const QString &why, qint64 nowMs);
    /// The port could not be opened: nothing was sent (see portOpenError()).
    void onOpenFailed(const QString &portName, const QString &linkError, qint64 nowMs);

    QByteArray takeOutgoing();
    State state() const { return m_state; }
    bool finished() const { return m_state == State::Finished; }
    int confirmedChars() const { return m_confirmed; }
    /// The field being sent (or about to be).
    Pic18Field currentField() const { return m_field; }
    const Pic18PushResult &result() const { return m_result; }

private:
    void send(char c, qint64 nowMs);
    void sendNextChar(qint64 nowMs);
    void enter(State s, qint64 nowMs);
    void fail(const QString &error);
    void finish(qint64 nowMs);
    void process(qint64 nowMs);
    QString boardStateText() const;

    Pic18ProtocolOptions m_opt;
    State m_state = State::Idle;
    Pic18Config m_config;
    QByteArray m_push;
    QByteArray m_buffer;
    QByteArray m_out;
    Pic18Field m_field = Pic18Field::Ts;
    int m_confirmed = 0;
    bool m_charInFlight = false;
    bool m_cSent = false;
    bool m_blindC = false;
    bool m_configStarted = false;
    int m_mismatchAt = -1; ///< push index of a character the board echoed (and stored) differently
    char m_mismatchGot = 0;
    qint64 m_startMs = 0;
    qint64 m_nowMs = 0;
    qint64 m_charSentMs = 0;
    qint64 m_stateSinceMs = 0;
    qint64 m_lastByteMs = 0;
    qint64 m_promptSeenMs = -1;
    Pic18PushResult m_result;
};

struct Pic18ReadResult {
    std::optional<Pic18Readout> readout;
    QString error;
    bool linkFailed = false; ///< the port could not be opened or went away (a retry may succeed)
    bool ok() const { return readout.has_value(); }
};

/// "Cannot open /dev/xyz: no such port. Check the cable and the port name (...)." when the port does not exist;
/// otherwise the link's own message (busy, permissions). One sentence group, no doubled periods.
QString portOpenError(const QString &portName, const QString &linkError);

/// Waits for the boot readout (the user resets the board) and parses it.
class Pic18ReadEngine {
public:
    explicit Pic18ReadEngine(int timeoutMs = Pic18Timeouts::PromptWaitMs);
    void start(qint64 nowMs);
    void onBytes(QByteArrayView bytes, qint64 nowMs);
    void onTick(qint64 nowMs);
    void onLinkLost(const QString &why, qint64 nowMs);
    void onOpenFailed(const QString &portName, const QString &linkError, qint64 nowMs);
    bool finished() const { return m_finished; }
    const Pic18ReadResult &result() const { return m_result; }

private:
    int m_timeoutMs;
    qint64 m_startMs = 0;
    qint64 m_nowMs = 0;
    qint64 m_charSentMs = 0;
    qint64 m_lastByteMs = 0;
    bool m_finished = false;
    QByteArray m_buffer;
    Pic18ReadResult m_result;
};

} // namespace rehab::device
