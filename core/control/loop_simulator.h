// SPDX-License-Identifier: GPL-3.0-or-later
// The closed digital loop as a microcontroller runs it: ZOH plant, PID at Ts, converters, float or double.
#pragma once

#include "core/control/discretize.h"
#include "core/control/quantizer.h"
#include "core/control/state_space.h"
#include "core/control/step_metrics.h"

#include <QString>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::control {

struct PidGains {
    double kp = 0.0;
    double ki = 0.0;
    double kd = 0.0;
};

enum class DerivativeOn { Error, Measurement };
enum class Arithmetic { Double, Float32 };
/// What the integrator does while the controller's output limit holds u:
/// None keeps integrating (the firmware), ConditionalIntegration skips the step that pushes further into the
/// limit, BackCalculation feeds (u_limited - u) Ts / Tt back into the integrator.
enum class AntiWindup { None, ConditionalIntegration, BackCalculation };

/// A static map between the stimulator's input voltage and the plant's input: what the muscle receives for a D/A
/// voltage v when the controller linearizes with one recruitment curve and the patient has another.
/// apply(v) = 0 for v <= 0 (no pulse), else clamp(gain (min(v, inputMaxV) - offsetV), 0, outputMaxV): a residual
/// deadband of offsetV (a patient threshold above the one linearized), a gain error (another slope or plateau), and
/// the plateau. The loop applies it after the D/A and the actuator, before plantInputGain.
struct PlantInputMap {
    double gain = 1.0;
    double offsetV = 0.0;
    double inputMaxV = HUGE_VAL;  ///< the command at which the linearization's inverse saturates
    double outputMaxV = HUGE_VAL; ///< the patient's plateau, in the plant's input volts

    double apply(double v) const
    {
        if (!(v > 0.0))
            return 0.0;
        const double w = gain * ((v < inputMaxV ? v : inputMaxV) - offsetV);
        return w < 0.0 ? 0.0 : (outputMaxV < w ? outputMaxV : w);
    }
};

/// Null when the map can run (finite gain >= 0 and offset, positive limits); otherwise one line naming the field.
std::optional<QString> validatePlantInputMap(const PlantInputMap &map);

/// Everything the loop needs besides the plant. The controller law is the firmware's (thesis eqs. 2.9-2.14):
/// I(k) = I(k-1) + Ki*e(k)*Ts, P = Kp*e(k), D = (Kd/Ts)*(e(k)-e(k-1)) or (Kd/Ts)*(y(k-1)-y(k)),
/// u = P + I + D, evaluated in that order in the chosen arithmetic.
struct LoopConfig {
    double samplingTimeS = 1e-3;     ///< Ts as the controller uses it in its law
    double plantPeriodS = 0.0;       ///< the real sampling period (timer); 0 means samplingTimeS
    double durationS = 10.0;
    double setpoint = 1.0;           ///< step of the reference at t = 0
    PidGains gains;
    DerivativeOn derivative = DerivativeOn::Error;
    Arithmetic arithmetic = Arithmetic::Double;
    ConverterSpec adc;               ///< disabled: the controller sees y exactly
    ConverterSpec dac;               ///< disabled: the plant receives u exactly
    std::optional<double> actuatorMinV; ///< saturation of the stimulator output after the D/A (controller unaware)
    std::optional<double> actuatorMaxV;
    std::optional<double> outputLimitMinV; ///< the controller's own limit on u (the clinician's largest stimulus)
    std::optional<double> outputLimitMaxV;
    AntiWindup antiWindup = AntiWindup::None;
    double trackingTimeS = 0.0;      ///< back-calculation Tt; 0: sqrt(Ti Td), or Ti without derivative
    std::vector<double> setpointProfile; ///< r(k) per sample (the last value holds); empty: the step `setpoint`
    std::vector<double> plantInputGain;  ///< multiplies the plant input per sample (fatigue); empty: 1
    /// The static map from the applied voltage to the plant's input (a recruitment curve that differs from the one
    /// the controller linearizes with); unset: the plant receives the applied voltage. In a batch, every plant's.
    std::optional<PlantInputMap> plantInputMap;
    /// The controller's computation and conversion time: u(k), computed from the sample at t_k, reaches the plant
    /// at t_k + computationDelayS (c2dZohDelayed). Used where the loop discretizes a continuous plant itself.
    double computationDelayS = 0.0;

    double periodS() const { return plantPeriodS > 0.0 ? plantPeriodS : samplingTimeS; }
    std::size_t sampleCount() const;
};

/// A run of consecutive samples in which something went out of range.
struct LoopEvent {
    enum class Kind { DacWrap, DacClamp, AdcWrap, AdcClamp, ActuatorSaturation, OutputLimit };
    Kind kind = Kind::DacWrap;
    double startS = 0.0;
    double endS = 0.0;
    std::size_t samples = 0;
    double worstValue = 0.0; ///< the controller output (D/A, saturation) or plant output (A/D) farthest out
};

QString eventKindKey(LoopEvent::Kind kind);

/// The back-calculation tracking time the loop uses: trackingTimeS, or sqrt(Ti Td), or Ti, or Ts.
double effectiveTrackingTime(const LoopConfig &c);

struct LoopTrace {
    std::vector<double> t, r, y, u, uApplied, e;
};

struct LoopResult {
    LoopTrace trace;          ///< empty when the run was streamed (streamLoop)
    std::size_t samples = 0;  ///< samples run (up to where it diverged)
    std::vector<LoopEvent> events;
    bool diverged = false; ///< the state became non-finite or enormous; the run stopped there
};

/// Checks a configuration; returns a message naming the bad field, or nullopt when it can run.
std::optional<QString> validateLoopConfig(const LoopConfig &config);

/// Runs the loop on a plant already discretized at config.periodS() (strictly proper, SISO).
LoopResult simulateLoop(const StateSpace &plantDiscrete, const LoopConfig &config);
/// The same into caller-owned buffers (reused without reallocating); false when it diverged or cannot run.
bool simulateLoopInto(const StateSpace &plantDiscrete, const LoopConfig &config, LoopTrace &trace,
                      std::vector<LoopEvent> *events);

/// The longest computation delay a loop takes, in sampling periods.
constexpr int MaxDelayPeriods = 10;
/// Null when delayS is a computation delay a loop sampled every periodS takes (0 to MaxDelayPeriods periods);
/// otherwise one line saying the accepted range in seconds at that period.
std::optional<QString> computationDelayProblem(double delayS, double periodS);

/// The plant as the loop runs it: ZOH at config.periodS() with config.computationDelayS (nullopt when improper,
/// of too high an order with its delay states, or when the delay is invalid).
std::optional<StateSpace> loopPlant(const TransferFunction &plantContinuous, const LoopConfig &config);

/// A plant whose computation delay changes from sample to sample (jitter), among a finite set of levels: the
/// output of sample k reaches the plant at t_k + tau_k, tau_k one of levelsS. Every level lies in one band of a
/// period, d Ts <= tau <= (d+1) Ts, so that the outputs arrive in order, one per period: with f_k = tau_k - d Ts,
/// over [t_{k+d}, t_{k+d+1}) the plant sees u(k-1) until t_{k+d} + f_k and u(k) after, that is
/// x(k+1) = Ad x(k) + G0(f_{k-d}) u(k-d) + G1(f_{k-d}) u(k-d-1) (zohDelayColumns). This is exact for every level:
/// G0 and G1 are computed once per level, never per sample. A real interrupt routine's delay is a whole number of
/// instruction cycles (its branches take different paths), so a delay drawn from a finite set of levels is the
/// physics of the controller, not an approximation of a continuous jitter.
struct JitterPlant {
    StateSpace plant;        ///< the augmented ZOH plant in c2dZohDelayed's layout; its input columns are per level
    int plantOrder = 0;      ///< n, the order of the continuous plant (the rest are held inputs)
    int wholePeriods = 0;    ///< d
    bool fractional = false; ///< some level is not a whole number of periods past d Ts: G1 has its held input
    std::vector<double> levelsS;
    std::vector<ZohDelayColumns> columns; ///< per level
};

/// The most delay levels a JitterPlant holds.
constexpr int MaxDelayLevels = 4096;

/// The loop plant of `plantContinuous` at config.periodS() for the delay levels `levelsS` (config's own
/// computationDelayS is not used). nullopt, with *error set when given, when the plant is not strictly proper or
/// too large, the levels are empty, more than MaxDelayLevels, outside 0 .. MaxDelayPeriods periods, or do not lie
/// in one band d Ts .. (d+1) Ts.
std::optional<JitterPlant> jitterPlant(const TransferFunction &plantContinuous, const LoopConfig &config,
                                       const std::vector<double> &levelsS, QString *error = nullptr);

/// Runs the loop as simulateLoop does, the output of sample k delayed by plant.levelsS[levelOfSample[k]] (the last
/// entry holds for the later samples; empty: level 0). One level everywhere gives bit for bit the run of the
/// constant delay (simulateLoop with computationDelayS). Diverged and empty when the configuration cannot run or
/// an index is not a level.
LoopResult simulateLoop(const JitterPlant &plant, const LoopConfig &config,
                        const std::vector<std::uint16_t> &levelOfSample);

/// Takes the samples of a streamed run one by one, in order, instead of a trace (a long run's CSV, its metrics).
class LoopSampleSink {
public:
    virtual ~LoopSampleSink() = default;
    virtual void sample(std::size_t k, double t, double r, double y, double u, double uApplied, double e) = 0;
};

/// Runs the loop as simulateLoop does, handing every sample to `sink` and keeping none: the result's trace stays
/// empty, its events, samples and divergence are those simulateLoop gives. Memory does not grow with the duration.
LoopResult streamLoop(const StateSpace &plantDiscrete, const LoopConfig &config, LoopSampleSink &sink);
std::optional<LoopResult> streamLoop(const TransferFunction &plantContinuous, const LoopConfig &config,
                                     LoopSampleSink &sink);

/// Discretizes a continuous plant with a ZOH at config.periodS() (and its computation delay) and runs the loop.
std::optional<LoopResult> simulateLoop(const TransferFunction &plantContinuous, const LoopConfig &config);

/// One plant's outcome in a batch run (no traces kept).
struct BatchOutcome {
    StepMetrics metrics;
    Range y;
    Range u;
    std::size_t dacWrapSamples = 0;
    std::size_t saturationSamples = 0;
    bool diverged = false;
};

/// Per-sample extremes over a batch: the band every response stayed in.
struct LoopEnvelope {
    std::vector<double> t, yMin, yMax, uMin, uMax;
};

/// Runs the same loop on many discretized plants, over `threads` worker threads (0: all cores); fills the
/// envelope of y and u over the plants that did not diverge when one is given.
std::vector<BatchOutcome> simulateBatch(const std::vector<StateSpace> &plantsDiscrete, const LoopConfig &config,
                                        const StepMetricsSpec &metricsSpec, unsigned threads = 0,
                                        LoopEnvelope *envelope = nullptr);
/// The same with a plant input map per plant (inputMaps[i] for plant i, in place of config.plantInputMap; empty:
/// config's for every plant). Every plant's outcome is bit for bit that of simulateLoop with config.plantInputMap
/// set to its map. A size other than the plants' or an invalid map: every outcome diverged.
std::vector<BatchOutcome> simulateBatch(const std::vector<StateSpace> &plantsDiscrete,
                                        const std::vector<PlantInputMap> &inputMaps, const LoopConfig &config,
                                        const StepMetricsSpec &metricsSpec, unsigned threads = 0,
                                        LoopEnvelope *envelope = nullptr);

} // namespace rehab::control
