// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl eenm stimulation|recruitment`: pulses on the skin, the safety envelope, the patient's recruitment curve.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "study_options.h"

#include "core/eenm/pulse_simulation.h"
#include "core/eenm/recruitment_identification.h"
#include "core/io/csv.h"
#include "core/io/study_json.h"

#include <QJsonArray>

#include <cmath>

namespace rehab::cli {

using namespace rehab::eenm;

namespace {
QString num(double v)
{
    return std::isfinite(v) ? QString::number(v, 'g', 5) : QStringLiteral("-");
}

/// A value option that must be above 0.
double positive(const QCommandLineParser &p, const char *name, double fallback)
{
    const QString n = QString::fromLatin1(name);
    const double v = doubleOption(p, n, fallback);
    if (!(v > 0.0))
        throw UsageError(QStringLiteral("--%1: \"%2\" must be above 0").arg(n, p.value(n)));
    return v;
}

void range(const QCommandLineParser &p, const char *name, const char *unit, const char *example, double &lo, double &hi)
{
    if (auto r = optionalRange(p, QString::fromLatin1(name), QString::fromLatin1(unit), QString::fromLatin1(example))) {
        lo = r->first;
        hi = r->second;
    }
}

QJsonObject marginJson(const LimitMargin &m)
{
    return {{QStringLiteral("limit"), m.key},       {QStringLiteral("unit"), m.unit},
            {QStringLiteral("value"), m.value},     {QStringLiteral("max"), m.limit},
            {QStringLiteral("margin"), m.margin},   {QStringLiteral("marginPct"), m.marginPct},
            {QStringLiteral("exceeded"), m.exceeded()}};
}

QJsonObject envelopeJson(const EnvelopeCheck &c, const SafetyEnvelope &e)
{
    QJsonArray margins, violations;
    for (const LimitMargin &m : c.margins)
        margins.append(marginJson(m));
    for (const QString &v : c.violations())
        violations.append(v);
    return {{QStringLiteral("verdict"), c.within() ? QStringLiteral("within") : QStringLiteral("refused")},
            {QStringLiteral("violations"), violations},
            {QStringLiteral("margins"), margins},
            {QStringLiteral("electrodeAreaCm2"), e.electrodeAreaCm2},
            {QStringLiteral("loadOhm"), e.loadOhm},
            {QStringLiteral("slew"), QJsonObject{{QStringLiteral("pulseWidthUsPerPulse"), e.maxPulseWidthStepUs},
                                                 {QStringLiteral("currentMaPerPulse"), e.maxCurrentStepMa},
                                                 {QStringLiteral("frequencyHzPerPulse"), e.maxFrequencyStepHz}}}};
}

QJsonObject runJson(const PulseSimulationResult &r, bool linearized)
{
    QJsonArray refused;
    for (const LimitMargin &m : r.refusedPulse.exceeded)
        refused.append(marginJson(m));
    double worst = std::numeric_limits<double>::quiet_NaN();
    for (const LimitMargin &m : r.worstPulse.margins)
        worst = std::isnan(worst) ? m.marginPct : std::min(worst, m.marginPct);
    return {{QStringLiteral("linearized"), linearized},
            {QStringLiteral("samples"), static_cast<qint64>(r.loop.t.size())},
            {QStringLiteral("pulses"), static_cast<qint64>(r.pulses.t.size())},
            {QStringLiteral("settled"), r.metrics.settled},
            {QStringLiteral("settlingTime"), io::jsonNumber(r.metrics.settlingTimeS)},
            {QStringLiteral("overshootPct"), io::jsonNumber(r.metrics.overshootPct)},
            {QStringLiteral("firstForceS"), io::jsonNumber(r.firstForceS)},
            {QStringLiteral("meanForceLastSecond"), io::jsonNumber(r.meanForceLastSecondN)},
            {QStringLiteral("forceRipple"), io::jsonNumber(r.forceRippleN)},
            {QStringLiteral("slewLimitedPulses"), static_cast<qint64>(r.slewLimitedPulses)},
            {QStringLiteral("saturatedSamples"), static_cast<qint64>(r.saturatedSamples)},
            {QStringLiteral("smallestMarginPct"), io::jsonNumber(worst)},
            {QStringLiteral("refusedAt"), r.refusedAtS ? QJsonValue(*r.refusedAtS) : QJsonValue(QJsonValue::Null)},
            {QStringLiteral("refusedLimits"), refused},
            {QStringLiteral("stoppedAt"), r.stoppedAtS ? QJsonValue(*r.stoppedAtS) : QJsonValue(QJsonValue::Null)}};
}

void printRun(const char *what, const PulseSimulationResult &r)
{
    printLine(QStringLiteral("%1: %2 pulses, settling time %3, first force at %4 s, mean force over the last second %5 N "
                             "(ripple %6 N), %7 slew-limited pulses")
                  .arg(QString::fromLatin1(what))
                  .arg(r.pulses.t.size())
                  .arg(r.metrics.settled ? num(r.metrics.settlingTimeS) + QStringLiteral(" s") : QStringLiteral("not settled"))
                  .arg(num(r.firstForceS), num(r.meanForceLastSecondN), num(r.forceRippleN))
                  .arg(r.slewLimitedPulses));
    if (r.refusedAtS)
        printLine(QStringLiteral("  REFUSED at %1 s: %2").arg(num(*r.refusedAtS), r.refusedPulse.violations().join(QStringLiteral("; "))));
}
} // namespace

Options stimulationOptions()
{
    Options o = designOptions();
    for (const Option &s : simulationOptions())
        if (s.name == QLatin1String("kp") || s.name == QLatin1String("ki") || s.name == QLatin1String("kd") ||
            s.name == QLatin1String("duration") || s.name == QLatin1String("setpoint"))
            o.push_back(s);
    o << Options{
        opt("modulation", "What the D/A voltage sets: the pulse width, the current (amplitude) or the pulse rate.", "law", "pw")
            .unit("none").range("pw|amplitude|frequency"),
        opt("input-range-v", "The D/A voltages that map onto the modulated parameter's minimum and maximum.", "LO:HI", "0:0.1").unit("V").range("LO < HI"),
        opt("pw-us", "Fixed pulse width per phase (when not modulated).", "us", "300").unit("us").range("within --pw-range-us"),
        opt("pw-range-us", "The stimulator's pulse width range.", "LO:HI", "20:500").unit("us").range("0 < LO < HI"),
        opt("current-ma", "Fixed current (when not modulated).", "mA", "40").unit("mA").range("within --current-range-ma"),
        opt("current-range-ma", "The stimulator's current range.", "LO:HI", "1:130").unit("mA").range("0 < LO < HI"),
        opt("frequency-hz", "Fixed stimulation frequency (when not modulated); the muscle model's nominal rate.", "Hz", "40").unit("Hz").range("within --frequency-range-hz"),
        opt("frequency-range-hz", "The stimulator's frequency range.", "LO:HI", "10:100").unit("Hz").range("0 < LO < HI"),
        flag("monophasic", "Monophasic pulses (default: biphasic, charge-balanced)."),
        opt("gap-us", "Interphase gap of a biphasic pulse.", "us", "100").unit("us").range("0 or more"),
        opt("curve", "Recruitment curve shape.", "shape", "linear").unit("none").range("linear|sigmoid"),
        opt("threshold-us", "Recruitment threshold: no force below this pulse width (at --recruitment-current-ma).", "us", "100").unit("us").range("0 or more"),
        opt("saturation-us", "Recruitment saturation: the plateau above this pulse width.", "us", "400").unit("us").range("above --threshold-us"),
        opt("recruitment-current-ma", "The current at which --threshold-us and --saturation-us were measured.", "mA").unit("mA").def("--current-ma").range("above 0"),
        opt("max-force", "Plateau force of the recruitment curve.", "N", "3.05").unit("N").range("above 0"),
        flag("no-linearize", "Drive the stimulator with the PID's output directly (no inverse of the recruitment curve)."),
        opt("stop-at-s", "Press the stop at this time (never rate-limited).", "s").unit("s").def("none").range("0 or more"),
        opt("max-pw-us", "Envelope: largest pulse width.", "us", "500").unit("us").range("above 0"),
        opt("max-current-ma", "Envelope: largest current.", "mA", "130").unit("mA").range("above 0"),
        opt("max-frequency-hz", "Envelope: largest frequency.", "Hz", "100").unit("Hz").range("above 0"),
        opt("max-charge-uc", "Envelope: largest charge per phase Q = I PW.", "uC", "65").unit("uC").range("above 0"),
        opt("electrode-cm2", "Electrode area, for the charge density.", "cm2", "25").unit("cm2").range("above 0"),
        opt("max-density-uc-cm2", "Envelope: largest charge density per phase.", "uC/cm2", "2.6").unit("uC/cm2").range("above 0"),
        opt("max-energy-mj", "Envelope: largest energy per pulse into --load-ohm (IEC 60601-2-10: 300 mJ into 500 ohm).", "mJ", "300").unit("mJ").range("above 0, at most 300 (IEC 60601-2-10)"),
        opt("load-ohm", "The load the energy is computed into.", "ohm", "500").unit("ohm").range("above 0"),
        opt("slew-pw-us", "Envelope: largest pulse width change per pulse.", "us", "50").unit("us").range("above 0"),
        opt("slew-current-ma", "Envelope: largest current change per pulse.", "mA", "10").unit("mA").range("above 0"),
        opt("slew-frequency-hz", "Envelope: largest frequency change per pulse.", "Hz", "10").unit("Hz").range("above 0"),
        flag("json", "Print JSON instead of text."),
    };
    return o;
}

int runStimulationCommand(const QCommandLineParser &p)
{
    PulseSimulationSpec spec;
    const StudySpec study = studySpecFromOptions(p, false);
    spec.patient = study.patient;
    spec.samplingTimeS = study.design.samplingTimeS;
    StimulatorSpec &st = spec.stimulator;
    const QString law = optionalChoice(p, QStringLiteral("modulation"), {QStringLiteral("pw"), QStringLiteral("amplitude"), QStringLiteral("frequency")})
                            .value_or(QStringLiteral("pw"));
    st.modulation = *modulationFromKey(law);
    range(p, "input-range-v", "V", "0:0.1", st.inputMinV, st.inputMaxV);
    range(p, "pw-range-us", "us", "20:500", st.pulseWidthMinUs, st.pulseWidthMaxUs);
    range(p, "current-range-ma", "mA", "1:130", st.currentMinMa, st.currentMaxMa);
    range(p, "frequency-range-hz", "Hz", "10:100", st.frequencyMinHz, st.frequencyMaxHz);
    st.pulseWidthUs = positive(p, "pw-us", st.pulseWidthUs);
    st.currentMa = positive(p, "current-ma", st.currentMa);
    st.frequencyHz = positive(p, "frequency-hz", st.frequencyHz);
    st.biphasic = !p.isSet(QStringLiteral("monophasic"));
    st.interphaseGapUs = doubleOption(p, QStringLiteral("gap-us"), st.interphaseGapUs);
    if (auto e = validateStimulator(st))
        throw UsageError(*e);

    RecruitmentCurve &rc = spec.recruitment;
    rc.shape = *recruitmentShapeFromKey(
        optionalChoice(p, QStringLiteral("curve"), {QStringLiteral("linear"), QStringLiteral("sigmoid")}).value_or(QStringLiteral("linear")));
    const double recruitmentMa = positive(p, "recruitment-current-ma", st.currentMa);
    const double thresholdUs = doubleOption(p, QStringLiteral("threshold-us"), 100.0);
    const double saturationUs = doubleOption(p, QStringLiteral("saturation-us"), 400.0);
    rc.thresholdUc = recruitmentMa * thresholdUs * 1e-3;
    rc.saturationUc = recruitmentMa * saturationUs * 1e-3;
    rc.maxForceN = positive(p, "max-force", rc.maxForceN);
    if (auto e = validateRecruitment(rc))
        throw UsageError(*e);

    SafetyEnvelope &e = spec.envelope;
    e.maxPulseWidthUs = positive(p, "max-pw-us", e.maxPulseWidthUs);
    e.maxCurrentMa = positive(p, "max-current-ma", e.maxCurrentMa);
    e.maxFrequencyHz = positive(p, "max-frequency-hz", e.maxFrequencyHz);
    e.maxChargePerPhaseUc = positive(p, "max-charge-uc", e.maxChargePerPhaseUc);
    e.electrodeAreaCm2 = positive(p, "electrode-cm2", e.electrodeAreaCm2);
    e.maxChargeDensityUcPerCm2 = positive(p, "max-density-uc-cm2", e.maxChargeDensityUcPerCm2);
    e.maxEnergyPerPulseMj = positive(p, "max-energy-mj", e.maxEnergyPerPulseMj);
    e.loadOhm = positive(p, "load-ohm", e.loadOhm);
    e.maxPulseWidthStepUs = positive(p, "slew-pw-us", e.maxPulseWidthStepUs);
    e.maxCurrentStepMa = positive(p, "slew-current-ma", e.maxCurrentStepMa);
    e.maxFrequencyStepHz = positive(p, "slew-frequency-hz", e.maxFrequencyStepHz);
    if (auto err = validateEnvelope(e)) // the IEC 60601-2-10 ceiling among them: refused, never clamped
        throw UsageError(QStringLiteral("the safety envelope: %1").arg(*err));
    spec.linearize = !p.isSet(QStringLiteral("no-linearize"));
    if (auto s = optionalDouble(p, QStringLiteral("stop-at-s"))) {
        if (*s < 0.0)
            throw UsageError(QStringLiteral("--stop-at-s: \"%1\" must be 0 s or more").arg(p.value(QStringLiteral("stop-at-s"))));
        spec.stopAtS = *s;
    }
    spec.durationS = positive(p, "duration", spec.durationS);
    spec.setpointN = doubleOption(p, QStringLiteral("setpoint"), spec.setpointN);

    // the gains: the design's, or the ones given
    StudyResult design = runStudyOrThrow(study);
    spec.gains = design.design.design->gains;
    if (auto v = optionalDouble(p, QStringLiteral("kp")))
        spec.gains.kp = *v;
    if (auto v = optionalDouble(p, QStringLiteral("ki")))
        spec.gains.ki = *v;
    if (auto v = optionalDouble(p, QStringLiteral("kd")))
        spec.gains.kd = *v;
    noteAveragePatient(p);

    // the law's largest pulse against the envelope: refused before any pulse, never clamped
    const EnvelopeCheck lawCheck = checkStimulator(st, e);
    if (!lawCheck.checked) // never "within" unchecked
        throw UsageError(lawCheck.error);
    const Pulse largest = largestPulse(st);
    QJsonObject json{{QStringLiteral("modulation"), law},
                     {QStringLiteral("largestPulse"), QJsonObject{{QStringLiteral("pulseWidthUs"), largest.pulseWidthUs},
                                                                  {QStringLiteral("currentMa"), largest.currentMa},
                                                                  {QStringLiteral("frequencyHz"), largest.frequencyHz},
                                                                  {QStringLiteral("biphasic"), largest.biphasic},
                                                                  {QStringLiteral("interphaseGapUs"), largest.interphaseGapUs}}},
                     {QStringLiteral("chargePerPhaseUc"), largest.chargePerPhaseUc()},
                     {QStringLiteral("energyPerPulseMj"), largest.energyMj(e.loadOhm)},
                     {QStringLiteral("chargeDensityUcPerCm2"), largest.chargePerPhaseUc() / e.electrodeAreaCm2},
                     {QStringLiteral("recruitment"), QJsonObject{{QStringLiteral("shape"), recruitmentShapeKey(rc.shape)},
                                                                 {QStringLiteral("thresholdUc"), rc.thresholdUc},
                                                                 {QStringLiteral("saturationUc"), rc.saturationUc},
                                                                 {QStringLiteral("thresholdUs"), thresholdUs},
                                                                 {QStringLiteral("saturationUs"), saturationUs},
                                                                 {QStringLiteral("currentMa"), recruitmentMa},
                                                                 {QStringLiteral("maxForce"), rc.maxForceN}}},
                     {QStringLiteral("gains"), QJsonObject{{QStringLiteral("kp"), spec.gains.kp},
                                                           {QStringLiteral("ki"), spec.gains.ki},
                                                           {QStringLiteral("kd"), spec.gains.kd}}},
                     {QStringLiteral("envelope"), envelopeJson(lawCheck, e)}};
    const bool json_ = p.isSet(QStringLiteral("json"));
    if (!json_) {
        printLine(QStringLiteral("Largest pulse of the %1 law: %2 us x %3 mA at %4 Hz, %5: Q = %6 uC per phase, %7 uC/cm2 over %8 cm2, "
                                 "E = %9 mJ into %10 ohm")
                      .arg(law, num(largest.pulseWidthUs), num(largest.currentMa), num(largest.frequencyHz),
                           largest.biphasic ? QStringLiteral("biphasic") : QStringLiteral("monophasic"),
                           num(largest.chargePerPhaseUc()), num(largest.chargePerPhaseUc() / e.electrodeAreaCm2),
                           num(e.electrodeAreaCm2), num(largest.energyMj(e.loadOhm)))
                      .arg(num(e.loadOhm)));
        for (const LimitMargin &m : lawCheck.margins)
            printLine(QStringLiteral("  %1: %2 of %3 %4, margin %5 %4 (%6 %)%7")
                          .arg(limitName(m.key), num(m.value), num(m.limit), m.unit, num(m.margin), QString::number(m.marginPct, 'f', 1),
                               m.exceeded() ? QStringLiteral("  EXCEEDED") : QString()));
    }
    if (!lawCheck.within()) {
        if (json_)
            printJson(json);
        throw UsageError(QStringLiteral("the stimulator's law is outside the safety envelope: %1 (bring the stimulator's range or its fixed values within the patient's limits; nothing is clamped)")
                             .arg(lawCheck.violations().join(QStringLiteral("; "))));
    }

    const PulseSimulationResult run = simulatePulses(spec);
    if (!run.ok())
        throw UsageError(run.error);
    PulseSimulationSpec other = spec;
    other.linearize = !spec.linearize;
    const PulseSimulationResult compared = simulatePulses(other);
    json.insert(QStringLiteral("simulation"), runJson(run, spec.linearize));
    json.insert(spec.linearize ? QStringLiteral("withoutLinearization") : QStringLiteral("withLinearization"),
                runJson(compared, other.linearize));
    if (json_) {
        printJson(json);
    } else {
        printRun(spec.linearize ? "Linearized loop" : "Direct loop (no linearization)", run);
        printRun(spec.linearize ? "Compared, without linearization" : "Compared, with linearization", compared);
    }
    if (run.refusedAtS)
        throw UsageError(QStringLiteral("a pulse at %1 s was outside the safety envelope, the stimulation stopped: %2")
                             .arg(num(*run.refusedAtS), run.refusedPulse.violations().join(QStringLiteral("; "))));
    return ExitOk;
}

Options recruitmentOptions()
{
    Options o{
        opt("preset", "The patient whose muscle dynamics (xi, wn) the force went through.", "name", "avg").unit("none").range("avg|p1|p2|p3|p4"),
        opt("xi", "Damping ratio of the muscle (instead of the preset's); give --wn with it.", "X").unit("none").def("the preset's").range("above 0"),
        opt("wn", "Natural frequency of the muscle (instead of the preset's); give --xi with it.", "W").unit("rad/s").def("the preset's").range("above 0"),
        opt("csv", "The isometric recording: columns time [s], pulse width [us], force [N].", "file").unit("path").def("required").range("a CSV of 3 columns"),
        opt("current-ma", "The current of the recording, to give the curve in charge per phase too.", "mA").unit("mA").def("none").range("above 0"),
        opt("residuals", "Write t, force, model, residual to this CSV.", "file").unit("path").def("none").range("a writable file"),
        flag("json", "Print JSON instead of text."),
    };
    return o;
}

int runRecruitmentCommand(const QCommandLineParser &p)
{
    if (!p.isSet(QStringLiteral("csv")))
        throw UsageError(QStringLiteral("--csv FILE is required (columns: time, pulse width, force)"));
    const io::CsvReadResult csv = io::readCsvFile(p.value(QStringLiteral("csv")), 3);
    if (!csv.table)
        throw UsageError(QStringLiteral("--csv: %1").arg(csv.error));
    std::optional<double> currentMa;
    if (p.isSet(QStringLiteral("current-ma")))
        currentMa = positive(p, "current-ma", 0.0);
    // the muscle's dynamics (xi, wn) of the patient: the fit is of the static curve through them
    const QString preset = p.value(QStringLiteral("preset"));
    const std::optional<Patient> fromPreset = presetPatient(preset);
    if (!fromPreset)
        throw UsageError(QStringLiteral("--preset: \"%1\" must be one of avg, p1, p2, p3, p4").arg(preset));
    Patient dynamics = *fromPreset;
    if (p.isSet(QStringLiteral("xi")) != p.isSet(QStringLiteral("wn")))
        throw UsageError(QStringLiteral("--xi and --wn go together: give both"));
    if (p.isSet(QStringLiteral("xi"))) {
        dynamics.xi = positive(p, "xi", 0.0);
        dynamics.wnRadS = positive(p, "wn", 0.0);
    }
    const RecruitmentRecording rec{csv.table->columns[0], csv.table->columns[1], csv.table->columns[2]};
    const RecruitmentIdentification r = identifyRecruitment(rec, dynamics);
    if (!r.fit)
        throw UsageError(QStringLiteral("--csv: %1").arg(r.error));
    if (p.isSet(QStringLiteral("residuals")))
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("residuals")), {"t", "force", "model", "residual"},
                                      {&rec.timeS, &rec.force, &r.model, &r.residuals}))
            throw UsageError(QStringLiteral("--residuals: %1").arg(*e));
    const RecruitmentFit &f = *r.fit;
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray residuals;
        for (double v : r.residuals)
            residuals.append(v);
        QJsonObject o{{QStringLiteral("thresholdUs"), f.thresholdUs},
                      {QStringLiteral("saturationUs"), f.saturationUs},
                      {QStringLiteral("maxForce"), f.maxForceN},
                      {QStringLiteral("nrmse"), r.nrmsePct},
                      {QStringLiteral("noise"), r.noiseN},
                      {QStringLiteral("iterations"), r.iterations},
                      {QStringLiteral("samples"), static_cast<qint64>(rec.timeS.size())},
                      {QStringLiteral("xi"), dynamics.xi},
                      {QStringLiteral("wn"), dynamics.wnRadS},
                      {QStringLiteral("residuals"), residuals},
                      {QStringLiteral("initialGuess"), QJsonObject{{QStringLiteral("thresholdUs"), r.initialGuess.thresholdUs},
                                                                   {QStringLiteral("saturationUs"), r.initialGuess.saturationUs},
                                                                   {QStringLiteral("maxForce"), r.initialGuess.maxForceN}}}};
        if (currentMa) {
            o.insert(QStringLiteral("currentMa"), *currentMa);
            o.insert(QStringLiteral("thresholdUc"), *currentMa * f.thresholdUs * 1e-3);
            o.insert(QStringLiteral("saturationUc"), *currentMa * f.saturationUs * 1e-3);
        }
        printJson(o);
    } else {
        printLine(QStringLiteral("threshold = %1 us, saturation = %2 us, plateau force = %3 N").arg(num(f.thresholdUs), num(f.saturationUs), num(f.maxForceN)));
        if (currentMa)
            printLine(QStringLiteral("at %1 mA: threshold %2 uC, saturation %3 uC per phase")
                          .arg(num(*currentMa), num(*currentMa * f.thresholdUs * 1e-3), num(*currentMa * f.saturationUs * 1e-3)));
        printLine(QStringLiteral("NRMSE = %1 %, noise %2 N, %3 samples, %4 iterations (muscle xi %5, wn %6 rad/s)")
                      .arg(r.nrmsePct, 0, 'f', 2)
                      .arg(num(r.noiseN))
                      .arg(rec.timeS.size())
                      .arg(r.iterations)
                      .arg(num(dynamics.xi), num(dynamics.wnRadS)));
    }
    return ExitOk;
}

} // namespace rehab::cli
