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

/// How far the patients' recruitment curves spread around the nominal one (+/- percent of its threshold, its
/// saturation and its plateau force), each from 0 to below 100. All 0: every patient has the nominal curve, whose
/// inverse the controller cancels exactly, and the family is the linear model's (no map at the plant input).
struct RecruitmentSpread {
    double thresholdPct = 0.0;
    double saturationPct = 0.0;
    double plateauPct = 0.0;
    bool any() const { return thresholdPct > 0.0 || saturationPct > 0.0 || plateauPct > 0.0; }
};

/// What the muscle of a patient with curve `patient` receives, in the linear model's volts, when the controller
/// linearizes with the curve `nominal` (pulse_simulation's inverse, designed on beta = nominalBeta): the command
/// v asks for the activation a0 = v / vFull (vFull = nominal.maxForceN / nominalBeta), the charge
/// nominal.inverse(a0), and the patient gives patient.activation(that charge) of patient.maxForceN. For the
/// piecewise-linear curves in pulse-width or amplitude modulation that is exactly
/// gain = (F / F0) (S0 - T0) / (S - T), offset = vFull (T - T0) / (S0 - T0), input limit vFull, plateau vFull F / F0;
/// in frequency modulation (the fixed pulse's charge qf) gain = F a(qf) / (F0 a0(qf)), no offset. nullopt, with
/// *error set when given, for a sigmoid curve (its composition is not piecewise linear) or invalid curves.
std::optional<control::PlantInputMap> recruitmentMismatchMap(const RecruitmentCurve &nominal,
                                                             const RecruitmentCurve &patient,
                                                             const StimulatorSpec &stimulator, double nominalBeta,
                                                             QString *error = nullptr);

struct RobustnessSpec {
    StudySpec nominal;        ///< the design is made once, on the nominal patient, and kept for every plant
    ParameterRange beta, xi, wn;
    /// The patients' recruitment curves around the nominal one (nominal.stimulation's, or the default curve); the
    /// controller linearizes with the nominal curve, each plant receives recruitmentMismatchMap of its own. Grid:
    /// gridPoints values on each axis with a spread, one (the nominal) on the others; Monte Carlo: drawn from a
    /// stream of their own, so the muscle parameters of the family are those drawn without a spread.
    RecruitmentSpread recruitment;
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
    RecruitmentCurve recruitment;                  ///< the patient's curve (the nominal one without a spread)
    std::optional<control::PlantInputMap> inputMap; ///< what its muscle receives (only with a spread)
    control::BatchOutcome outcome;
    bool meetsSpec = false;
    bool reachesSetpoint = true; ///< came within the settling band of the setpoint at some time of the run
};

struct RobustnessResult {
    std::vector<FamilyMember> members;
    Distribution settlingTimeS, overshootPct, steadyStateError, peakOutputV;
    double shareMeetingSpec = 0.0;
    std::size_t unstable = 0;      ///< diverged or never settled
    std::size_t dacWrapPlants = 0; ///< plants whose D/A wrapped around at least once
    /// Plants that did not diverge and never came within the settling band of the setpoint in the whole run (the
    /// force lost in a residual deadband, or at the patient's plateau).
    std::size_t neverReachSetpoint = 0;
    RecruitmentSpread recruitmentSpread; ///< the spread the family was run with
    RecruitmentCurve nominalRecruitment; ///< the curve the controller linearized with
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

/// The trace of member `index` of a run of `spec` (its patient, the run's gains, its plant input map), bit for bit
/// what the batch ran; nullopt when it cannot run.
std::optional<control::LoopResult> memberLoop(const RobustnessSpec &spec, const RobustnessResult &result,
                                              std::size_t index);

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
