// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl wheelchair identify`: a motor K / (T s + 1) from a recorded voltage step.
#include "wheelchair_common.h"

#include "core/io/motor_step_csv.h"

#include <cstdio>

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");

int runIdentify(const QCommandLineParser &p)
{
    const QString path = requiredValue(p, "csv", "the recorded step (time, voltage, speed)");
    IdentificationParams params;
    params.cutoffHz = doubleOption(p, QStringLiteral("cutoff-hz"), 50.0);
    const io::CsvTable table = readTable(path, 3, "time [s], input voltage [V], wheel speed");
    const IdentificationResult r = io::identifyMotorStep(table, params);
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
    if (f.nrmsePercent > PoorFitNrmsePercent) {
        std::fprintf(stderr,
                     "rehabctl: the fit is poor (NRMSE %.1f %%, above %.0f %%): the record does not look like a first-order "
                     "motor's voltage step; check the columns (time, voltage, speed), the step and the noise\n",
                     f.nrmsePercent, PoorFitNrmsePercent);
        return ExitFailure;
    }
    return ExitOk;
}

} // namespace

Command wheelchairIdentifyCommand()
{
    Options o = Options{
        opt("csv", "Recorded step: columns time [s], input voltage [V], wheel speed.", "FILE").unit("path").def("required").range("a CSV of 3 columns"),
        opt("cutoff-hz", "Low-pass cut-off applied to both signals (0: none).", "HZ").unit("Hz").def("50").range("0 (none), or below 0.45 times the sampling rate"),
        opt("residuals", "Write t, measured (filtered), model, residual to this CSV.", "FILE").unit("path").def("none").range("a writable file"),
        flag("json", "Print JSON."),
    };
    return {QStringLiteral("wheelchair"), QStringLiteral("identify"), QStringLiteral("Identify a motor K m / (T s + 1) from a recorded voltage step."), o,
            QStringLiteral("rehabctl wheelchair identify --csv step.csv --cutoff-hz 50 --json"), runIdentify};
}

} // namespace rehab::cli
