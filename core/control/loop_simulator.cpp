// SPDX-License-Identifier: GPL-3.0-or-later
// The closed digital loop as a microcontroller runs it: ZOH plant, PID at Ts, converters, float or double.
#include "core/control/loop_simulator.h"

#include "core/control/discretize.h"
#include "core/control/loop_lanes.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

namespace rehab::control {

namespace {
constexpr int MaxPlantOrder = 16;
constexpr double DivergenceLimit = 1e12;

QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::control", text);
}

/// Keeps the open run of one kind of event and closes it when the condition stops.
class EventTracker {
public:
    explicit EventTracker(LoopEvent::Kind kind) { current_.kind = kind; }
    void mark(bool active, double t, double value, std::vector<LoopEvent> &out)
    {
        if (active) {
            if (!open_) {
                open_ = true;
                current_.startS = t;
                current_.samples = 0;
                current_.worstValue = value;
            }
            current_.endS = t;
            ++current_.samples;
            if (std::abs(value) > std::abs(current_.worstValue))
                current_.worstValue = value;
        } else {
            flush(out);
        }
    }
    void flush(std::vector<LoopEvent> &out)
    {
        if (open_)
            out.push_back(current_);
        open_ = false;
    }

private:
    LoopEvent current_;
    bool open_ = false;
};

struct FlatPlant {
    int n = 0;
    std::array<double, MaxPlantOrder * MaxPlantOrder> a{};
    std::array<double, MaxPlantOrder> b{};
    std::array<double, MaxPlantOrder> c{};
    double d = 0.0;

    FlatPlant() = default;
    explicit FlatPlant(const StateSpace &ss)
        : n(ss.order())
    {
        for (int i = 0; i < n; ++i) {
            b[static_cast<std::size_t>(i)] = ss.b(i);
            c[static_cast<std::size_t>(i)] = ss.c(i);
            for (int j = 0; j < n; ++j)
                a[static_cast<std::size_t>(i * n + j)] = ss.a(i, j);
        }
        d = ss.d;
    }
};

/// A converter's constants as locals of the loop: read once, not reloaded after every store of a double.
struct Converter {
    bool enabled;
    double lowV;
    double lsbV;
    std::int64_t codeCount;
    std::int64_t codeOffset;
    Rounding rounding;
    Overflow overflow;

    explicit Converter(const ConverterSpec &s)
        : enabled(s.enabled), lowV(s.lowV), lsbV(s.lsbV()), codeCount(s.codeCount()), codeOffset(s.codeOffset),
          rounding(s.rounding), overflow(s.overflow)
    {
    }
};

/// Loads, before each plant update, the input columns of the delay level that sample's output has (JitterPlant).
class DelaySchedule {
public:
    DelaySchedule(FlatPlant &plant, const JitterPlant &jitter, const std::vector<std::uint16_t> &levelOfSample)
        : plant_(plant), jitter_(jitter), levels_(levelOfSample), n_(jitter.plantOrder),
          g0Column_(jitter.wholePeriods == 0 ? -1 : n_ + jitter.wholePeriods - 1),
          g1Column_(jitter.fractional ? n_ + jitter.wholePeriods : -1)
    {
    }
    /// At step k the plant takes u(k-d) and u(k-d-1): the columns of sample k-d (before that, the inputs are 0).
    void load(std::size_t k)
    {
        const std::size_t d = static_cast<std::size_t>(jitter_.wholePeriods);
        const std::size_t sample = k >= d ? k - d : 0;
        const std::size_t level = levels_.empty() ? 0 : levels_[std::min(sample, levels_.size() - 1)];
        if (level == loaded_)
            return;
        loaded_ = level;
        const ZohDelayColumns &c = jitter_.columns[level];
        const int width = plant_.n;
        for (int i = 0; i < n_; ++i) {
            const double g0 = c.g0(i);
            if (g0Column_ < 0)
                plant_.b[static_cast<std::size_t>(i)] = g0;
            else
                plant_.a[static_cast<std::size_t>(i * width + g0Column_)] = g0;
            if (g1Column_ >= 0)
                plant_.a[static_cast<std::size_t>(i * width + g1Column_)] = c.g1(i);
        }
    }

private:
    FlatPlant &plant_;
    const JitterPlant &jitter_;
    const std::vector<std::uint16_t> &levels_;
    int n_;
    int g0Column_;
    int g1Column_;
    std::size_t loaded_ = static_cast<std::size_t>(-1);
};

/// Takes the whole trace and the events of one plant (Lanes == 1), or hands the samples to `stream` and keeps none.
class TraceSink {
public:
    TraceSink(LoopTrace &trace, std::vector<LoopEvent> *events, const LoopConfig &cfg, LoopSampleSink *stream = nullptr)
        : trace_(trace), events_(events), stream_(stream), count_(cfg.sampleCount()), end_(count_),
          dacEvents_(cfg.dac.overflow == Overflow::Wrap ? LoopEvent::Kind::DacWrap : LoopEvent::Kind::DacClamp),
          adcEvents_(cfg.adc.overflow == Overflow::Wrap ? LoopEvent::Kind::AdcWrap : LoopEvent::Kind::AdcClamp),
          satEvents_(LoopEvent::Kind::ActuatorSaturation), limitEvents_(LoopEvent::Kind::OutputLimit)
    {
        resizeTrace(count_);
    }
    void diverged(int, std::size_t k)
    {
        diverged_ = true;
        end_ = k;
        resizeTrace(k);
    }
    void adc(int, double t, bool overflowed, double y)
    {
        if (events_)
            adcEvents_.mark(overflowed, t, y, *events_);
    }
    void limit(int, double t, bool held, double u)
    {
        if (events_)
            limitEvents_.mark(held, t, u, *events_);
    }
    void dac(int, double t, bool overflowed, double u)
    {
        if (events_)
            dacEvents_.mark(overflowed, t, u, *events_);
    }
    void saturation(int, double t, bool clamped, double out)
    {
        if (events_)
            satEvents_.mark(clamped, t, out, *events_);
    }
    void sample(int, std::size_t k, double t, double r, double y, double u, double out, double e)
    {
        if (stream_) {
            stream_->sample(k, t, r, y, u, out, e);
            return;
        }
        trace_.t[k] = t;
        trace_.r[k] = r;
        trace_.y[k] = y;
        trace_.u[k] = u;
        trace_.uApplied[k] = out;
        trace_.e[k] = e;
    }
    /// Closes the open events; false when the run diverged.
    bool finish()
    {
        if (events_) {
            dacEvents_.flush(*events_);
            adcEvents_.flush(*events_);
            satEvents_.flush(*events_);
            limitEvents_.flush(*events_);
            std::sort(events_->begin(), events_->end(),
                      [](const LoopEvent &a, const LoopEvent &b) { return a.startS < b.startS; });
        }
        return !diverged_;
    }
    std::size_t samples() const { return end_; }

private:
    void resizeTrace(std::size_t n)
    {
        if (stream_)
            return;
        for (auto *v : {&trace_.t, &trace_.r, &trace_.y, &trace_.u, &trace_.uApplied, &trace_.e})
            v->resize(n);
    }

    LoopTrace &trace_;
    std::vector<LoopEvent> *events_;
    LoopSampleSink *stream_;
    std::size_t count_;
    std::size_t end_;
    EventTracker dacEvents_, adcEvents_, satEvents_, limitEvents_;
    bool diverged_ = false;
};

/// The loop in the controller's arithmetic `Real`, in the firmware's order of operations, for `Lanes` plants of
/// the same order side by side (each lane computes exactly what it would alone). The batch runs its own copy of
/// this loop in SIMD lanes (loop_lanes.cpp): a change of an operation here must be made there too, and
/// batchMatchesSingleRunsBitForBit says when they differ. Order > 0 fixes the plant order
/// at compile time (the muscle model is 2), 0 takes it from the plants. A lane that diverges is reported to the
/// sink and computes nothing that is kept; with one lane the loop stops there.
template <typename Real, int Order, int Lanes, typename Sink>
void runLanes(const FlatPlant *const *plants, const LoopConfig &cfg, Sink &sink, DelaySchedule *schedule)
{
    static_assert(Lanes >= 1);
    constexpr std::size_t Width = Order > 0 ? Order : MaxPlantOrder;
    const std::size_t count = cfg.sampleCount();
    const int n = Order > 0 ? Order : plants[0]->n;

    const Real ts = static_cast<Real>(cfg.samplingTimeS);
    const Real kp = static_cast<Real>(cfg.gains.kp);
    const Real ki = static_cast<Real>(cfg.gains.ki);
    const Real kd = static_cast<Real>(cfg.gains.kd);
    const Real kdOverTs = kd / ts; // the firmware's (Kd/Ts): the same operation, done once
    const Real setpoint = static_cast<Real>(cfg.setpoint);
    const bool onMeasurement = cfg.derivative == DerivativeOn::Measurement;

    const Converter adc(cfg.adc);
    const Converter dac(cfg.dac);
    const Real adcScale = static_cast<Real>(cfg.adc.rangeV()) / static_cast<Real>(cfg.adc.codeCount());
    const Real dacCodes = static_cast<Real>(cfg.dac.codeCount());
    const Real dacRange = static_cast<Real>(cfg.dac.rangeV());
    const bool limited = cfg.outputLimitMinV || cfg.outputLimitMaxV;
    const Real limitMin = static_cast<Real>(cfg.outputLimitMinV.value_or(-HUGE_VAL));
    const Real limitMax = static_cast<Real>(cfg.outputLimitMaxV.value_or(HUGE_VAL));
    const AntiWindup antiWindup = cfg.antiWindup;
    const Real trackingGain = static_cast<Real>(cfg.samplingTimeS / effectiveTrackingTime(cfg));
    const double *const profile = cfg.setpointProfile.data();
    const std::size_t profileLast = cfg.setpointProfile.empty() ? 0 : cfg.setpointProfile.size() - 1;
    const bool hasProfile = !cfg.setpointProfile.empty();
    const double *const inputGain = cfg.plantInputGain.data();
    const std::size_t inputGainLast = cfg.plantInputGain.empty() ? 0 : cfg.plantInputGain.size() - 1;
    const bool hasInputGain = !cfg.plantInputGain.empty();
    const bool saturates = cfg.actuatorMinV || cfg.actuatorMaxV;
    const double uMin = cfg.actuatorMinV.value_or(-HUGE_VAL);
    const double uMax = cfg.actuatorMaxV.value_or(HUGE_VAL);
    const double setpointOut = cfg.setpoint;
    const double period = cfg.periodS();
    const bool mapped = cfg.plantInputMap.has_value();
    const PlantInputMap inputMap = cfg.plantInputMap.value_or(PlantInputMap{});

    std::array<std::array<double, Width>, Lanes> x{};
    std::array<double, Lanes> applied{};
    std::array<Real, Lanes> sensor{}, error{}, integral{};
    std::array<bool, Lanes> alive;
    alive.fill(true);
    int live = Lanes;

    for (std::size_t k = 0; k < count; ++k) {
        const double t = static_cast<double>(k) * period;
        std::array<double, Lanes> y;
        for (int l = 0; l < Lanes; ++l) {
            const FlatPlant &p = *plants[l];
            double v = p.d * applied[l];
            for (int i = 0; i < n; ++i)
                v += p.c[static_cast<std::size_t>(i)] * x[l][static_cast<std::size_t>(i)];
            y[l] = v;
        }
        for (int l = 0; l < Lanes; ++l) {
            if (alive[l] && !(std::abs(y[l]) < DivergenceLimit)) {
                alive[l] = false;
                --live;
                sink.diverged(l, k);
                x[l] = {}; // what the lane computes from here on is thrown away; keep it finite
                applied[l] = 0.0;
                integral[l] = 0;
                y[l] = 0.0;
            }
        }
        if (live == 0)
            break;

        // A/D: the hardware converts, the firmware rescales the code.
        const std::array<Real, Lanes> sensorPrev = sensor;
        for (int l = 0; l < Lanes; ++l) {
            if (adc.enabled) {
                const CodeResult code =
                    fitCode(roundToCode((y[l] - adc.lowV) / adc.lsbV, adc.rounding), adc.codeCount, adc.overflow);
                sink.adc(l, t, code.overflowed && alive[l], y[l]);
                sensor[l] = static_cast<Real>(code.code - adc.codeOffset) * adcScale;
            } else {
                sensor[l] = static_cast<Real>(y[l]);
            }
        }

        // The PID law (thesis eqs. 2.9-2.14), operand order as in the firmware listing.
        const double referenceOut = hasProfile ? profile[std::min(k, profileLast)] : setpointOut;
        const Real reference = hasProfile ? static_cast<Real>(referenceOut) : setpoint;
        std::array<Real, Lanes> u;
        for (int l = 0; l < Lanes; ++l) {
            const Real errorPrev = error[l];
            error[l] = reference - sensor[l];
            const Real derivative =
                onMeasurement ? kdOverTs * (sensorPrev[l] - sensor[l]) : kdOverTs * (error[l] - errorPrev);
            const Real integralBefore = integral[l];
            integral[l] = integral[l] + ki * error[l] * ts;
            const Real proportional = kp * error[l];
            Real v = proportional + integral[l] + derivative;
            if (limited) {
                const Real held = std::clamp(v, limitMin, limitMax);
                sink.limit(l, t, held != v && alive[l], static_cast<double>(v));
                if (held != v) {
                    if (antiWindup == AntiWindup::ConditionalIntegration && (v > held) == (error[l] > 0))
                        integral[l] = integralBefore;
                    else if (antiWindup == AntiWindup::BackCalculation)
                        integral[l] = integral[l] + (held - v) * trackingGain;
                }
                v = held;
            }
            u[l] = v;
        }

        // D/A: the firmware scales and truncates; codes out of range wrap (or are clamped).
        const double gain = hasInputGain ? inputGain[std::min(k, inputGainLast)] : 1.0;
        for (int l = 0; l < Lanes; ++l) {
            double out;
            if (dac.enabled) {
                const Real scaled = u[l] * dacCodes / dacRange;
                const CodeResult code = fitCode(roundToCode(static_cast<double>(scaled), dac.rounding) + dac.codeOffset,
                                                dac.codeCount, dac.overflow);
                sink.dac(l, t, code.overflowed && alive[l], static_cast<double>(u[l]));
                out = dac.lowV + static_cast<double>(code.code) * dac.lsbV;
            } else {
                out = static_cast<double>(u[l]);
            }
            if (saturates) {
                const double clamped = std::clamp(out, uMin, uMax);
                sink.saturation(l, t, clamped != out && alive[l], out);
                out = clamped;
            }
            sink.sample(l, k, t, referenceOut, y[l], static_cast<double>(u[l]), out, static_cast<double>(error[l]));
            const double received = mapped ? inputMap.apply(out) : out; // what the muscle receives
            applied[l] = received;

            if (schedule) // one lane: plants[0] is the schedule's plant
                schedule->load(k);
            const FlatPlant &p = *plants[l];
            const double input = hasInputGain ? received * gain : received;
            std::array<double, Width> next;
            for (int i = 0; i < n; ++i) {
                double acc = p.b[static_cast<std::size_t>(i)] * input;
                const double *row = &p.a[static_cast<std::size_t>(i * n)];
                for (int j = 0; j < n; ++j)
                    acc += row[j] * x[l][static_cast<std::size_t>(j)];
                next[static_cast<std::size_t>(i)] = acc;
            }
            for (int i = 0; i < n; ++i)
                x[l][static_cast<std::size_t>(i)] = next[static_cast<std::size_t>(i)];
        }
    }
}

template <typename Real, int Lanes, typename Sink>
void runInArithmetic(const FlatPlant *const *plants, const LoopConfig &cfg, Sink &sink, DelaySchedule *schedule)
{
    switch (plants[0]->n) {
    case 1: return runLanes<Real, 1, Lanes>(plants, cfg, sink, schedule);
    case 2: return runLanes<Real, 2, Lanes>(plants, cfg, sink, schedule);
    case 3: return runLanes<Real, 3, Lanes>(plants, cfg, sink, schedule);
    default: return runLanes<Real, 0, Lanes>(plants, cfg, sink, schedule);
    }
}

/// Runs `Lanes` plants of one order, at most MaxPlantOrder, side by side.
/// With a schedule (one lane only), plants[0] must be the schedule's plant.
template <int Lanes, typename Sink>
void run(const FlatPlant *const *plants, const LoopConfig &cfg, Sink &sink, DelaySchedule *schedule = nullptr)
{
    if (cfg.arithmetic == Arithmetic::Float32)
        runInArithmetic<float, Lanes>(plants, cfg, sink, schedule);
    else
        runInArithmetic<double, Lanes>(plants, cfg, sink, schedule);
}

std::optional<QString> validateConverter(const ConverterSpec &c, const char *name)
{
    if (!c.enabled)
        return std::nullopt;
    if (c.bits < 1 || c.bits > 32)
        return tr("%1: bits must be between 1 and 32 (got %2).").arg(QLatin1String(name)).arg(c.bits);
    if (!std::isfinite(c.lowV) || !std::isfinite(c.highV) || !(c.highV > c.lowV))
        return tr("%1: the range must be finite with its upper end above its lower end (got %2 .. %3 V).")
            .arg(QLatin1String(name))
            .arg(c.lowV)
            .arg(c.highV);
    return std::nullopt;
}
} // namespace

double effectiveTrackingTime(const LoopConfig &c)
{
    if (c.trackingTimeS > 0.0)
        return c.trackingTimeS;
    const double ti = c.gains.ki != 0.0 ? c.gains.kp / c.gains.ki : 0.0;
    const double td = c.gains.kp != 0.0 ? c.gains.kd / c.gains.kp : 0.0;
    if (ti > 0.0 && td > 0.0)
        return std::sqrt(ti * td);
    return ti > 0.0 ? ti : c.samplingTimeS;
}

QString eventKindKey(LoopEvent::Kind kind)
{
    switch (kind) {
    case LoopEvent::Kind::DacWrap: return QStringLiteral("dac-wrap");
    case LoopEvent::Kind::DacClamp: return QStringLiteral("dac-clamp");
    case LoopEvent::Kind::AdcWrap: return QStringLiteral("adc-wrap");
    case LoopEvent::Kind::AdcClamp: return QStringLiteral("adc-clamp");
    case LoopEvent::Kind::ActuatorSaturation: return QStringLiteral("actuator-saturation");
    case LoopEvent::Kind::OutputLimit: return QStringLiteral("output-limit");
    }
    return {};
}

std::size_t LoopConfig::sampleCount() const
{
    const double p = periodS();
    if (!(p > 0.0) || !(durationS >= 0.0))
        return 0;
    return static_cast<std::size_t>(std::floor(durationS / p + 1e-9)) + 1;
}

std::optional<QString> computationDelayProblem(double delayS, double periodS)
{
    if (std::isfinite(delayS) && delayS >= 0.0 && delayS <= MaxDelayPeriods * periodS * (1.0 + 1e-12))
        return std::nullopt;
    return tr("The computation delay must be between 0 and %1 sampling periods (%2 s at Ts = %3 s; got %4 s).")
        .arg(MaxDelayPeriods)
        .arg(MaxDelayPeriods * periodS)
        .arg(periodS)
        .arg(delayS);
}

std::optional<QString> validatePlantInputMap(const PlantInputMap &m)
{
    if (!std::isfinite(m.gain) || m.gain < 0.0)
        return tr("The plant input map's gain must be a finite number of 0 or more (got %1).").arg(m.gain);
    if (!std::isfinite(m.offsetV))
        return tr("The plant input map's offset must be a finite number of volts.");
    if (!(m.inputMaxV > 0.0) || !(m.outputMaxV >= 0.0))
        return tr("The plant input map's limits must be above 0 V.");
    return std::nullopt;
}

std::optional<QString> validateLoopConfig(const LoopConfig &c)
{
    if (!std::isfinite(c.samplingTimeS) || c.samplingTimeS <= 0.0)
        return tr("Sampling time Ts must be a positive number of seconds (got %1).").arg(c.samplingTimeS);
    if (!std::isfinite(c.plantPeriodS) || c.plantPeriodS < 0.0)
        return tr("The real sampling period must be positive, or 0 for Ts (got %1).").arg(c.plantPeriodS);
    if (!std::isfinite(c.durationS) || c.durationS <= 0.0)
        return tr("Duration must be a positive number of seconds (got %1).").arg(c.durationS);
    if (c.durationS / c.periodS() > 5e7)
        return tr("Duration %1 s at a sampling period of %2 s needs more than 50 million samples; "
                  "shorten the duration or lengthen Ts.")
            .arg(c.durationS)
            .arg(c.periodS());
    if (!std::isfinite(c.setpoint))
        return tr("The setpoint must be a finite number (got %1).").arg(c.setpoint);
    if (!std::isfinite(c.gains.kp) || !std::isfinite(c.gains.ki) || !std::isfinite(c.gains.kd))
        return tr("The gains Kp, Ki and Kd must be finite numbers.");
    if (auto e = validateConverter(c.adc, "A/D"))
        return e;
    if (auto e = validateConverter(c.dac, "D/A"))
        return e;
    if (c.actuatorMinV && c.actuatorMaxV && !(*c.actuatorMaxV > *c.actuatorMinV))
        return tr("The actuator limits must have the maximum above the minimum.");
    if (c.outputLimitMinV && c.outputLimitMaxV && !(*c.outputLimitMaxV > *c.outputLimitMinV))
        return tr("The output limit must have its maximum above its minimum.");
    if (auto e = computationDelayProblem(c.computationDelayS, c.periodS()))
        return e;
    if (!std::isfinite(c.trackingTimeS) || c.trackingTimeS < 0.0)
        return tr("The anti-windup tracking time must be 0 (automatic) or a positive number of seconds.");
    if (c.plantInputMap)
        if (auto e = validatePlantInputMap(*c.plantInputMap))
            return e;
    for (const auto *profile : {&c.setpointProfile, &c.plantInputGain})
        for (double v : *profile)
            if (!std::isfinite(v))
                return tr("A setpoint or plant-gain profile holds a value that is not a finite number.");
    return std::nullopt;
}

bool simulateLoopInto(const StateSpace &plantDiscrete, const LoopConfig &config, LoopTrace &trace,
                      std::vector<LoopEvent> *events)
{
    if (plantDiscrete.order() > MaxPlantOrder || validateLoopConfig(config)) {
        trace = {};
        return false;
    }
    if (events)
        events->clear();
    const FlatPlant plant(plantDiscrete);
    const FlatPlant *plants[] = {&plant};
    TraceSink sink(trace, events, config);
    run<1>(plants, config, sink);
    return sink.finish();
}

LoopResult simulateLoop(const StateSpace &plantDiscrete, const LoopConfig &config)
{
    LoopResult result;
    result.diverged = !simulateLoopInto(plantDiscrete, config, result.trace, &result.events);
    result.samples = result.trace.t.size();
    return result;
}

LoopResult streamLoop(const StateSpace &plantDiscrete, const LoopConfig &config, LoopSampleSink &stream)
{
    LoopResult result;
    if (plantDiscrete.order() > MaxPlantOrder || validateLoopConfig(config)) {
        result.diverged = true;
        return result;
    }
    const FlatPlant plant(plantDiscrete);
    const FlatPlant *plants[] = {&plant};
    TraceSink sink(result.trace, &result.events, config, &stream);
    run<1>(plants, config, sink);
    result.diverged = !sink.finish();
    result.samples = sink.samples();
    return result;
}

std::optional<LoopResult> streamLoop(const TransferFunction &plantContinuous, const LoopConfig &config,
                                     LoopSampleSink &sink)
{
    if (!plantContinuous.isStrictlyProper() || plantContinuous.den.degree() > MaxPlantOrder
        || validateLoopConfig(config))
        return std::nullopt;
    const auto plant = loopPlant(plantContinuous, config);
    if (!plant)
        return std::nullopt;
    return streamLoop(*plant, config, sink);
}

std::optional<LoopResult> simulateLoop(const TransferFunction &plantContinuous, const LoopConfig &config)
{
    if (!plantContinuous.isStrictlyProper() || plantContinuous.den.degree() > MaxPlantOrder
        || validateLoopConfig(config))
        return std::nullopt;
    const auto plant = loopPlant(plantContinuous, config);
    if (!plant)
        return std::nullopt;
    return simulateLoop(*plant, config);
}

std::optional<StateSpace> loopPlant(const TransferFunction &plantContinuous, const LoopConfig &config)
{
    if (!plantContinuous.isStrictlyProper() || validateLoopConfig(config))
        return std::nullopt;
    const auto ss = realize(plantContinuous);
    if (!ss)
        return std::nullopt;
    StateSpace d = c2dZohDelayed(*ss, config.periodS(), config.computationDelayS);
    if (d.order() > MaxPlantOrder)
        return std::nullopt;
    return d;
}

std::optional<JitterPlant> jitterPlant(const TransferFunction &plantContinuous, const LoopConfig &config,
                                       const std::vector<double> &levelsS, QString *error)
{
    const auto fail = [error](const QString &why) -> std::optional<JitterPlant> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (auto e = validateLoopConfig(config))
        return fail(*e);
    if (!plantContinuous.isStrictlyProper() || plantContinuous.den.degree() > MaxPlantOrder)
        return fail(tr("The plant must be strictly proper and of order at most %1.").arg(MaxPlantOrder));
    if (levelsS.empty() || levelsS.size() > static_cast<std::size_t>(MaxDelayLevels))
        return fail(tr("A varying computation delay needs 1 to %1 delay levels (got %2).")
                        .arg(MaxDelayLevels)
                        .arg(levelsS.size()));
    const double ts = config.periodS();
    for (double level : levelsS)
        if (auto e = computationDelayProblem(level, ts))
            return fail(*e);
    const auto ss = realize(plantContinuous);
    if (!ss)
        return fail(tr("The plant cannot be realized in state space."));
    JitterPlant j;
    j.plantOrder = ss->order();
    j.levelsS = levelsS;
    const double lowest = *std::min_element(levelsS.begin(), levelsS.end());
    j.wholePeriods = splitDelay(lowest, ts).wholePeriods;
    std::vector<double> fractions;
    for (double level : levelsS) {
        const DelaySplit split = splitDelay(level, ts);
        double f = split.fractionS;
        if (split.wholePeriods == j.wholePeriods + 1 && f == 0.0)
            f = ts; // (d+1) Ts: the whole period late in the band of d
        else if (split.wholePeriods != j.wholePeriods)
            return fail(tr("The delay levels must lie within one sampling period, from %1 to %2 s at Ts = %3 s "
                           "(got %4 s).")
                            .arg(j.wholePeriods * ts)
                            .arg((j.wholePeriods + 1) * ts)
                            .arg(ts)
                            .arg(level));
        j.fractional = j.fractional || f > 0.0;
        fractions.push_back(f);
    }
    // The layout of c2dZohDelayed: with a fraction, the held u(k-d-1) is a state; its columns are loaded per level.
    const double layoutDelay = j.fractional ? j.wholePeriods * ts + 0.5 * ts : j.wholePeriods * ts;
    j.plant = c2dZohDelayed(*ss, ts, layoutDelay);
    if (j.plant.order() > MaxPlantOrder)
        return fail(tr("The plant with its delay states is of order %1, more than %2.")
                        .arg(j.plant.order())
                        .arg(MaxPlantOrder));
    j.columns.reserve(fractions.size());
    for (double f : fractions)
        j.columns.push_back(zohDelayColumns(*ss, ts, f));
    return j;
}

LoopResult simulateLoop(const JitterPlant &jitter, const LoopConfig &config,
                        const std::vector<std::uint16_t> &levelOfSample)
{
    LoopResult result;
    const bool badLevel = std::any_of(levelOfSample.begin(), levelOfSample.end(),
                                      [&](std::uint16_t l) { return l >= jitter.columns.size(); });
    if (jitter.columns.empty() || badLevel || jitter.plant.order() > MaxPlantOrder || validateLoopConfig(config)) {
        result.diverged = true;
        return result;
    }
    FlatPlant plant(jitter.plant);
    const FlatPlant *plants[] = {&plant};
    DelaySchedule schedule(plant, jitter, levelOfSample);
    TraceSink sink(result.trace, &result.events, config);
    run<1>(plants, config, sink, &schedule);
    result.diverged = !sink.finish();
    result.samples = result.trace.t.size();
    return result;
}

namespace {
void initEnvelope(LoopEnvelope &e, std::size_t n)
{
    e.yMin.assign(n, HUGE_VAL);
    e.uMin.assign(n, HUGE_VAL);
    e.yMax.assign(n, -HUGE_VAL);
    e.uMax.assign(n, -HUGE_VAL);
}

/// Widens the envelope by `plants` responses of n samples each (y[p][k], u[p][k]), plant after plant at each sample.
void widenEnvelope(LoopEnvelope &e, const double *const *y, const double *const *u, std::size_t plants, std::size_t n)
{
    for (std::size_t k = 0; k < n && k < e.yMin.size(); ++k) {
        double yLo = e.yMin[k], yHi = e.yMax[k], uLo = e.uMin[k], uHi = e.uMax[k];
        for (std::size_t p = 0; p < plants; ++p) {
            yLo = std::min(yLo, y[p][k]);
            yHi = std::max(yHi, y[p][k]);
            uLo = std::min(uLo, u[p][k]);
            uHi = std::max(uHi, u[p][k]);
        }
        e.yMin[k] = yLo;
        e.yMax[k] = yHi;
        e.uMin[k] = uLo;
        e.uMax[k] = uHi;
    }
}
} // namespace

std::vector<BatchOutcome> simulateBatch(const std::vector<StateSpace> &plants, const LoopConfig &config,
                                        const StepMetricsSpec &metricsSpec, unsigned threads, LoopEnvelope *envelope)
{
    return simulateBatch(plants, {}, config, metricsSpec, threads, envelope);
}

std::vector<BatchOutcome> simulateBatch(const std::vector<StateSpace> &plants, const std::vector<PlantInputMap> &maps,
                                        const LoopConfig &config, const StepMetricsSpec &metricsSpec, unsigned threads,
                                        LoopEnvelope *envelope)
{
    std::vector<BatchOutcome> out(plants.size());
    const bool badMaps = (!maps.empty() && maps.size() != plants.size())
                         || std::any_of(maps.begin(), maps.end(),
                                        [](const PlantInputMap &m) { return validatePlantInputMap(m).has_value(); });
    if (badMaps || validateLoopConfig(config)) {
        for (auto &o : out)
            o.diverged = true;
        return out;
    }
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(plants.size(), 1)));

    const std::size_t samples = config.sampleCount();
    std::vector<double> t(samples); // the same for every plant: the time the trace would hold
    for (std::size_t k = 0; k < samples; ++k)
        t[k] = static_cast<double>(k) * config.periodS();
    std::vector<LoopEnvelope> partial(envelope ? threads : 0);
    for (LoopEnvelope &e : partial)
        initEnvelope(e, samples);
    auto work = [&](std::size_t begin, std::size_t end, unsigned worker) {
        // Groups of up to eight consecutive plants of one order run in the SIMD lanes of one kernel call; a group
        // of fewer is padded with copies of its last plant, whose lanes are not kept.
        detail::LaneBlock block;
        detail::LaneOutput lanes; // reused by every group of this thread
        std::size_t i = begin;
        while (i < end) {
            if (plants[i].order() > MaxPlantOrder) {
                out[i].diverged = true;
                ++i;
                continue;
            }
            std::size_t group = 1;
            while (group < std::size_t{detail::LaneCount} && i + group < end
                   && plants[i + group].order() == plants[i].order())
                ++group;
            for (int l = 0; l < detail::LaneCount; ++l) {
                const std::size_t at = i + std::min(static_cast<std::size_t>(l), group - 1);
                block.set(l, plants[at]);
                if (!maps.empty())
                    block.setMap(l, maps[at]);
                else if (config.plantInputMap)
                    block.setMap(l, *config.plantInputMap);
                else
                    block.mapped = false;
            }
            detail::runLaneBlock(block, config, lanes);
            std::array<const double *, detail::LaneCount> keptY{}, keptU{};
            std::size_t kept = 0;
            for (std::size_t l = 0; l < group; ++l) {
                const int lane = static_cast<int>(l);
                BatchOutcome &o = out[i + l];
                const std::size_t n = lanes.end[l];
                o.diverged = n < samples;
                o.metrics = computeStepMetrics(t.data(), lanes.yOf(lane), n, config.setpoint, metricsSpec);
                o.y = rangeOf(lanes.yOf(lane), n);
                o.u = rangeOf(lanes.uOf(lane), n);
                o.dacWrapSamples = lanes.dacWrap[l];
                o.saturationSamples = lanes.saturation[l];
                if (!o.diverged) {
                    keptY[kept] = lanes.yOf(lane);
                    keptU[kept++] = lanes.uOf(lane);
                }
            }
            if (envelope) // sample by sample over the plants, in their order: the lanes' rows read side by side
                widenEnvelope(partial[worker], keptY.data(), keptU.data(), kept, samples);
            i += group;
        }
    };
    std::vector<std::thread> pool;
    const std::size_t lanes = detail::LaneCount; // whole groups per thread: no padded group in the middle
    const std::size_t chunk = ((plants.size() + threads - 1) / threads + lanes - 1) / lanes * lanes;
    for (unsigned w = 1; w < threads; ++w) {
        const std::size_t begin = std::min(plants.size(), w * chunk);
        pool.emplace_back(work, begin, std::min(plants.size(), begin + chunk), w);
    }
    work(0, std::min(plants.size(), chunk), 0);
    for (auto &th : pool)
        th.join();
    if (envelope) {
        initEnvelope(*envelope, samples);
        envelope->t = t;
        for (const LoopEnvelope &p : partial) {
            for (std::size_t k = 0; k < samples; ++k) {
                envelope->yMin[k] = std::min(envelope->yMin[k], p.yMin[k]);
                envelope->yMax[k] = std::max(envelope->yMax[k], p.yMax[k]);
                envelope->uMin[k] = std::min(envelope->uMin[k], p.uMin[k]);
                envelope->uMax[k] = std::max(envelope->uMax[k], p.uMax[k]);
            }
        }
    }
    return out;
}

} // namespace rehab::control
