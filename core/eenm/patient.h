// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's muscle force model (thesis eq. 1.1) and the Law & Shields presets (thesis table 4.1).
#pragma once

#include "core/control/transfer_function.h"

#include <QString>

#include <optional>
#include <span>

namespace rehab::eenm {

/// G(s) = beta * wn^2 / (s^2 + 2 xi wn s + wn^2): force in response to the stimulus.
struct Patient {
    QString id;
    QString name;
    QString notes;
    double beta = 30.5;   ///< static gain [N.s]
    double xi = 0.69;     ///< damping ratio
    double wnRadS = 14.4; ///< natural frequency [rad/s]
};

struct PatientLimits {
    static constexpr double BetaMax = 1e4;
    static constexpr double XiMax = 10.0;
    static constexpr double WnMaxRadS = 1e4;
};

struct PatientPreset {
    const char *key;   ///< avg, p1 .. p4
    const char *label; ///< English label, translated by the UI
    double beta;
    double xi;
    double wnRadS;
};

std::span<const PatientPreset> patientPresets();
std::optional<Patient> presetPatient(const QString &key);

/// Null when the parameters are valid; otherwise one line naming the field and the accepted range.
std::optional<QString> validatePatient(const Patient &p);

control::TransferFunction plantTransferFunction(const Patient &p);

} // namespace rehab::eenm
