// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl eenm robustness|fatigue`: one design over a family of patients, and a tiring muscle.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "study_options.h"

#include "core/eenm/robustness.h"
#include "core/io/csv.h"
#include "core/io/study_json.h"

#include <QJsonArray>

#include <cmath>

namespace rehab::cli {

using namespace rehab::eenm;

namespace {
/// "LO:HI" absolute, or "P%" around the nominal value.
ParameterRange rangeOption(const QCommandLineParser &p, const QString &name, double nominal, double defaultPct, const QString &unit)
{
    if (!p.isSet(name))
        return {nominal * (1 - defaultPct / 100), nominal * (1 + defaultPct / 100)};
    const QString v = p.value(name).trimmed();
    const QString example = QStringLiteral("%1:%2").arg(nominal * 0.8, 0, 'g', 3).arg(nominal * 1.2, 0, 'g', 3);
    if (v.endsWith(QLatin1Char('%'))) {
        bool ok = false;
        const double pct = v.chopped(1).toDouble(&ok);
        if (!ok || !(pct >= 0.0) || pct >= 100.0)
            throw UsageError(QStringLiteral("--%1: \"%2\" must be a percentage from 0 to below 100, e.g. 20%").arg(name, v));
        return {nominal * (1 - pct / 100), nominal * (1 + pct / 100)};
    }
    const QStringList parts = v.split(QLatin1Char(':'));
    bool ok1 = false, ok2 = false;
    const double lo = parts.size() == 2 ? parts[0].toDouble(&ok1) : 0.0;
    const double hi = parts.size() == 2 ? parts[1].toDouble(&ok2) : 0.0;
    if (!ok1 || !ok2 || !std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !(lo > 0.0))
        throw UsageError(QStringLiteral("--%1: \"%2\" must be LO:HI%3 with 0 < LO < HI, or P% around the patient's value, e.g. %4 or 20%")
                             .arg(name, v, unit.isEmpty() ? QString() : QStringLiteral(" in ") + unit, example));
    return {lo, hi};
}

/// "P%" or "P": a spread of 0 to below 100 percent.
double spreadOption(const QCommandLineParser &p, const QString &name)
{
    if (!p.isSet(name))
        return 0.0;
    const QString v = p.value(name).trimmed();
    bool ok = false;
    const double pct = (v.endsWith(QLatin1Char('%')) ? v.chopped(1) : v).toDouble(&ok);
    if (!ok || !(pct >= 0.0) || pct >= 100.0)
        throw UsageError(QStringLiteral("--%1: \"%2\" must be a percentage from 0 to below 100, e.g. 20%").arg(name, v));
    return pct;
}

QJsonObject distributionToJson(const Distribution &d)
{
    return {{QStringLiteral("min"), io::jsonNumber(d.min)},   {QStringLiteral("p5"), io::jsonNumber(d.p5)},
            {QStringLiteral("median"), io::jsonNumber(d.median)}, {QStringLiteral("mean"), io::jsonNumber(d.mean)},
            {QStringLiteral("p95"), io::jsonNumber(d.p95)},   {QStringLiteral("max"), io::jsonNumber(d.max)},
            {QStringLiteral("count"), static_cast<qint64>(d.count)}};
}

QJsonArray verdictToJson(const std::vector<Diagnostic> &v)
{
    QJsonArray a;
    for (const Diagnostic &d : v)
        a.append(QJsonObject{{QStringLiteral("code"), d.code}, {QStringLiteral("message"), d.message}});
    return a;
}
} // namespace

Options robustnessOptions()
{
    Options o = designOptions();
    o << simulationOptions();
    o << Options{
        opt("beta-range", "beta range: LO:HI, or P% around the patient's beta.", "range").unit("N.s, or %").def("20%").range("0 < LO < HI, or 0 <= P < 100"),
        opt("xi-range", "xi range: LO:HI, or P% around the patient's xi.", "range").unit("none, or %").def("20%").range("0 < LO < HI, or 0 <= P < 100"),
        opt("wn-range", "wn range: LO:HI, or P% around the patient's wn.", "range").unit("rad/s, or %").def("20%").range("0 < LO < HI, or 0 <= P < 100"),
        opt("samples", "Monte Carlo plants.", "N").unit("plants").def("200").range("1 to 100000"),
        opt("grid", "Grid of N points per parameter instead of Monte Carlo.", "N").unit("points").def("none (Monte Carlo)").range("1 to 46"),
        opt("seed", "Monte Carlo seed.", "seed").unit("none").def("1").range("0 to 2147483647"),
        opt("threshold-spread", "Spread of the patients' recruitment threshold around the nominal curve's (the patient "
                                "file's, or 4 uC); the controller linearizes with the nominal curve.", "P%").unit("%").def("0%").range("0 <= P < 100"),
        opt("saturation-spread", "Spread of the patients' recruitment saturation around the nominal curve's (16 uC).", "P%").unit("%").def("0%").range("0 <= P < 100"),
        opt("plateau-spread", "Spread of the patients' plateau force around the nominal curve's (3.05 N).", "P%").unit("%").def("0%").range("0 <= P < 100"),
    };
    return o;
}

int runRobustnessCommand(const QCommandLineParser &p)
{
    RobustnessSpec spec;
    spec.nominal = studySpecFromOptions(p, true);
    const Patient &n = spec.nominal.patient;
    spec.beta = rangeOption(p, QStringLiteral("beta-range"), n.beta, 20, QStringLiteral("N.s"));
    spec.xi = rangeOption(p, QStringLiteral("xi-range"), n.xi, 20, QString());
    spec.wn = rangeOption(p, QStringLiteral("wn-range"), n.wnRadS, 20, QStringLiteral("rad/s"));
    if (p.isSet(QStringLiteral("grid")) && p.isSet(QStringLiteral("samples")))
        throw UsageError(QStringLiteral("--grid and --samples exclude each other"));
    if (const auto g = optionalInt(p, QStringLiteral("grid"), 1, 46)) {
        spec.sampling = FamilySampling::Grid;
        spec.gridPoints = *g;
    }
    spec.samples = optionalInt(p, QStringLiteral("samples"), 1, 100000).value_or(200);
    spec.seed = static_cast<std::uint64_t>(optionalInt(p, QStringLiteral("seed"), 0, 2147483647).value_or(1));
    spec.recruitment.thresholdPct = spreadOption(p, QStringLiteral("threshold-spread"));
    spec.recruitment.saturationPct = spreadOption(p, QStringLiteral("saturation-spread"));
    spec.recruitment.plateauPct = spreadOption(p, QStringLiteral("plateau-spread"));
    runStudyOrThrow(spec.nominal); // the nominal design must be valid first
    const RobustnessResult r = runRobustness(spec);
    if (!r.ok())
        throw UsageError(r.error);
    noteAveragePatient(p);

    if (p.isSet(QStringLiteral("csv"))) {
        std::vector<double> beta, xi, wn, settling, overshoot, sse, peakU, meets, threshold, saturation, plateau, reaches;
        for (const FamilyMember &m : r.members) {
            threshold.push_back(m.recruitment.thresholdUc);
            saturation.push_back(m.recruitment.saturationUc);
            plateau.push_back(m.recruitment.maxForceN);
            reaches.push_back(m.reachesSetpoint ? 1.0 : 0.0);
            beta.push_back(m.patient.beta);
            xi.push_back(m.patient.xi);
            wn.push_back(m.patient.wnRadS);
            settling.push_back(m.outcome.metrics.settlingTimeS);
            overshoot.push_back(m.outcome.metrics.overshootPct);
            sse.push_back(m.outcome.metrics.steadyStateError);
            peakU.push_back(m.outcome.u.max);
            meets.push_back(m.meetsSpec ? 1.0 : 0.0);
        }
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("csv")),
                                      {"beta", "xi", "wn", "settlingTime", "overshootPct", "steadyStateError", "peakU", "meetsSpec",
                                       "thresholdUc", "saturationUc", "plateauN", "reachesSetpoint"},
                                      {&beta, &xi, &wn, &settling, &overshoot, &sse, &peakU, &meets, &threshold, &saturation,
                                       &plateau, &reaches}))
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    }
    QJsonObject o{{QStringLiteral("plants"), static_cast<qint64>(r.members.size())},
                  {QStringLiteral("shareMeetingSpec"), r.shareMeetingSpec},
                  {QStringLiteral("unstable"), static_cast<qint64>(r.unstable)},
                  {QStringLiteral("dacWrapPlants"), static_cast<qint64>(r.dacWrapPlants)},
                  {QStringLiteral("neverReachSetpoint"), static_cast<qint64>(r.neverReachSetpoint)},
                  {QStringLiteral("recruitmentSpread"),
                   QJsonObject{{QStringLiteral("thresholdPct"), r.recruitmentSpread.thresholdPct},
                               {QStringLiteral("saturationPct"), r.recruitmentSpread.saturationPct},
                               {QStringLiteral("plateauPct"), r.recruitmentSpread.plateauPct}}},
                  {QStringLiteral("nominalRecruitment"),
                   QJsonObject{{QStringLiteral("thresholdUc"), r.nominalRecruitment.thresholdUc},
                               {QStringLiteral("saturationUc"), r.nominalRecruitment.saturationUc},
                               {QStringLiteral("maxForceN"), r.nominalRecruitment.maxForceN}}},
                  {QStringLiteral("settlingTime"), distributionToJson(r.settlingTimeS)},
                  {QStringLiteral("overshootPct"), distributionToJson(r.overshootPct)},
                  {QStringLiteral("steadyStateError"), distributionToJson(r.steadyStateError)},
                  {QStringLiteral("peakOutput"), distributionToJson(r.peakOutputV)},
                  {QStringLiteral("gains"), QJsonObject{{QStringLiteral("Kp"), r.gains.kp}, {QStringLiteral("Ki"), r.gains.ki}, {QStringLiteral("Kd"), r.gains.kd}}},
                  {QStringLiteral("verdict"), verdictToJson(r.verdict)}};
    if (r.worst) {
        const FamilyMember &w = r.members[*r.worst];
        o.insert(QStringLiteral("worst"), QJsonObject{{QStringLiteral("patient"), io::patientToJsonObject(w.patient)},
                                                      {QStringLiteral("settlingTime"), io::jsonNumber(w.outcome.metrics.settlingTimeS)},
                                                      {QStringLiteral("overshootPct"), io::jsonNumber(w.outcome.metrics.overshootPct)},
                                                      {QStringLiteral("dacWrapSamples"), static_cast<qint64>(w.outcome.dacWrapSamples)},
                                                      {QStringLiteral("reachesSetpoint"), w.reachesSetpoint},
                                                      {QStringLiteral("recruitment"),
                                                       QJsonObject{{QStringLiteral("thresholdUc"), w.recruitment.thresholdUc},
                                                                   {QStringLiteral("saturationUc"), w.recruitment.saturationUc},
                                                                   {QStringLiteral("maxForceN"), w.recruitment.maxForceN}}}});
    }
    if (p.isSet(QStringLiteral("json"))) {
        printJson(o);
    } else {
        printLine(QStringLiteral("%1 plants, %2 % meet the specification; settling time median %3 s, worst %4 s")
                      .arg(r.members.size())
                      .arg(r.shareMeetingSpec * 100.0, 0, 'f', 1)
                      .arg(r.settlingTimeS.median, 0, 'g', 4)
                      .arg(r.settlingTimeS.max, 0, 'g', 4));
        for (const Diagnostic &d : r.verdict)
            printLine(d.message);
    }
    return ExitOk;
}

Options fatigueOptions()
{
    Options o = designOptions();
    o << simulationOptions();
    o << Options{
        opt("profile", "Fatigue profile: how beta falls.", "profile").unit("none").def("exponential").range("linear|exponential"),
        opt("final-fraction", "beta falls to this fraction of the patient's.", "fraction").unit("none").def("0.6").range("above 0, at most 1"),
        opt("fatigue-time", "Linear: time to reach the final fraction; exponential: its time constant.", "seconds").unit("s").def("60").range("above 0"),
        opt("steps", "Setpoint steps \"t:value,t:value\".", "list").unit("s:V").def("none (one step)").range("t >= 0, finite values"),
    };
    return o;
}

int runFatigueCommand(const QCommandLineParser &p)
{
    FatigueSpec f;
    f.nominal = studySpecFromOptions(p, true);
    f.durationS = p.isSet(QStringLiteral("duration")) ? f.nominal.simulation.durationS : 120.0;
    if (const auto prof = optionalChoice(p, QStringLiteral("profile"), {QStringLiteral("linear"), QStringLiteral("exponential")}))
        f.profile = *prof == QLatin1String("linear") ? FatigueProfile::Linear : FatigueProfile::Exponential;
    f.finalFraction = doubleOption(p, QStringLiteral("final-fraction"), 0.6);
    f.overTimeS = doubleOption(p, QStringLiteral("fatigue-time"), 60.0);
    if (p.isSet(QStringLiteral("steps"))) {
        for (const QString &item : p.value(QStringLiteral("steps")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const QStringList tv = item.split(QLatin1Char(':'));
            bool ok1 = false, ok2 = false;
            const double t = tv.size() == 2 ? tv[0].toDouble(&ok1) : 0.0;
            const double v = tv.size() == 2 ? tv[1].toDouble(&ok2) : 0.0;
            if (!ok1 || !ok2 || t < 0.0 || !std::isfinite(v))
                throw UsageError(QStringLiteral("--steps: \"%1\" must be time:value, e.g. 30:0.8").arg(item));
            f.setpointSteps.emplace_back(t, v);
        }
    }
    runStudyOrThrow(f.nominal);
    const FatigueResult r = runFatigue(f);
    if (!r.ok())
        throw UsageError(r.error);
    noteAveragePatient(p);
    if (p.isSet(QStringLiteral("csv"))) {
        const auto &t = r.loop.trace;
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("csv")), {"t", "r", "y", "u", "e", "betaFraction"},
                                      {&t.t, &t.r, &t.y, &t.u, &t.e, &r.betaFraction}))
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    }
    QJsonObject o{{QStringLiteral("holdsForce"), r.holdsForce},
                  {QStringLiteral("worstTrackingError"), r.worstTrackingError},
                  {QStringLiteral("worstTrackingTime"), r.worstTrackingTimeS},
                  {QStringLiteral("firstLimitTime"), r.firstLimitS ? QJsonValue(*r.firstLimitS) : QJsonValue(QJsonValue::Null)},
                  {QStringLiteral("finalOutput"), r.loop.trace.u.empty() ? QJsonValue() : QJsonValue(r.loop.trace.u.back())},
                  {QStringLiteral("verdict"), verdictToJson(r.verdict)}};
    if (p.isSet(QStringLiteral("json"))) {
        printJson(o);
    } else {
        for (const Diagnostic &d : r.verdict)
            printLine(d.message);
    }
    return r.holdsForce ? ExitOk : ExitFailure;
}

} // namespace rehab::cli
