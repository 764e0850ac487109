// SPDX-License-Identifier: GPL-3.0-or-later
// The EENM-PID tab: patient and specification panels, design & simulate (debounced), results, plots, files.
#pragma once

#include "core/eenm/eenm_study.h"
#include "widgets/eenm/study_plots.h"
#include "widgets/report/report_layout.h"

#include <QTimer>
#include <functional>
#include <QWidget>

#include <optional>

class QLabel;
class QPushButton;

namespace rehab::widgets {

class PatientPanel;
class SpecPanel;
class ResultsPanel;
class ResponsePlot;
class RobustnessView;
class FatigueView;
class FrequencyView;
class TimingView;
class StimulationView;
class IdentifyDialog;

class EenmTab : public QWidget {
    Q_OBJECT
public:
    static constexpr int DebounceMs = 150;

    explicit EenmTab(QWidget *parent = nullptr);

    eenm::StudySpec studySpec() const;
    void setStudySpec(const eenm::StudySpec &spec); ///< designs at once; leaves the modified flag alone
    const eenm::StudyResult &result() const { return m_result; }

    bool isModified() const { return m_modified; }
    void setModified(bool modified);
    QString patientPath() const { return m_path; }

    /// Takes over the file path of a tab this one replaces (language switch); no file is touched.
    void adoptPath(const QString &path);
    void newPatient();
    /// Restores the whole session the file holds (patient, specifications, simulation); error text, or nullopt.
    std::optional<QString> openPatient(const QString &path);
    /// The format version of the file last opened (1: the patient only, the specifications were left at the defaults).
    int openedFileVersion() const { return m_openedVersion; }
    /// Saves the whole session (patient file version 2).
    std::optional<QString> savePatient(const QString &path);
    std::optional<QString> importMeasured(const QString &path);
    std::optional<QString> exportTraceCsv(const QString &path) const;
    /// The report with the clinician's fields (prepared by, clinic, session date).
    std::optional<QString> exportReport(const QString &path, const ClinicianFields &clinician = {});

    bool addComparison(); ///< false when MaxComparisons are already shown or there is nothing to compare
    void clearComparisons();
    int comparisonCount() const { return int(m_comparisons.size()); }
    bool hasMeasured() const { return m_measured.has_value(); }

    ResponsePlot *forcePlot() const { return m_forcePlot; }
    ResponsePlot *controlPlot() const { return m_controlPlot; }
    ResultsPanel *resultsPanel() const { return m_results; }
    bool designPending() const { return m_debounce.isActive(); }
    /// A field holds a wrong entry: nothing is designed, and what is shown is the last valid design.
    bool isStale() const { return m_stale; }
    RobustnessView *robustnessView() const { return m_robustness; }
    FatigueView *fatigueView() const { return m_fatigue; }
    FrequencyView *frequencyView() const { return m_frequency; }
    TimingView *timingView() const { return m_timing; }
    StimulationView *stimulationView() const { return m_stimulation; }
    /// Fits the patient to a recording (time, stimulus, force) and applies beta, xi, wn only if confirm says so
    /// (by default the dialog's answer). Returns the error, if any.
    std::optional<QString> identifyFromRecording(const QString &path,
                                                 const std::function<bool(IdentifyDialog &)> &confirm = {});

public slots:
    void designNow();
    void resetZoom();
    void copyGains();
    void identifyInteractive(); ///< asks for the CSV, then identifyFromRecording

signals:
    void modifiedChanged(bool modified);
    void patientPathChanged(const QString &path);
    void designed(double elapsedMs);
    void statusMessage(const QString &message);

private:
    void scheduleDesign();
    void redraw();
    bool inputsAcceptable() const;
    void setStale(bool stale);

    PatientPanel *m_patient = nullptr;
    SpecPanel *m_spec = nullptr;
    ResultsPanel *m_results = nullptr;
    ResponsePlot *m_forcePlot = nullptr;
    ResponsePlot *m_controlPlot = nullptr;
    QPushButton *m_compareButton = nullptr;
    QLabel *m_staleLabel = nullptr;
    RobustnessView *m_robustness = nullptr;
    FatigueView *m_fatigue = nullptr;
    FrequencyView *m_frequency = nullptr;
    TimingView *m_timing = nullptr;
    StimulationView *m_stimulation = nullptr;
    QTimer m_debounce;
    eenm::StudySpec m_lastSpec;
    eenm::StudyResult m_result;
    std::vector<OverlayTrace> m_comparisons;
    std::optional<OverlayTrace> m_measured;
    QString m_path;
    bool m_modified = false;
    int m_openedVersion = 0;
    bool m_stale = false;
};

} // namespace rehab::widgets
