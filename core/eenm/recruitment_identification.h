// SPDX-License-Identifier: GPL-3.0-or-later
// The recruitment curve (threshold, saturation, plateau force) from an isometric recording of a pulse-width ramp.
#pragma once

#include "core/eenm/patient.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::eenm {

/// An isometric recording: the pulse width the stimulator delivered and the force, sampled uniformly.
struct RecruitmentRecording {
    std::vector<double> timeS;
    std::vector<double> pulseWidthUs;
    std::vector<double> force;
};

struct RecruitmentFit {
    double thresholdUs = 0.0;  ///< no force below
    double saturationUs = 0.0; ///< the plateau above
    double maxForceN = 0.0;    ///< the plateau force
};

struct RecruitmentIdentification {
    std::optional<RecruitmentFit> fit;
    RecruitmentFit initialGuess;
    double nrmsePct = 0.0;         ///< 100 ||force - model|| / ||force - mean(force)||
    double noiseN = 0.0;           ///< the force's noise, estimated from its sample-to-sample differences
    std::vector<double> model;     ///< the fitted model's force
    std::vector<double> residuals; ///< force - model
    int iterations = 0;
    QString error;                 ///< why the recording cannot support a fit, in words
};

/// The model: force = maxForce x H(s) x a(pw), a the piecewise-linear recruitment in pulse width (0 below the
/// threshold, 1 above saturation), H(s) = wn^2 / (s^2 + 2 xi wn s + wn^2) the muscle's dynamics of `dynamics`
/// (xi and wn; its beta is not used), the activation held between samples (exact ZOH). Levenberg-Marquardt on the
/// three parameters from a guess read off the force. Refuses a recording that never reaches the threshold (no force
/// above the noise), starts above it (no force-free part to place it), or never reaches the plateau.
RecruitmentIdentification identifyRecruitment(const RecruitmentRecording &recording, const Patient &dynamics);

/// The model's force for a recorded pulse width sampled every periodS (zero initial state).
std::vector<double> simulateRecruitment(const RecruitmentFit &fit, const Patient &dynamics,
                                        const std::vector<double> &pulseWidthUs, double periodS);

} // namespace rehab::eenm
