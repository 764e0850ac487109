// SPDX-License-Identifier: GPL-3.0-or-later
// Robustness and fatigue runs as the window and the report show them: example responses, plots, verdict text.
#include "widgets/eenm/robustness_plots.h"

#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/response_plot.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace rehab::widgets {

using namespace rehab::eenm;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::widgets", text);
}

const QColor EnvelopeColor(0x1f, 0x5f, 0xa8);
const QColor DangerColor(0xc0, 0x20, 0x20);

std::optional<OverlayTrace> memberResponse(const RobustnessSpec &spec, const RobustnessResult &r, std::size_t index,
                                           const QString &label)
{
    if (r.members[index].inputMap) { // its recruitment curve: the loop with its map, as the batch ran it
        const auto loop = memberLoop(spec, r, index);
        if (!loop)
            return std::nullopt;
        return OverlayTrace{label, loop->trace.t, loop->trace.y, loop->trace.u};
    }
    StudySpec s = spec.nominal;
    s.patient = r.members[index].patient;
    s.simulation.gainsOverride = r.gains;
    const StudyResult sr = runStudy(s);
    if (!sr.ok() || !sr.loop)
        return std::nullopt;
    return OverlayTrace{label, sr.loop->trace.t, sr.loop->trace.y, sr.loop->trace.u};
}
} // namespace

RobustnessRun computeRobustnessRun(const RobustnessSpec &spec, double betaPct, double xiPct, double wnPct,
                                   const std::atomic<bool> *cancel)
{
    QElapsedTimer clock;
    clock.start();
    RobustnessRun run;
    run.spec = spec;
    run.betaPct = betaPct;
    run.xiPct = xiPct;
    run.wnPct = wnPct;
    run.result = runRobustness(spec, cancel);
    if (run.result.ok() && !(cancel && cancel->load())) {
        // the nominal patient with the same gains
        {
            StudySpec s = spec.nominal;
            s.simulation.gainsOverride = run.result.gains;
            const StudyResult sr = runStudy(s);
            if (sr.ok() && sr.loop)
                run.examples.push_back({tr("Nominal patient"), sr.loop->trace.t, sr.loop->trace.y, sr.loop->trace.u});
        }
        const std::size_t n = run.result.members.size();
        if (run.result.worst)
            if (auto t = memberResponse(spec, run.result, *run.result.worst,
                                        tr("Worst: %1").arg(run.result.members[*run.result.worst].patient.name)))
                run.examples.push_back(*t);
        for (std::size_t k = 0; k < n && run.examples.size() < std::size_t(RobustnessExampleCount); ++k) {
            const std::size_t index = (k * 7919 + n / 3) % n; // spread over the family, reproducible
            if (run.result.worst && index == *run.result.worst)
                continue;
            if (auto t = memberResponse(spec, run.result, index, run.result.members[index].patient.name))
                run.examples.push_back(*t);
        }
    }
    run.elapsedMs = double(clock.nsecsElapsed()) / 1e6;
    return run;
}

FatigueRun computeFatigueRun(const FatigueSpec &spec)
{
    QElapsedTimer clock;
    clock.start();
    FatigueRun run;
    run.spec = spec;
    run.result = runFatigue(spec);
    run.elapsedMs = double(clock.nsecsElapsed()) / 1e6;
    return run;
}

bool isDanger(const Diagnostic &d)
{
    return d.code == QLatin1String("family-unstable") || d.code == QLatin1String("family-dac-wrap") ||
           d.message.startsWith(QLatin1String("DANGER"));
}

std::vector<Diagnostic> orderedVerdict(const std::vector<Diagnostic> &verdict)
{
    std::vector<Diagnostic> v = verdict;
    std::stable_partition(v.begin(), v.end(), isDanger);
    return v;
}

QString verdictHtml(const std::vector<Diagnostic> &verdict)
{
    QString html;
    for (const Diagnostic &d : orderedVerdict(verdict)) {
        const QString text = d.message.toHtmlEscaped();
        if (isDanger(d))
            html += QStringLiteral("<p style=\"color:#c02020\"><b>%1</b></p>").arg(text);
        else if (d.code == QLatin1String("fatigue-lags") || d.code == QLatin1String("fatigue-limit"))
            html += QStringLiteral("<p style=\"color:#8a5a00\">%1</p>").arg(text);
        else
            html += QStringLiteral("<p>%1</p>").arg(text);
    }
    return html;
}

QString familyDescription(const RobustnessRun &run)
{
    const QString ranges = tr("β ±%1 %, ξ ±%2 %, ωn ±%3 %")
                               .arg(numberText(run.betaPct), numberText(run.xiPct), numberText(run.wnPct));
    const QString how = run.spec.sampling == FamilySampling::Grid
                            ? tr("grid of %1 points per parameter, %2 patients")
                                  .arg(run.spec.gridPoints)
                                  .arg(run.result.members.size())
                            : tr("Monte Carlo, %1 patients, seed %2").arg(run.result.members.size()).arg(run.spec.seed);
    const RecruitmentSpread &c = run.spec.recruitment;
    if (!c.any())
        return tr("%1 · %2").arg(ranges, how);
    const QString curve = tr("recruitment threshold ±%1 %, saturation ±%2 %, plateau ±%3 %")
                              .arg(numberText(c.thresholdPct), numberText(c.saturationPct), numberText(c.plateauPct));
    return tr("%1 · %2 · %3").arg(ranges, curve, how);
}

QString distributionText(const Distribution &d, int digits)
{
    if (d.count == 0)
        return tr("(no finite value)");
    return tr("min %1 · p5 %2 · median %3 · p95 %4 · max %5")
        .arg(numberText(d.min, QString(), digits), numberText(d.p5, QString(), digits),
             numberText(d.median, QString(), digits), numberText(d.p95, QString(), digits),
             numberText(d.max, QString(), digits));
}

void fillEnvelopePlot(ResponsePlot &plot, const RobustnessRun &run)
{
    plot.clear();
    plot.setAxisLabels(tr("Time [s]"), tr("Force signal y [V]"));
    // beside the plot: six entries would cover the responses of a low plot wherever they sat inside it
    plot.setLegendCorner(Qt::AlignAbsolute | Qt::AlignRight | Qt::AlignTop);
    plot.setPlaceholder(tr("The current design is simulated here, by itself, on a family of patients around this one."));
    const RobustnessResult &r = run.result;
    if (!r.ok() || r.envelope.t.empty()) {
        plot.finish();
        return;
    }
    const double tEnd = r.envelope.t.back();
    plot.addEnvelope(tr("Envelope of %1 patients (min .. max)").arg(r.members.size()), r.envelope.t, r.envelope.yMin,
                     r.envelope.yMax, EnvelopeColor);
    plot.addLevel(tr("Setpoint"), run.spec.nominal.simulation.setpoint, 0.0, tEnd, QColor(0x55, 0x55, 0x55));
    for (std::size_t i = 0; i < run.examples.size(); ++i) {
        const OverlayTrace &e = run.examples[i];
        const bool worst = r.worst && i == 1;
        plot.addSeries(e.label, e.t, e.y, i == 0 ? QColor(0x10, 0x10, 0x10) : worst ? DangerColor : overlayColor(int(i)),
                       i == 0 ? ResponsePlot::Style::Line : worst ? ResponsePlot::Style::Line : ResponsePlot::Style::Dashed,
                       i == 0 || worst ? 1.8 : 1.1);
    }
    plot.finish();
}

void fillMetricsScatter(ResponsePlot &plot, const RobustnessRun &run)
{
    plot.clear();
    plot.setAxisLabels(tr("Settling time [s]"), tr("Overshoot [%]"));
    // beside the plot: a patient's dot can be anywhere, and none may hide under the legend
    plot.setLegendCorner(Qt::AlignAbsolute | Qt::AlignRight | Qt::AlignTop);
    plot.setPlaceholder(tr("Each patient of the family will be a dot here: its settling time and overshoot."));
    // every patient is a dot; one that does not settle within the record is drawn at the record's end
    const double tEnd = run.spec.nominal.simulation.durationS;
    std::vector<double> okX, okY, badX, badY, lateX, lateY;
    std::optional<std::size_t> fastest, slowest;
    for (std::size_t i = 0; i < run.result.members.size(); ++i) {
        const FamilyMember &m = run.result.members[i];
        const control::StepMetrics &mt = m.outcome.metrics;
        const double os = !m.outcome.diverged && std::isfinite(mt.overshootPct) ? mt.overshootPct : 0.0;
        if (m.outcome.diverged || !mt.settled || !std::isfinite(mt.settlingTimeS)) {
            lateX.push_back(tEnd);
            lateY.push_back(os);
            continue;
        }
        (m.meetsSpec ? okX : badX).push_back(mt.settlingTimeS);
        (m.meetsSpec ? okY : badY).push_back(os);
        if (!fastest || mt.settlingTimeS < run.result.members[*fastest].outcome.metrics.settlingTimeS)
            fastest = i;
        if (!slowest || mt.settlingTimeS > run.result.members[*slowest].outcome.metrics.settlingTimeS)
            slowest = i;
    }
    if (!okX.empty())
        plot.addSeries(tr("Meets the specification (%1)").arg(okX.size()), okX, okY, QColor(0x2c, 0xa0, 0x2c),
                       ResponsePlot::Style::Points);
    if (!badX.empty())
        plot.addSeries(tr("Does not meet it (%1)").arg(badX.size()), badX, badY, DangerColor, ResponsePlot::Style::Points);
    if (!lateX.empty())
        plot.addSeries(tr("Not settled within %1 s (%2), drawn at the end").arg(numberText(tEnd)).arg(lateX.size()),
                       lateX, lateY, QColor(0x60, 0x00, 0x10), ResponsePlot::Style::Points);
    if (!run.result.members.empty()) {
        const double te = run.spec.nominal.design.settlingTimeS;
        const double tolerancePct = run.spec.acceptance.settlingTolerance * 100.0;
        const double limitTs = te * (1.0 + run.spec.acceptance.settlingTolerance);
        double maxOs = run.spec.acceptance.maxOvershootPct;
        for (const auto *v : {&okY, &badY, &lateY})
            for (double y : *v)
                maxOs = std::max(maxOs, y);
        plot.addLevel(tr("Overshoot limit %1 %").arg(numberText(run.spec.acceptance.maxOvershootPct)),
                      run.spec.acceptance.maxOvershootPct, 0.0, limitTs, QColor(0x90, 0x90, 0x90));
        plot.addSeries(tr("Requested settling time te = %1 s").arg(numberText(te, QString(), 4)), {te, te}, {0.0, maxOs},
                       QColor(0x1f, 0x5f, 0xa8), ResponsePlot::Style::Dotted, 1.2);
        plot.addSeries(tr("Accepted up to %1 s (te + %2 % tolerance)")
                           .arg(numberText(limitTs, QString(), 4), numberText(tolerancePct)),
                       {limitTs, limitTs}, {0.0, maxOs}, QColor(0x90, 0x90, 0x90), ResponsePlot::Style::Dashed, 1.2);
        std::vector<PlotMarker> markers;
        if (fastest) {
            const control::StepMetrics &f = run.result.members[*fastest].outcome.metrics;
            markers.push_back({tr("Fastest %1 s").arg(numberText(f.settlingTimeS, QString(), 4)), f.settlingTimeS,
                               std::isfinite(f.overshootPct) ? f.overshootPct : 0.0});
        }
        if (slowest && slowest != fastest) {
            const control::StepMetrics &w = run.result.members[*slowest].outcome.metrics;
            markers.push_back({tr("Slowest settled %1 s").arg(numberText(w.settlingTimeS, QString(), 4)), w.settlingTimeS,
                               std::isfinite(w.overshootPct) ? w.overshootPct : 0.0});
        }
        plot.setMarkers(markers);
    }
    plot.finish();
}

void fillFatigueForcePlot(ResponsePlot &plot, const FatigueRun &run)
{
    plot.clear();
    plot.setAxisLabels(tr("Time [s]"), tr("Force signal y [V]"));
    plot.setPlaceholder(tr("The current design is simulated here, by itself, while the muscle tires."));
    const control::LoopTrace &t = run.result.loop.trace;
    if (run.result.ok() && !t.t.empty()) {
        plot.addSeries(tr("Setpoint r(t)"), t.t, t.r, QColor(0x55, 0x55, 0x55), ResponsePlot::Style::Dashed, 1.4);
        plot.addSeries(tr("Force y(t)"), t.t, t.y, EnvelopeColor, ResponsePlot::Style::Line, 1.8);
        std::vector<PlotMarker> markers;
        if (run.result.worstTrackingError > 0.0) {
            double y = 0.0;
            for (std::size_t k = 0; k < t.t.size(); ++k)
                if (t.t[k] >= run.result.worstTrackingTimeS) {
                    y = t.y[k];
                    break;
                }
            markers.push_back({tr("Worst error %1 at %2 s")
                                   .arg(numberText(run.result.worstTrackingError, QString(), 3),
                                        numberText(run.result.worstTrackingTimeS, QString(), 4)),
                               run.result.worstTrackingTimeS, y});
        }
        plot.setMarkers(markers);
    }
    plot.finish();
}

void fillFatigueStimulusPlot(ResponsePlot &plot, const FatigueRun &run)
{
    plot.clear();
    plot.setAxisLabels(tr("Time [s]"), tr("Stimulus u [V]"));
    // beside the plot: u(t) rises from the bottom left to the limit lines at the top, no corner is free
    plot.setLegendCorner(Qt::AlignAbsolute | Qt::AlignRight | Qt::AlignTop);
    const control::LoopTrace &t = run.result.loop.trace;
    if (run.result.ok() && !t.t.empty()) {
        const SimulationOptions &o = run.spec.nominal.simulation;
        const double tEnd = t.t.back();
        if (o.outputLimitV)
            plot.addLevel(tr("Output limit %1 V").arg(numberText(*o.outputLimitV)), *o.outputLimitV, 0.0, tEnd,
                          QColor(0xe0, 0x7b, 0x00));
        if (o.dac.enabled)
            plot.addLevel(tr("D/A upper limit %1 V").arg(numberText(o.dac.highV)), o.dac.highV, 0.0, tEnd, DangerColor);
        plot.addSeries(tr("u(t): PID output"), t.t, t.u, EnvelopeColor, ResponsePlot::Style::Line, 1.6);
        if (!t.uApplied.empty())
            plot.addSeries(tr("Stimulus applied"), t.t, t.uApplied, QColor(0x90, 0x90, 0x90), ResponsePlot::Style::Dashed,
                           1.2);
        if (run.result.firstLimitS)
            plot.setMarkers({{tr("Limit reached at %1 s").arg(numberText(*run.result.firstLimitS, QString(), 4)),
                              *run.result.firstLimitS, o.outputLimitV.value_or(o.dac.highV)}});
    }
    plot.finish();
}

void fillFatigueBetaPlot(ResponsePlot &plot, const FatigueRun &run)
{
    plot.clear();
    plot.setAxisLabels(tr("Time [s]"), tr("β / β at start"));
    plot.setLegendAbove(2); // the falling curve and its final level fill the corners of this low plot
    const control::LoopTrace &t = run.result.loop.trace;
    if (run.result.ok() && !t.t.empty()) {
        const std::size_t n = std::min(t.t.size(), run.result.betaFraction.size());
        const std::vector<double> x(t.t.begin(), t.t.begin() + std::ptrdiff_t(n));
        const std::vector<double> y(run.result.betaFraction.begin(), run.result.betaFraction.begin() + std::ptrdiff_t(n));
        plot.addSeries(tr("Muscle gain fraction"), x, y, QColor(0x94, 0x40, 0xc0), ResponsePlot::Style::Line, 1.8);
        plot.addLevel(tr("Final fraction %1").arg(numberText(run.spec.finalFraction)), run.spec.finalFraction, 0.0,
                      t.t.back(), QColor(0x90, 0x90, 0x90));
    }
    plot.finish();
}

} // namespace rehab::widgets
