// SPDX-License-Identifier: GPL-3.0-or-later
// The specifications panel: clock, Ts, settling time, method and its parameters, converters, arithmetic, metrics.
#pragma once

#include "core/eenm/eenm_study.h"

#include <QGroupBox>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace rehab::widgets {

class OutputLimitEditor;

class SpecPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit SpecPanel(QWidget *parent = nullptr);

    /// The study without its patient (the patient panel owns that).
    eenm::StudySpec spec() const;
    void setSpec(const eenm::StudySpec &s); ///< does not emit changed()

signals:
    void changed();

private:
    void applySimulationPreset(int index);
    void updateEnabled();
    void setSimulation(const eenm::SimulationOptions &o);
    control::ConverterSpec converter(const control::ConverterSpec &base, bool enabled, int bits, double low,
                                     double high) const;

    QDoubleSpinBox *m_clock = nullptr;
    QDoubleSpinBox *m_ts = nullptr;
    QDoubleSpinBox *m_settling = nullptr;
    QComboBox *m_method = nullptr;
    QDoubleSpinBox *m_psi = nullptr;
    QDoubleSpinBox *m_overshoot = nullptr;
    QDoubleSpinBox *m_alpha = nullptr;
    QDoubleSpinBox *m_precision = nullptr;
    QComboBox *m_simPreset = nullptr;
    QDoubleSpinBox *m_duration = nullptr;
    QDoubleSpinBox *m_setpoint = nullptr;
    QComboBox *m_derivative = nullptr;
    QComboBox *m_arithmetic = nullptr;
    QCheckBox *m_firmwareGains = nullptr;
    QCheckBox *m_timerPeriod = nullptr;
    QCheckBox *m_adcOn = nullptr;
    QSpinBox *m_adcBits = nullptr;
    QDoubleSpinBox *m_adcLow = nullptr;
    QDoubleSpinBox *m_adcHigh = nullptr;
    QCheckBox *m_dacOn = nullptr;
    QSpinBox *m_dacBits = nullptr;
    QDoubleSpinBox *m_dacLow = nullptr;
    QDoubleSpinBox *m_dacHigh = nullptr;
    QComboBox *m_dacOverflow = nullptr;
    QDoubleSpinBox *m_band = nullptr;
    OutputLimitEditor *m_limits = nullptr;
    control::ConverterSpec m_adcBase;
    control::ConverterSpec m_dacBase;
    bool m_loading = false;
};

} // namespace rehab::widgets
