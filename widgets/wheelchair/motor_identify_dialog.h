// SPDX-License-Identifier: GPL-3.0-or-later
// "Identify from CSV…" for a chair motor: fits K m and T to a recorded voltage step and shows data, fit and residuals.
#pragma once

#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/motor_identification.h"

#include <QDialog>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;

namespace rehab::widgets {

class ResponsePlot;

/// The model in the paper's pole form, "318.7 / (s + 10.09)", four significant digits in the UI's locale.
QString motorPoleFormText(const wheelchair::MotorModel &m);

class MotorIdentifyDialog : public QDialog {
    Q_OBJECT
public:
    MotorIdentifyDialog(wheelchair::MotorSide side, const wheelchair::MotorModel &current, QWidget *parent = nullptr);

    /// Reads the CSV (columns time [s], voltage [V], speed [rad/s]) and fits. The error says what is wrong: with
    /// the file (then hasRecording() is false and there is nothing to show), or why the recording cannot support
    /// a fit (then the dialog shows the recording and the reason, and Apply stays disabled).
    std::optional<QString> load(const QString &path);

    bool hasRecording() const { return !m_timeS.empty(); }
    const wheelchair::IdentificationResult &identification() const { return m_result; }
    /// The fitted motor, or nullopt when the recording was refused.
    std::optional<wheelchair::MotorModel> motorToApply() const;
    wheelchair::MotorSide side() const { return m_side; }

    QLabel *summary() const { return m_summary; }
    ResponsePlot *speedPlot() const { return m_speedPlot; }
    ResponsePlot *voltagePlot() const { return m_voltagePlot; }
    ResponsePlot *residualPlot() const { return m_residualPlot; }
    QPushButton *applyButton() const { return m_apply; }

private:
    wheelchair::MotorSide m_side;
    wheelchair::MotorModel m_current;
    std::vector<double> m_timeS, m_voltageV, m_speedRadS;
    wheelchair::IdentificationResult m_result;
    QLabel *m_summary = nullptr;
    ResponsePlot *m_speedPlot = nullptr;
    ResponsePlot *m_voltagePlot = nullptr;
    ResponsePlot *m_residualPlot = nullptr;
    QPushButton *m_apply = nullptr;
};

} // namespace rehab::widgets
