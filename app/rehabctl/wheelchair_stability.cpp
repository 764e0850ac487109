// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl control stability` (alias `rehabctl wheelchair stability`): the exact set of stabilizing Kp of a loop.
#include "wheelchair_common.h"

#include <cmath>

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");

int runStability(const QCommandLineParser &p)
{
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

} // namespace

Command controlStabilityCommand()
{
    Options o = plantOptionList();
    o << Options{
        opt("controller", "The controller whose Kp is free.", "KIND").unit("none").def("required").range("p|pi|pid"),
        opt("ki", "Fixed integral gain (pi, pid).", "K").unit("1/s").def("0").range("finite"),
        opt("kd", "Fixed derivative gain (pid).", "K").unit("s").def("0").range("finite"),
        flag("json", "Print JSON."),
    };
    return {QStringLiteral("control"), QStringLiteral("stability"), QStringLiteral("Exact set of stabilizing Kp (Routh-Hurwitz with the gain as a parameter)."), o,
            QStringLiteral("rehabctl control stability --num \"1\" --den \"1 3 3 1\" --controller pi --ki 0.5 --json"), runStability};
}

} // namespace rehab::cli
