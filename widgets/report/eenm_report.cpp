// SPDX-License-Identifier: GPL-3.0-or-later
// The EENM-PID report: an A4 PDF rendered without a window (works under QT_QPA_PLATFORM=offscreen).
#include "widgets/report/eenm_report.h"

#include "core/eenm/firmware_format.h"
#include "core/io/study_json.h"
#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/eenm/robustness_plots.h"
#include "widgets/eenm/study_plots.h"
#include "widgets/eenm/stimulation_view.h"
#include "widgets/eenm/timing_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/report/report_layout.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace rehab::widgets {

using namespace rehab::eenm;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::widgets", text);
}

QString num(double v, int significant = 5)
{
    return numberText(v, QString(), significant);
}

QString converterText(const control::ConverterSpec &c)
{
    if (!c.enabled)
        return tr("not simulated (ideal)");
    return tr("%1 bits over %2 .. %3 V, code offset %4, out of range: %5")
        .arg(c.bits)
        .arg(numberText(c.lowV), numberText(c.highV))
        .arg(c.codeOffset)
        .arg(overflowLabel(c.overflow));
}

QList<QPair<QString, QString>> outputLimitRows(const SimulationOptions &o)
{
    QString mode;
    if (o.limitOutsideController)
        mode = tr("none, as the firmware: the limit acts after the D/A and the integral winds up");
    else if (o.antiWindup == control::AntiWindup::ConditionalIntegration)
        mode = tr("conditional integration");
    else if (o.antiWindup == control::AntiWindup::BackCalculation)
        mode = tr("back-calculation");
    else
        mode = tr("none");
    return {{tr("Clinical output limit"), o.outputLimitV ? tr("%1 V").arg(num(*o.outputLimitV)) : tr("none (the D/A range)")},
            {tr("Anti-windup"), mode}};
}

void verdictParagraphs(PageFlow &flow, const std::vector<Diagnostic> &verdict)
{
    for (const Diagnostic &d : orderedVerdict(verdict))
        flow.paragraph(d.message, isDanger(d) ? QColor(0xc0, 0x20, 0x20) : QColor(0x20, 0x20, 0x20));
}

void robustnessSection(PageFlow &flow, const RobustnessRun &run)
{
    const RobustnessResult &r = run.result;
    flow.heading(tr("Robustness"));
    flow.paragraph(tr("The design above, kept fixed, simulated on a family of patients around this one: how it "
                      "behaves on the patient you will really have."));
    QList<QPair<QString, QString>> rows = {
        {tr("Family"), familyDescription(run)},
        {tr("Ranges"), tr("β %1 .. %2 N·s, ξ %3 .. %4, ωn %5 .. %6 rad/s")
                           .arg(num(run.spec.beta.lo, 4), num(run.spec.beta.hi, 4), num(run.spec.xi.lo, 4),
                                num(run.spec.xi.hi, 4), num(run.spec.wn.lo, 4), num(run.spec.wn.hi, 4))},
        {tr("Recruitment curve"),
         r.recruitmentSpread.any()
             ? tr("threshold %1 µC ±%2 %, saturation %3 µC ±%4 %, plateau %5 N ±%6 % (the controller linearizes with "
                  "the nominal curve)")
                   .arg(num(r.nominalRecruitment.thresholdUc, 4), num(r.recruitmentSpread.thresholdPct, 3),
                        num(r.nominalRecruitment.saturationUc, 4), num(r.recruitmentSpread.saturationPct, 3),
                        num(r.nominalRecruitment.maxForceN, 4), num(r.recruitmentSpread.plateauPct, 3))
             : tr("no spread: every patient has the nominal curve (threshold %1 µC, saturation %2 µC, plateau %3 N)")
                   .arg(num(r.nominalRecruitment.thresholdUc, 4), num(r.nominalRecruitment.saturationUc, 4),
                        num(r.nominalRecruitment.maxForceN, 4))},
        {tr("Share meeting the specification"), tr("%1 %").arg(QLocale().toString(r.shareMeetingSpec * 100.0, 'f', 1))},
        {tr("Unstable or never settling"), QString::number(r.unstable)},
        {tr("Never reaching the setpoint"), QString::number(r.neverReachSetpoint)},
        {tr("D/A wrap-around"), QString::number(r.dacWrapPlants)},
        {tr("Settling time [s]"), distributionText(r.settlingTimeS)},
        {tr("Overshoot [%]"), distributionText(r.overshootPct, 3)},
        {tr("Steady-state error [V]"), distributionText(r.steadyStateError, 3)},
        {tr("Peak output [V]"), distributionText(r.peakOutputV, 4)},
    };
    if (r.worst) {
        const FamilyMember &w = r.members[*r.worst];
        rows.append({tr("Worst patient"), tr("%1: settling time %2, overshoot %3 %")
                                              .arg(w.patient.name, settlingText(w.outcome.metrics),
                                                   num(w.outcome.metrics.overshootPct, 3))});
    }
    flow.table(rows);
    ResponsePlot envelope;
    envelope.resize(int(flow.width()), 280);
    fillEnvelopePlot(envelope, run);
    flow.plot(envelope, tr("Figure 3. Envelope (min .. max) of the force y(t) over the family, with the nominal "
                           "patient, the worst patient and a few others."),
              280);
    verdictParagraphs(flow, r.verdict);
}

void stimulationSection(PageFlow &flow, const eenm::StimulationSettings &st, const StimulationRun &run)
{
    QLocale loc;
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    const auto n = [&loc](double v) { return loc.toString(v, 'g', 4); };
    const auto unit = [](QString u) {
        return u.replace(QStringLiteral("uC"), QStringLiteral("µC")).replace(QStringLiteral("us"), QStringLiteral("µs")).replace(QStringLiteral("cm2"), QStringLiteral("cm²"));
    };
    flow.heading(tr("Stimulation"));
    flow.paragraph(tr("How the controller's output becomes pulses on the skin: the stimulator's modulation law, the "
                      "patient's recruitment curve, and every pulse checked against the patient's safety envelope "
                      "(a pulse outside a limit is refused, never clamped)."));
    const eenm::StimulatorSpec &m = st.stimulator;
    const QString law = m.modulation == eenm::Modulation::PulseWidth  ? tr("pulse width, %1 .. %2 µs").arg(n(m.pulseWidthMinUs), n(m.pulseWidthMaxUs))
                        : m.modulation == eenm::Modulation::Amplitude ? tr("current, %1 .. %2 mA").arg(n(m.currentMinMa), n(m.currentMaxMa))
                                                                      : tr("frequency, %1 .. %2 Hz").arg(n(m.frequencyMinHz), n(m.frequencyMaxHz));
    QList<QPair<QString, QString>> rows = {
        {tr("Modulated by the D/A voltage"), law},
        {tr("Fixed pulse"), (m.biphasic ? tr("%1 µs, %2 mA, %3 Hz, biphasic with a %4 µs gap") : tr("%1 µs, %2 mA, %3 Hz, monophasic"))
                                .arg(n(m.pulseWidthUs), n(m.currentMa), n(m.frequencyHz), n(m.interphaseGapUs))},
        {tr("Recruitment curve"), tr("threshold %1 µs, saturation %2 µs at %3 mA, plateau force %4 N")
                                      .arg(n(st.recruitment.thresholdUc * 1e3 / m.currentMa), n(st.recruitment.saturationUc * 1e3 / m.currentMa),
                                           n(m.currentMa), n(st.recruitment.maxForceN))},
        {tr("Limits set by"), st.envelope.setBy.isEmpty() ? tr("(not entered)") : st.envelope.setBy},
    };
    for (const eenm::LimitMargin &l : run.law.margins)
        rows.append({eenm::limitName(l.key), tr("largest pulse %1 %2 of %3 %2: margin %4 %").arg(n(l.value), unit(l.unit), n(l.limit), loc.toString(l.marginPct, 'f', 1))});
    // "within" only for a law that was checked; an unchecked one says why
    const QString envelopeVerdict = !run.law.checked ? tr("NOT CHECKED: %1").arg(run.error.isEmpty() ? run.law.error : run.error)
                                    : run.law.within() ? tr("within every limit")
                                                       : tr("REFUSED: %1").arg(run.law.violations().join(QStringLiteral("; ")));
    rows.append({tr("Safety envelope"), envelopeVerdict});
    if (run.law.checked && !run.error.isEmpty())
        rows.append({tr("Not simulated"), run.error});
    if (run.linearized && run.linearized->ok() && run.direct && run.direct->ok()) {
        rows.append({tr("Settling time, linearized"), settlingText(run.linearized->metrics)});
        rows.append({tr("Settling time, without linearization"), settlingText(run.direct->metrics)});
    }
    flow.table(rows);
    ResponsePlot curve;
    curve.resize(int(flow.width()), 200);
    curve.setAxisLabels(tr("Pulse width [µs]"), tr("Force [N]"));
    curve.setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    fillRecruitmentPlot(curve, st);
    flow.plot(curve, tr("The patient's recruitment curve: force against pulse width at the fixed current, with its threshold and saturation."), 200);
}

void timingSection(PageFlow &flow, const TimingRun &run)
{
    const TimingResult &r = run.result;
    QLocale loc; // numbers without group separators: 1000,0 µs
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    flow.heading(tr("Timing"));
    flow.paragraph(tr("The design above run with the controller's output arriving later after each sample (its "
                      "computation and conversion time), constant and drawn at random each sample (jitter): how late "
                      "the controller can be and still meet the specification."));
    const double ts = r.samplingTimeS;
    const auto delay = [ts, &loc](double s) {
        return tr("%1 µs (%2 periods)").arg(loc.toString(s * 1e6, 'f', 1), loc.toString(s / ts, 'f', 3));
    };
    QList<QPair<QString, QString>> rows = {
        {tr("Sampling period"), tr("%1 µs").arg(loc.toString(ts * 1e6, 'f', 1))},
        {tr("Specification"), tr("settling within %1 s, overshoot at most %2 %").arg(num(r.settlingLimitS, 4), num(r.overshootLimitPct, 3))},
        {tr("Constant delays studied"), tr("%1, from 0 to %2").arg(r.points.size()).arg(delay(r.points.empty() ? 0.0 : r.points.back().delayS))},
        {tr("Largest delay that keeps it"), r.largestDelayS ? delay(*r.largestDelayS) : tr("none: not met even without delay")},
        {tr("The controller's own delay"), tr("%1, settling time %2").arg(delay(r.nominal.delayS), settlingText(r.nominal.metrics))},
    };
    if (!r.jitter.empty() && run.spec.jitterS) {
        rows.append({tr("Jitter"), tr("%1 .. %2 µs, %3 runs, seed %4")
                                       .arg(loc.toString(run.spec.jitterS->lo * 1e6, 'f', 1),
                                            loc.toString(run.spec.jitterS->hi * 1e6, 'f', 1))
                                       .arg(r.jitter.size())
                                       .arg(run.spec.seed)});
        rows.append({tr("Runs meeting the specification"), tr("%1 %").arg(loc.toString(r.jitterShareMeetingSpec * 100.0, 'f', 0))});
        rows.append({tr("Settling time with jitter [s]"), distributionText(r.jitterSettlingTimeS)});
        rows.append({tr("Overshoot with jitter [%]"), distributionText(r.jitterOvershootPct, 3)});
    }
    flow.table(rows);
    ResponsePlot settling;
    settling.resize(int(flow.width()), 240);
    fillTimingMetricPlot(settling, run, false);
    flow.plot(settling, tr("Figure 5. Settling time against the computation delay, with the specification's limit, "
                           "the jitter runs at their mean delay and the largest delay that keeps the specification."),
              240);
    verdictParagraphs(flow, r.verdict);
}

void fatigueSection(PageFlow &flow, const FatigueRun &run)
{
    flow.heading(tr("Fatigue"));
    flow.table({{tr("Profile"), run.spec.profile == FatigueProfile::Linear ? tr("linear") : tr("exponential")},
                {tr("β falls to"), tr("%1 % over %2 s").arg(num(run.spec.finalFraction * 100.0)).arg(num(run.spec.overTimeS))},
                {tr("Session"), tr("%1 s").arg(num(run.spec.durationS))},
                {tr("Worst tracking error"), tr("%1 V at %2 s")
                                                 .arg(num(run.result.worstTrackingError, 3),
                                                      num(run.result.worstTrackingTimeS, 4))}});
    ResponsePlot force;
    force.resize(int(flow.width()), 220);
    fillFatigueForcePlot(force, run);
    flow.plot(force, tr("Figure 4. Force and setpoint while the muscle tires."), 220);
    verdictParagraphs(flow, run.result.verdict);
}
} // namespace

std::optional<QString> writeEenmReport(const QString &pdfPath, const StudySpec &spec, const StudyResult &r,
                                       const ReportOptions &options)
{
    const QString version = options.softwareVersion.isEmpty() ? QStringLiteral(REHAB_VERSION) : options.softwareVersion;
    const QString sha = io::studySpecSha256(spec);
    const QString when = reportDateTimeText(options.generatedAt);
    const QString who = spec.patient.name.isEmpty() ? tr("(no name)") : spec.patient.name;
    const QDate sessionDate = options.clinician.sessionDate.isValid() ? options.clinician.sessionDate
                                                                      : options.generatedAt.date();
    const QString footer = tr("Rehab Control Workbench %1 · %2 · session of %3")
                               .arg(version, who, reportDateText(sessionDate));
    return writeReportPdf(pdfPath, tr("EENM-PID report: %1").arg(who), version, footer, [&](PageFlow &flow) {
        flow.title(tr("EENM-PID report"),
                   tr("Digital PID for neuromuscular electrical stimulation · %1 · Rehab Control Workbench %2")
                       .arg(when, version));

        flow.clinicianTable(options.clinician, options.generatedAt.date());

        flow.heading(tr("Patient"));
        const Patient &p = spec.patient;
        QList<QPair<QString, QString>> patientRows = {
            {tr("Name"), who},
            {tr("ID"), p.id.isEmpty() ? tr("(none)") : p.id},
            {tr("Static gain β"), tr("%1 N·s").arg(num(p.beta))},
            {tr("Damping ξ"), num(p.xi)},
            {tr("Natural frequency ωn"), tr("%1 rad/s").arg(num(p.wnRadS))},
            {tr("Muscle model G(s)"), tr("β ωn² / (s² + 2 ξ ωn s + ωn²) = %1 / (s² + %2 s + %3)")
                                          .arg(num(p.beta * p.wnRadS * p.wnRadS), num(2 * p.xi * p.wnRadS),
                                               num(p.wnRadS * p.wnRadS))},
        };
        if (!p.notes.trimmed().isEmpty())
            patientRows.append({tr("Notes"), p.notes.trimmed()});
        flow.table(patientRows);

        flow.heading(tr("Specifications and method"));
        QList<QPair<QString, QString>> specRows = {
            {tr("Microcontroller clock"), tr("%1 MHz").arg(num(spec.clockMHz))},
            {tr("Sampling time Ts"), tr("%1 s").arg(num(spec.design.samplingTimeS, 6))},
            {tr("Desired settling time"), tr("%1 s").arg(num(spec.design.settlingTimeS))},
            {tr("Design method"), methodLabel(spec.design.method)},
        };
        if (spec.design.method == DesignMethod::ZPlane)
            specRows.append({tr("Method parameters"), tr("ψ = %1").arg(num(spec.design.psi))});
        else
            specRows.append({tr("Method parameters"), tr("overshoot %1 %, α = %2")
                                                         .arg(num(spec.design.overshootPct))
                                                         .arg(num(spec.design.alpha))});
        const SimulationOptions &o = spec.simulation;
        specRows.append({tr("Precision for sizing"), tr("%1 % of the setpoint").arg(num(spec.precisionFraction * 100.0))});
        specRows.append({tr("Simulation"), tr("%1 s, step of %2 V").arg(num(o.durationS)).arg(num(o.setpoint))});
        specRows.append({tr("Derivative"), derivativeLabel(o.derivative)});
        specRows.append({tr("Arithmetic"), arithmeticLabel(o.arithmetic)});
        specRows.append({tr("A/D converter"), converterText(o.adc)});
        specRows.append({tr("D/A converter"), converterText(o.dac)});
        specRows.append({tr("Gains as the firmware reads them"), o.gainsAsFirmwareReadsThem ? tr("yes") : tr("no")});
        specRows.append({tr("Sampling at the timer's real period"), o.samplePeriodFromTimer ? tr("yes") : tr("no")});
        specRows.append({tr("Settling band"), tr("±%1 %").arg(num(o.metrics.settlingBand * 100.0))});
        specRows.append(outputLimitRows(o));
        flow.table(specRows);

        flow.heading(tr("PID gains"));
        if (r.design.design) {
            const PidDesign &d = *r.design.design;
            auto gainRow = [](const QString &name, double v, const QString &unit) {
                return QStringList{name, numberText(v, unit, 10), firmwareText(v)};
            };
            flow.grid({tr("Quantity"), tr("Value"), tr("Characters sent to the stimulator")},
                      {gainRow(tr("Kp"), d.gains.kp, QString()), gainRow(tr("Ki"), d.gains.ki, tr("1/s")),
                       gainRow(tr("Kd"), d.gains.kd, tr("s")), gainRow(tr("Ti = Kp/Ki"), d.tiS, tr("s")),
                       gainRow(tr("Td = Kd/Kp"), d.tdS, tr("s")), gainRow(tr("Ts"), spec.design.samplingTimeS, tr("s"))},
                      {0.3, 0.35, 0.35});
            flow.paragraph(tr("The last column is exactly what the stimulator receives: 11 characters in the "
                              "firmware's own notation, with a decimal point; the value column is the full-precision "
                              "result."),
                           QColor(0x55, 0x55, 0x55), true);
        } else {
            flow.paragraph(tr("No design: %1").arg(r.error), QColor(0xb0, 0x00, 0x20));
        }

        if (r.loop) {
            flow.heading(tr("Simulated step response"));
            const control::StepMetrics &m = r.metrics;
            const double band = o.metrics.settlingBand * 100.0;
            flow.table({
                {tr("Rise time (%1-%2 %)").arg(num(o.metrics.riseLow * 100), num(o.metrics.riseHigh * 100)),
                 numberText(m.riseTimeS, tr("s"), 4)},
                {tr("Settling time (±%1 %)").arg(num(band)), m.settled ? numberText(m.settlingTimeS, tr("s"), 4) : tr("not settled")},
                {tr("Overshoot"), numberText(m.overshootPct, tr("%"), 3)},
                {tr("Peak"), tr("%1 at %2").arg(numberText(m.peak, tr("V"), 4), numberText(m.peakTimeS, tr("s"), 4))},
                {tr("Final value"), numberText(m.finalValue, tr("V"), 5)},
                {tr("Steady-state error"), numberText(m.steadyStateError, tr("V"), 3)},
                {tr("Force signal range"), tr("%1 to %2 V").arg(num(r.yRange.min, 4), num(r.yRange.max, 4))},
                {tr("Controller output range"), tr("%1 to %2 V").arg(num(r.uRange.min, 4), num(r.uRange.max, 4))},
            });
            flow.ensure(110); // the definitions stay together
            flow.paragraph(tr("Definitions"), QColor(0x40, 0x40, 0x40));
            for (const QString &def : metricDefinitions(o.metrics))
                flow.paragraph(QStringLiteral("• ") + def, QColor(0x40, 0x40, 0x40), true);
        }

        flow.heading(tr("Digital implementation"));
        QList<QPair<QString, QString>> implRows = {
            {tr("A/D bits needed"), tr("%1 (log2(range / precision) = %2)")
                                        .arg(r.adcSizing.bits)
                                        .arg(num(r.adcSizing.exactBits, 3))},
            {tr("D/A bits needed"), tr("%1 (log2(range × static gain / precision) = %2)")
                                        .arg(r.dacSizing.bits)
                                        .arg(num(r.dacSizing.exactBits, 3))},
            {tr("Word length"), tr("%1 bits: the smallest value %2 = %3 = 2^%4 needs %5 mantissa bits plus a sign bit")
                                    .arg(r.wordLength.totalBits)
                                    .arg(r.wordLength.smallestName)
                                    .arg(num(r.wordLength.smallestValue))
                                    .arg(num(r.wordLength.exponent, 4))
                                    .arg(r.wordLength.mantissaBits)},
            {tr("Fits 32-bit float"), r.wordLength.fitsFloat32 ? tr("yes") : tr("no")},
        };
        if (r.timer.config) {
            const PicTimerConfig &t = *r.timer.config;
            implRows.append({tr("Timer 0 increments N"),
                             formatFirmwareIncrements(t.increments).value_or(QString::number(t.increments))});
            implRows.append({tr("Prescaler / T0CON code"), tr("1:%1 / %2 (T0CON = 0x80 + code)").arg(t.prescaler).arg(t.t0conCode)});
            implRows.append({tr("Real sampling period"), tr("%1 s").arg(num(t.actualTsS, 8))});
        } else {
            implRows.append({tr("Timer 0"), r.timer.error});
        }
        implRows.append({tr("Computation delay"),
                         tr("%1 µs (%2): from the A/D sample to the D/A write")
                             .arg(num(r.device.delay.seconds * 1e6, 4), r.device.delay.describe())});
        flow.table(implRows);

        const IsrBudget &budget = r.device.isrBudget;
        if (budget.ok()) {
            flow.heading(tr("The interrupt routine's time"));
            flow.paragraph(tr("The PIC18F4520 firmware reads the A/D, computes the PID law in 32-bit software floating "
                              "point and writes the D/A in its Timer 0 interrupt, at %1 MHz (one instruction cycle = 4 "
                              "clocks; TAD = %2 µs). Float costs: Microchip AN575's published worst cases, an upper bound "
                              "for the PIC18.")
                               .arg(num(budget.clockMHz), num(budget.tadUs, 3)),
                           QColor(0x30, 0x30, 0x30), true);
            QList<QPair<QString, QString>> budgetRows;
            for (const BudgetRow &row : budget.rows)
                budgetRows.append({row.operation, tr("%1 × %2 = %3 cycles, %4 µs")
                                                      .arg(row.count)
                                                      .arg(num(row.cyclesEach))
                                                      .arg(num(row.cycles))
                                                      .arg(num(row.us, 4))});
            budgetRows.append({tr("Total"), tr("%1 cycles, %2 µs (from %3 to %4 µs)")
                                                .arg(num(budget.totalCycles, 6), num(budget.totalUs, 4),
                                                     num(budget.lowUs, 4), num(budget.highUs, 4))});
            budgetRows.append({tr("Sampling period"),
                               r.device.isrFit.fits
                                   ? tr("%1 µs: %2 % idle").arg(num(r.device.isrFit.periodUs, 6),
                                                               num(r.device.isrFit.idleFraction * 100.0, 3))
                                   : tr("%1 µs: overrun, the routine takes up to %2 periods")
                                         .arg(num(r.device.isrFit.periodUs, 6),
                                              num(budget.highUs / r.device.isrFit.periodUs, 3))});
            flow.table(budgetRows);
            if (r.device.isrFit.finding)
                flow.paragraph(QStringLiteral("• ") + r.device.isrFit.finding->message,
                               r.device.isrFit.finding->severity == Severity::Danger ? QColor(0xb0, 0x00, 0x20)
                                                                                      : QColor(0x80, 0x50, 0x00));
        }

        if (r.design.design) {
            flow.heading(tr("Stability margins"));
            const double delayS = r.device.delay.seconds;
            flow.paragraph(delayS > 0.0
                               ? tr("The digital loop L(z) = C(z) G(z): the PID law with the gains sent, on the patient's "
                                    "model sampled at Ts, broken at the stimulus; the stimulus computed from a sample "
                                    "reaches the patient %1 ms after it (computation delay).")
                                     .arg(QLocale().toString(delayS * 1e3, 'g', 4))
                               : tr("The digital loop L(z) = C(z) G(z): the PID law with the gains sent, on the patient's "
                                    "model sampled at Ts, broken at the stimulus (no computation delay)."));
            QList<QPair<QString, QString>> marginTable;
            for (const MarginRow &row : marginRows(r.margins))
                marginTable.append({row.name, row.value});
            flow.table(marginTable);
            flow.paragraph(stabilityText(r.margins),
                           r.margins.stable ? QColor(0x20, 0x60, 0x20) : QColor(0xb0, 0x00, 0x20));
            for (const Diagnostic &d : control::marginFindings(r.margins, control::LoopSubject::PatientLoop))
                flow.paragraph(QStringLiteral("• ") + d.message,
                               d.severity == Severity::Danger ? QColor(0xb0, 0x00, 0x20) : QColor(0x80, 0x50, 0x00));
        }

        flow.heading(tr("Warnings"));
        // the verdict is the firmware's run of these gains, whatever simulation preset the report shows
        const SendVerdict verdict = sendVerdict(r);
        if (verdict.canBeSent && r.warnings.empty())
            flow.paragraph(tr("No warnings: the design can be sent to the stimulator."), QColor(0x20, 0x60, 0x20));
        else
            flow.paragraph(verdict.headline, verdict.canBeSent ? QColor(0x20, 0x60, 0x20) : QColor(0xb0, 0x00, 0x20));
        flow.paragraph(verdict.detail, QColor(0x30, 0x30, 0x30), true);
        for (const Diagnostic &d : r.warnings) {
            const ClinicianWarning w = clinicianWarning(d);
            flow.paragraph(QStringLiteral("• ") + w.headline,
                           w.severity == Severity::Danger    ? QColor(0xb0, 0x00, 0x20)
                           : w.severity == Severity::Warning ? QColor(0x80, 0x50, 0x00)
                                                             : QColor(0x30, 0x30, 0x30));
            flow.paragraph(w.detail, QColor(0x30, 0x30, 0x30), true);
        }

        if (r.loop) {
            ResponsePlot force, control;
            force.resize(int(flow.width()), 300);
            control.resize(int(flow.width()), 210);
            fillForcePlot(force, spec, r);
            fillControlPlot(control, spec, r);
            flow.heading(tr("Plots"));
            flow.plot(force, tr("Figure 1. Force signal y(t) of the simulated digital loop, with the setpoint, the "
                                "settling band and the rise-time, settling-time and peak markers."),
                      300);
            flow.plot(control, tr("Figure 2. Controller output u(t) with the D/A converter's range."), 210);
        }
        if (r.design.design && r.openLoop.isDiscrete()) {
            const control::FrequencyResponse response = loopResponse(r.openLoop, r.margins);
            ResponsePlot magnitude, phase;
            magnitude.resize(int(flow.width()), 190);
            phase.resize(int(flow.width()), 190);
            fillBodeMagnitude(magnitude, response, r.margins);
            fillBodePhase(phase, response, r.margins);
            flow.plot(magnitude, tr("Figure 3. Bode magnitude of the digital loop L, with the gain crossover ωc, the "
                                    "phase crossover ω180 and the gain margin."),
                      190);
            flow.plot(phase, tr("Figure 4. Bode phase of the digital loop L, with the phase margin at ωc."), 190);
        }

        if (options.robustness)
            robustnessSection(flow, *options.robustness);
        if (options.fatigue)
            fatigueSection(flow, *options.fatigue);
        if (options.timing && options.timing->result.ok())
            timingSection(flow, *options.timing);
        if (options.stimulation && spec.stimulation)
            stimulationSection(flow, *spec.stimulation, *options.stimulation);

        flow.heading(tr("Configuration"));
        flow.table({{tr("Software version"), version},
                    {tr("Report date"), when},
                    {tr("SHA-256 of the configuration"), sha.left(32) + QLatin1Char(' ') + sha.mid(32)}});
        flow.paragraph(tr("The SHA-256 identifies every input of this study (patient, specifications, method and "
                          "simulation options); the same configuration always gives the same digest."),
                       QColor(0x55, 0x55, 0x55), true);
        flow.signatureBlock(options.clinician);
    });
}

} // namespace rehab::widgets
