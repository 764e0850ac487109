// SPDX-License-Identifier: GPL-3.0-or-later
// Recomputes a view's result while the user edits: debounced, on a worker thread, an older result dropped.
#pragma once

#include <QObject>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>

class QThread;

namespace rehab::widgets {

/// One worker at a time. schedule() after each edit: the running job is told to stop (its cancel flag) and
/// whatever it still hands over is dropped (generation counter); due() is emitted after DebounceMs of quiet, and
/// the view then reads its fields and calls start(). The destructor stops the job and waits for it.
class LiveRun : public QObject {
    Q_OBJECT
public:
    /// Hands a result to the GUI thread: `show` runs there, unless a newer edit came meanwhile.
    using Deliver = std::function<void(std::function<void()> show)>;
    using Job = std::function<void(const std::atomic<bool> &cancelled, const Deliver &deliver)>;

    explicit LiveRun(int debounceMs, QObject *parent = nullptr);
    ~LiveRun() override;

    void schedule();    ///< a newer edit: drop the running job, due() after the quiet time
    void drop();        ///< drop the running job and any due(), e.g. while a field is wrong
    /// Runs job on a worker (after the one still stopping, if any); only its last delivery ends the run.
    void start(Job job);
    bool isBusy() const { return m_thread != nullptr || m_queued != nullptr; }
    bool isDue() const { return m_debounce.isActive(); }
    quint64 generation() const { return m_generation; }

signals:
    void due();

private:
    void launch();

    QTimer m_debounce;
    quint64 m_generation = 0;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    QThread *m_thread = nullptr;   ///< the running worker, maybe one whose results are dropped
    std::unique_ptr<Job> m_queued; ///< started while an older worker was still stopping
};

} // namespace rehab::widgets
