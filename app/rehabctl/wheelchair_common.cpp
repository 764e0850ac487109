// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces the `rehabctl wheelchair` commands share, and the wheelchair group's table.
#include "wheelchair_common.h"

#include <QRegularExpression>

#include <cmath>

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

QString requiredValue(const QCommandLineParser &p, const char *name, const char *what)
{
    const QString n = QLatin1String(name);
    if (!p.isSet(n) || p.value(n).trimmed().isEmpty())
        throw UsageError(QStringLiteral("--%1 is required: %2").arg(n, QLatin1String(what)));
    return p.value(n);
}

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

static QJsonValue bound(double v)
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

Options plantOptionList()
{
    return {
        opt("num", "Plant numerator, coefficients in descending powers of s.", "C...").unit("none").def("required").range("finite numbers"),
        opt("den", "Plant denominator, coefficients in descending powers of s.", "C...").unit("none").def("required").range("finite numbers, leading one not 0"),
        opt("ts", "Analyse the digital loop at this sampling time (ZOH plant, the firmware's PID).", "SECONDS").unit("s").def("none (the continuous loop)").range("above 0, at most 10"),
    };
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

Options decoderOptions()
{
    return {
        opt("full-scale", "Flow sensor full scale.", "X").unit("flow units").def("1.0").range("above 0"),
        opt("threshold", "Pulse threshold, fraction of full scale.", "F").unit("none").def("0.2").range("above the hysteresis, below 1"),
        opt("hysteresis", "Release hysteresis, fraction of full scale.", "F").unit("none").def("0.05").range("0 or above, below the threshold"),
        opt("short", "Short pulse window centre.", "S").unit("s").def("0.5").range("above the tolerance; windows apart"),
        opt("medium", "Medium pulse window centre.", "S").unit("s").def("1.0").range("between short and long; windows apart"),
        opt("long", "Long pulse window centre.", "S").unit("s").def("1.5").range("above medium; windows apart"),
        opt("tolerance", "Half-width of every window.", "S").unit("s").def("0.2").range("above 0"),
        opt("min-gap", "A dip shorter than this does not end a pulse.", "S").unit("s").def("0.05").range("0 or above"),
        opt("baseline-tau", "Drift tracking time constant (0: off).", "S").unit("s").def("5").range("0 or above"),
    };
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
                             {QStringLiteral("durationS"), c.durationS},
                             {QStringLiteral("hard"), c.hard}});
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

std::vector<Command> controlCommands()
{
    return {controlStabilityCommand(), controlRegionCommand()};
}

namespace {
/// The same command under the wheelchair group, where it was first: the old command lines keep working.
Command wheelchairAlias(Command c)
{
    c.summary = QStringLiteral("Alias of rehabctl control %1: %2").arg(c.name, c.summary);
    c.group = QStringLiteral("wheelchair");
    c.example.replace(QStringLiteral("rehabctl control "), QStringLiteral("rehabctl wheelchair "));
    return c;
}
} // namespace

std::vector<Command> wheelchairCommands()
{
    return {wheelchairAlias(controlStabilityCommand()), wheelchairAlias(controlRegionCommand()), wheelchairIdentifyCommand(), wheelchairDecodeCommand(),
            wheelchairSimulateCommand(), wheelchairMarginsCommand(), wheelchairBudgetCommand()};
}

} // namespace rehab::cli
