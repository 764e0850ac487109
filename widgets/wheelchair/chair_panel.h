// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab's side panel: the chair's geometry and limits, the two motor models, the command speeds.
#pragma once

#include "core/wheelchair/chair_setup.h"

#include <QWidget>

#include <functional>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace rehab::widgets {

class ChairDocument;
class MotorIdentifyDialog;

/// Edits go to the document as they are typed (nothing typed is lost, also when it is invalid: the problem is
/// shown in words under the fields); the fields follow the document on setupChanged.
class ChairPanel : public QWidget {
    Q_OBJECT
public:
    explicit ChairPanel(ChairDocument *document, QWidget *parent = nullptr);

    /// Fits the motor of `side` to the recording at `path` and shows the dialog; `confirm` stands in for the
    /// user (true: apply), by default the dialog is run. The motor changes only on confirmation of a fit. Returns
    /// the error: the file cannot be read (no dialog was shown) or the recording was refused (shown in the dialog).
    std::optional<QString> identifyFromRecording(wheelchair::MotorSide side, const QString &path,
                                                 const std::function<bool(MotorIdentifyDialog &)> &confirm = {});
    /// Asks for the CSV, then identifyFromRecording.
    void identifyInteractive(wheelchair::MotorSide side);

signals:
    void statusMessage(const QString &message);

private:
    struct MotorFields {
        QDoubleSpinBox *gain = nullptr;
        QDoubleSpinBox *timeConstant = nullptr;
        QLabel *poleForm = nullptr;
    };

    QWidget *buildChairGroup();
    QWidget *buildMotorsGroup();
    QWidget *buildCommandsGroup();
    void refresh();      ///< document -> fields, without emitting edits
    void updateStatus(); ///< the pole forms and the problem line, from the document
    void commitSetup();  ///< fields -> document
    void commitMotor(wheelchair::MotorSide side);
    MotorFields &fields(wheelchair::MotorSide side) { return side == wheelchair::MotorSide::Left ? m_left : m_right; }

    ChairDocument *m_document = nullptr;
    bool m_committing = false;
    QLineEdit *m_name = nullptr;
    QDoubleSpinBox *m_wheelRadius = nullptr;
    QDoubleSpinBox *m_trackWidth = nullptr;
    QDoubleSpinBox *m_gearRatio = nullptr;
    QDoubleSpinBox *m_pwmLimit = nullptr;
    QDoubleSpinBox *m_maxSpeed = nullptr;
    QDoubleSpinBox *m_maxTurnRate = nullptr;
    QDoubleSpinBox *m_maxAccel = nullptr;
    QDoubleSpinBox *m_maxAngularAccel = nullptr;
    MotorFields m_left;
    MotorFields m_right;
    QDoubleSpinBox *m_cruiseSpeed = nullptr;
    QDoubleSpinBox *m_reverseSpeed = nullptr;
    QDoubleSpinBox *m_turnRate = nullptr;
    QCheckBox *m_turnWhileMoving = nullptr;
    QLabel *m_problem = nullptr;
};

} // namespace rehab::widgets
