// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl control region` (alias `rehabctl wheelchair region`): the stable Kp intervals over a grid of Ki (and Kd).
#include "wheelchair_common.h"

#include <cmath>

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");

int runRegion(const QCommandLineParser &p)
{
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

} // namespace

Command controlRegionCommand()
{
    Options o = plantOptionList();
    o << Options{
        opt("controller", "The controller.", "KIND").unit("none").def("required").range("pi|pid"),
        opt("ki", "Grid of Ki values.", "LO:HI:N").unit("1/s").def("required").range("LO <= HI, N from 1 to 100000"),
        opt("kd", "Grid of Kd values (pid).", "LO:HI:N").unit("s").def("0").range("LO <= HI, N from 1 to 100000; at most 1000000 pairs"),
        opt("csv", "Write the rows (ki, kd, intervals, kp_lo, kp_hi; inf for an unbounded end, nan when none).", "FILE").unit("path").def("required").range("a writable file"),
        flag("json", "Print a JSON summary."),
    };
    return {QStringLiteral("control"), QStringLiteral("region"), QStringLiteral("Stability region: the stable Kp intervals over a grid of Ki (and Kd)."), o,
            QStringLiteral("rehabctl control region --num \"1\" --den \"1 3 3 1\" --controller pi --ki 0:2:200 --csv region.csv"), runRegion};
}

} // namespace rehab::cli
