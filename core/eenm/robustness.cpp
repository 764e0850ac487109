// SPDX-License-Identifier: GPL-3.0-or-later
// One design over a family of patients (grid or seeded Monte Carlo), and the fatigue scenario.
#include "core/eenm/robustness.h"

#include "core/control/discretize.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace rehab::eenm {

using namespace rehab::control;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

constexpr std::size_t MaxFamilySize = 100000;

std::optional<QString> checkRange(const char *name, const ParameterRange &r)
{
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo <= 0.0 || r.hi < r.lo)
        return tr("The %1 range must be positive with its upper end at or above its lower end (got %L2 .. %L3).")
            .arg(QLatin1String(name))
            .arg(r.lo)
            .arg(r.hi);
    return std::nullopt;
}

/// The nominal recruitment curve of a study: its patient file's, or the default one.
RecruitmentCurve nominalCurveOf(const StudySpec &s)
{
    return s.stimulation ? s.stimulation->recruitment : RecruitmentCurve{};
}

StimulatorSpec stimulatorOf(const StudySpec &s)
{
    return s.stimulation ? s.stimulation->stimulator : StimulatorSpec{};
}

/// +/- pct around v.
ParameterRange around(double v, double pct)
{
    return {v * (1 - pct / 100), v * (1 + pct / 100)};
}

struct Plant {
    Patient patient;
    RecruitmentCurve curve;
};

std::vector<Plant> family(const RobustnessSpec &s)
{
    std::vector<Plant> out;
    const Patient base = s.nominal.patient;
    const RecruitmentCurve nominalCurve = nominalCurveOf(s.nominal);
    const bool spread = s.recruitment.any();
    const ParameterRange threshold = around(nominalCurve.thresholdUc, s.recruitment.thresholdPct);
    const ParameterRange saturation = around(nominalCurve.saturationUc, s.recruitment.saturationPct);
    const ParameterRange plateau = around(nominalCurve.maxForceN, s.recruitment.plateauPct);
    const auto make = [&](double b, double x, double w, double t, double sat, double f) {
        Patient p = base;
        p.beta = b;
        p.xi = x;
        p.wnRadS = w;
        // the symbols and the decimal separator of the user's language (%L: QLocale's default)
        p.name = QStringLiteral("β %L1 N·s, ξ %L2, ωn %L3 rad/s").arg(b, 0, 'g', 4).arg(x, 0, 'g', 3).arg(w, 0, 'g', 4);
        RecruitmentCurve c = nominalCurve;
        if (spread) {
            c.thresholdUc = t;
            c.saturationUc = sat;
            c.maxForceN = f;
            p.name += QStringLiteral(", %1 %L2 µC, %3 %L4 µC, %5 %L6 N")
                          .arg(tr("threshold"))
                          .arg(t, 0, 'g', 3)
                          .arg(tr("saturation"))
                          .arg(sat, 0, 'g', 3)
                          .arg(tr("plateau"))
                          .arg(f, 0, 'g', 3);
        }
        out.push_back({p, c});
    };
    // the recruitment axes with a spread come after the muscle's (the others hold the nominal curve's value)
    std::vector<ParameterRange> curveAxes;
    std::vector<int> curveAxis; // 0 threshold, 1 saturation, 2 plateau
    for (const auto &[axis, range, pct] : {std::tuple{0, threshold, s.recruitment.thresholdPct},
                                           std::tuple{1, saturation, s.recruitment.saturationPct},
                                           std::tuple{2, plateau, s.recruitment.plateauPct}})
        if (pct > 0.0) {
            curveAxes.push_back(range);
            curveAxis.push_back(axis);
        }
    const auto makeWith = [&](double b, double x, double w, const double *curve) {
        double v[3] = {nominalCurve.thresholdUc, nominalCurve.saturationUc, nominalCurve.maxForceN};
        for (std::size_t k = 0; k < curveAxis.size(); ++k)
            v[curveAxis[k]] = curve[k];
        make(b, x, w, v[0], v[1], v[2]);
    };
    if (s.sampling == FamilySampling::Grid) { // every combination, the curve's axes turning fastest
        std::vector<ParameterRange> ranges{s.beta, s.xi, s.wn};
        ranges.insert(ranges.end(), curveAxes.begin(), curveAxes.end());
        for (const std::vector<double> &v : sampleParameterFamily(ranges, s.sampling, s.gridPoints, s.samples, s.seed))
            makeWith(v[0], v[1], v[2], v.data() + 3);
    } else { // the curves from a stream of their own: the muscle parameters stay those drawn without a spread
        const auto muscles = sampleParameterFamily({s.beta, s.xi, s.wn}, s.sampling, s.gridPoints, s.samples, s.seed);
        const auto curves = curveAxes.empty()
                                ? std::vector<std::vector<double>>(muscles.size())
                                : sampleParameterFamily(curveAxes, s.sampling, s.gridPoints, s.samples,
                                                        s.seed ^ 0x9E3779B97F4A7C15ull);
        for (std::size_t i = 0; i < muscles.size(); ++i)
            makeWith(muscles[i][0], muscles[i][1], muscles[i][2], curves[i].data());
    }
    return out;
}

std::size_t axisPoints(const RobustnessSpec &s)
{
    const std::size_t n = static_cast<std::size_t>(std::max(1, s.gridPoints));
    std::size_t size = n * n * n;
    for (double pct : {s.recruitment.thresholdPct, s.recruitment.saturationPct, s.recruitment.plateauPct})
        if (pct > 0.0)
            size = size > MaxFamilySize ? size : size * n;
    return size;
}
} // namespace

std::optional<control::PlantInputMap> recruitmentMismatchMap(const RecruitmentCurve &nominal,
                                                             const RecruitmentCurve &patient,
                                                             const StimulatorSpec &stimulator, double nominalBeta,
                                                             QString *error)
{
    const auto fail = [error](const QString &why) -> std::optional<control::PlantInputMap> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (auto e = validateRecruitment(nominal))
        return fail(*e);
    if (auto e = validateRecruitment(patient))
        return fail(tr("A patient's recruitment curve of the family is invalid (%1): narrow the curve's spreads.").arg(*e));
    if (nominal.shape != RecruitmentCurve::Shape::PiecewiseLinear || patient.shape != RecruitmentCurve::Shape::PiecewiseLinear)
        return fail(tr("The recruitment curve's spread is modelled for the piecewise-linear curve only; set the "
                       "curve's shape to piecewise linear, or its spreads to 0 %."));
    if (!(nominalBeta > 0.0) || !std::isfinite(nominalBeta))
        return fail(tr("The nominal patient's beta must be above 0."));
    const double full = nominal.maxForceN / nominalBeta; // the command of full activation
    control::PlantInputMap m;
    m.inputMaxV = full;
    if (stimulator.modulation == Modulation::Frequency) {
        const double q = stimulator.currentMa * stimulator.pulseWidthUs * 1e-3;
        const double a0 = nominal.activation(q);
        if (!(a0 > 0.0))
            return fail(tr("In frequency modulation the fixed pulse must be above the nominal recruitment threshold."));
        m.gain = (patient.maxForceN * patient.activation(q)) / (nominal.maxForceN * a0);
        m.outputMaxV = m.gain * full;
        return m;
    }
    const double nominalSpan = nominal.saturationUc - nominal.thresholdUc;
    m.gain = (patient.maxForceN / nominal.maxForceN) * (nominalSpan / (patient.saturationUc - patient.thresholdUc));
    m.offsetV = full * ((patient.thresholdUc - nominal.thresholdUc) / nominalSpan);
    m.outputMaxV = full * (patient.maxForceN / nominal.maxForceN);
    return m;
}

Distribution distributionOf(std::vector<double> v)
{
    Distribution d;
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    d.count = v.size();
    if (v.empty())
        return d;
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
        const double pos = q * static_cast<double>(v.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(pos));
        const std::size_t j = std::min(i + 1, v.size() - 1);
        return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
    };
    d.min = v.front();
    d.max = v.back();
    d.p5 = at(0.05);
    d.median = at(0.5);
    d.p95 = at(0.95);
    d.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    return d;
}

RobustnessSpec robustnessAroundNominal(const StudySpec &nominal, double betaPct, double xiPct, double wnPct)
{
    RobustnessSpec s;
    s.nominal = nominal;
    const Patient &p = nominal.patient;
    s.beta = {p.beta * (1 - betaPct / 100), p.beta * (1 + betaPct / 100)};
    s.xi = {p.xi * (1 - xiPct / 100), p.xi * (1 + xiPct / 100)};
    s.wn = {p.wnRadS * (1 - wnPct / 100), p.wnRadS * (1 + wnPct / 100)};
    return s;
}

RobustnessResult runRobustness(const RobustnessSpec &spec, const std::atomic<bool> *cancel)
{
    RobustnessResult r;
    for (const auto &[name, range] : {std::pair{"beta", spec.beta}, std::pair{"xi", spec.xi}, std::pair{"wn", spec.wn}})
        if (auto e = checkRange(name, range)) {
            r.error = *e;
            return r;
        }
    for (double pct : {spec.recruitment.thresholdPct, spec.recruitment.saturationPct, spec.recruitment.plateauPct})
        if (!(pct >= 0.0) || !(pct < 100.0)) {
            r.error = tr("The recruitment curve's spreads must be from 0 to below 100 % (got %L1 %).").arg(pct);
            return r;
        }
    const std::size_t size = spec.sampling == FamilySampling::Grid ? axisPoints(spec)
                                                                   : static_cast<std::size_t>(std::max(0, spec.samples));
    if (size == 0 || size > MaxFamilySize) {
        r.error = tr("The family must have between 1 and %1 plants (asked for %2).").arg(MaxFamilySize).arg(size);
        return r;
    }
    const StudyResult nominal = runStudy(spec.nominal);
    if (!nominal.ok()) {
        r.error = nominal.error;
        return r;
    }
    r.gains = spec.nominal.simulation.gainsOverride.value_or(nominal.design.design->gains);
    const double timerPeriod = nominal.timer.config ? nominal.timer.config->actualTsS : 0.0;
    const LoopConfig cfg = loopConfigFor(spec.nominal, r.gains, timerPeriod);

    r.recruitmentSpread = spec.recruitment;
    r.nominalRecruitment = nominalCurveOf(spec.nominal);
    const bool spread = spec.recruitment.any();
    const std::vector<Plant> members = family(spec);
    std::vector<StateSpace> plants;
    std::vector<PlantInputMap> maps;
    plants.reserve(members.size());
    for (const auto &[p, curve] : members) {
        if (spread) {
            QString why;
            const auto map = recruitmentMismatchMap(r.nominalRecruitment, curve, stimulatorOf(spec.nominal),
                                                    spec.nominal.patient.beta, &why);
            if (!map) {
                r = RobustnessResult{};
                r.error = why;
                return r;
            }
            maps.push_back(*map);
        }
        if (auto e = validatePatient(p)) {
            r.error = tr("A plant of the family is invalid: %1").arg(*e);
            return r;
        }
        const auto plant = loopPlant(plantTransferFunction(p), cfg);
        if (!plant) {
            r.error = tr("A plant of the family cannot be run with this computation delay.");
            return r;
        }
        plants.push_back(*plant);
    }
    std::vector<BatchOutcome> outcomes;
    const auto cancelled = [&] {
        if (!cancel || !cancel->load(std::memory_order_relaxed))
            return false;
        r = RobustnessResult{};
        r.error = tr("Cancelled.");
        return true;
    };
    if (!cancel) {
        outcomes = simulateBatch(plants, maps, cfg, spec.nominal.simulation.metrics, spec.threads, &r.envelope);
    } else { // chunk after chunk, the envelope widened by each (min and max: the same numbers as in one batch)
        outcomes.reserve(plants.size());
        for (std::size_t begin = 0; begin < plants.size(); begin += CancelChunk) {
            if (cancelled())
                return r;
            const std::vector<StateSpace> part(plants.begin() + std::ptrdiff_t(begin),
                                               plants.begin() + std::ptrdiff_t(std::min(plants.size(), begin + CancelChunk)));
            const std::size_t stop = std::min(plants.size(), begin + CancelChunk);
            const std::vector<PlantInputMap> partMaps =
                maps.empty() ? std::vector<PlantInputMap>{}
                             : std::vector<PlantInputMap>(maps.begin() + std::ptrdiff_t(begin),
                                                          maps.begin() + std::ptrdiff_t(stop));
            LoopEnvelope e;
            const auto o = simulateBatch(part, partMaps, cfg, spec.nominal.simulation.metrics, spec.threads, &e);
            outcomes.insert(outcomes.end(), o.begin(), o.end());
            if (begin == 0) {
                r.envelope = std::move(e);
                continue;
            }
            for (std::size_t k = 0; k < r.envelope.t.size() && k < e.t.size(); ++k) {
                r.envelope.yMin[k] = std::min(r.envelope.yMin[k], e.yMin[k]);
                r.envelope.yMax[k] = std::max(r.envelope.yMax[k], e.yMax[k]);
                r.envelope.uMin[k] = std::min(r.envelope.uMin[k], e.uMin[k]);
                r.envelope.uMax[k] = std::max(r.envelope.uMax[k], e.uMax[k]);
            }
        }
        if (cancelled())
            return r;
    }

    const double te = spec.nominal.design.settlingTimeS;
    const double setpoint = cfg.setpoint;
    std::vector<double> settling, overshoot, sse, peakU;
    std::size_t meeting = 0;
    const auto badness = [](const FamilyMember &m) {
        const BatchOutcome &o = m.outcome;
        const double s = o.metrics.settled ? o.metrics.settlingTimeS : 1e9;
        return (o.diverged || !o.metrics.settled ? 2e12 : 0.0) + (o.dacWrapSamples > 0 ? 1e12 : 0.0) + s;
    };
    const double band = spec.nominal.simulation.metrics.settlingBand * std::abs(setpoint);
    for (std::size_t i = 0; i < members.size(); ++i) {
        FamilyMember m{members[i].patient, members[i].curve,
                       spread ? std::optional<PlantInputMap>(maps[i]) : std::nullopt, outcomes[i], false, true};
        const StepMetrics &mt = m.outcome.metrics;
        const bool unstable = m.outcome.diverged || !mt.settled;
        if (unstable)
            ++r.unstable;
        // came within the band at some sample: its range reaches the band's near edge
        m.reachesSetpoint = m.outcome.diverged
                            || (setpoint >= 0.0 ? m.outcome.y.max >= setpoint - band : m.outcome.y.min <= setpoint + band);
        if (!m.reachesSetpoint)
            ++r.neverReachSetpoint;
        if (m.outcome.dacWrapSamples > 0)
            ++r.dacWrapPlants;
        m.meetsSpec = !unstable && m.outcome.dacWrapSamples == 0
                      && mt.settlingTimeS <= te * (1.0 + spec.acceptance.settlingTolerance)
                      && mt.overshootPct <= spec.acceptance.maxOvershootPct
                      && std::abs(mt.steadyStateError) <= spec.acceptance.maxSteadyStateErrorFraction * std::abs(setpoint);
        meeting += m.meetsSpec ? 1 : 0;
        settling.push_back(mt.settlingTimeS);
        overshoot.push_back(mt.overshootPct);
        sse.push_back(mt.steadyStateError);
        peakU.push_back(std::max(std::abs(m.outcome.u.max), std::abs(m.outcome.u.min)));
        if (!r.worst || badness(m) > badness(r.members[*r.worst]))
            r.worst = r.members.size();
        r.members.push_back(std::move(m));
    }
    r.settlingTimeS = distributionOf(settling);
    r.overshootPct = distributionOf(overshoot);
    r.steadyStateError = distributionOf(sse);
    r.peakOutputV = distributionOf(peakU);
    const std::size_t total = members.size();
    r.shareMeetingSpec = static_cast<double>(meeting) / static_cast<double>(total);

    const QString worstName = r.worst ? r.members[*r.worst].patient.name : QString();
    if (r.unstable > 0)
        r.verdict.push_back({QStringLiteral("family-unstable"),
                             tr("DANGER: %1 of %2 patients in this range do not settle or are unstable with these "
                                "gains (worst: %3). Do not use this design on a patient whose parameters are "
                                "uncertain in this range; ask for a longer settling time.")
                                 .arg(r.unstable)
                                 .arg(total)
                                 .arg(worstName)});
    if (r.neverReachSetpoint > 0)
        r.verdict.push_back(
            {QStringLiteral("family-never-reaches"),
             spread ? tr("DANGER: %1 of %2 patients never come within %L3 % of the setpoint in the %L4 s run: force is "
                         "lost where the patient's recruitment threshold lies above the curve the controller "
                         "linearizes with (a residual deadband the integrator must cross), or at the patient's "
                         "plateau. Identify this patient's recruitment curve before stimulating.")
                          .arg(r.neverReachSetpoint)
                          .arg(total)
                          .arg(spec.nominal.simulation.metrics.settlingBand * 100.0)
                          .arg(cfg.durationS)
                    : tr("DANGER: %1 of %2 patients never come within %L3 % of the setpoint in the %L4 s run.")
                          .arg(r.neverReachSetpoint)
                          .arg(total)
                          .arg(spec.nominal.simulation.metrics.settlingBand * 100.0)
                          .arg(cfg.durationS)});
    if (r.dacWrapPlants > 0)
        r.verdict.push_back({QStringLiteral("family-dac-wrap"),
                             tr("DANGER: for %1 of %2 patients the stimulator output wraps around (D/A out of range). "
                                "Widen the D/A range or soften the design.")
                                 .arg(r.dacWrapPlants)
                                 .arg(total)});
    r.verdict.push_back({QStringLiteral("family-share"),
                         tr("%L1 % of the %2 patients meet the specification (settling within %L3 s, overshoot at most "
                            "%L4 %, steady-state error at most %L5 % of the setpoint). Slowest settling: %L6 s (%7).")
                             .arg(r.shareMeetingSpec * 100.0, 0, 'f', 1)
                             .arg(total)
                             .arg(te * (1.0 + spec.acceptance.settlingTolerance), 0, 'g', 4)
                             .arg(spec.acceptance.maxOvershootPct)
                             .arg(spec.acceptance.maxSteadyStateErrorFraction * 100.0)
                             .arg(r.settlingTimeS.max, 0, 'g', 4)
                             .arg(worstName)});
    return r;
}

std::optional<LoopResult> memberLoop(const RobustnessSpec &spec, const RobustnessResult &result, std::size_t index)
{
    if (index >= result.members.size())
        return std::nullopt;
    const StudyResult nominal = runStudy(spec.nominal);
    if (!nominal.ok())
        return std::nullopt;
    LoopConfig cfg = loopConfigFor(spec.nominal, result.gains, nominal.timer.config ? nominal.timer.config->actualTsS : 0.0);
    cfg.plantInputMap = result.members[index].inputMap;
    const auto plant = loopPlant(plantTransferFunction(result.members[index].patient), cfg);
    if (!plant)
        return std::nullopt;
    return simulateLoop(*plant, cfg);
}

FatigueResult runFatigue(const FatigueSpec &spec)
{
    FatigueResult r;
    if (!(spec.finalFraction > 0.0 && spec.finalFraction <= 1.0) || !(spec.overTimeS > 0.0) || !(spec.durationS > 0.0)) {
        r.error = tr("Fatigue: the final fraction must be in (0, 1], and the fatigue time and duration positive.");
        return r;
    }
    const StudyResult nominal = runStudy(spec.nominal);
    if (!nominal.ok()) {
        r.error = nominal.error;
        return r;
    }
    const PidGains gains = spec.nominal.simulation.gainsOverride.value_or(nominal.design.design->gains);
    const double timerPeriod = nominal.timer.config ? nominal.timer.config->actualTsS : 0.0;
    StudySpec s = spec.nominal;
    s.simulation.durationS = spec.durationS;
    LoopConfig cfg = loopConfigFor(s, gains, timerPeriod);
    const std::size_t n = cfg.sampleCount();
    r.betaFraction.resize(n);
    cfg.plantInputGain.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * cfg.periodS();
        const double f = spec.profile == FatigueProfile::Linear
                             ? 1.0 - (1.0 - spec.finalFraction) * std::min(1.0, t / spec.overTimeS)
                             : spec.finalFraction + (1.0 - spec.finalFraction) * std::exp(-t / spec.overTimeS);
        r.betaFraction[k] = f;
        cfg.plantInputGain[k] = f;
    }
    if (!spec.setpointSteps.empty()) {
        cfg.setpointProfile.assign(n, cfg.setpoint);
        for (const auto &[at, value] : spec.setpointSteps)
            for (std::size_t k = static_cast<std::size_t>(std::max(0.0, std::ceil(at / cfg.periodS() - 1e-9))); k < n; ++k)
                cfg.setpointProfile[k] = value;
    }
    const auto plant = loopPlant(plantTransferFunction(s.patient), cfg);
    if (!plant) {
        r.error = tr("The patient's plant cannot be run with this computation delay.");
        return r;
    }
    r.loop = simulateLoop(*plant, cfg);
    const LoopTrace &t = r.loop.trace;
    const double settleAfter = spec.nominal.design.settlingTimeS;
    for (std::size_t k = 0; k < t.t.size(); ++k) {
        if (t.t[k] < settleAfter)
            continue;
        // Skip the settling after each setpoint step as well.
        bool nearStep = false;
        for (const auto &step : spec.setpointSteps)
            nearStep = nearStep || (t.t[k] >= step.first && t.t[k] < step.first + settleAfter);
        if (nearStep)
            continue;
        const double err = std::abs(t.r[k] - t.y[k]);
        if (err > r.worstTrackingError) {
            r.worstTrackingError = err;
            r.worstTrackingTimeS = t.t[k];
        }
    }
    for (const LoopEvent &e : r.loop.events) {
        if (!r.firstLimitS || e.startS < *r.firstLimitS)
            r.firstLimitS = e.startS;
    }
    const double band = spec.nominal.simulation.metrics.settlingBand * std::abs(cfg.setpoint);
    r.holdsForce = !r.loop.diverged && r.worstTrackingError <= band;
    if (r.holdsForce)
        r.verdict.push_back({QStringLiteral("fatigue-holds"),
                             tr("The integral action keeps up: as the muscle's gain falls to %L1 % the force stays "
                                "within %L2 V of the setpoint (worst %L3 V at t = %L4 s).")
                                 .arg(spec.finalFraction * 100.0)
                                 .arg(band, 0, 'g', 3)
                                 .arg(r.worstTrackingError, 0, 'g', 3)
                                 .arg(r.worstTrackingTimeS, 0, 'g', 4)});
    else
        r.verdict.push_back({QStringLiteral("fatigue-lags"),
                             tr("The force drops behind the setpoint as the muscle tires: worst error %L1 V at t = %L2 s, "
                                "beyond the %L3 V band. Consider a faster design, or shorter sessions.")
                                 .arg(r.worstTrackingError, 0, 'g', 3)
                                 .arg(r.worstTrackingTimeS, 0, 'g', 4)
                                 .arg(band, 0, 'g', 3)});
    if (r.firstLimitS)
        r.verdict.push_back({QStringLiteral("fatigue-limit"),
                             tr("The stimulus reaches its limit (or the D/A range) at t = %L1 s: from then on the "
                                "controller cannot compensate further fatigue.")
                                 .arg(*r.firstLimitS, 0, 'g', 4)});
    return r;
}

} // namespace rehab::eenm
