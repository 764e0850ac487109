// SPDX-License-Identifier: GPL-3.0-or-later
// The patient panel: identity, notes, the muscle model's beta, xi, wn with units and ranges, presets, formula.
#pragma once

#include "core/eenm/patient.h"

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace rehab::widgets {

class PatientPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit PatientPanel(QWidget *parent = nullptr);

    eenm::Patient patient() const;
    void setPatient(const eenm::Patient &p); ///< does not emit changed()

signals:
    void changed();
    void identifyRequested();

private:
    void applyPreset(int index);
    void updateFormula();
    int presetIndexOf(double beta, double xi, double wnRadS) const;

    QComboBox *m_preset = nullptr;
    QLineEdit *m_name = nullptr;
    QLineEdit *m_id = nullptr;
    QPlainTextEdit *m_notes = nullptr;
    QDoubleSpinBox *m_beta = nullptr;
    QDoubleSpinBox *m_xi = nullptr;
    QDoubleSpinBox *m_wn = nullptr;
    QLabel *m_formula = nullptr;
    bool m_loading = false;
};

} // namespace rehab::widgets
