// SPDX-License-Identifier: GPL-3.0-or-later
// One chair study: stable Kp sets and regions, margins, motor steps, motion responses, the decoder, the drive and braking.
#pragma once

#include "core/control/stability_region.h"
#include "core/control/step_metrics.h"
#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/dsp_budget.h"
#include "core/wheelchair/motion_response.h"
#include "core/wheelchair/motor_loop.h"
#include "core/wheelchair/sip_puff_decoder.h"
#include "core/wheelchair/speed_loop_margins.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// Both stability regions (the continuous loop and the digital loop at Ts) over one Kp x Ki window.
struct RegionWindow {
    control::RegionMap continuous;
    control::RegionMap digital;
    double kpLo = 0, kpHi = 1, kiLo = 0, kiHi = 1;
};

/// The (Kp, Ki) region of a PI/PID speed loop at its Kd, framed twice: the whole digital region (Ki from 0 to a bit
/// above the digital Ki limit) and around the current gains.
struct SpeedLoopRegion {
    RegionWindow whole;
    RegionWindow near;
    double kp = 0, ki = 0;
    /// The Ki above which no Kp stabilizes the digital loop (bisected to 40 halvings); infinity when there is none
    /// below 1e12, NaN when no Ki tried is stable.
    double digitalKiLimit = 0.0;
    QString error;
};

/// The Ki limit of the digital loop for the family (kind, Kd, Ts), bisected from `ki` (1 when ki <= 0).
double digitalKiLimit(const control::PreparedPlant &plant, control::ControllerKind kind, double kd, double ts, double ki);
/// The region of a PI or PID loop, framed as above (161 Ki rows for the whole region, 121 near the gains).
SpeedLoopRegion speedLoopRegion(const MotorModel &motor, const MotorLoopSetup &loop);

/// The finite bound of the interval holding kp nearest to it (NaN when kp is in no interval or both ends are open).
double nearestBoundary(const control::GainSet &set, double kp);

/// Everything about one speed loop.
struct LoopStudy {
    MotorSide side = MotorSide::Left;
    control::PidGains gains;                 ///< the gains the controller kind uses
    control::KpSetResult continuousKp;       ///< the exact stable Kp set of the continuous loop at this Ki, Kd
    control::KpSetResult digitalKp;          ///< the same for the digital loop at Ts
    double nearestDigitalBoundaryKp = 0.0;   ///< nearestBoundary(digitalKp.kp, Kp)
    SpeedLoopMarginsResult margins;          ///< with the computation delay
    DspBudget budget;                        ///< the DSP's interrupt for this law on both motors
    DspBudgetFit budgetFit;
    std::optional<SpeedLoopRegion> region;   ///< PI and PID loops, when ChairStudySpec::regions
    MotorStepSpec stepSpec;                  ///< the cruise speed at the shaft from rest
    MotorStepResult step;
};

/// The stopping distances of a braking test: the chair at its top speed, forward and in reverse, then "stop".
struct BrakingCheckSpec {
    double forwardTopSpeedMS = 0.6;
    double reverseTopSpeedMS = 0.3;
    double decelerationMS2 = 0.6;
    std::optional<double> accelerationMS2;   ///< nullopt: the chair's ramp
    double tremorDampingPercent = 0.0;
    double limitM = 1.0;                     ///< the largest allowed stopping distance, set by the clinician
};

struct BrakingCheckResult {
    StopDistance forward;
    StopDistance reverse;
    double worstDistanceM = 0.0;             ///< the longer of the two
    bool forwardOverLimit = false;
    bool reverseOverLimit = false;
    double limitM = 0.0;
    QString error;

    bool ok() const { return error.isEmpty(); }
    bool overLimit() const { return forwardOverLimit || reverseOverLimit; }
    /// What a push over the limit must be confirmed with, naming the distance, the direction and the limit (empty
    /// when within the limit).
    QString confirmationText() const;
};


/// Drives the setup's loops at each top speed until steady, gives "stop" and measures the distance to standstill.
BrakingCheckResult brakingCheck(const ChairSetup &setup, const BrakingCheckSpec &spec);

struct ChairStudySpec {
    ChairSetup setup = defaultChairSetup();
    double motorStepDurationS = 1.0;
    control::StepMetricsSpec metrics;
    bool loops = true;                       ///< study the two speed loops (left, right)
    bool regions = true;                     ///< with them, frame the stability regions (the slow part)
    std::vector<DriveCommand> motionCommands{DriveCommand::Forward, DriveCommand::Right};
    double motionDurationS = 4.0;
    double motionRecordEveryS = 0.0;         ///< 0: every control period
    /// A drive: a flow recording to decode (flowTimeS non-empty), else these commands (none: no drive).
    std::vector<double> flowTimeS;
    std::vector<double> flow;
    std::vector<TimedCommand> commands;
    std::optional<double> driveDurationS;    ///< nullopt: the last command + 5 s, or the recording + 2 s
    std::optional<double> accelerationMS2;   ///< drive options (DriveSimParams)
    std::optional<double> decelerationMS2;
    double tremorDampingPercent = 0.0;
    std::optional<BrakingCheckSpec> braking;
};

/// The braking test of a study's chair as the study drives it: from its cruise and reverse speeds (within the chair's
/// maximum), with the study's deceleration (the chair's V ramp when it sets none), acceleration and tremor damping, so
/// that the braking check and the drive of one study agree; no limit (the largest double) unless one is given.
BrakingCheckSpec brakingSpecFor(const ChairStudySpec &spec, std::optional<double> limitM = std::nullopt);

/// The braking check of one driving profile: from its top speeds (within the chair's maximum), with its deceleration,
/// acceleration and tremor damping, against its braking-distance limit, on the setup with the profile applied.
BrakingCheckSpec brakingSpecOf(const ChairSetup &setup, const DrivingProfile &profile);
BrakingCheckResult profileBrakingCheck(const ChairSetup &setup, const DrivingProfile &profile);
/// A study that drives with `profile`: the profile applied to the setup, its ramps and tremor damping as the drive
/// options, and its braking check (with its limit).
void applyProfile(ChairStudySpec &spec, const DrivingProfile &profile);

struct ChairStudyResult {
    LoopStudy left;
    LoopStudy right;
    std::vector<MotionStepResult> motions;   ///< one per ChairStudySpec::motionCommands
    std::optional<DecodeResult> decoded;     ///< when a recording was given (also when error is set)
    std::optional<DriveSimResult> drive;     ///< when there were commands (given or decoded)
    double driveDurationS = 0.0;             ///< the drive's simulated time
    std::optional<BrakingCheckResult> braking;
    QString error;                           ///< the setup cannot be studied

    bool ok() const { return error.isEmpty(); }
    const LoopStudy &loop(MotorSide side) const { return side == MotorSide::Left ? left : right; }
};

/// One loop of the study (what a drag of the gains marker changes, without the region when regions is false).
LoopStudy studyLoop(const ChairSetup &setup, MotorSide side, double stepDurationS,
                    const control::StepMetricsSpec &metrics, bool regions);
/// The drive simulation parameters of the study (the setup's, with the drive options).
DriveSimParams driveParamsFor(const ChairStudySpec &spec, double durationS);
/// Validates and computes everything. Never throws.
ChairStudyResult runChairStudy(const ChairStudySpec &spec);

} // namespace rehab::wheelchair
