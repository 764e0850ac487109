// SPDX-License-Identifier: GPL-3.0-or-later
// Device links off the GUI thread: a worker that owns the port and the protocol engine, and the front objects the UI uses.
#pragma once

#include "core/device/dsp_engine.h"
#include "core/device/pic18_session.h"
#include "core/device/serial_link.h"

#include <QElapsedTimer>
#include <QObject>
#include <QThread>

#include <optional>

class QTimer;

namespace rehab::device {

/// Runs a DspEngine over a SerialLink with a tick timer; lives on whatever thread it is moved to and never blocks.
/// Call it only from its own thread (DspLink does that with queued calls; DspSession runs it in the caller's).
class DspLinkWorker : public QObject {
    Q_OBJECT
public:
    static constexpr int TickMs = 5; ///< how often timeouts are checked

    explicit DspLinkWorker(QObject *parent = nullptr);
    ~DspLinkWorker() override;

    /// Opens the port (the settings are captured here) and exchanges HELLO/IDENTITY; ends with opFinished(Hello).
    void open(const SerialSettings &settings);
    void close();
    /// Starts an operation on the open link; ends with opFinished.
    void start(const DspRequest &request);
    /// Stops the operation under way (its opFinished says cancelled) and closes the port; what the chair holds.
    QString shutdown();

    bool isOpen() const;
    bool busy() const { return m_engine.busy(); }
    const dsp::IdentityInfo &identity() const { return m_identity; }
    int retries() const { return m_engine.retries(); }
    QString stageKey() const { return m_engine.stageKey(); }

signals:
    void opFinished(const rehab::device::DspOpResult &result);
    /// Push: requests answered of all (writes, commit, re-reads, hash).
    void progress(int done, int total);
    void telemetryReceived(const rehab::device::dsp::TelemetrySample &sample);
    void exchanged(const QByteArray &bytes, bool outgoing);
    /// The link broke after it was connected (cable pulled, device gone); at most once per connection.
    void linkFailed(const QString &message);

private:
    void onBytes(const QByteArray &bytes);
    void onLinkError(const QString &message);
    void onTick();
    void afterEngine();

    SerialLink *m_link = nullptr;
    QTimer *m_tick = nullptr;
    DspEngine m_engine;
    QElapsedTimer m_clock;
    dsp::IdentityInfo m_identity;
    QString m_linkError;
    bool m_connected = false;
    bool m_failReported = false;
    int m_lastProgress = -1;
    bool m_inAfterEngine = false;
};

/// What a link was doing when its owner went away, and the state it left the device in.
struct LinkShutdown {
    bool wasBusy = false;
    QString operation;   ///< "push", "read", ... ("" when idle)
    QString stage;       ///< the engine's stage when it was stopped
    QString deviceState; ///< in plain words, for the audit log
    std::optional<Pic18PushResult> picPush; ///< the PIC push that was cancelled
};

/// The GUI's side of a wheelchair DSP link: the worker on its own thread, reached only by queued calls and signals.
class DspLink : public QObject {
    Q_OBJECT
public:
    explicit DspLink(QObject *parent = nullptr);
    ~DspLink() override;

    void connectTo(const SerialSettings &settings);
    void disconnectFrom();
    /// Ignored (false) while another operation runs or the link is closed.
    bool start(const DspRequest &request);
    /// Stops whatever runs, closes the port and ends the thread (waits a few milliseconds); safe to call twice.
    LinkShutdown shutdown();

    bool isOpen() const { return m_open; }
    bool busy() const { return m_busy; }
    const dsp::IdentityInfo &identity() const { return m_identity; }

signals:
    void opFinished(const rehab::device::DspOpResult &result);
    void progress(int done, int total);
    void telemetryReceived(const rehab::device::dsp::TelemetrySample &sample);
    void exchanged(const QByteArray &bytes, bool outgoing);
    void linkFailed(const QString &message);

private:
    void onOpFinished(const DspOpResult &r);

    QThread m_thread;
    DspLinkWorker *m_worker = nullptr;
    bool m_open = false;
    bool m_busy = false;
    DspRequest::Op m_op = DspRequest::Op::Hello;
    dsp::IdentityInfo m_identity;
};

/// The GUI's side of a PIC18F4520 link: a Pic18Session on its own thread, reached only by queued calls and signals.
class Pic18Link : public QObject {
    Q_OBJECT
public:
    explicit Pic18Link(QObject *parent = nullptr);
    ~Pic18Link() override;

    void startPush(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options = {});
    void startRead(const SerialSettings &settings, int timeoutMs = Pic18Timeouts::PromptWaitMs);
    void cancel();
    /// Stops whatever runs (a push ends Cancelled, its result in picPush), closes the port and ends the thread.
    LinkShutdown shutdown();
    bool busy() const { return m_busy; }

signals:
    void progress(int confirmedChars, int totalChars, const QString &field);
    void exchanged(const QByteArray &bytes, bool outgoing);
    void pushFinished(const rehab::device::Pic18PushResult &result);
    void readFinished(const rehab::device::Pic18ReadResult &result);

private:
    QThread m_thread;
    Pic18Session *m_session = nullptr;
    bool m_busy = false;
    bool m_pushing = false;
};

} // namespace rehab::device
