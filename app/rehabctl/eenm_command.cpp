// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl eenm design|simulate`: the stimulator's PID design and the simulated digital loop.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "margins_output.h"
#include "study_options.h"

#include "core/control/digital_loop.h"
#include "core/eenm/firmware_format.h"
#include "core/io/csv.h"
#include "core/io/trace_csv.h"
#include "core/io/patient_file.h"
#include "core/io/study_json.h"

#include <QJsonArray>

#include <cmath>
#include <iterator>
#include <optional>

namespace rehab::cli {

using namespace rehab::eenm;

namespace {
QString sci(double v)
{
    return formatFirmwareFloat(v).value_or(QString::number(v, 'e', 4));
}

QString num(double v, int digits = 5)
{
    return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("-");
}

void printDesignText(const StudySpec &s, const StudyResult &r)
{
    const PidDesign &d = *r.design.design;
    const Patient &p = s.patient;
    printLine(QStringLiteral("Patient: %1 (beta %2 N.s, xi %3, wn %4 rad/s)").arg(p.name).arg(p.beta).arg(p.xi).arg(p.wnRadS));
    printLine(QStringLiteral("G(s) = %1 / (s^2 + %2 s + %3)")
                  .arg(num(d.plant.num.coefficient(0), 6), num(d.plant.den.coefficient(1), 6), num(d.plant.den.coefficient(0), 6)));
    printLine(QStringLiteral("Method: %1, Ts = %2 s, settling time %3 s, clock %4 MHz")
                  .arg(d.method == DesignMethod::ZPlane ? QStringLiteral("z-plane pole-zero cancellation")
                                                        : QStringLiteral("analog pole placement"))
                  .arg(s.design.samplingTimeS)
                  .arg(s.design.settlingTimeS)
                  .arg(s.clockMHz));
    printLine(QStringLiteral("Kp = %1").arg(sci(d.gains.kp)));
    printLine(QStringLiteral("Ki = %1").arg(sci(d.gains.ki)));
    printLine(QStringLiteral("Kd = %1").arg(sci(d.gains.kd)));
    printLine(QStringLiteral("Ti = %1").arg(sci(d.tiS)));
    printLine(QStringLiteral("Td = %1").arg(sci(d.tdS)));
    if (r.timer.config) {
        const PicTimerConfig &t = *r.timer.config;
        printLine(QStringLiteral("Timer 0: N = %1 increments, prescaler 1:%2, T0CON code %3, real Ts = %4 s")
                      .arg(formatFirmwareIncrements(t.increments).value_or(QString::number(t.increments)))
                      .arg(t.prescaler)
                      .arg(t.t0conCode)
                      .arg(t.actualTsS, 0, 'g', 8));
    }
    printLine(QStringLiteral("A/D: %1 bits needed (%2 for %3 V at %4)")
                  .arg(r.adcSizing.bits)
                  .arg(num(r.adcSizing.exactBits, 5))
                  .arg(r.adcSizing.rangeV)
                  .arg(r.adcSizing.precision));
    printLine(QStringLiteral("D/A: %1 bits needed (%2 for %3 V x DC gain %4 at %5)")
                  .arg(r.dacSizing.bits)
                  .arg(num(r.dacSizing.exactBits, 5))
                  .arg(r.dacSizing.rangeV)
                  .arg(num(d.plant.dcGain(), 6))
                  .arg(r.dacSizing.precision));
    printLine(QStringLiteral("Word length: %1 bits (%2 = %3 = 2^%4: %5 mantissa bits + sign)")
                  .arg(r.wordLength.totalBits)
                  .arg(r.wordLength.smallestName)
                  .arg(sci(r.wordLength.smallestValue))
                  .arg(num(r.wordLength.exponent, 4))
                  .arg(r.wordLength.mantissaBits));
}

void printMetricsText(const StudySpec &s, const StudyResult &r)
{
    const auto &m = r.metrics;
    printLine(QStringLiteral("Simulated %1 s (%2 samples): %3")
                  .arg(s.simulation.durationS)
                  .arg(r.loop ? r.loop->samples : 0)
                  .arg(s.simulation.adc.enabled || s.simulation.dac.enabled || s.simulation.arithmetic == control::Arithmetic::Float32
                           ? QStringLiteral("digital loop with converters/arithmetic as configured")
                           : QStringLiteral("ideal digital loop")));
    printLine(QStringLiteral("Rise time (10-90 %) = %1 s").arg(num(m.riseTimeS)));
    printLine(QStringLiteral("Settling time (%1 % band) = %2")
                  .arg(s.simulation.metrics.settlingBand * 100.0)
                  .arg(m.settled ? num(m.settlingTimeS) + QStringLiteral(" s") : QStringLiteral("not settled")));
    printLine(QStringLiteral("Overshoot = %1 %, peak %2 at %3 s").arg(num(m.overshootPct, 4), num(m.peak), num(m.peakTimeS)));
    printLine(QStringLiteral("Steady-state error = %1").arg(num(m.steadyStateError, 4)));
    printLine(QStringLiteral("Output range y = [%1, %2], controller output u = [%3, %4] V")
                  .arg(num(r.yRange.min), num(r.yRange.max), num(r.uRange.min), num(r.uRange.max)));
}

void printWarnings(const StudyResult &r)
{
    for (const Diagnostic &w : r.warnings)
        printLine(QStringLiteral("%1: %2")
                      .arg(w.severity == Severity::Danger    ? QStringLiteral("Danger")
                           : w.severity == Severity::Warning ? QStringLiteral("Warning")
                                                             : QStringLiteral("Note"),
                           w.message));
    printLine(r.canBeSent() ? QStringLiteral("Device check (firmware preset): passed, the design can be sent.")
                            : QStringLiteral("Device check (firmware preset): FAILED, do not send this design."));
}

int runDesign(const QCommandLineParser &p)
{
    const StudySpec session = studySpecFromOptions(p, false);
    // the design's own check runs the loop the design assumes, whatever the session simulates
    StudySpec spec = session;
    spec.simulation = idealSimulation();
    spec.simulation.durationS = session.simulation.durationS;
    spec.simulation.setpoint = session.simulation.setpoint;
    spec.simulation.metrics = session.simulation.metrics;
    const StudyResult r = runStudyOrThrow(spec);
    noteAveragePatient(p);
    if (p.isSet(QStringLiteral("save-patient"))) {
        const QString path = p.value(QStringLiteral("save-patient"));
        if (path.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--save-patient needs a file name"));
        if (auto e = io::writePatientFile(path, session))
            throw UsageError(QStringLiteral("--save-patient: %1").arg(*e));
    }
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o = io::designToJson(r);
        o.insert(QStringLiteral("spec"), io::studySpecToJson(spec));
        o.insert(QStringLiteral("firmwareFields"), io::firmwareFieldsToJson(r, spec.simulation.setpoint, spec.design.samplingTimeS));
        o.insert(QStringLiteral("idealLoop"), io::simulationToJson(r).value(QStringLiteral("metrics")));
        printJson(o);
    } else {
        printDesignText(spec, r);
        printWarnings(r);
    }
    return ExitOk;
}

/// Refuses, before anything runs, a --csv run that cannot run or whose file would not fit where it goes.
void checkCsvRun(const StudySpec &spec, const QString &path)
{
    const DesignResult design = designPid(spec.patient, spec.design);
    if (!design.design)
        return; // runStudy says why
    throwOnNegativeGains(spec, *design.design);
    const PicTimerResult timer = picTimer0(spec.design.samplingTimeS, spec.clockMHz);
    const control::LoopConfig cfg = loopConfigFor(spec, spec.simulation.gainsOverride.value_or(design.design->gains),
                                                  timer.config ? timer.config->actualTsS : 0.0);
    if (auto e = control::validateLoopConfig(cfg))
        throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    const std::size_t rows = cfg.sampleCount();
    const qint64 bytes = io::csvBytesUpperBound(io::traceCsvHeader(), io::traceCsvHeader().size(), rows);
    if (auto e = io::checkCsvRoom(path, bytes, rows, io::freeBytesFor(path)))
        throw UsageError(QStringLiteral("--csv: %1").arg(*e));
}

int runSimulate(const QCommandLineParser &p)
{
    const StudySpec spec = studySpecFromOptions(p, true);
    std::optional<StudyResult> result;
    if (p.isSet(QStringLiteral("csv"))) {
        // streamed: written as it is simulated, only what the metrics need kept
        const QString path = p.value(QStringLiteral("csv"));
        if (path.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--csv needs a file name"));
        checkCsvRun(spec, path);
        io::CsvStreamWriter writer(path);
        if (auto e = writer.open(io::traceCsvHeader()))
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
        io::TraceCsvSink sink(writer);
        result = runStudyOrThrow(spec, &sink); // on a usage error the file is not committed
        if (auto e = writer.commit())
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    } else {
        result = runStudyOrThrow(spec);
    }
    const StudyResult &r = *result;
    noteAveragePatient(p);
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject o = io::simulationToJson(r);
        o.insert(QStringLiteral("spec"), io::studySpecToJson(spec));
        o.insert(QStringLiteral("design"), io::designToJson(r));
        printJson(o);
    } else {
        printDesignText(spec, r);
        printMetricsText(spec, r);
        printWarnings(r);
    }
    return ExitOk;
}
/// The gains whose margins are asked for: the design's, each overridden by --kp, --ki, --kd.
control::PidGains marginGains(const QCommandLineParser &p, const PidDesign &d)
{
    control::PidGains g = d.gains;
    if (const auto kp = optionalDouble(p, QStringLiteral("kp")))
        g.kp = *kp;
    if (const auto ki = optionalDouble(p, QStringLiteral("ki")))
        g.ki = *ki;
    if (const auto kd = optionalDouble(p, QStringLiteral("kd")))
        g.kd = *kd;
    for (const double k : {g.kp, g.ki, g.kd})
        if (!std::isfinite(k))
            throw UsageError(QStringLiteral("--kp, --ki and --kd must be finite numbers"));
    return g;
}

int runMargins(const QCommandLineParser &p)
{
    const StudySpec spec = studySpecFromOptions(p, false);
    const DesignResult design = designPid(spec.patient, spec.design);
    if (!design.design)
        throw UsageError(design.error);
    noteAveragePatient(p);
    const control::PidGains g = marginGains(p, *design.design);
    const double ts = spec.design.samplingTimeS;
    // --delay-s, else the patient file's session, else the PIC18F4520 interrupt routine's time at --clock-mhz: the
    // firmware's loop, as the margins of `eenm design` and `simulate` take it
    SimulationOptions firmware = deviceSimulationFor(spec.simulation);
    if (const auto entered = computationDelayOption(p, ts))
        firmware.computationDelayS = *entered;
    const ComputationDelay delay = computationDelayFor(firmware, spec.clockMHz);
    const double delayS = delay.seconds;
    if (const auto e = control::computationDelayProblem(delayS, ts))
        throw UsageError(QStringLiteral("--patient: %1").arg(*e));
    const auto loop = control::digitalOpenLoop(g, ts, design.design->plant, delayS);
    if (!loop)
        throw UsageError(QStringLiteral("the loop with a computation delay of %1 s cannot be discretized").arg(delayS));
    const control::StabilityMargins m = control::discreteMargins(*loop);
    const std::vector<Diagnostic> findings = control::marginFindings(m, control::LoopSubject::PatientLoop);
    const QString loopText =
        QStringLiteral("the firmware's PID (Kp %1, Ki %2, Kd %3) on the ZOH plant at Ts = %4 s, broken at the plant input%5")
            .arg(sci(g.kp), sci(g.ki), sci(g.kd))
            .arg(ts)
            .arg(delayS > 0.0 ? QStringLiteral(", computation delay %1 s (%2)").arg(delayS).arg(delay.describe()) : QString());
    printMargins(p.isSet(QStringLiteral("json")), m, g, ts, delayS, findings, loopText);
    return ExitOk;
}

/// The PIC18F4520 interrupt routine's time at --clock-mhz against the period Timer 0 gives for --ts.
int runBudget(const QCommandLineParser &p)
{
    const StudySpec spec = studySpecFromOptions(p, false);
    const IsrBudget b = picIsrBudget({spec.clockMHz, PicIsrBudgetSpec{}.adcon2});
    if (!b.ok())
        throw UsageError(QStringLiteral("--clock-mhz: %1").arg(b.error));
    const PicTimerResult timer = picTimer0(spec.design.samplingTimeS, spec.clockMHz);
    const IsrFit f = picIsrFit(b, timer.config ? timer.config->actualTsS : spec.design.samplingTimeS);
    if (p.isSet(QStringLiteral("json"))) {
        printJson(io::isrBudgetToJson(b, f));
    } else {
        printLine(QStringLiteral("PIC18F4520 interrupt routine at %1 MHz (TCY %2 us, TAD %3 us):")
                      .arg(b.clockMHz)
                      .arg(b.cycleUs)
                      .arg(b.tadUs));
        printLine(QStringLiteral("%1 %2 %3 %4 %5")
                      .arg(QStringLiteral("operation"), -52)
                      .arg(QStringLiteral("count"), 5)
                      .arg(QStringLiteral("cycles each"), 12)
                      .arg(QStringLiteral("cycles"), 8)
                      .arg(QStringLiteral("us"), 8));
        for (const BudgetRow &r : b.rows)
            printLine(QStringLiteral("%1 %2 %3 %4 %5")
                          .arg(r.operation, -52)
                          .arg(r.count, 5)
                          .arg(num(r.cyclesEach), 12)
                          .arg(num(r.cycles), 8)
                          .arg(QString::number(r.us, 'f', 1), 8));
        printLine(QStringLiteral("Total %1 cycles = %2 us (low %3 us, high %4 us); A/D %5 us, control law %6 us")
                      .arg(num(b.totalCycles, 7), QString::number(b.totalUs, 'f', 1), QString::number(b.lowUs, 'f', 1),
                           QString::number(b.highUs, 'f', 1), QString::number(b.inputUs, 'f', 1),
                           QString::number(b.controlLawUs, 'f', 1)));
        printLine(QStringLiteral("From the sample to the D/A write (the loop's computation delay): %1 us")
                      .arg(QString::number(b.delayS * 1e6, 'f', 1)));
        if (f.fits)
            printLine(QStringLiteral("Sampling period %1 us: fits, %2 % idle")
                          .arg(QString::number(f.periodUs, 'f', 1), QString::number(f.idleFraction * 100.0, 'f', 1)));
        else // a negative idle share says nothing: how many periods the routine takes does
            printLine(QStringLiteral("Sampling period %1 us: OVERRUN, the routine takes up to %2 periods")
                          .arg(QString::number(f.periodUs, 'f', 1), QString::number(b.highUs / f.periodUs, 'f', 2)));
        for (const Diagnostic &d : b.findings)
            printLine(QStringLiteral("Warning: %1").arg(d.message));
        if (f.finding)
            printLine(QStringLiteral("%1: %2")
                          .arg(f.finding->severity == Severity::Danger ? QStringLiteral("Danger") : QStringLiteral("Warning"),
                               f.finding->message));
    }
    return f.fits ? ExitOk : ExitFailure;
}
} // namespace

std::vector<Command> eenmCommands()
{
    const QString g = QStringLiteral("eenm");
    Options design = designOptions();
    design.push_back(opt("save-patient", "Write the session (patient, specifications, method and the patient file's simulation "
                                         "options) to this patient file (version 2).", "file")
                         .unit("path").def("none").range("a writable file"));
    Options simulate = designOptions();
    simulate << simulationOptions();
    Options margins = designOptions();
    for (const Option &o : simulationOptions())
        if (o.name == QLatin1String("kp") || o.name == QLatin1String("ki") || o.name == QLatin1String("kd"))
            margins.push_back(o);
    margins.push_back(computationDelayDefinition());
    return {
        {g, QStringLiteral("design"), QStringLiteral("Design the stimulator's PID for a patient."), design,
         QStringLiteral("rehabctl eenm design --preset p1 --settling 4 --ts 0.001 --json"), runDesign},
        {g, QStringLiteral("simulate"), QStringLiteral("Simulate the stimulator's digital loop."), simulate,
         QStringLiteral("rehabctl eenm simulate --preset avg --firmware --duration 10 --csv trace.csv"), runSimulate},
        {g, QStringLiteral("margins"),
         QStringLiteral("Stability margins of the digital loop: gain, phase and delay margins, sensitivity peak, bandwidth."),
         margins, QStringLiteral("rehabctl eenm margins --preset p1 --kp 0.2 --ki 1 --json"), runMargins},
        {g, QStringLiteral("budget"),
         QStringLiteral("The PIC18F4520 interrupt routine's time (A/D, software-float PID, port writes) against the "
                        "sampling period; exit 1 when it overruns."),
         designOptions(), QStringLiteral("rehabctl eenm budget --preset avg --ts 0.001 --clock-mhz 40 --json"), runBudget},
        {g, QStringLiteral("robustness"), QStringLiteral("Evaluate one design over a family of patients."), robustnessOptions(),
         QStringLiteral("rehabctl eenm robustness --preset avg --beta-range 20% --samples 200 --json"), runRobustnessCommand},
        {g, QStringLiteral("fatigue"), QStringLiteral("Hold a force while the muscle tires."), fatigueOptions(),
         QStringLiteral("rehabctl eenm fatigue --preset avg --profile exponential --final-fraction 0.6 --duration 120"), runFatigueCommand},
        {g, QStringLiteral("timing"),
         QStringLiteral("How late the controller can be: the response and margins against a constant computation delay, "
                        "and with a delay drawn per sample (jitter)."),
         timingOptions(), QStringLiteral("rehabctl eenm timing --preset avg --points 21 --jitter-s 0:0.0009 --runs 100 --json"),
         runTimingCommand},
        {g, QStringLiteral("identify"), QStringLiteral("Fit the patient's muscle model to a recorded step (CSV: time, stimulus, force)."),
         identifyOptions(), QStringLiteral("rehabctl eenm identify --csv step.csv --save-patient fitted.json"), runIdentifyCommand},
        {g, QStringLiteral("stimulation"),
         QStringLiteral("Pulses on the skin: the modulation law, the recruitment curve, the safety envelope's margins and the "
                        "pulse-level loop with and without linearization; exit 2 when a limit is exceeded."),
         stimulationOptions(), QStringLiteral("rehabctl eenm stimulation --preset avg --modulation pw --max-charge-uc 20 --json"),
         runStimulationCommand},
        {g, QStringLiteral("recruitment"),
         QStringLiteral("Fit the recruitment curve (threshold, saturation, plateau force) to an isometric recording (CSV: time, "
                        "pulse width, force)."),
         recruitmentOptions(), QStringLiteral("rehabctl eenm recruitment --csv recruitment_ramp.csv --json"), runRecruitmentCommand},
    };
}

} // namespace rehab::cli
