// SPDX-License-Identifier: GPL-3.0-or-later
// Shared pieces of the rehabctl commands: usage errors, number parsing, output.
#include "cli_common.h"

#include <QJsonDocument>

#include <cmath>
#include <cstdio>

namespace rehab::cli {

void parseOrThrow(QCommandLineParser &parser, const QStringList &args)
{
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    if (!parser.parse(args))
        throw UsageError(parser.errorText());
    if (!parser.positionalArguments().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument \"%1\"").arg(parser.positionalArguments().first()));
}

std::optional<double> optionalDouble(const QCommandLineParser &p, const QString &name)
{
    if (!p.isSet(name))
        return std::nullopt;
    bool ok = false;
    const QString text = p.value(name);
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw UsageError(QStringLiteral("--%1: \"%2\" is not a finite number").arg(name, text));
    return v;
}

double doubleOption(const QCommandLineParser &p, const QString &name, double fallback)
{
    return optionalDouble(p, name).value_or(fallback);
}

std::optional<int> optionalInt(const QCommandLineParser &p, const QString &name, int min, int max)
{
    if (!p.isSet(name))
        return std::nullopt;
    bool ok = false;
    const int v = p.value(name).toInt(&ok);
    if (!ok || v < min || v > max)
        throw UsageError(QStringLiteral("--%1: \"%2\" must be a whole number from %3 to %4")
                             .arg(name, p.value(name))
                             .arg(min)
                             .arg(max));
    return v;
}

std::optional<std::pair<double, double>> optionalRange(const QCommandLineParser &p, const QString &name, const QString &unit,
                                                       const QString &example)
{
    if (!p.isSet(name))
        return std::nullopt;
    const QString text = p.value(name);
    const QStringList parts = text.split(QLatin1Char(':'));
    bool ok1 = false, ok2 = false;
    const double lo = parts.size() == 2 ? parts[0].toDouble(&ok1) : 0.0;
    const double hi = parts.size() == 2 ? parts[1].toDouble(&ok2) : 0.0;
    if (!ok1 || !ok2 || !std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
        throw UsageError(QStringLiteral("--%1: \"%2\" must be LO:HI%3 with LO < HI, e.g. %4")
                             .arg(name, text, unit.isEmpty() ? QString() : QStringLiteral(" in ") + unit, example));
    return std::make_pair(lo, hi);
}

std::optional<QString> optionalChoice(const QCommandLineParser &p, const QString &name, const QStringList &allowed)
{
    if (!p.isSet(name))
        return std::nullopt;
    const QString v = p.value(name);
    if (!allowed.contains(v))
        throw UsageError(QStringLiteral("--%1: \"%2\" is not one of %3").arg(name, v, allowed.join(QLatin1Char('|'))));
    return v;
}

void printJson(const QJsonObject &o)
{
    const QByteArray bytes = QJsonDocument(o).toJson(QJsonDocument::Indented);
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

void printLine(const QString &s)
{
    const QByteArray bytes = s.toUtf8() + '\n';
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
}

} // namespace rehab::cli
