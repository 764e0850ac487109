// SPDX-License-Identifier: GPL-3.0-or-later
// One EENM-PID study: design, timer, sizing and the simulated digital loop, as the UI, CLI and report show it.
#include "core/eenm/eenm_study.h"

#include "core/eenm/firmware_format.h"

#include <QCoreApplication>

#include <cmath>

namespace rehab::eenm {

using namespace rehab::control;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

double asFirmwareReads(double v)
{
    return firmwareRoundTrip(v).value_or(v);
}

void addEventWarnings(const LoopResult &loop, std::vector<Diagnostic> &out)
{
    std::size_t wrapSamples = 0, clampSamples = 0, satSamples = 0, adcSamples = 0, limitSamples = 0;
    double firstWrap = -1.0, worstWrap = 0.0;
    for (const LoopEvent &e : loop.events) {
        switch (e.kind) {
        case LoopEvent::Kind::DacWrap:
            wrapSamples += e.samples;
            if (firstWrap < 0.0)
                firstWrap = e.startS;
            if (std::abs(e.worstValue) > std::abs(worstWrap))
                worstWrap = e.worstValue;
            break;
        case LoopEvent::Kind::DacClamp: clampSamples += e.samples; break;
        case LoopEvent::Kind::ActuatorSaturation: satSamples += e.samples; break;
        case LoopEvent::Kind::AdcWrap:
        case LoopEvent::Kind::AdcClamp: adcSamples += e.samples; break;
        case LoopEvent::Kind::OutputLimit: limitSamples += e.samples; break;
        }
    }
    if (wrapSamples > 0)
        out.push_back({QStringLiteral("dac-wrap"),
                       tr("DANGER: the controller asked for %1 V, outside the D/A range, and the firmware's code "
                          "wrapped around (first at t = %2 s, %3 samples in all): the stimulator output jumps to "
                          "the opposite end. Widen the D/A range, lower the gains, use the derivative on the "
                          "measurement, or ask for a longer settling time.")
                           .arg(worstWrap, 0, 'g', 4)
                           .arg(firstWrap, 0, 'g', 4)
                           .arg(wrapSamples)});
    if (clampSamples > 0)
        out.push_back({QStringLiteral("dac-clamp"),
                       tr("The controller output went beyond the D/A range for %1 samples and was held at its "
                          "limit; the response is slower than designed.")
                           .arg(clampSamples)});
    if (satSamples > 0)
        out.push_back({QStringLiteral("actuator-saturation"),
                       tr("The stimulator output was at its limit for %1 samples.").arg(satSamples)});
    if (limitSamples > 0)
        out.push_back({QStringLiteral("output-limit"),
                       tr("The controller held the stimulus at the clinical output limit for %1 samples; the force "
                          "rises more slowly than designed.")
                           .arg(limitSamples)});
    if (adcSamples > 0)
        out.push_back({QStringLiteral("adc-range"),
                       tr("The force signal left the A/D range for %1 samples; widen the A/D range.")
                           .arg(adcSamples)});
    if (loop.diverged)
        out.push_back({QStringLiteral("unstable"),
                       tr("The simulated loop is unstable: its output grew without bound. Do not use these "
                          "gains.")});
}
/// With the D/A not modelled but the law as the firmware runs it (derivative on the measurement), a command
/// beyond the D/A range would wrap on the stimulator: say so. (With the derivative on the error the kick at the
/// step is the design's idealisation, which the firmware does not have.)
void addUnmodelledDacWarning(const SimulationOptions &o, const LoopTrace &t, std::vector<Diagnostic> &out)
{
    const ConverterSpec &dac = o.dac;
    if (dac.enabled || t.u.empty() || o.derivative != DerivativeOn::Measurement)
        return;
    const double top = dac.lowV + static_cast<double>(dac.codeCount() - 1) * dac.lsbV();
    std::size_t worst = 0;
    double excess = 0.0;
    for (std::size_t k = 0; k < t.u.size(); ++k) {
        const double beyond = std::max(t.u[k] - top, dac.lowV - t.u[k]);
        if (beyond > excess) {
            excess = beyond;
            worst = k;
        }
    }
    if (excess <= 0.0)
        return;
    out.push_back({QStringLiteral("u-beyond-dac-range"),
                   tr("This simulation does not model the D/A, but the controller asks for %1 V at t = %2 s, beyond "
                      "the D/A range %3 .. %4 V: on the stimulator that output would wrap around. Simulate with the "
                      "firmware preset to see what the device would do, and soften the design or widen the D/A "
                      "range.")
                       .arg(t.u[worst], 0, 'g', 4)
                       .arg(t.t[worst], 0, 'g', 4)
                       .arg(dac.lowV)
                       .arg(dac.highV)});
}
} // namespace

ConverterSpec firmwareAdc()
{
    ConverterSpec c;
    c.enabled = true;
    c.bits = 10;
    c.lowV = -0.1;
    c.highV = 1.1;
    c.codeOffset = 0x55;
    c.rounding = Rounding::Floor;
    c.overflow = Overflow::Clamp; // the PIC's A/D saturates at its references
    return c;
}

ConverterSpec firmwareDac()
{
    ConverterSpec c;
    c.enabled = true;
    c.bits = 10;
    c.lowV = -0.1;
    c.highV = 0.1;
    c.codeOffset = 0x1FF;
    c.rounding = Rounding::TowardZero; // C's (signed int) cast
    c.overflow = Overflow::Wrap;       // only the low 10 bits reach the converter
    return c;
}

SimulationOptions idealSimulation()
{
    SimulationOptions o;
    o.adc = firmwareAdc();
    o.adc.enabled = false;
    o.dac = firmwareDac();
    o.dac.enabled = false;
    return o;
}

SimulationOptions firmwareSimulation()
{
    SimulationOptions o;
    o.derivative = DerivativeOn::Measurement;
    o.arithmetic = Arithmetic::Float32;
    o.adc = firmwareAdc();
    o.dac = firmwareDac();
    o.gainsAsFirmwareReadsThem = true;
    o.samplePeriodFromTimer = true;
    o.antiWindup = AntiWindup::None;
    o.limitOutsideController = true;
    return o;
}

LoopConfig loopConfigFor(const StudySpec &spec, const PidGains &gains, double timerPeriodS)
{
    const SimulationOptions &o = spec.simulation;
    LoopConfig c;
    c.samplingTimeS = spec.design.samplingTimeS;
    c.gains = gains;
    if (o.gainsAsFirmwareReadsThem) {
        c.samplingTimeS = asFirmwareReads(c.samplingTimeS);
        c.gains = {asFirmwareReads(gains.kp), asFirmwareReads(gains.ki), asFirmwareReads(gains.kd)};
    }
    c.plantPeriodS = o.samplePeriodFromTimer && timerPeriodS > 0.0 ? timerPeriodS : 0.0;
    c.durationS = o.durationS;
    c.setpoint = o.gainsAsFirmwareReadsThem ? asFirmwareReads(o.setpoint) : o.setpoint;
    c.derivative = o.derivative;
    c.arithmetic = o.arithmetic;
    c.adc = o.adc;
    c.dac = o.dac;
    if (o.outputLimitV) {
        if (o.limitOutsideController) {
            c.actuatorMaxV = *o.outputLimitV;
        } else {
            c.outputLimitMaxV = *o.outputLimitV;
            c.antiWindup = o.antiWindup;
        }
    }
    return c;
}

StudyResult runStudy(const StudySpec &spec)
{
    StudyResult r;
    r.design = designPid(spec.patient, spec.design);
    if (!r.design.design) {
        r.error = r.design.error;
        return r;
    }
    const PidDesign &d = *r.design.design;
    for (const Diagnostic &w : d.warnings)
        r.warnings.push_back(w);

    r.timer = picTimer0(spec.design.samplingTimeS, spec.clockMHz);
    if (!r.timer.config)
        r.warnings.push_back({QStringLiteral("timer-unreachable"), r.timer.error});
    else if (!r.timer.config->matchesRequest)
        r.warnings.push_back({QStringLiteral("timer-mismatch"), r.timer.config->warning});

    const double precision = spec.precisionFraction * std::abs(spec.simulation.setpoint);
    const double dcGain = d.plant.dcGain();
    r.adcSizing = adcBitsNeeded(spec.simulation.adc.lowV, spec.simulation.adc.highV, precision);
    r.dacSizing = dacBitsNeeded(spec.simulation.dac.lowV, spec.simulation.dac.highV, dcGain, precision);
    const PidGains gains = spec.simulation.gainsOverride.value_or(d.gains);
    r.wordLength = wordLengthNeeded(gains, spec.design.samplingTimeS, spec.simulation.setpoint / dcGain);
    if (!r.wordLength.fitsFloat32)
        r.warnings.push_back({QStringLiteral("word-length"),
                              tr("%1 = %2 needs %3 bits of mantissa, more than IEEE single precision has: the "
                                 "firmware will lose it to rounding.")
                                  .arg(r.wordLength.smallestName)
                                  .arg(r.wordLength.smallestValue, 0, 'g', 5)
                                  .arg(r.wordLength.mantissaBits)});
    if (spec.simulation.adc.enabled && spec.simulation.adc.bits < r.adcSizing.bits)
        r.warnings.push_back({QStringLiteral("adc-bits"),
                              tr("The A/D has %1 bits; %2 are needed for a precision of %3 % of the setpoint.")
                                  .arg(spec.simulation.adc.bits)
                                  .arg(r.adcSizing.bits)
                                  .arg(spec.precisionFraction * 100.0)});
    if (spec.simulation.dac.enabled && spec.simulation.dac.bits < r.dacSizing.bits)
        r.warnings.push_back({QStringLiteral("dac-bits"),
                              tr("The D/A has %1 bits; %2 are needed for a precision of %3 % of the setpoint.")
                                  .arg(spec.simulation.dac.bits)
                                  .arg(r.dacSizing.bits)
                                  .arg(spec.precisionFraction * 100.0)});

    const double timerPeriod = r.timer.config ? r.timer.config->actualTsS : 0.0;
    const LoopConfig cfg = loopConfigFor(spec, gains, timerPeriod);
    r.simulatedGains = cfg.gains;
    if (auto e = validateLoopConfig(cfg)) {
        r.error = *e;
        return r;
    }
    r.loop = simulateLoop(d.plant, cfg);
    if (!r.loop) {
        r.error = tr("The loop could not be simulated for this plant.");
        return r;
    }
    const LoopTrace &t = r.loop->trace;
    r.metrics = computeStepMetrics(t.t, t.y, cfg.setpoint, spec.simulation.metrics);
    r.yRange = rangeOf(t.y);
    r.uRange = rangeOf(t.u);
    r.uAppliedRange = rangeOf(t.uApplied);
    addEventWarnings(*r.loop, r.warnings);
    addUnmodelledDacWarning(spec.simulation, t, r.warnings);
    if (!r.loop->diverged && !r.metrics.settled)
        r.warnings.push_back({QStringLiteral("not-settled"),
                              tr("The response has not settled within the %1 s simulated; simulate longer or check "
                                 "the design.")
                                  .arg(spec.simulation.durationS)});
    return r;
}

} // namespace rehab::eenm
