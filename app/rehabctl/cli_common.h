// SPDX-License-Identifier: GPL-3.0-or-later
// Shared pieces of the rehabctl commands: usage errors, number parsing, output.
#pragma once

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <stdexcept>

namespace rehab::cli {

/// Bad input from the user: main() prints it as one line on stderr and exits with code 2.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString &message)
        : std::runtime_error(message.toStdString())
    {
    }
    QString message() const { return QString::fromStdString(what()); }
};

constexpr int ExitOk = 0;
constexpr int ExitFailure = 1; ///< the command ran but the outcome is negative (e.g. not verified)
constexpr int ExitUsage = 2;

/// Parses args (args[0] is the command path for help text); throws UsageError on unknown options.
void parseOrThrow(QCommandLineParser &parser, const QStringList &args);

/// The option's value as a finite double; throws naming the option when it is not one.
std::optional<double> optionalDouble(const QCommandLineParser &p, const QString &name);
double doubleOption(const QCommandLineParser &p, const QString &name, double fallback);
std::optional<int> optionalInt(const QCommandLineParser &p, const QString &name, int min, int max);
/// "LO:HI" with LO < HI; unit ("V", "N.s") and example ("-0.1:1.1") word the error.
std::optional<std::pair<double, double>> optionalRange(const QCommandLineParser &p, const QString &name, const QString &unit,
                                                       const QString &example);
/// One of the allowed words; throws listing them.
std::optional<QString> optionalChoice(const QCommandLineParser &p, const QString &name, const QStringList &allowed);

void printJson(const QJsonObject &o);
void printLine(const QString &s);

} // namespace rehab::cli
