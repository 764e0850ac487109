// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the PIC18F4520 push and read engines over a SerialLink, with a tick timer; the front object the UI and CLI use.
#include "core/device/pic18_session.h"

#include <QEventLoop>
#include <QSignalBlocker>

namespace rehab::device {

Pic18Session::Pic18Session(QObject *parent)
    : QObject(parent)
{
    // Children, so that moveToThread() takes them along (Pic18Link runs the session on its own thread).
    m_link.setParent(this);
    m_tick.setParent(this);
    m_tick.setInterval(TickMs);
    connect(&m_tick, &QTimer::timeout, this, &Pic18Session::onTick);
    connect(&m_link, &SerialLink::bytesReceived, this, &Pic18Session::onBytes);
    connect(&m_link, &SerialLink::errorOccurred, this, &Pic18Session::onLinkError);
}

void Pic18Session::startPush(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options)
{
    m_read.reset();
    m_push = std::make_unique<Pic18PushEngine>(options);
    m_lastProgress = -1;
    m_clock.start();
    m_push->start(config, 0);
    if (m_push->finished()) { // refused before anything was sent
        afterEngine();
        return;
    }
    bool opened = false;
    {
        const QSignalBlocker quiet(m_link); // an open failure is reported once, below, as such (not as a lost link)
        opened = m_link.open(settings);
    }
    if (!opened) {
        if (m_push) {
            m_push->onOpenFailed(settings.portName, m_link.lastError(), m_clock.elapsed());
            afterEngine();
        }
        return;
    }
    m_tick.start();
}

void Pic18Session::startRead(const SerialSettings &settings, int timeoutMs)
{
    m_push.reset();
    m_read = std::make_unique<Pic18ReadEngine>(timeoutMs);
    m_clock.start();
    m_read->start(0);
    bool opened = false;
    {
        const QSignalBlocker quiet(m_link); // an open failure is reported once, below, as such (not as a lost link)
        opened = m_link.open(settings);
    }
    if (!opened) {
        if (m_read) {
            m_read->onOpenFailed(settings.portName, m_link.lastError(), m_clock.elapsed());
            afterEngine();
        }
        return;
    }
    m_tick.start();
}

void Pic18Session::cancel()
{
    if (m_push)
        m_push->cancel(m_clock.elapsed());
    if (m_read)
        m_read->onLinkLost(tr("cancelled"), m_clock.elapsed());
    afterEngine();
}

void Pic18Session::onBytes(const QByteArray &bytes)
{
    emit exchanged(bytes, false);
    if (m_push)
        m_push->onBytes(bytes, m_clock.elapsed());
    if (m_read)
        m_read->onBytes(bytes, m_clock.elapsed());
    afterEngine();
}

void Pic18Session::onLinkError(const QString &message)
{
    if (m_push)
        m_push->onLinkLost(message, m_clock.elapsed());
    if (m_read)
        m_read->onLinkLost(message, m_clock.elapsed());
    afterEngine();
}

void Pic18Session::onTick()
{
    if (m_push)
        m_push->onTick(m_clock.elapsed());
    if (m_read)
        m_read->onTick(m_clock.elapsed());
    afterEngine();
}

void Pic18Session::afterEngine()
{
    if (m_inAfterEngine)
        return; // the outer call finishes the job
    m_inAfterEngine = true;
    if (m_push) {
        const QByteArray out = m_push->takeOutgoing();
        if (!out.isEmpty()) {
            emit exchanged(out, true);
            if (!m_link.write(out))
                m_push->onLinkLost(m_link.lastError(), m_clock.elapsed());
        }
        if (m_push->confirmedChars() != m_lastProgress) {
            m_lastProgress = m_push->confirmedChars();
            emit progress(m_lastProgress, Pic18TotalChars, fieldName(m_push->currentField()));
        }
        if (m_push->finished()) {
            m_tick.stop();
            m_link.close();
            const Pic18PushResult r = m_push->result();
            m_push.reset();
            m_inAfterEngine = false;
            emit pushFinished(r);
            return;
        }
    }
    if (m_read && m_read->finished()) {
        m_tick.stop();
        m_link.close();
        const Pic18ReadResult r = m_read->result();
        m_read.reset();
        m_inAfterEngine = false;
        emit readFinished(r);
        return;
    }
    m_inAfterEngine = false;
}

Pic18PushResult Pic18Session::push(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options)
{
    Pic18Session s;
    Pic18PushResult result;
    QEventLoop loop;
    connect(&s, &Pic18Session::pushFinished, &loop, [&](const Pic18PushResult &r) {
        result = r;
        loop.quit();
    });
    bool done = false;
    connect(&s, &Pic18Session::pushFinished, &loop, [&done] { done = true; });
    s.startPush(settings, config, options);
    if (!done)
        loop.exec();
    return result;
}

Pic18ReadResult Pic18Session::read(const SerialSettings &settings, int timeoutMs)
{
    Pic18Session s;
    Pic18ReadResult result;
    QEventLoop loop;
    bool done = false;
    connect(&s, &Pic18Session::readFinished, &loop, [&](const Pic18ReadResult &r) {
        result = r;
        done = true;
        loop.quit();
    });
    s.startRead(settings, timeoutMs);
    if (!done)
        loop.exec();
    return result;
}

} // namespace rehab::device
