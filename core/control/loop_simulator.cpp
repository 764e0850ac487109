// SPDX-License-Identifier: GPL-3.0-or-later
// The closed digital loop as a microcontroller runs it: ZOH plant, PID at Ts, converters, float or double.
#include "core/control/loop_simulator.h"

#include "core/control/discretize.h"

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

/// The loop in the controller's arithmetic `Real`, in the firmware's order of operations; Order > 0 fixes the
/// plant order at compile time (the muscle model is 2), 0 takes it from the plant.
template <typename Real, int Order>
bool runLoop(const FlatPlant &plant, const LoopConfig &cfg, LoopTrace &trace, std::vector<LoopEvent> *events)
{
    const std::size_t count = cfg.sampleCount();
    trace.t.resize(count);
    trace.r.resize(count);
    trace.y.resize(count);
    trace.u.resize(count);
    trace.uApplied.resize(count);
    trace.e.resize(count);

    const int n = Order > 0 ? Order : plant.n;
    std::array<double, MaxPlantOrder> x{};
    std::array<double, MaxPlantOrder> xNext{};

    const Real ts = static_cast<Real>(cfg.samplingTimeS);
    const Real kp = static_cast<Real>(cfg.gains.kp);
    const Real ki = static_cast<Real>(cfg.gains.ki);
    const Real kd = static_cast<Real>(cfg.gains.kd);
    const Real setpoint = static_cast<Real>(cfg.setpoint);
    const bool onMeasurement = cfg.derivative == DerivativeOn::Measurement;

    const ConverterSpec &adc = cfg.adc;
    const ConverterSpec &dac = cfg.dac;
    const Real adcScale = static_cast<Real>(adc.rangeV()) / static_cast<Real>(adc.codeCount());
    const double adcLsb = adc.lsbV(); // the hardware's step, as adcConvert() uses it
    const double dacLsb = dac.lsbV();
    const Real dacCodes = static_cast<Real>(dac.codeCount());
    const Real dacRange = static_cast<Real>(dac.rangeV());
    const bool limited = cfg.outputLimitMinV || cfg.outputLimitMaxV;
    const Real limitMin = static_cast<Real>(cfg.outputLimitMinV.value_or(-HUGE_VAL));
    const Real limitMax = static_cast<Real>(cfg.outputLimitMaxV.value_or(HUGE_VAL));
    const Real trackingGain = static_cast<Real>(cfg.samplingTimeS / effectiveTrackingTime(cfg));
    const bool hasProfile = !cfg.setpointProfile.empty();
    const bool hasInputGain = !cfg.plantInputGain.empty();
    const bool saturates = cfg.actuatorMinV || cfg.actuatorMaxV;
    const double uMin = cfg.actuatorMinV.value_or(-HUGE_VAL);
    const double uMax = cfg.actuatorMaxV.value_or(HUGE_VAL);

    EventTracker dacEvents(dac.overflow == Overflow::Wrap ? LoopEvent::Kind::DacWrap : LoopEvent::Kind::DacClamp);
    EventTracker adcEvents(adc.overflow == Overflow::Wrap ? LoopEvent::Kind::AdcWrap : LoopEvent::Kind::AdcClamp);
    EventTracker satEvents(LoopEvent::Kind::ActuatorSaturation);
    EventTracker limitEvents(LoopEvent::Kind::OutputLimit);

    Real sensorPrev = 0, sensor = 0, errorPrev = 0, error = 0, integral = 0;
    double applied = 0.0;
    const double period = cfg.periodS();
    bool diverged = false;
    std::size_t k = 0;
    for (; k < count; ++k) {
        const double t = static_cast<double>(k) * period;
        double y = plant.d * applied;
        for (int i = 0; i < n; ++i)
            y += plant.c[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
        if (!(std::abs(y) < DivergenceLimit)) {
            diverged = true;
            break;
        }

        // A/D: the hardware converts, the firmware rescales the code.
        sensorPrev = sensor;
        if (adc.enabled) {
            const CodeResult code = fitCode(roundToCode((y - adc.lowV) / adcLsb, adc.rounding), adc);
            if (events)
                adcEvents.mark(code.overflowed, t, y, *events);
            sensor = static_cast<Real>(code.code - adc.codeOffset) * adcScale;
        } else {
            sensor = static_cast<Real>(y);
        }

        // The PID law (thesis eqs. 2.9-2.14), operand order as in the firmware listing.
        const Real reference = hasProfile ? static_cast<Real>(cfg.setpointProfile[std::min(k, cfg.setpointProfile.size() - 1)])
                                          : setpoint;
        errorPrev = error;
        error = reference - sensor;
        const Real derivative = onMeasurement ? (kd / ts) * (sensorPrev - sensor) : (kd / ts) * (error - errorPrev);
        const Real integralBefore = integral;
        integral = integral + ki * error * ts;
        const Real proportional = kp * error;
        Real u = proportional + integral + derivative;
        if (limited) {
            const Real held = std::clamp(u, limitMin, limitMax);
            if (events)
                limitEvents.mark(held != u, t, static_cast<double>(u), *events);
            if (held != u) {
                if (cfg.antiWindup == AntiWindup::ConditionalIntegration && (u > held) == (error > 0))
                    integral = integralBefore;
                else if (cfg.antiWindup == AntiWindup::BackCalculation)
                    integral = integral + (held - u) * trackingGain;
            }
            u = held;
        }

        // D/A: the firmware scales and truncates; codes out of range wrap (or are clamped).
        double out;
        if (dac.enabled) {
            const Real scaled = u * dacCodes / dacRange;
            const CodeResult code = fitCode(roundToCode(static_cast<double>(scaled), dac.rounding) + dac.codeOffset, dac);
            if (events)
                dacEvents.mark(code.overflowed, t, static_cast<double>(u), *events);
            out = dac.lowV + static_cast<double>(code.code) * dacLsb;
        } else {
            out = static_cast<double>(u);
        }
        if (saturates) {
            const double clamped = std::clamp(out, uMin, uMax);
            if (events)
                satEvents.mark(clamped != out, t, out, *events);
            out = clamped;
        }
        applied = out;

        trace.t[k] = t;
        trace.r[k] = static_cast<double>(hasProfile ? cfg.setpointProfile[std::min(k, cfg.setpointProfile.size() - 1)]
                                                    : cfg.setpoint);
        trace.y[k] = y;
        trace.u[k] = static_cast<double>(u);
        trace.uApplied[k] = out;
        trace.e[k] = static_cast<double>(error);

        const double input = hasInputGain ? out * cfg.plantInputGain[std::min(k, cfg.plantInputGain.size() - 1)] : out;
        for (int i = 0; i < n; ++i) {
            double acc = plant.b[static_cast<std::size_t>(i)] * input;
            const double *row = &plant.a[static_cast<std::size_t>(i * n)];
            for (int j = 0; j < n; ++j)
                acc += row[j] * x[static_cast<std::size_t>(j)];
            xNext[static_cast<std::size_t>(i)] = acc;
        }
        for (int i = 0; i < n; ++i)
            x[static_cast<std::size_t>(i)] = xNext[static_cast<std::size_t>(i)];
    }
    if (k < count) {
        trace.t.resize(k);
        trace.r.resize(k);
        trace.y.resize(k);
        trace.u.resize(k);
        trace.uApplied.resize(k);
        trace.e.resize(k);
    }
    if (events) {
        dacEvents.flush(*events);
        adcEvents.flush(*events);
        satEvents.flush(*events);
        limitEvents.flush(*events);
        std::sort(events->begin(), events->end(),
                  [](const LoopEvent &a, const LoopEvent &b) { return a.startS < b.startS; });
    }
    return !diverged;
}

template <typename Real>
bool runInArithmetic(const FlatPlant &plant, const LoopConfig &cfg, LoopTrace &trace, std::vector<LoopEvent> *events)
{
    switch (plant.n) {
    case 1: return runLoop<Real, 1>(plant, cfg, trace, events);
    case 2: return runLoop<Real, 2>(plant, cfg, trace, events);
    case 3: return runLoop<Real, 3>(plant, cfg, trace, events);
    default: return runLoop<Real, 0>(plant, cfg, trace, events);
    }
}

bool run(const FlatPlant &plant, const LoopConfig &cfg, LoopTrace &trace, std::vector<LoopEvent> *events)
{
    return cfg.arithmetic == Arithmetic::Float32 ? runInArithmetic<float>(plant, cfg, trace, events)
                                                 : runInArithmetic<double>(plant, cfg, trace, events);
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
    if (!std::isfinite(c.trackingTimeS) || c.trackingTimeS < 0.0)
        return tr("The anti-windup tracking time must be 0 (automatic) or a positive number of seconds.");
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
    return run(FlatPlant(plantDiscrete), config, trace, events);
}

LoopResult simulateLoop(const StateSpace &plantDiscrete, const LoopConfig &config)
{
    LoopResult result;
    result.diverged = !simulateLoopInto(plantDiscrete, config, result.trace, &result.events);
    return result;
}

std::optional<LoopResult> simulateLoop(const TransferFunction &plantContinuous, const LoopConfig &config)
{
    if (!plantContinuous.isStrictlyProper() || plantContinuous.den.degree() > MaxPlantOrder
        || validateLoopConfig(config))
        return std::nullopt;
    const auto ss = realize(plantContinuous);
    if (!ss)
        return std::nullopt;
    return simulateLoop(c2dZoh(*ss, config.periodS()), config);
}

namespace {
void initEnvelope(LoopEnvelope &e, std::size_t n)
{
    e.yMin.assign(n, HUGE_VAL);
    e.uMin.assign(n, HUGE_VAL);
    e.yMax.assign(n, -HUGE_VAL);
    e.uMax.assign(n, -HUGE_VAL);
}

void widenEnvelope(LoopEnvelope &e, const std::vector<double> &y, const std::vector<double> &u)
{
    for (std::size_t k = 0; k < y.size() && k < e.yMin.size(); ++k) {
        e.yMin[k] = std::min(e.yMin[k], y[k]);
        e.yMax[k] = std::max(e.yMax[k], y[k]);
        e.uMin[k] = std::min(e.uMin[k], u[k]);
        e.uMax[k] = std::max(e.uMax[k], u[k]);
    }
}
} // namespace

std::vector<BatchOutcome> simulateBatch(const std::vector<StateSpace> &plants, const LoopConfig &config,
                                        const StepMetricsSpec &metricsSpec, unsigned threads, LoopEnvelope *envelope)
{
    std::vector<BatchOutcome> out(plants.size());
    if (validateLoopConfig(config)) {
        for (auto &o : out)
            o.diverged = true;
        return out;
    }
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(plants.size(), 1)));

    const std::size_t samples = config.sampleCount();
    std::vector<LoopEnvelope> partial(envelope ? threads : 0);
    for (LoopEnvelope &e : partial)
        initEnvelope(e, samples);
    auto work = [&](std::size_t begin, std::size_t end, unsigned worker) {
        LoopTrace trace;
        std::vector<LoopEvent> events;
        for (std::size_t i = begin; i < end; ++i) {
            BatchOutcome &o = out[i];
            if (plants[i].order() > MaxPlantOrder) {
                o.diverged = true;
                continue;
            }
            events.clear();
            o.diverged = !run(FlatPlant(plants[i]), config, trace, &events);
            o.metrics = computeStepMetrics(trace.t, trace.y, config.setpoint, metricsSpec);
            o.y = rangeOf(trace.y);
            o.u = rangeOf(trace.u);
            if (envelope && !o.diverged)
                widenEnvelope(partial[worker], trace.y, trace.u);
            for (const LoopEvent &e : events) {
                if (e.kind == LoopEvent::Kind::DacWrap)
                    o.dacWrapSamples += e.samples;
                else if (e.kind == LoopEvent::Kind::ActuatorSaturation || e.kind == LoopEvent::Kind::DacClamp)
                    o.saturationSamples += e.samples;
            }
        }
    };
    std::vector<std::thread> pool;
    const std::size_t chunk = (plants.size() + threads - 1) / threads;
    for (unsigned w = 1; w < threads; ++w) {
        const std::size_t begin = std::min(plants.size(), w * chunk);
        pool.emplace_back(work, begin, std::min(plants.size(), begin + chunk), w);
    }
    work(0, std::min(plants.size(), chunk), 0);
    for (auto &t : pool)
        t.join();
    if (envelope) {
        initEnvelope(*envelope, samples);
        envelope->t.resize(samples);
        for (std::size_t k = 0; k < samples; ++k)
            envelope->t[k] = static_cast<double>(k) * config.periodS();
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
