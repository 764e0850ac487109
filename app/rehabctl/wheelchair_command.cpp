// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl wheelchair stability|region|identify|decode|simulate`: the chair's speed loops, motors, sip-and-puff and drive.
#include "cli_common.h"
#include "commands.h"

#include "core/control/stability_region.h"
#include "core/io/csv.h"
#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/motor_identification.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QJsonArray>
#include <QRegularExpression>

#include <cmath>

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
QCommandLineOption opt(const char *name, const char *help, const char *valueName = nullptr)
{
    QCommandLineOption o{QString::fromLatin1(name), QString::fromLatin1(help)};
    if (valueName)
        o.setValueName(QLatin1String(valueName));
    return o;
}

const QString Json = QStringLiteral("json");

QString requiredValue(const QCommandLineParser &p, const char *name, const char *what)
{
    const QString n = QLatin1String(name);
    if (!p.isSet(n) || p.value(n).trimmed().isEmpty())
        throw UsageError(QStringLiteral("--%1 is required: %2").arg(n, QLatin1String(what)));
    return p.value(n);
}

/// "1 3 3 1", "1,3,3,1" or "[1, 3, 3, 1]": coefficients in descending powers.
Polynomial coefficientsOption(const QCommandLineParser &p, const char *name)
{
    QString text = requiredValue(p, name, "coefficients in descending powers of s, e.g. \"1 3 3 1\"");
    text.remove(QLatin1Char('[')).remove(QLatin1Char(']'));
    const QStringList parts = text.split(QRegularExpression(QStringLiteral("[\\s,;]+")), Qt::SkipEmptyParts);
    std::vector<double> c;
    for (const QString &s : parts) {
        bool ok = false;
        const double v = s.toDouble(&ok);
        if (!ok || !std::isfinite(v))
            throw UsageError(QStringLiteral("--%1: \"%2\" is not a number; give coefficients in descending powers of s, "
                                            "e.g. \"1 3 3 1\"")
                                 .arg(QLatin1String(name), s));
        c.push_back(v);
    }
    if (c.empty())
        throw UsageError(QStringLiteral("--%1 is empty; give coefficients in descending powers of s").arg(QLatin1String(name)));
    return Polynomial::fromDescending(c);
}

ControllerKind controllerOption(const QCommandLineParser &p, const QStringList &allowed)
{
    const QString v = requiredValue(p, "controller", qPrintable(allowed.join(QLatin1Char('|'))));
    if (!allowed.contains(v))
        throw UsageError(QStringLiteral("--controller: \"%1\" is not one of %2").arg(v, allowed.join(QLatin1Char('|'))));
    return *controllerKindFromKey(v);
}

double samplingTimeOption(const QCommandLineParser &p)
{
    const auto ts = optionalDouble(p, QStringLiteral("ts"));
    if (ts && !(*ts > 0.0 && *ts <= 10.0))
        throw UsageError(QStringLiteral("--ts must be a sampling time in seconds above 0 and at most 10 (got %1)").arg(*ts));
    return ts.value_or(0.0);
}

/// LO:HI:N, N from 1 to maxCount, LO <= HI.
std::vector<double> gridOption(const QCommandLineParser &p, const QString &name, int maxCount)
{
    const QString text = p.value(name);
    const QStringList parts = text.split(QLatin1Char(':'));
    bool ok1 = false, ok2 = false, ok3 = false;
    const double lo = parts.size() == 3 ? parts[0].toDouble(&ok1) : 0.0;
    const double hi = parts.size() == 3 ? parts[1].toDouble(&ok2) : 0.0;
    const int n = parts.size() == 3 ? parts[2].toInt(&ok3) : 0;
    if (!ok1 || !ok2 || !ok3 || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo || n < 1 || n > maxCount)
        throw UsageError(QStringLiteral("--%1: \"%2\" must be LO:HI:N with LO <= HI and N from 1 to %3, e.g. 0:50:400")
                             .arg(name, text)
                             .arg(maxCount));
    return linearGrid(lo, hi, n);
}

QJsonValue bound(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonArray intervalsJson(const GainSet &s)
{
    QJsonArray a;
    for (const GainInterval &i : s.intervals)
        a.append(QJsonArray{bound(i.lo), bound(i.hi)});
    return a;
}

QString intervalsText(const GainSet &s)
{
    if (s.empty())
        return QStringLiteral("none (no Kp stabilizes this loop)");
    QStringList parts;
    for (const GainInterval &i : s.intervals)
        parts << QStringLiteral("(%1, %2)").arg(std::isfinite(i.lo) ? QString::number(i.lo, 'g', 10) : QStringLiteral("-inf"),
                                                std::isfinite(i.hi) ? QString::number(i.hi, 'g', 10) : QStringLiteral("+inf"));
    return parts.join(QStringLiteral(" U "));
}

QJsonArray descendingJson(const Polynomial &p)
{
    QJsonArray a;
    for (double c : p.descending())
        a.append(c);
    return a;
}

TransferFunction plantOptions(const QCommandLineParser &p)
{
    return TransferFunction::continuous(coefficientsOption(p, "num"), coefficientsOption(p, "den"));
}

void addPlantOptions(QCommandLineParser &p)
{
    p.addOption(opt("num", "Plant numerator, coefficients in descending powers of s.", "C..."));
    p.addOption(opt("den", "Plant denominator, coefficients in descending powers of s.", "C..."));
    p.addOption(opt("ts", "Analyse the digital loop at this sampling time [s] (ZOH plant, the firmware's PID).", "SECONDS"));
}

void addHelp(QCommandLineParser &p)
{
    p.addHelpOption();
}

bool helpRequested(const QStringList &args)
{
    return args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h"));
}

int runStability(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Exact set of stabilizing Kp (Routh-Hurwitz with the gain as a parameter)."));
    addHelp(p);
    addPlantOptions(p);
    p.addOption(opt("controller", "p | pi | pid: the controller whose Kp is free.", "KIND"));
    p.addOption(opt("ki", "Fixed integral gain (pi, pid; default 0).", "K"));
    p.addOption(opt("kd", "Fixed derivative gain (pid; default 0).", "K"));
    p.addOption(opt("json", "Print JSON."));
    parseOrThrow(p, args);
    if (helpRequested(args)) {
        printLine(p.helpText());
        return ExitOk;
    }
    const TransferFunction plant = plantOptions(p);
    const ControllerKind kind = controllerOption(p, {QStringLiteral("p"), QStringLiteral("pi"), QStringLiteral("pid")});
    const LoopFamilySpec spec{kind, doubleOption(p, QStringLiteral("ki"), 0.0), doubleOption(p, QStringLiteral("kd"), 0.0),
                              samplingTimeOption(p)};
    const KpSetResult r = stableKpSet(plant, spec);
    if (!r.error.isEmpty())
        throw UsageError(r.error);
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("kpIntervals"), intervalsJson(r.kp));
        o.insert(QStringLiteral("controller"), controllerKindKey(kind));
        o.insert(QStringLiteral("ki"), kind == ControllerKind::P ? 0.0 : spec.ki);
        o.insert(QStringLiteral("kd"), kind == ControllerKind::PID ? spec.kd : 0.0);
        o.insert(QStringLiteral("loop"), spec.samplingTimeS > 0.0 ? QStringLiteral("digital") : QStringLiteral("continuous"));
        o.insert(QStringLiteral("samplingTimeS"), spec.samplingTimeS > 0.0 ? QJsonValue(spec.samplingTimeS) : QJsonValue(QJsonValue::Null));
        QJsonObject ch;
        ch.insert(QStringLiteral("variable"), r.characteristic.discrete ? QStringLiteral("z") : QStringLiteral("s"));
        ch.insert(QStringLiteral("a"), descendingJson(r.characteristic.family.a));
        ch.insert(QStringLiteral("b"), descendingJson(r.characteristic.family.b));
        ch.insert(QStringLiteral("form"), QStringLiteral("a + Kp b, descending powers"));
        o.insert(QStringLiteral("characteristic"), ch);
        QJsonArray b;
        for (double v : r.analysis.boundaries)
            b.append(v);
        o.insert(QStringLiteral("candidateBoundaries"), b);
        // The Routh first column as rational functions of Kp (in s, or in w for the digital loop).
        QJsonArray column;
        const auto &dets = r.analysis.hurwitzDeterminants;
        if (!dets.empty()) {
            column.append(QJsonObject{{QStringLiteral("numerator"), descendingJson(r.analysis.leadingCoefficient)},
                                      {QStringLiteral("denominator"), QJsonArray{1.0}}});
            for (std::size_t i = 1; i < dets.size(); ++i)
                column.append(QJsonObject{{QStringLiteral("numerator"), descendingJson(dets[i])},
                                          {QStringLiteral("denominator"), descendingJson(dets[i - 1])}});
        }
        o.insert(QStringLiteral("routhFirstColumn"), column);
        o.insert(QStringLiteral("routhVariable"), r.characteristic.discrete ? QStringLiteral("w = (z - 1)/(z + 1)") : QStringLiteral("s"));
        o.insert(QStringLiteral("warnings"), r.warning.isEmpty() ? QJsonArray{} : QJsonArray{r.warning});
        printJson(o);
    } else {
        printLine(QStringLiteral("%1 loop, %2 controller%3: stable Kp %4")
                      .arg(spec.samplingTimeS > 0.0 ? QStringLiteral("Digital (Ts = %1 s)").arg(spec.samplingTimeS)
                                                    : QStringLiteral("Continuous"),
                           controllerKindKey(kind).toUpper(),
                           kind == ControllerKind::P ? QString()
                                                     : QStringLiteral(" (Ki = %1%2)")
                                                           .arg(spec.ki)
                                                           .arg(kind == ControllerKind::PID ? QStringLiteral(", Kd = %1").arg(spec.kd) : QString()),
                           intervalsText(r.kp)));
        if (!r.warning.isEmpty())
            printLine(QStringLiteral("Warning: %1").arg(r.warning));
    }
    return ExitOk;
}

int runRegion(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Stability region: the stable Kp intervals over a grid of Ki (and Kd)."));
    addHelp(p);
    addPlantOptions(p);
    p.addOption(opt("controller", "pi | pid.", "KIND"));
    p.addOption(opt("ki", "Grid of Ki values.", "LO:HI:N"));
    p.addOption(opt("kd", "Grid of Kd values (pid; default 0).", "LO:HI:N"));
    p.addOption(opt("csv", "Write the rows (ki, kd, intervals, kp_lo, kp_hi; inf for an unbounded end, nan when none).", "FILE"));
    p.addOption(opt("json", "Print a JSON summary."));
    parseOrThrow(p, args);
    if (helpRequested(args)) {
        printLine(p.helpText());
        return ExitOk;
    }
    const TransferFunction plant = plantOptions(p);
    const ControllerKind kind = controllerOption(p, {QStringLiteral("pi"), QStringLiteral("pid")});
    requiredValue(p, "ki", "a grid LO:HI:N of Ki values");
    const QString csvPath = requiredValue(p, "csv", "the file to write the region to");
    RegionSweepSpec spec;
    spec.controller = kind;
    spec.kiValues = gridOption(p, QStringLiteral("ki"), 100000);
    if (p.isSet(QStringLiteral("kd"))) {
        if (kind != ControllerKind::PID)
            throw UsageError(QStringLiteral("--kd needs --controller pid"));
        spec.kdValues = gridOption(p, QStringLiteral("kd"), 100000);
    }
    if (spec.kiValues.size() * spec.kdValues.size() > 1000000)
        throw UsageError(QStringLiteral("the grid has more than 1000000 (Ki, Kd) pairs: use fewer points"));
    spec.samplingTimeS = samplingTimeOption(p);
    spec.threads = 2;
    const RegionSweepResult r = sweepStabilityRegion(plant, spec);
    if (!r.error.isEmpty())
        throw UsageError(r.error);
    std::vector<double> ki, kd, count, lo, hi;
    std::size_t stableRows = 0;
    for (const RegionRow &row : r.rows) {
        stableRows += row.kp.empty() ? 0 : 1;
        if (row.kp.empty()) {
            ki.push_back(row.ki);
            kd.push_back(row.kd);
            count.push_back(0.0);
            lo.push_back(std::nan(""));
            hi.push_back(std::nan(""));
        }
        for (const GainInterval &i : row.kp.intervals) {
            ki.push_back(row.ki);
            kd.push_back(row.kd);
            count.push_back(static_cast<double>(row.kp.intervals.size()));
            lo.push_back(i.lo);
            hi.push_back(i.hi);
        }
    }
    if (auto e = io::writeCsvFile(csvPath, {QStringLiteral("ki"), QStringLiteral("kd"), QStringLiteral("intervals"),
                                            QStringLiteral("kp_lo"), QStringLiteral("kp_hi")},
                                  {&ki, &kd, &count, &lo, &hi}))
        throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("csv"), csvPath);
        o.insert(QStringLiteral("controller"), controllerKindKey(kind));
        o.insert(QStringLiteral("loop"), spec.samplingTimeS > 0.0 ? QStringLiteral("digital") : QStringLiteral("continuous"));
        o.insert(QStringLiteral("samplingTimeS"), spec.samplingTimeS > 0.0 ? QJsonValue(spec.samplingTimeS) : QJsonValue(QJsonValue::Null));
        o.insert(QStringLiteral("gridPoints"), static_cast<qint64>(r.rows.size()));
        o.insert(QStringLiteral("stablePoints"), static_cast<qint64>(stableRows));
        o.insert(QStringLiteral("csvRows"), static_cast<qint64>(ki.size()));
        printJson(o);
    } else {
        printLine(QStringLiteral("%1 grid points, %2 with a stable Kp interval; written to %3")
                      .arg(r.rows.size())
                      .arg(stableRows)
                      .arg(csvPath));
    }
    return ExitOk;
}

io::CsvTable readTable(const QString &path, int minColumns, const char *what)
{
    const io::CsvReadResult r = io::readCsvFile(path, minColumns);
    if (!r.table)
        throw UsageError(QStringLiteral("--csv %1: %2").arg(path, r.error));
    if (static_cast<int>(r.table->columns.size()) < minColumns)
        throw UsageError(QStringLiteral("%1 needs %2 columns: %3").arg(path).arg(minColumns).arg(QLatin1String(what)));
    return *r.table;
}

int runIdentify(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Identify a motor K m / (T s + 1) from a recorded voltage step."));
    addHelp(p);
    p.addOption(opt("csv", "Recorded step: columns time [s], input voltage [V], wheel speed.", "FILE"));
    p.addOption(opt("cutoff-hz", "Low-pass cut-off applied to both signals (default 50; 0: none).", "HZ"));
    p.addOption(opt("residuals", "Write t, measured (filtered), model, residual to this CSV.", "FILE"));
    p.addOption(opt("json", "Print JSON."));
    parseOrThrow(p, args);
    if (helpRequested(args)) {
        printLine(p.helpText());
        return ExitOk;
    }
    const QString path = requiredValue(p, "csv", "the recorded step (time, voltage, speed)");
    IdentificationParams params;
    params.cutoffHz = doubleOption(p, QStringLiteral("cutoff-hz"), 50.0);
    const io::CsvTable table = readTable(path, 3, "time [s], input voltage [V], wheel speed");
    const IdentificationResult r = identifyFirstOrder(table, params);
    if (!r.fit)
        throw UsageError(QStringLiteral("%1: %2").arg(path, r.error));
    const FirstOrderFit &f = *r.fit;
    if (p.isSet(QStringLiteral("residuals"))) {
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("residuals")),
                                      {QStringLiteral("t"), QStringLiteral("measured"), QStringLiteral("model"), QStringLiteral("residual")},
                                      {&f.t, &f.measured, &f.model, &f.residuals}))
            throw UsageError(QStringLiteral("--residuals: %1").arg(*e));
    }
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("K"), f.gain);
        o.insert(QStringLiteral("T"), f.timeConstantS);
        o.insert(QStringLiteral("nrmse"), f.nrmsePercent);
        o.insert(QStringLiteral("fitPercent"), f.fitPercent);
        o.insert(QStringLiteral("poleForm"), QJsonObject{{QStringLiteral("numerator"), f.gain / f.timeConstantS},
                                                         {QStringLiteral("pole"), 1.0 / f.timeConstantS}});
        o.insert(QStringLiteral("arx"), QJsonObject{{QStringLiteral("a"), f.arxA},
                                                    {QStringLiteral("b"), f.arxB},
                                                    {QStringLiteral("leastSquaresK"), f.arxGain},
                                                    {QStringLiteral("leastSquaresT"), f.arxTimeConstantS}});
        o.insert(QStringLiteral("samplingTimeS"), f.samplingTimeS);
        o.insert(QStringLiteral("samples"), static_cast<qint64>(f.t.size()));
        o.insert(QStringLiteral("stepTimeS"), f.stepTimeS);
        o.insert(QStringLiteral("stepAmplitudeV"), f.stepAmplitudeV);
        o.insert(QStringLiteral("cutoffHz"), params.cutoffHz);
        QJsonArray w;
        for (const QString &s : f.warnings)
            w.append(s);
        o.insert(QStringLiteral("warnings"), w);
        printJson(o);
    } else {
        printLine(QStringLiteral("H(s) = %1 / (%2 s + 1)  =  %3 / (s + %4)")
                      .arg(f.gain, 0, 'g', 6)
                      .arg(f.timeConstantS, 0, 'g', 6)
                      .arg(f.gain / f.timeConstantS, 0, 'g', 6)
                      .arg(1.0 / f.timeConstantS, 0, 'g', 6));
        printLine(QStringLiteral("K = %1, T = %2 s, NRMSE = %3 % (fit %4 %), %5 samples at %6 s, step %7 V at %8 s")
                      .arg(f.gain, 0, 'g', 6)
                      .arg(f.timeConstantS, 0, 'g', 6)
                      .arg(f.nrmsePercent, 0, 'f', 2)
                      .arg(f.fitPercent, 0, 'f', 2)
                      .arg(f.t.size())
                      .arg(f.samplingTimeS)
                      .arg(f.stepAmplitudeV)
                      .arg(f.stepTimeS));
        for (const QString &s : f.warnings)
            printLine(QStringLiteral("Warning: %1").arg(s));
    }
    return ExitOk;
}

void addDecoderOptions(QCommandLineParser &p)
{
    p.addOption(opt("full-scale", "Flow sensor full scale (default 1.0).", "X"));
    p.addOption(opt("threshold", "Pulse threshold, fraction of full scale (default 0.2).", "F"));
    p.addOption(opt("hysteresis", "Release hysteresis, fraction of full scale (default 0.05).", "F"));
    p.addOption(opt("short", "Short pulse window centre [s] (default 0.5).", "S"));
    p.addOption(opt("medium", "Medium pulse window centre [s] (default 1.0).", "S"));
    p.addOption(opt("long", "Long pulse window centre [s] (default 1.5).", "S"));
    p.addOption(opt("tolerance", "Half-width of every window [s] (default 0.2).", "S"));
    p.addOption(opt("min-gap", "A dip shorter than this does not end a pulse [s] (default 0.05).", "S"));
    p.addOption(opt("baseline-tau", "Drift tracking time constant [s] (default 5; 0: off).", "S"));
}

SipPuffParams decoderParams(const QCommandLineParser &p)
{
    SipPuffParams s;
    s.fullScale = doubleOption(p, QStringLiteral("full-scale"), s.fullScale);
    s.threshold = doubleOption(p, QStringLiteral("threshold"), s.threshold);
    s.hysteresis = doubleOption(p, QStringLiteral("hysteresis"), s.hysteresis);
    s.shortS = doubleOption(p, QStringLiteral("short"), s.shortS);
    s.mediumS = doubleOption(p, QStringLiteral("medium"), s.mediumS);
    s.longS = doubleOption(p, QStringLiteral("long"), s.longS);
    s.toleranceS = doubleOption(p, QStringLiteral("tolerance"), s.toleranceS);
    s.minGapS = doubleOption(p, QStringLiteral("min-gap"), s.minGapS);
    s.baselineTimeConstantS = doubleOption(p, QStringLiteral("baseline-tau"), s.baselineTimeConstantS);
    if (auto e = validateSipPuffParams(s))
        throw UsageError(*e);
    return s;
}

DecodeResult decodeFile(const QString &path, const SipPuffParams &params)
{
    const io::CsvTable table = readTable(path, 2, "time [s], flow");
    const DecodeResult r = decodeSipPuff(table.columns[0], table.columns[1], params);
    if (!r.error.isEmpty())
        throw UsageError(QStringLiteral("%1: %2").arg(path, r.error));
    return r;
}

QJsonArray commandsJson(const DecodeResult &r)
{
    QJsonArray a;
    for (const DecodedCommand &c : r.commands)
        a.append(QJsonObject{{QStringLiteral("t"), c.tS},
                             {QStringLiteral("command"), driveCommandKey(c.command)},
                             {QStringLiteral("kind"), pulseKindKey(c.kind)},
                             {QStringLiteral("startS"), c.startS},
                             {QStringLiteral("durationS"), c.durationS}});
    return a;
}

QJsonArray rejectedJson(const DecodeResult &r)
{
    QJsonArray a;
    for (const RejectedPulse &p : r.rejected)
        a.append(QJsonObject{{QStringLiteral("t"), p.startS},
                             {QStringLiteral("durationS"), p.durationS},
                             {QStringLiteral("kind"), pulseKindKey(p.kind)},
                             {QStringLiteral("code"), p.code},
                             {QStringLiteral("reason"), p.reason}});
    return a;
}

int runDecode(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Decode a sip-and-puff flow recording into drive commands."));
    addHelp(p);
    p.addOption(opt("csv", "Flow recording: columns time [s], flow (puff positive, sip negative).", "FILE"));
    addDecoderOptions(p);
    p.addOption(opt("json", "Print JSON."));
    parseOrThrow(p, args);
    if (helpRequested(args)) {
        printLine(p.helpText());
        return ExitOk;
    }
    const QString path = requiredValue(p, "csv", "the flow recording (time, flow)");
    const SipPuffParams params = decoderParams(p);
    const DecodeResult r = decodeFile(path, params);
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("commands"), commandsJson(r));
        o.insert(QStringLiteral("rejected"), rejectedJson(r));
        printJson(o);
    } else {
        for (const DecodedCommand &c : r.commands)
            printLine(QStringLiteral("%1 s  %2  (%3 of %4 s)")
                          .arg(c.tS, 8, 'f', 3)
                          .arg(driveCommandKey(c.command), -8)
                          .arg(pulseKindKey(c.kind))
                          .arg(c.durationS, 0, 'f', 3));
        for (const RejectedPulse &x : r.rejected)
            printLine(QStringLiteral("%1 s  rejected: %2").arg(x.startS, 8, 'f', 3).arg(x.reason));
    }
    return ExitOk;
}

std::optional<PidGains> gainsOption(const QCommandLineParser &p)
{
    const auto kp = optionalDouble(p, QStringLiteral("kp"));
    const auto ki = optionalDouble(p, QStringLiteral("ki"));
    const auto kd = optionalDouble(p, QStringLiteral("kd"));
    if (!kp && !ki && !kd)
        return std::nullopt;
    if (!kp || !ki)
        throw UsageError(QStringLiteral("give both --kp and --ki (and optionally --kd) to override the speed-loop gains"));
    return PidGains{*kp, *ki, kd.value_or(0.0)};
}

int runSimulate(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Simulate the chair driven by commands or a flow recording."));
    addHelp(p);
    p.addOption(opt("commands", "Command list, e.g. \"forward@0,left@3,stop@5\".", "LIST"));
    p.addOption(opt("flow", "Flow recording (time, flow) to decode into commands.", "FILE"));
    p.addOption(opt("duration", "Simulated time [s] (default: last command + 5 s, or the recording + 2 s).", "S"));
    p.addOption(opt("ts", "Control period [s] (default 0.001).", "SECONDS"));
    p.addOption(opt("cruise", "Forward speed [m/s] (default 0.6).", "MS"));
    p.addOption(opt("reverse", "Backward speed [m/s] (default 0.3).", "MS"));
    p.addOption(opt("turn-rate", "Turn rate [rad/s] (default 0.5).", "RADS"));
    p.addOption(opt("turn-while-moving", "Left/right keep the current speed instead of turning on the spot."));
    p.addOption(opt("kp", "Speed-loop Kp for both motors (default: pole placement per motor).", "K"));
    p.addOption(opt("ki", "Speed-loop Ki for both motors.", "K"));
    p.addOption(opt("kd", "Speed-loop Kd for both motors (default 0).", "K"));
    p.addOption(opt("csv", "Write the trajectory (t, x, y, heading, v_ref, w_ref, v, w, wheel speeds, voltages).", "FILE"));
    addDecoderOptions(p);
    p.addOption(opt("json", "Print JSON."));
    parseOrThrow(p, args);
    if (helpRequested(args)) {
        printLine(p.helpText());
        return ExitOk;
    }
    const bool hasCommands = p.isSet(QStringLiteral("commands"));
    const bool hasFlow = p.isSet(QStringLiteral("flow"));
    if (hasCommands == hasFlow)
        throw UsageError(QStringLiteral("give exactly one of --commands \"forward@0,left@3,stop@5\" or --flow FILE"));
    DriveSimParams params;
    std::vector<TimedCommand> commands;
    std::optional<DecodeResult> decoded;
    double defaultDuration = 0.0;
    if (hasCommands) {
        const CommandListResult c = parseCommandList(p.value(QStringLiteral("commands")));
        if (!c.error.isEmpty())
            throw UsageError(QStringLiteral("--commands: %1").arg(c.error));
        commands = c.commands;
        defaultDuration = commands.back().tS + 5.0;
    } else {
        const QString path = p.value(QStringLiteral("flow"));
        decoded = decodeFile(path, decoderParams(p));
        commands = decoded->timedCommands();
        const io::CsvTable table = readTable(path, 2, "time [s], flow");
        defaultDuration = table.columns[0].back() + 2.0;
    }
    params.durationS = doubleOption(p, QStringLiteral("duration"), defaultDuration);
    params.samplingTimeS = doubleOption(p, QStringLiteral("ts"), params.samplingTimeS);
    params.speeds.cruiseSpeedMS = doubleOption(p, QStringLiteral("cruise"), params.speeds.cruiseSpeedMS);
    params.speeds.reverseSpeedMS = doubleOption(p, QStringLiteral("reverse"), params.speeds.reverseSpeedMS);
    params.speeds.turnRateRadS = doubleOption(p, QStringLiteral("turn-rate"), params.speeds.turnRateRadS);
    params.speeds.turnWhileMoving = p.isSet(QStringLiteral("turn-while-moving"));
    params.leftGains = params.rightGains = gainsOption(p);
    const DriveSimResult r = simulateDrive(params, commands);
    if (!r.error.isEmpty())
        throw UsageError(r.error);
    if (p.isSet(QStringLiteral("csv"))) {
        std::vector<std::vector<double>> cols(14);
        for (const DriveSample &s : r.trace) {
            const double row[14] = {s.tS, s.pose.xM, s.pose.yM, s.pose.headingRad, s.reference.vMS, s.reference.wRadS,
                                    s.measured.vMS, s.measured.wRadS, s.wheelReference.leftRadS, s.wheelReference.rightRadS,
                                    s.wheel.leftRadS, s.wheel.rightRadS, s.leftVoltage, s.rightVoltage};
            for (int i = 0; i < 14; ++i)
                cols[static_cast<std::size_t>(i)].push_back(row[i]);
        }
        std::vector<const std::vector<double> *> ptrs;
        for (const auto &c : cols)
            ptrs.push_back(&c);
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("csv")),
                                      {QStringLiteral("t"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("heading"),
                                       QStringLiteral("v_ref"), QStringLiteral("w_ref"), QStringLiteral("v"), QStringLiteral("w"),
                                       QStringLiteral("wl_ref"), QStringLiteral("wr_ref"), QStringLiteral("wl"), QStringLiteral("wr"),
                                       QStringLiteral("ul"), QStringLiteral("ur")},
                                      ptrs))
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    }
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("finalPose"), QJsonObject{{QStringLiteral("x"), r.finalPose.xM},
                                                          {QStringLiteral("y"), r.finalPose.yM},
                                                          {QStringLiteral("heading"), r.finalPose.headingRad}});
        o.insert(QStringLiteral("distanceM"), r.distanceM);
        o.insert(QStringLiteral("durationS"), params.durationS);
        o.insert(QStringLiteral("samplingTimeS"), params.samplingTimeS);
        o.insert(QStringLiteral("samples"), static_cast<qint64>(r.trace.size()));
        QJsonArray cmds;
        for (const TimedCommand &c : r.commands)
            cmds.append(QJsonObject{{QStringLiteral("t"), c.tS}, {QStringLiteral("command"), driveCommandKey(c.command)}});
        o.insert(QStringLiteral("commands"), cmds);
        auto gains = [](const PidGains &g) {
            return QJsonObject{{QStringLiteral("kp"), g.kp}, {QStringLiteral("ki"), g.ki}, {QStringLiteral("kd"), g.kd}};
        };
        o.insert(QStringLiteral("gains"), QJsonObject{{QStringLiteral("left"), gains(r.leftGains)}, {QStringLiteral("right"), gains(r.rightGains)}});
        o.insert(QStringLiteral("saturatedS"), QJsonObject{{QStringLiteral("left"), r.leftSaturatedS}, {QStringLiteral("right"), r.rightSaturatedS}});
        o.insert(QStringLiteral("frame"), QStringLiteral("x along the initial heading, y to the left, heading counterclockwise; "
                                                         "the paper's W = R/D (wl - wr) is positive for a right turn"));
        if (decoded)
            o.insert(QStringLiteral("rejected"), rejectedJson(*decoded));
        if (p.isSet(QStringLiteral("csv")))
            o.insert(QStringLiteral("csv"), p.value(QStringLiteral("csv")));
        printJson(o);
    } else {
        printLine(QStringLiteral("%1 commands over %2 s: final x = %3 m, y = %4 m, heading = %5 rad, path %6 m")
                      .arg(r.commands.size())
                      .arg(params.durationS)
                      .arg(r.finalPose.xM, 0, 'f', 3)
                      .arg(r.finalPose.yM, 0, 'f', 3)
                      .arg(r.finalPose.headingRad, 0, 'f', 3)
                      .arg(r.distanceM, 0, 'f', 3));
        printLine(QStringLiteral("PWM at its limit: left %1 s, right %2 s").arg(r.leftSaturatedS).arg(r.rightSaturatedS));
    }
    return ExitOk;
}
} // namespace

int runWheelchairCommand(const QStringList &args)
{
    const QString sub = args.size() > 1 ? args[1] : QString();
    const QStringList rest = QStringList{QStringLiteral("rehabctl wheelchair ") + sub} + args.mid(2);
    if (sub == QLatin1String("stability"))
        return runStability(rest);
    if (sub == QLatin1String("region"))
        return runRegion(rest);
    if (sub == QLatin1String("identify"))
        return runIdentify(rest);
    if (sub == QLatin1String("decode"))
        return runDecode(rest);
    if (sub == QLatin1String("simulate"))
        return runSimulate(rest);
    throw UsageError(QStringLiteral("wheelchair: unknown command \"%1\"; use stability, region, identify, decode or simulate").arg(sub));
}

} // namespace rehab::cli
