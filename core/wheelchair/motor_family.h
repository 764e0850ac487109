// SPDX-License-Identifier: GPL-3.0-or-later
// One speed loop over a family of motors (K and T varied, grid or seeded Monte Carlo): envelope, worst case, unstable.
#pragma once

#include "core/control/loop_simulator.h"
#include "core/control/parameter_family.h"
#include "core/wheelchair/motor_loop.h"

#include <QString>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// The loop of `loop` (its gains, Ts and computation delay, as the DSP runs it) kept for every motor of the family:
/// K m within nominal (1 +/- gainSpreadPct %), T within nominal (1 +/- timeConstantSpreadPct %).
struct MotorFamilySpec {
    MotorModel nominal;
    MotorLoopSetup loop;
    MotorStepSpec step;
    double gainSpreadPct = 10.0;          ///< 0 .. <100
    double timeConstantSpreadPct = 10.0;  ///< 0 .. <100
    control::FamilySampling sampling = control::FamilySampling::MonteCarlo;
    int gridPoints = 5;                   ///< per parameter, for Grid
    int samples = 1000;                   ///< for MonteCarlo: the family's size, the nominal motor included
    std::uint64_t seed = 1;
};

inline constexpr std::size_t MaxMotorFamilySize = 100000;
/// Between two checks of the cancel flag.
inline constexpr std::size_t MotorFamilyCancelChunk = 32;

struct MotorFamilyMember {
    MotorModel motor;
    control::StepMetrics metrics;
    double saturatedS = 0.0;
    bool diverged = false;
    /// The digital loop with its computation delay has every closed-loop pole strictly inside the unit circle (Jury
    /// test of 1 + C(z) G(z), G the ZOH motor with the delay: exact, where the simulation's PWM limit can hide a
    /// runaway as a bounded oscillation).
    bool stable = false;
};

struct MotorFamilyResult {
    std::vector<MotorFamilyMember> members; ///< members[0] is the nominal motor, then the draw (or the grid)
    /// Per recorded sample, min and max of the speed and the voltage over the stable members (empty when none is).
    control::LoopEnvelope envelope;
    std::size_t unstable = 0;   ///< not stable (above) or diverged in the simulation
    std::size_t unsettled = 0;  ///< stable but not within the settling band by the end of the step
    double worstSettlingS = 0.0;   ///< the longest settling time of the stable members that settled (NaN: none did)
    double worstOvershootPct = 0.0; ///< the largest overshoot of the stable members (NaN: none)
    std::optional<std::size_t> worstSettling;  ///< its member (an unsettled one first)
    std::optional<std::size_t> worstOvershoot;
    QString error;
    bool ok() const { return error.isEmpty(); }
};

/// Validates the spec and runs every member's step with simulateMotorStep (so member 0, the nominal, is bit for bit
/// the single motor step). With `cancel`, stops between chunks of MotorFamilyCancelChunk motors once it is set (the
/// result then holds the error "Cancelled.").
MotorFamilyResult runMotorFamily(const MotorFamilySpec &spec, const std::atomic<bool> *cancel = nullptr);

/// Whether the digital loop (gains, Ts, delay) is stable on this motor, by the Jury test (false when it cannot be
/// formed).
bool motorLoopStable(const MotorModel &motor, const MotorLoopSetup &loop);

} // namespace rehab::wheelchair
