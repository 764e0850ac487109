// SPDX-License-Identifier: GPL-3.0-or-later
// One design over a family of patients (grid or seeded Monte Carlo), and the fatigue scenario.
#pragma once

#include "core/control/parameter_family.h"
#include "core/eenm/eenm_study.h"

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::eenm {

using control::FamilySampling; // the sampling the wheelchair's motor families share (core/control/parameter_family)
using control::ParameterRange;

/// What "meets the specification" means for one plant of the family.
struct Acceptance {
    double settlingTolerance = 0.10; ///< settling time within te * (1 + this)
    double maxOvershootPct = 5.0;
    double maxSteadyStateErrorFraction = 0.02; ///< of the setpoint
};

struct RobustnessSpec {
    StudySpec nominal;        ///< the design is made once, on the nominal patient, and kept for every plant
    ParameterRange beta, xi, wn;
    FamilySampling sampling = FamilySampling::MonteCarlo;
    int gridPoints = 5;       ///< per parameter, for Grid
    int samples = 200;        ///< for MonteCarlo
    std::uint64_t seed = 1;
    Acceptance acceptance;
    unsigned threads = 0;
};

/// Ranges given as +/- percent of the nominal patient's parameters.
RobustnessSpec robustnessAroundNominal(const StudySpec &nominal, double betaPct, double xiPct, double wnPct);

struct Distribution {
    double min = 0.0, p5 = 0.0, median = 0.0, mean = 0.0, p95 = 0.0, max = 0.0;
    std::size_t count = 0; ///< finite values summarized
};

/// The distribution of the finite values (percentiles linearly interpolated between the sorted values).
Distribution distributionOf(std::vector<double> values);

struct FamilyMember {
    Patient patient;
    control::BatchOutcome outcome;
    bool meetsSpec = false;
};

struct RobustnessResult {
    std::vector<FamilyMember> members;
    Distribution settlingTimeS, overshootPct, steadyStateError, peakOutputV;
    double shareMeetingSpec = 0.0;
    std::size_t unstable = 0;      ///< diverged or never settled
    std::size_t dacWrapPlants = 0; ///< plants whose D/A wrapped around at least once
    std::optional<std::size_t> worst; ///< index of the worst plant (unstable > wrap > slowest settling)
    control::LoopEnvelope envelope;
    control::PidGains gains;       ///< the nominal design the family was run with
    /// The plain-words conclusion, most important first; its numbers are written in the default QLocale when the
    /// run is made (the UI's language in the window, QLocale::c() in rehabctl).
    std::vector<Diagnostic> verdict;
    QString error;
    bool ok() const { return error.isEmpty(); }
};

/// With `cancel`, the family runs in chunks of CancelChunk plants and stops between them once *cancel is set
/// (the result then holds the error "Cancelled."); the numbers are the same as without.
RobustnessResult runRobustness(const RobustnessSpec &spec, const std::atomic<bool> *cancel = nullptr);
inline constexpr std::size_t CancelChunk = 128;

enum class FatigueProfile { Linear, Exponential };

struct FatigueSpec {
    StudySpec nominal;
    FatigueProfile profile = FatigueProfile::Exponential;
    double finalFraction = 0.6;  ///< beta falls to this fraction of its start
    double overTimeS = 60.0;     ///< linear: reached at this time; exponential: time constant
    double durationS = 120.0;
    std::vector<std::pair<double, double>> setpointSteps; ///< (time, setpoint); empty: hold nominal setpoint
};

struct FatigueResult {
    control::LoopResult loop;
    std::vector<double> betaFraction;  ///< the profile per sample
    double worstTrackingError = 0.0;   ///< largest |r - y| after the first settling time
    double worstTrackingTimeS = 0.0;
    std::optional<double> firstLimitS; ///< first time the output hit the D/A range or the output limit
    bool holdsForce = true;            ///< worst error within the settling band
    std::vector<Diagnostic> verdict;   ///< numbers in the default QLocale, as RobustnessResult::verdict
    QString error;
    bool ok() const { return error.isEmpty(); }
};

FatigueResult runFatigue(const FatigueSpec &spec);

} // namespace rehab::eenm
