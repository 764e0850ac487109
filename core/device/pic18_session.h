// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the PIC18F4520 push and read engines over a SerialLink, with a tick timer; the front object the UI and CLI use.
#pragma once

#include "core/device/pic18_protocol.h"
#include "core/device/serial_link.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

namespace rehab::device {

class Pic18Session : public QObject {
    Q_OBJECT
public:
    static constexpr int TickMs = 5; ///< how often timeouts are checked

    explicit Pic18Session(QObject *parent = nullptr);

    /// Opens the port and starts the push; finishes with pushFinished() (also when the port cannot be opened).
    void startPush(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options = {});
    /// Opens the port and waits for the next boot readout; finishes with readFinished().
    void startRead(const SerialSettings &settings, int timeoutMs = Pic18Timeouts::PromptWaitMs);
    void cancel();
    bool busy() const { return m_push || m_read; }

    /// Blocking helpers (run a local event loop) for the command line and tests.
    static Pic18PushResult push(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options = {});
    static Pic18ReadResult read(const SerialSettings &settings, int timeoutMs);

signals:
    void progress(int confirmedChars, int totalChars, const QString &field);
    /// Everything exchanged, for a console: outgoing true for what the host sent.
    void exchanged(const QByteArray &bytes, bool outgoing);
    void pushFinished(const rehab::device::Pic18PushResult &result);
    void readFinished(const rehab::device::Pic18ReadResult &result);

private:
    void onBytes(const QByteArray &bytes);
    void onLinkError(const QString &message);
    void onTick();
    void afterEngine();

    SerialLink m_link;
    QTimer m_tick;
    QElapsedTimer m_clock;
    std::unique_ptr<Pic18PushEngine> m_push;
    std::unique_ptr<Pic18ReadEngine> m_read;
    int m_lastProgress = -1;
    bool m_inAfterEngine = false; ///< a slot connected to progress() may call cancel()
};

} // namespace rehab::device
