// SPDX-License-Identifier: GPL-3.0-or-later
// The Robustness and Fatigue views of the EENM-PID tab: one design over a family of patients, a tiring muscle.
#pragma once

#include "widgets/eenm/robustness_plots.h"
#include "widgets/live_run.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTextBrowser;

namespace rehab::widgets {

class CheckedSpinBox;
class ResponsePlot;

class RobustnessView : public QWidget {
    Q_OBJECT
public:
    explicit RobustnessView(QWidget *parent = nullptr);
    ~RobustnessView() override;

    /// The study the design is made on (patient and specifications as the tab shows them).
    void setSpecProvider(std::function<eenm::StudySpec()> provider) { m_provider = std::move(provider); }
    /// Tells the view the nominal study changed: an earlier run is then out of date, and the family recomputed
    /// (debounced) while the view is shown, when it is shown otherwise.
    void nominalChanged(const eenm::StudySpec &spec);

    eenm::RobustnessSpec robustnessSpec() const; ///< the family as the controls give it, around the provider's study
    void setRanges(double betaPct, double xiPct, double wnPct);
    void setMonteCarlo(int samples, std::uint64_t seed);
    void setGrid(int points);
    /// The spreads of the patients' recruitment curves around the nominal one (percent; 0: none).
    void setRecruitmentSpread(double thresholdPct, double saturationPct, double plateauPct);

    bool isRunning() const { return m_state->running; }
    /// Grey: what is shown is not (yet) the current study's and fields'.
    bool isStale() const { return m_state->stale; }
    /// True while the first PreviewPatients of the family are shown and the whole family is still computing.
    bool isPreview() const { return m_run && m_preview; }
    /// The last run of the whole family, when it was made on the current nominal study and fields (never a greyed
    /// one, never the preview).
    const RobustnessRun *currentRun() const { return m_run && m_state->current && !m_state->stale && !m_preview ? &*m_run : nullptr; }
    const RobustnessRun *lastRun() const { return m_run ? &*m_run : nullptr; }
    ResponsePlot *envelopePlot() const { return m_envelope; }
    ResponsePlot *scatterPlot() const { return m_scatter; }

    /// One line per enabled field holding a wrong entry (naming it and its range); nothing runs while there is one.
    QStringList problems() const;

    static constexpr int DebounceMs = 60;
    /// A larger family shows its first this many patients first (a coarser grid of at most this many for a grid).
    static constexpr int PreviewPatients = 100;

public slots:
    void run();      ///< recompute now (the first patients, then the whole family)
    void schedule(); ///< recompute after DebounceMs of quiet while shown, when shown otherwise

signals:
    void started();      ///< a computation went to the worker (not when a wrong field refused it)
    void previewShown(); ///< the first PreviewPatients are on screen; the whole family follows
    void finished();     ///< the whole family is on screen (or the run failed)
    void statusMessage(const QString &message);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void showRun(RobustnessRun run, bool preview);
    void setStale(bool stale);
    void updateSampling();

    std::function<eenm::StudySpec()> m_provider;
    CheckedSpinBox *m_beta = nullptr;
    CheckedSpinBox *m_xi = nullptr;
    CheckedSpinBox *m_wn = nullptr;
    QComboBox *m_sampling = nullptr;
    CheckedSpinBox *m_samples = nullptr;
    CheckedSpinBox *m_seed = nullptr;
    CheckedSpinBox *m_grid = nullptr;
    CheckedSpinBox *m_threshold = nullptr;
    CheckedSpinBox *m_saturation = nullptr;
    CheckedSpinBox *m_plateau = nullptr;
    QPushButton *m_runButton = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_summary = nullptr;
    QTextBrowser *m_verdict = nullptr;
    QWidget *m_results = nullptr;
    ResponsePlot *m_envelope = nullptr;
    ResponsePlot *m_scatter = nullptr;
    LiveRun *m_live = nullptr;
    std::optional<RobustnessRun> m_run;
    std::unique_ptr<LiveViewState> m_state; ///< the live-recompute shape the Fatigue view shares
    bool m_preview = false;
};

class FatigueView : public QWidget {
    Q_OBJECT
public:
    explicit FatigueView(QWidget *parent = nullptr);
    ~FatigueView() override;

    void setSpecProvider(std::function<eenm::StudySpec()> provider) { m_provider = std::move(provider); }
    void nominalChanged(const eenm::StudySpec &spec);

    /// The scenario as the controls give it; the error when the setpoint steps cannot be read.
    /// A field holding a wrong entry is an error too.
    std::optional<eenm::FatigueSpec> fatigueSpec(QString *error = nullptr) const;
    bool isRunning() const { return m_state->running; }
    bool isStale() const { return m_state->stale; }
    /// The last run, when it was made on the current nominal study and fields (never a greyed one).
    const FatigueRun *currentRun() const { return m_run && m_state->current && !m_state->stale ? &*m_run : nullptr; }
    const FatigueRun *lastRun() const { return m_run ? &*m_run : nullptr; }
    ResponsePlot *forcePlot() const { return m_force; }
    ResponsePlot *stimulusPlot() const { return m_stimulus; }
    ResponsePlot *betaPlot() const { return m_beta; }

    static constexpr int DebounceMs = 60;

public slots:
    void run();      ///< recompute now
    void schedule(); ///< recompute after DebounceMs of quiet while shown, when shown otherwise

signals:
    void started(); ///< a computation went to the worker (not when a wrong field refused it)
    void finished();
    void statusMessage(const QString &message);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void showRun(FatigueRun run);
    void setStale(bool stale);

    std::function<eenm::StudySpec()> m_provider;
    QComboBox *m_profile = nullptr;
    CheckedSpinBox *m_final = nullptr;
    CheckedSpinBox *m_time = nullptr;
    CheckedSpinBox *m_duration = nullptr;
    QLineEdit *m_steps = nullptr;
    QPushButton *m_runButton = nullptr;
    QLabel *m_status = nullptr;
    QTextBrowser *m_verdict = nullptr;
    QWidget *m_results = nullptr;
    ResponsePlot *m_force = nullptr;
    ResponsePlot *m_stimulus = nullptr;
    ResponsePlot *m_beta = nullptr;
    LiveRun *m_live = nullptr;
    std::optional<FatigueRun> m_run;
    std::unique_ptr<LiveViewState> m_state;
};

/// A key that changes whenever anything the design or the simulation depends on changes.
QString nominalKey(const eenm::StudySpec &spec);
/// Reads "t:value, t:value" (seconds, volts); the error names the bad item.
std::optional<std::vector<std::pair<double, double>>> parseSetpointSteps(const QString &text, QString *error);

} // namespace rehab::widgets
