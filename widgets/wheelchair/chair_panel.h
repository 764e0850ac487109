// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab's side panel: the chair's geometry and limits, the two motor models, the command speeds.
#pragma once

#include "core/wheelchair/chair_setup.h"

#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;

namespace rehab::widgets {

class CheckedSpinBox;
class ChairDocument;
class MotorIdentifyDialog;

/// Edits go to the document as they are typed (nothing typed is lost: a value the chair cannot have is shown in
/// words under the fields); the fields follow the document on setupChanged. An entry outside a field's range (the
/// DSP protocol's) or not a number stays in the field, red, and does not reach the document.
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

    /// Every field holds a number in its range; a field that does not is shown red, explained under the fields,
    /// and not written to the document (which keeps the last acceptable value).
    bool isAcceptable() const;

signals:
    void statusMessage(const QString &message);

private:
    struct MotorFields {
        CheckedSpinBox *gain = nullptr;
        CheckedSpinBox *timeConstant = nullptr;
        QLabel *poleForm = nullptr;
    };

    QWidget *buildChairGroup();
    QWidget *buildMotorsGroup();
    QWidget *buildCommandsGroup();
    void refresh();      ///< document -> fields, without emitting edits
    void updateStatus(); ///< the pole forms and the problem line, from the document
    void commitSetup();  ///< fields -> document
    void commitMotor(wheelchair::MotorSide side);
    std::vector<CheckedSpinBox *> allFields() const;
    MotorFields &fields(wheelchair::MotorSide side) { return side == wheelchair::MotorSide::Left ? m_left : m_right; }

    ChairDocument *m_document = nullptr;
    bool m_committing = false;
    QLineEdit *m_name = nullptr;
    CheckedSpinBox *m_wheelRadius = nullptr;
    CheckedSpinBox *m_trackWidth = nullptr;
    CheckedSpinBox *m_gearRatio = nullptr;
    CheckedSpinBox *m_pwmLimit = nullptr;
    CheckedSpinBox *m_maxSpeed = nullptr;
    CheckedSpinBox *m_maxTurnRate = nullptr;
    CheckedSpinBox *m_maxAccel = nullptr;
    CheckedSpinBox *m_maxAngularAccel = nullptr;
    MotorFields m_left;
    MotorFields m_right;
    CheckedSpinBox *m_cruiseSpeed = nullptr;
    CheckedSpinBox *m_reverseSpeed = nullptr;
    CheckedSpinBox *m_turnRate = nullptr;
    QCheckBox *m_turnWhileMoving = nullptr;
    QLabel *m_problem = nullptr;
};

} // namespace rehab::widgets
