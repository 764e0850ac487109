// SPDX-License-Identifier: GPL-3.0-or-later
// The "Speed loops" view: per motor the controller and gains, the stability region with a draggable marker, the step.
#pragma once

#include "core/control/stability_region.h"
#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/motor_family.h"
#include "core/wheelchair/speed_loop_margins.h"

#include <QWidget>

#include <array>
#include <optional>

class QComboBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QStackedWidget;
class QTableWidget;

namespace rehab::widgets {

class CheckedSpinBox;
class ChairDocument;
class FrequencyView;
class LiveRun;
class RegionPlot;
class ResponsePlot;

/// Spin boxes -> ChairDocument::setLoop -> marker, step and metrics; a marker drag -> spin boxes and the document.
/// The region is recomputed only when what it depends on changes (the motor, the controller kind, Kd, Ts, or Ki
/// leaving the drawn rows once a drag ends), so a drag recomputes only the marker, the step and the metrics.
/// Per motor the children are named with the prefix "left" or "right": <side>KindCombo, <side>KpSpin, <side>KiSpin,
/// <side>KdSpin, <side>TsSpin, <side>DelaySpin, <side>SettlingSpin, <side>DampingSpin, <side>DesignButton,
/// <side>IntervalsLabel, <side>RegionPlot, <side>SpeedPlot, <side>VoltagePlot, <side>MetricsTable,
/// <side>UnstableWarning, <side>ProblemLabel, <side>FrequencyView.
/// The computation delay (µs) is the DSP's time from the sample to the PWM: the step and the margins (the frequency
/// view under each pane: Bode and Nyquist of L(z) = C(z) G(z), updated on every edit and during a drag) use it.
/// A wrong entry in a gain or Ts field is kept, flagged and not used; it is reported to
/// ChairDocument::setWrongEntries (the DSP panel then refuses to push), and a wrong entry in the pane refuses a design.
/// A wrong delay entry is kept, flagged and not used either (the DSP is not sent a delay: it does not block a push).
/// The step plots also show the envelope of a motor family around the motor (<side>GainSpreadSpin,
/// <side>TimeSpreadSpin, <side>FamilySizeSpin, <side>EnvelopeLabel): recomputed on a worker (LiveRun) after every
/// edit and during a drag, first PreviewMotors motors then the whole family; the last one greyed until it is replaced.
class SpeedLoopView : public QWidget {
    Q_OBJECT
public:
    explicit SpeedLoopView(ChairDocument *document, QWidget *parent = nullptr);
    ~SpeedLoopView() override;

    /// How many times each motor's region has been computed (a drag must not add to it).
    int regionComputations(wheelchair::MotorSide side) const;
    /// The last step of that motor's loop (empty when the digital loop is unstable).
    const wheelchair::MotorStepResult &lastStep(wheelchair::MotorSide side) const;
    /// The margins shown in that motor's Frequency tab.
    const wheelchair::SpeedLoopMarginsResult &lastMargins(wheelchair::MotorSide side) const;

    /// The envelope on screen (nullopt: none yet, or the step is not shown), the family it is of, and whether it is
    /// greyed (of older gains or motor than the step: a newer one is being computed).
    const std::optional<wheelchair::MotorFamilyResult> &lastEnvelope(wheelchair::MotorSide side) const;
    const wheelchair::MotorFamilySpec &lastEnvelopeSpec(wheelchair::MotorSide side) const;
    bool envelopeStale(wheelchair::MotorSide side) const;
    bool envelopeIsPreview(wheelchair::MotorSide side) const;
    /// How many family runs went to the worker (one per quiet time after edits, preview and whole together).
    int envelopeRuns(wheelchair::MotorSide side) const;
    /// The family spec the fields and the document give now.
    wheelchair::MotorFamilySpec envelopeSpecOf(wheelchair::MotorSide side) const;

    static constexpr int EnvelopeDebounceMs = 60;
    static constexpr int PreviewMotors = 100;

signals:
    /// An envelope was drawn: the first PreviewMotors (whole false) or the whole family (whole true).
    void envelopeDrawn(wheelchair::MotorSide side, bool whole);

private:
    struct RegionKey {
        control::ControllerKind controller = control::ControllerKind::PI;
        double kd = 0.0;
        double samplingTimeS = 0.0;
        double gainRadSPerV = 0.0;
        double timeConstantS = 0.0;
        bool operator==(const RegionKey &) const = default;
    };
    struct Pane {
        QGroupBox *box = nullptr;
        QComboBox *kind = nullptr;
        CheckedSpinBox *kp = nullptr;
        CheckedSpinBox *ki = nullptr;
        CheckedSpinBox *kd = nullptr;
        CheckedSpinBox *tsMs = nullptr;
        CheckedSpinBox *delayUs = nullptr;
        CheckedSpinBox *settlingS = nullptr;
        CheckedSpinBox *damping = nullptr;
        QPushButton *design = nullptr;
        QLabel *designNote = nullptr;
        QLabel *problem = nullptr; ///< the wrong entries of the pane, red
        QLabel *intervals = nullptr;
        RegionPlot *region = nullptr;
        FrequencyView *frequency = nullptr;
        QStackedWidget *stepStack = nullptr;
        ResponsePlot *speedPlot = nullptr;
        ResponsePlot *voltagePlot = nullptr;
        QTableWidget *metrics = nullptr;
        QLabel *warning = nullptr;
        CheckedSpinBox *gainSpread = nullptr;
        CheckedSpinBox *timeSpread = nullptr;
        CheckedSpinBox *familySize = nullptr;
        QLabel *envelopeLabel = nullptr;
        LiveRun *live = nullptr;
        std::optional<wheelchair::MotorFamilyResult> envelope;
        wheelchair::MotorFamilySpec envelopeSpec;
        bool envelopeStale = false;
        bool envelopePreview = false;
        double envelopeMs = 0.0;
        int envelopeRuns = 0;
        RegionKey key;
        bool hasRegion = false;
        double rowsKiLow = 0.0;
        double rowsKiHigh = 0.0;
        control::PreparedPlant continuous;
        control::PreparedPlant digital;
        wheelchair::MotorStepResult step;
        wheelchair::SpeedLoopMarginsResult margins;
        int regionComputations = 0;
    };

    QWidget *buildPane(wheelchair::MotorSide side, QWidget *parent);
    Pane &pane(wheelchair::MotorSide side) { return m_panes[side == wheelchair::MotorSide::Left ? 0 : 1]; }
    const Pane &pane(wheelchair::MotorSide side) const { return m_panes[side == wheelchair::MotorSide::Left ? 0 : 1]; }

    void editedInPane(wheelchair::MotorSide side);                   ///< a spin box or the kind changed
    void dragged(wheelchair::MotorSide side, double kp, double ki, bool finished);
    void designLoop(wheelchair::MotorSide side);
    void updateWrongEntries();                                       ///< the problem labels and the document's list
    QStringList problemsOf(wheelchair::MotorSide side, bool withDesign) const;
    void refreshAll();
    void refresh(wheelchair::MotorSide side, bool allowRegion);       ///< from the document
    void showLoopInPane(wheelchair::MotorSide side);
    void recomputeRegion(wheelchair::MotorSide side);
    void updateLoopResults(wheelchair::MotorSide side);
    void updateMargins(wheelchair::MotorSide side);
    void drawStep(wheelchair::MotorSide side);      ///< the nominal step with the envelope (greyed when stale)
    void scheduleEnvelope(wheelchair::MotorSide side);
    void dropEnvelope(wheelchair::MotorSide side);  ///< no step shown: no envelope, no run
    void runEnvelope(wheelchair::MotorSide side);
    void showEnvelope(wheelchair::MotorSide side, wheelchair::MotorFamilySpec spec, wheelchair::MotorFamilyResult r,
                      bool preview, double elapsedMs);
    void describeEnvelope(wheelchair::MotorSide side);
    RegionKey regionKeyOf(wheelchair::MotorSide side) const;

    ChairDocument *m_document = nullptr;
    std::array<Pane, 2> m_panes;
    bool m_dragging = false;
};

} // namespace rehab::widgets
