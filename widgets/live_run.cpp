// SPDX-License-Identifier: GPL-3.0-or-later
// Recomputes a view's result while the user edits: debounced, on a worker thread, an older result dropped.
#include "widgets/live_run.h"

#include <QThread>
#include <QWidget>

namespace rehab::widgets {

LiveRun::LiveRun(int debounceMs, QObject *parent)
    : QObject(parent)
{
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(debounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &LiveRun::due);
}

LiveRun::~LiveRun()
{
    m_debounce.stop();
    if (m_cancel)
        m_cancel->store(true);
    if (m_thread) { // stops at its next chunk; its deliveries die with this object
        m_thread->wait();
        delete m_thread;
    }
}

void LiveRun::drop()
{
    m_debounce.stop();
    ++m_generation;
    m_queued.reset();
    if (m_cancel)
        m_cancel->store(true);
}

void LiveRun::schedule()
{
    drop();
    m_debounce.start();
}

void LiveRun::start(Job job)
{
    drop();
    m_queued = std::make_unique<Job>(std::move(job));
    if (!m_thread)
        launch();
}

void LiveRun::launch()
{
    if (!m_queued)
        return;
    const Job job = std::move(*m_queued);
    m_queued.reset();
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const quint64 generation = m_generation;
    const Deliver deliver = [this, generation](std::function<void()> show) {
        // queued to the GUI thread; dropped there when a newer edit came, or with this object
        QMetaObject::invokeMethod(
            this,
            [this, generation, show = std::move(show)] {
                if (generation == m_generation)
                    show();
            },
            Qt::QueuedConnection);
    };
    m_thread = QThread::create([job, deliver, cancel = m_cancel] { job(*cancel, deliver); });
    connect(m_thread, &QThread::finished, this, [this] {
        // queued after the worker's last delivery (same sender thread, same receiver): the results came first
        m_thread->deleteLater();
        m_thread = nullptr;
        launch();
    });
    m_thread->start();
}

LiveViewState::Nominal LiveViewState::nominalChanged(const QString &key, const std::optional<QString> &runKey)
{
    if (key == nominalKey && (running || runKey))
        return Nominal::Same; // designed again on the same study: what is shown (or computing) is still its
    nominalKey = key;
    const bool wasCurrent = current;
    current = runKey && *runKey == nominalKey;
    schedule(runKey.has_value());
    return !m_view.isVisible() && runKey && wasCurrent && !current ? Nominal::OutOfDate : Nominal::Changed;
}

void LiveViewState::shown(bool hasRun)
{
    if (dirty || (!hasRun && !running))
        schedule(hasRun);
}

void LiveViewState::schedule(bool hasRun)
{
    setStale(true, hasRun);
    if (!m_view.isVisible()) { // nothing computed for a hidden view: it is when shown
        dirty = true;
        if (running) {
            m_live.drop();
            running = false;
        }
        return;
    }
    m_live.schedule();
}

void LiveViewState::setStale(bool s, bool hasRun)
{
    stale = s;
    if (m_results)
        m_results->setEnabled(!s || !hasRun); // the last run greyed until the new one replaces it
}

} // namespace rehab::widgets
