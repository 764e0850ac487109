// SPDX-License-Identifier: GPL-3.0-or-later
// Recomputes a view's result while the user edits: debounced, on a worker thread, an older result dropped.
#pragma once

#include <QObject>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include <QString>

class QThread;
class QWidget;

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

/// The shape the live views share around their LiveRun (the Robustness and Fatigue views): a hidden view computes
/// nothing and is recomputed when shown (dirty); an edit greys the shown run (stale) at once, until the new one
/// replaces it; a new nominal study makes the shown run out of date (not current), a design made again on the same
/// study keeps it. The view keeps its run and calls these from its slots and its showEvent.
class LiveViewState {
public:
    /// `view` is shown or not; `results` is greyed while stale (when a run is shown).
    LiveViewState(QWidget &view, LiveRun &live, QWidget *results) : m_view(view), m_live(live), m_results(results) {}

    enum class Nominal { Same, Changed, OutOfDate };
    /// The nominal study's key changed to `key` (runKey: the shown run's study, if a run is shown). Same: the same
    /// study with a run shown or computing, nothing to do. Otherwise the run's currency is updated and a recompute
    /// scheduled; OutOfDate when the view is hidden and the shown run just went out of date (the view says so).
    Nominal nominalChanged(const QString &key, const std::optional<QString> &runKey);
    /// From showEvent: recompute when an edit came while hidden, or when nothing is shown nor computing.
    void shown(bool hasRun);
    /// After an edit: stale at once; recompute after the quiet time while shown, when shown otherwise.
    void schedule(bool hasRun);
    void setStale(bool stale, bool hasRun);

    QString nominalKey;   ///< the current nominal study's
    bool current = false; ///< the shown run was made on the current nominal study
    bool running = false;
    bool dirty = true;    ///< the inputs changed while the view was hidden
    bool stale = true;

private:
    QWidget &m_view;
    LiveRun &m_live;
    QWidget *m_results;
};

} // namespace rehab::widgets
