// SPDX-License-Identifier: GPL-3.0-or-later
// The Stimulation view of the EENM-PID tab: modulation law, recruitment curve, pulse train and the safety envelope.
#pragma once

#include "core/eenm/eenm_study.h"
#include "core/eenm/pulse_simulation.h"

#include <QWidget>

#include <QSet>
#include <QStringList>

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace rehab::widgets {

class CheckedSpinBox;
class ResponsePlot;

/// The law's check and, when it is within the envelope, the pulse-level loop with and without linearization.
struct StimulationRun {
    eenm::EnvelopeCheck law;
    std::optional<eenm::PulseSimulationResult> linearized;
    std::optional<eenm::PulseSimulationResult> direct;
    QString error;
};

/// Pure (no widgets): designs the study's PID, checks the law and simulates both loops (a few ms: no worker thread).
StimulationRun computeStimulationRun(const eenm::StudySpec &study, const eenm::StimulationSettings &settings);

/// The recruitment curve as force against pulse width at the fixed current, with its threshold and saturation.
void fillRecruitmentPlot(ResponsePlot &plot, const eenm::StimulationSettings &settings);
/// The force of both loops (the chosen one first, solid) with the setpoint; false when there is nothing to draw.
bool fillStimulationForcePlot(ResponsePlot &plot, const StimulationRun &run, bool linearizedFirst, double setpoint);

class StimulationView : public QWidget {
    Q_OBJECT
public:
    explicit StimulationView(QWidget *parent = nullptr);

    /// The study changed: recomputed at once when the view is shown (a run takes a few milliseconds), else when it is.
    void nominalChanged(const eenm::StudySpec &spec);
    /// The user changed a stimulation setting, or they came from a patient file: the patient file keeps them.
    bool hasSettings() const { return m_kept; }
    /// The loaded (or default) settings with the fields the user edited replaced: a field not edited keeps the
    /// file's value exactly, whatever the field can show.
    eenm::StimulationSettings settings() const;
    /// The settings of a patient file, kept as they are; a value a field cannot hold is shown flagged.
    void setSettings(const eenm::StimulationSettings &s);
    /// Back to the defaults, not kept (a new patient, or a file without stimulation settings).
    void resetSettings();
    /// Every field holds a usable number; problems() names the ones that do not.
    bool isAcceptable() const;
    QStringList problems() const;
    const StimulationRun &currentRun() const { return m_run; }
    ResponsePlot *recruitmentPlot() const { return m_recruitment; }
    ResponsePlot *forcePlot() const { return m_force; }
    ResponsePlot *pulsePlot() const { return m_pulses; }

    /// From this width on the controls stand beside the results instead of above them.
    static constexpr int WideLayoutPx = 900;

public slots:
    void recompute();

signals:
    /// The user changed a setting (acceptable or not): the session is modified.
    void changed();

protected:
    void showEvent(QShowEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    /// The fixed pulse width, current and frequency fields accept the stimulator's range, and, for a parameter the
    /// law does not modulate, no more than the safety envelope's limit (a value outside stays, flagged, naming it).
    void followLimits(const eenm::StimulationSettings &s);
    void showRun();
    void edited(QObject *field);
    QList<CheckedSpinBox *> fields() const;

    eenm::StudySpec m_spec;
    bool m_kept = false;
    eenm::StimulationSettings m_base; ///< the file's (or the default) settings the edits are applied to
    QSet<const QObject *> m_edited;   ///< the controls the user changed since they were set
    bool m_dirty = true;
    bool m_wide = false;
    bool m_layoutSet = false;
    std::function<void(bool)> m_wideLayout;
    StimulationRun m_run;
    QComboBox *m_modulation = nullptr;
    QComboBox *m_shape = nullptr;
    CheckedSpinBox *m_pw = nullptr;
    CheckedSpinBox *m_current = nullptr;
    CheckedSpinBox *m_frequency = nullptr;
    CheckedSpinBox *m_threshold = nullptr;
    CheckedSpinBox *m_saturation = nullptr;
    CheckedSpinBox *m_maxForce = nullptr;
    CheckedSpinBox *m_maxPw = nullptr;
    CheckedSpinBox *m_maxCurrent = nullptr;
    CheckedSpinBox *m_maxFrequency = nullptr;
    CheckedSpinBox *m_maxCharge = nullptr;
    CheckedSpinBox *m_area = nullptr;
    CheckedSpinBox *m_maxDensity = nullptr;
    CheckedSpinBox *m_maxEnergy = nullptr;
    CheckedSpinBox *m_slew = nullptr;
    QLineEdit *m_setBy = nullptr;
    QCheckBox *m_linearize = nullptr;
    QLabel *m_curveHint = nullptr;
    QLabel *m_verdict = nullptr;
    QTableWidget *m_margins = nullptr;
    ResponsePlot *m_recruitment = nullptr;
    ResponsePlot *m_force = nullptr;
    ResponsePlot *m_pulses = nullptr;
};

} // namespace rehab::widgets
