// SPDX-License-Identifier: GPL-3.0-or-later
// The drive simulation: commands -> (V, W) -> wheel references -> digital PI/PID per motor with PWM limits -> motors -> trajectory.
#pragma once

#include "core/control/loop_simulator.h"
#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/motor_model.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// The default speed-loop gains for a motor: PI by pole placement on K m / (T s + 1), a double pole
/// at 4 / settlingTimeS (critically damped), for the motor-shaft speed in rad/s and volts out.
control::PidGains defaultSpeedGains(const MotorModel &m, double samplingTimeS, double settlingTimeS = 0.25);

struct DriveSimParams {
    ChairParams chair = defaultChair();
    CommandSpeeds speeds;
    double samplingTimeS = 1e-3;   ///< the DSP's control period (the paper's 1 ms)
    double durationS = 10.0;
    double recordEveryS = 0.01;    ///< spacing of the returned trace
    /// Gains of each motor's speed loop (on the shaft speed); nullopt: defaultSpeedGains().
    std::optional<control::PidGains> leftGains;
    std::optional<control::PidGains> rightGains;
    /// Each speed loop's computation delay: the voltage computed at t_k reaches the motor at t_k + delay
    /// (0 to control::MaxDelayPeriods periods; MotorLoopSetup::computationDelayS).
    double leftComputationDelayS = 0.0;
    double rightComputationDelayS = 0.0;
    /// The ramp on the V reference while |V| grows; nullopt: the chair's maxAccelerationMS2.
    std::optional<double> accelerationMS2;
    /// The ramp on the V reference while |V| shrinks (towards a stop or a slower command); nullopt: the acceleration.
    std::optional<double> decelerationMS2;
    /// Tremor damping, 0 to 100 %: a first-order low-pass on the command's (V, W) before the ramps, of time constant
    /// tremorDampingPercent / 100 * TremorDampingFullScaleS (0 %: off). Stronger damping, longer stopping distance.
    double tremorDampingPercent = 0.0;
};

/// The largest acceleration or deceleration a drive option takes [m/s²] (about 0.5 g).
constexpr double MaxRampMS2 = 5.0;
/// The low-pass time constant of 100 % tremor damping [s] (a stated choice: the manuals give percentages only).
constexpr double TremorDampingFullScaleS = 1.0;
/// Standstill: both drive wheels' rim speeds below this [m/s] (1 mm/s).
constexpr double StandstillSpeedMS = 1e-3;

std::optional<QString> validateDriveSimParams(const DriveSimParams &p);

/// The V reference's ramp over one period: at the deceleration step while |V| shrinks (towards 0, a slower command or
/// across 0 to reverse), at the acceleration step while it grows; the period that crosses 0 takes the deceleration's
/// step whole. The simulation and the (virtual) DSP use this one function.
double rampSpeed(double current, double target, double accelStep, double decelStep);

/// One recorded sample. Wheel speeds are at the wheel (shaft speed / gear ratio).
struct DriveSample {
    double tS = 0.0;
    Pose pose;
    BodySpeed reference; ///< after the acceleration ramps
    BodySpeed measured;  ///< from the measured wheel speeds (forward kinematics)
    WheelSpeeds wheelReference;
    WheelSpeeds wheel;
    double leftVoltage = 0.0;
    double rightVoltage = 0.0;
};

/// How far the chair went after one stop command: from the command to standstill (both rim speeds below
/// StandstillSpeedMS), along the path. A stop that a later command or the end of the run interrupts has reached false
/// and the distance so far.
struct StopDistance {
    double commandTimeS = 0.0;
    double speedAtCommandMS = 0.0;   ///< measured V when the stop was given
    Pose poseAtCommand;
    Pose poseAtStandstill;           ///< the pose when standstill was reached (or when the stop ended)
    double standstillTimeS = 0.0;    ///< when standstill was reached (or when the stop ended)
    double stoppingTimeS = 0.0;      ///< standstillTimeS - commandTimeS
    double stoppingDistanceM = 0.0;  ///< path length from the command to standstill
    bool reached = false;
};

struct DriveSimResult {
    std::vector<DriveSample> trace;
    Pose finalPose;
    double distanceM = 0.0;          ///< path length
    double leftSaturatedS = 0.0;     ///< time the left PWM spent at its limit
    double rightSaturatedS = 0.0;
    control::PidGains leftGains;
    control::PidGains rightGains;
    std::vector<TimedCommand> commands; ///< the commands applied
    std::vector<StopDistance> stops;    ///< one per stop command, in time order
    QString error;
};

/// Per motor, every Ts: e = ref - y; P = Kp e; I += Ki Ts e (held while the PWM is saturated in the
/// direction of e: conditional-integration anti-windup); D = (Kd/Ts)(y(k-1) - y(k)) on the
/// measurement, as the firmware law of the EENM engine; u = P + I + D clamped to +/- pwmLimitV;
/// the motor advances exactly over Ts (ZOH). The command's (V, W), within the chair's limits, goes through the tremor
/// low-pass, then the V reference ramps at the acceleration (|V| growing) or the deceleration (|V| shrinking) and W at
/// maxAngularAccelerationRadS2. A command at t applies from the first period at or after t. Without
/// CommandSpeeds::turnWhileMoving, W's reference is held at 0 while |V's reference| >= StandstillSpeedMS: "left" or
/// "right" while moving first stops the chair, then turns it on the spot.
DriveSimResult simulateDrive(const DriveSimParams &params, const std::vector<TimedCommand> &commands);

} // namespace rehab::wheelchair
