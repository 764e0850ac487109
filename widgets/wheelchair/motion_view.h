// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab's "Motion" view: simulated V(t) and W(t) from rest (the paper's figures 12 and 13), a measured overlay.
#pragma once

#include "core/io/csv.h"
#include "core/wheelchair/chair_study.h"
#include "core/wheelchair/motion_recording.h"
#include "core/wheelchair/motion_response.h"

#include <QTimer>
#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace rehab::widgets {

class ChairDocument;
class CheckedSpinBox;
class ResponsePlot;

/// Two step responses of the document's chair, each from rest: a linear command (forward or backward)
/// and a turn (left or right), with their metrics. A measured recording (see core/wheelchair/
/// motion_recording.h for the columns) is drawn on the plot of its motion, the matching command is
/// chosen, and the simulation is compared with it.
class MotionView : public QWidget {
    Q_OBJECT
public:
    static constexpr int DebounceMs = 100;
    static constexpr double MaxDurationS = 60.0;

    explicit MotionView(ChairDocument *document, QWidget *parent = nullptr);

    /// Reads and overlays the recording; on error nothing changes and the error says what is wrong.
    std::optional<QString> importMeasured(const QString &path);
    void clearMeasured();
    /// Both simulated responses (core writeMotionResponsesCsv); refused, naming it, while the duration field holds a
    /// wrong entry.
    std::optional<QString> exportCsv(const QString &path);

    bool hasMeasured() const { return m_recording.has_value(); }
    const wheelchair::MotionStepResult &linear() const { return m_linear; }
    const wheelchair::MotionStepResult &angular() const { return m_angular; }
    /// The stopping distances from the cruise and reverse speeds at the chair's ramp (the study's braking test).
    const std::optional<wheelchair::BrakingCheckResult> &braking() const { return m_braking; }
    const std::optional<wheelchair::MotionComparison> &comparison() const { return m_comparison; }
    ResponsePlot *linearPlot() const { return m_linearPlot; }
    ResponsePlot *angularPlot() const { return m_angularPlot; }
    bool recomputePending() const { return m_debounce.isActive(); }

public slots:
    void recomputeNow();
    void importInteractive();
    void exportInteractive();

signals:
    void statusMessage(const QString &message);
    void recomputed();

private:
    void redraw();
    void showMetrics();
    void showComparison();
    void showErrors(); ///< the simulation's errors and a wrong duration
    void showStopping();
    void rederiveRecording();

    ChairDocument *m_document = nullptr;
    QComboBox *m_linearCommand = nullptr;
    QComboBox *m_turnCommand = nullptr;
    CheckedSpinBox *m_duration = nullptr;
    QCheckBox *m_showWheels = nullptr;
    QPushButton *m_clearMeasured = nullptr;
    QPushButton *m_export = nullptr;
    ResponsePlot *m_linearPlot = nullptr;
    ResponsePlot *m_angularPlot = nullptr;
    ResponsePlot *m_linearWheelPlot = nullptr;
    ResponsePlot *m_angularWheelPlot = nullptr;
    QTableWidget *m_metrics = nullptr;
    QLabel *m_error = nullptr;
    QLabel *m_comparisonCaption = nullptr;
    QTableWidget *m_comparisonTable = nullptr;
    QLabel *m_stopping = nullptr;
    QTimer m_debounce;
    wheelchair::MotionStepResult m_linear;
    wheelchair::MotionStepResult m_angular;
    std::optional<wheelchair::BrakingCheckResult> m_braking;
    std::optional<io::CsvTable> m_measuredTable; ///< kept to derive V and W again when the geometry changes
    QString m_measuredName;
    std::optional<wheelchair::MotionRecording> m_recording;
    std::optional<wheelchair::MotionComparison> m_comparison;
    QString m_recordingError;
    QStringList m_simulationErrors;
};

} // namespace rehab::widgets
