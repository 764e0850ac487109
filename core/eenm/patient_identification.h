// SPDX-License-Identifier: GPL-3.0-or-later
// Patient identification: beta, xi and wn of the 2nd-order muscle model from a recorded stimulation step.
#pragma once

#include "core/eenm/patient.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::eenm {

struct ForceRecording {
    std::vector<double> timeS;
    std::vector<double> stimulus; ///< the stimulator's input to the muscle, held between samples
    std::vector<double> force;
};

struct IdentificationResult {
    std::optional<Patient> patient; ///< beta, xi, wnRadS fitted; the rest empty
    Patient initialGuess;
    double nrmsePct = 0.0;          ///< 100 ||force - model|| / ||force - mean(force)||
    double fitPct = 0.0;            ///< 100 - nrmsePct (MATLAB's "fit")
    std::vector<double> model;      ///< the fitted model's response to the recorded stimulus
    std::vector<double> residuals;  ///< force - model
    int iterations = 0;
    QString error;                  ///< why the recording cannot support a fit
};

/// Least squares on the response (Levenberg-Marquardt on log-parameters, exact ZOH simulation of the
/// recorded stimulus), from an initial guess read off the step (final value, overshoot, peak or rise time).
IdentificationResult identifyPatient(const ForceRecording &recording);

/// The model's response to a stimulus sampled every periodS (zero initial state, input held).
std::vector<double> simulatePatientResponse(const Patient &p, const std::vector<double> &stimulus, double periodS);

} // namespace rehab::eenm
