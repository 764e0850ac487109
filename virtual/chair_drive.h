// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's drive: reference ramps, wheelchair::SpeedLoop per motor on encoder feedback, the motor models.
#pragma once

#include "core/device/dsp_protocol.h"
#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/kinematics.h"
#include "core/wheelchair/motor_loop.h"
#include "core/wheelchair/motor_model.h"

#include <optional>

namespace rehab::device {

constexpr int ChairEncoderCountsPerRev = 4096; ///< 1024-line quadrature encoder on each motor shaft

/// What the DSP's control interrupt does, in simulated time: every left period the V/W reference ramps and the
/// inverse kinematics, every period of each motor its SpeedLoop (the workbench's own law) on the speed the
/// encoder measured over the last period, and the motor advanced exactly over the period (ZOH). The references follow
/// `simulateDrive`: the tremor low-pass (tremor_damping_pct), the V ramp at max_accel_m_s2 growing and decel_m_s2
/// shrinking, and without turn_while_moving no W while V's reference is not 0.
class VirtualChairDrive {
public:
    explicit VirtualChairDrive(const dsp::ParamValues &params);
    /// The parameters in RAM; each loop uses them from its next period on.
    void setParams(const dsp::ParamValues &params);
    /// A decoded command: the new (V, W) target, limited to max_speed and max_turn_rate.
    void command(wheelchair::DriveCommand c);
    /// Runs every loop period due at or before tS.
    void advanceTo(double tS);

    struct State {
        double wheelLeftRadS = 0, wheelRightRadS = 0; ///< from the encoders, at the wheel
        double refLeftRadS = 0, refRightRadS = 0;     ///< after the ramps, at the wheel
        double dutyLeft = 0, dutyRight = 0;           ///< -1 .. 1
    };
    State state() const;

private:
    struct Motor {
        double nextS = 0.0;
        double ts = 0.0;
        double baseS = 0.0;        ///< when the period last changed: period k starts at baseS + k ts (no drift)
        long long index = 0;
        wheelchair::MotorModel model;
        std::optional<wheelchair::MotorStepper> stepper;
        wheelchair::SpeedLoop loop{{}, 1e-3, 24.0};
        double measured = 0.0; ///< shaft rad/s from the encoder
        double angleRad = 0.0;
        long long counts = 0;
        double voltage = 0.0;
    };
    void step(Motor &m, bool left);
    double param(const char *key) const { return dsp::paramValue(m_params, key); }

    dsp::ParamValues m_params;
    Motor m_left, m_right;
    wheelchair::BodySpeed m_target, m_damped, m_ref; ///< the command's set point, after the tremor low-pass, after the ramps
    wheelchair::WheelSpeeds m_wheelRef;
};

} // namespace rehab::device
