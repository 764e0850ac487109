// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's drive: reference ramps, wheelchair::SpeedLoop per motor on encoder feedback, the motor models.
#include "virtual/chair_drive.h"

#include "core/wheelchair/drive_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rehab::device {

VirtualChairDrive::VirtualChairDrive(const dsp::ParamValues &params)
    : m_params(params)
{
    const wheelchair::ChairParams chair = wheelchair::defaultChair();
    m_left.model = chair.left;
    m_right.model = chair.right;
}

void VirtualChairDrive::setParams(const dsp::ParamValues &params)
{
    m_params = params;
}

void VirtualChairDrive::command(wheelchair::DriveCommand c)
{
    wheelchair::CommandSpeeds cs;
    cs.cruiseSpeedMS = param("cruise_speed_m_s");
    cs.reverseSpeedMS = param("reverse_speed_m_s");
    cs.turnRateRadS = param("turn_rate_rad_s");
    cs.turnWhileMoving = param("turn_while_moving") != 0.0;
    m_target = wheelchair::setPointFor(c, cs, m_target);
    m_target.vMS = std::clamp(m_target.vMS, -param("max_speed_m_s"), param("max_speed_m_s"));
    m_target.wRadS = std::clamp(m_target.wRadS, -param("max_turn_rate_rad_s"), param("max_turn_rate_rad_s"));
}

void VirtualChairDrive::advanceTo(double tS)
{
    for (int k = 0; k < 2; ++k) {
        Motor &m = k == 0 ? m_left : m_right;
        while (m.nextS <= tS) {
            step(m, k == 0);
            m.nextS = m.baseS + double(++m.index) * m.ts;
        }
    }
}

void VirtualChairDrive::step(Motor &m, bool left)
{
    const double ts = param(left ? "left_ts_s" : "right_ts_s");
    const double limit = param("pwm_limit_v");
    const double gear = param("gear_ratio");
    const control::PidGains g{param(left ? "left_kp" : "right_kp"), param(left ? "left_ki" : "right_ki"),
                              param(left ? "left_kd" : "right_kd")};
    m.loop.retune(g, ts, limit);
    if (!m.stepper || m.ts != ts) {
        const double speed = m.stepper ? m.stepper->speed() : 0.0;
        m.stepper.emplace(m.model, ts);
        m.stepper->reset(speed);
        m.ts = ts;
        m.baseS = m.nextS;
        m.index = 0;
    }
    if (left) {
        // The reference ramps run with the left loop.
        const double tau = param("tremor_damping_pct") / 100.0 * wheelchair::TremorDampingFullScaleS;
        const double alpha = tau > 0.0 ? 1.0 - std::exp(-ts / tau) : 1.0;
        m_damped.vMS += alpha * (m_target.vMS - m_damped.vMS);
        m_damped.wRadS += alpha * (m_target.wRadS - m_damped.wRadS);
        m_ref.vMS = wheelchair::rampSpeed(m_ref.vMS, m_damped.vMS, param("max_accel_m_s2") * ts, param("decel_m_s2") * ts);
        const bool mayTurn = param("turn_while_moving") != 0.0 || std::abs(m_ref.vMS) < wheelchair::StandstillSpeedMS;
        const double wRate = param("max_ang_accel_rad_s2") * ts;
        m_ref.wRadS += std::clamp((mayTurn ? m_damped.wRadS : 0.0) - m_ref.wRadS, -wRate, wRate);
        m_wheelRef = wheelchair::inverseKinematics({param("wheel_radius_m"), param("track_width_m")}, m_ref);
    }
    const double ref = (left ? m_wheelRef.leftRadS : m_wheelRef.rightRadS) * gear;
    m.voltage = m.loop.update(ref, m.measured).first;
    const double before = m.stepper->speed();
    m.stepper->step(m.voltage);
    m.angleRad += 0.5 * (before + m.stepper->speed()) * ts;
    const long long counts = (long long)std::floor(m.angleRad / (2.0 * std::numbers::pi) * ChairEncoderCountsPerRev);
    m.measured = double(counts - m.counts) * 2.0 * std::numbers::pi / ChairEncoderCountsPerRev / ts;
    m.counts = counts;
}

VirtualChairDrive::State VirtualChairDrive::state() const
{
    const double gear = param("gear_ratio");
    const double pwm = param("pwm_limit_v");
    return {m_left.measured / gear, m_right.measured / gear, m_wheelRef.leftRadS, m_wheelRef.rightRadS,
            m_left.voltage / pwm, m_right.voltage / pwm};
}

} // namespace rehab::device
