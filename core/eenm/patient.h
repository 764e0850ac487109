// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's muscle force model (thesis eq. 1.1) and the Law & Shields presets (thesis table 4.1).
#pragma once

#include "core/control/transfer_function.h"

#include <QString>
#include <QStringList>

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

/// Where measured patients lie. Law & Shields 2006 (thesis table 4.1), the soleus of four people with chronic
/// spinal cord injury: beta 27 to 32.8 N.s, xi 0.63 to 0.80, wn 12.7 to 15.8 rad/s. A valid patient outside these
/// bands is possible (another muscle, electrode or force sensor scales beta; a fresher or a fatigued muscle is
/// slower or faster) but more often a typing or unit error, so it is warned about, not refused: beta and wn within
/// about a factor of three of the table (10 to 100 N.s, 5 to 40 rad/s), xi from lightly damped to overdamped
/// (0.3 to 1.5).
struct PatientPlausibility {
    static constexpr double BetaLow = 10.0;
    static constexpr double BetaHigh = 100.0;
    static constexpr double XiLow = 0.3;
    static constexpr double XiHigh = 1.5;
    static constexpr double WnLowRadS = 5.0;
    static constexpr double WnHighRadS = 40.0;
};

/// One line per parameter of a valid patient outside its PatientPlausibility band (empty: all plausible).
QStringList patientPlausibilityWarnings(const Patient &p);

control::TransferFunction plantTransferFunction(const Patient &p);

} // namespace rehab::eenm
