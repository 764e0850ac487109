// SPDX-License-Identifier: GPL-3.0-or-later
// The patient panel: identity, notes, the muscle model's beta, xi, wn with units and ranges, presets, formula.
#pragma once

#include "core/eenm/patient.h"

#include <QGroupBox>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace rehab::widgets {

class CheckedSpinBox;

/// The name and ID describe the parameters they came with (a preset, a file): once beta, xi or wn are edited away
/// from them the name reads "<name> (modified)" and a preset's ID (its key) is cleared, and both come back when
/// the values do. A name or an ID the user typed is the user's and is never rewritten.
class PatientPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit PatientPanel(QWidget *parent = nullptr);

    eenm::Patient patient() const;
    void setPatient(const eenm::Patient &p); ///< does not emit changed()

    /// Every field holds a number in its range (otherwise patient() is not to be used).
    bool isAcceptable() const;
    /// One line per field that is not acceptable.
    QStringList problems() const;
    /// The plausibility warnings of an acceptable patient (eenm::patientPlausibilityWarnings).
    QStringList warnings() const;

signals:
    void changed();
    void identifyRequested();

private:
    void applyPreset(int index);
    void updateFormula();
    int presetIndexOf(double beta, double xi, double wnRadS) const;
    void parametersEdited();
    void updateChecks();
    void showIdentity(const QString &name, const QString &id);

    QComboBox *m_preset = nullptr;
    QLineEdit *m_name = nullptr;
    QLineEdit *m_id = nullptr;
    QPlainTextEdit *m_notes = nullptr;
    CheckedSpinBox *m_beta = nullptr;
    CheckedSpinBox *m_xi = nullptr;
    CheckedSpinBox *m_wn = nullptr;
    QLabel *m_formula = nullptr;
    QLabel *m_problem = nullptr;
    QLabel *m_warning = nullptr;
    eenm::Patient m_origin;    ///< the identity and the parameters it belongs to
    bool m_originIsPreset = false;
    bool m_userName = false;   ///< the user typed the name
    bool m_userId = false;     ///< the user typed the ID
    bool m_loading = false;
};

} // namespace rehab::widgets
