// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's driving profiles in the wheelchair tab: pick, add, duplicate, rename, delete, the attendant mark, braking.
#pragma once

#include "core/wheelchair/chair_setup.h"

#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace rehab::widgets {

class CheckedSpinBox;
class ChairDocument;

/// The profile picked in the list is the active one: the one the tab's fields (command speeds, ramps, decoder) edit,
/// the one simulated and the one pushed. This panel edits what only a profile holds (its name, deceleration, tremor
/// damping, hard threshold, braking limit) and shows its braking check, red when over its limit.
class ProfilePanel : public QWidget {
    Q_OBJECT
public:
    explicit ProfilePanel(ChairDocument *document, QWidget *parent = nullptr);

    /// Deletes the active profile after a confirmation (`confirm` stands in for the user; default: a message box).
    void deleteActive(const std::function<bool(const QString &)> &confirm = {});

signals:
    void statusMessage(const QString &message);

private:
    void refresh();        ///< document -> widgets
    void commitFields();   ///< the fields -> the active profile
    void commitName();
    void addProfile(bool duplicate);
    void updateBraking();
    void setProfiles(wheelchair::ChairSetup s, const QString &message);

    ChairDocument *m_document = nullptr;
    bool m_committing = false;
    QComboBox *m_list = nullptr;
    QLineEdit *m_name = nullptr;
    QPushButton *m_add = nullptr;
    QPushButton *m_duplicate = nullptr;
    QPushButton *m_delete = nullptr;
    QCheckBox *m_attendant = nullptr;
    CheckedSpinBox *m_decel = nullptr;
    CheckedSpinBox *m_tremor = nullptr;
    CheckedSpinBox *m_hard = nullptr;
    CheckedSpinBox *m_limit = nullptr;
    QLabel *m_braking = nullptr;
    QLabel *m_problem = nullptr;
};

} // namespace rehab::widgets
