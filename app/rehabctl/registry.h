// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl's one command table: every group, command and option, with help, man page and completion made from it.
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <vector>

namespace rehab::cli {

/// One option of a command. A flag has no valueName; a value option documents its unit, default and accepted range.
struct Option {
    QString name;
    QString help;
    QString valueName;     ///< empty: a flag
    QString parserDefault; ///< the value the parser returns when the option is not given
    QString unitText;      ///< "s", "V", "N.s", "rad/s", "path", "text", "none" (dimensionless)...
    QString defaultText;   ///< what the command uses without the option ("required", "none", "today", or a value)
    QString rangeText;     ///< the accepted values

    Option &unit(const char *u) { unitText = QString::fromUtf8(u); return *this; }
    Option &def(const char *d) { defaultText = QString::fromUtf8(d); return *this; }
    Option &range(const char *r) { rangeText = QString::fromUtf8(r); return *this; }
    bool isFlag() const { return valueName.isEmpty(); }
    QString shownDefault() const { return defaultText.isEmpty() ? parserDefault : defaultText; }
};

/// An option; parserDefault is also the documented default unless def() says otherwise.
Option opt(const char *name, const char *help, const char *valueName = nullptr, const char *parserDefault = nullptr);
/// A flag (no value).
Option flag(const char *name, const char *help);

using Options = std::vector<Option>;
Options &operator<<(Options &to, const Options &more);

struct Command {
    QString group;   ///< "eenm", "control", "device", "devsim", "report", "wheelchair"
    QString name;    ///< empty for a group that is its own command (report)
    QString summary; ///< one line
    Options options;
    QString example; ///< a full command line
    int (*run)(const QCommandLineParser &p) = nullptr;
    /// Commands sharing a group and a name are chosen by this option's value (device push|read --device NAME).
    QString selectorOption{};
    QString selectorValue{};
    bool needsGui = false; ///< runs under the QApplication of runReportMain

    QString path() const { return name.isEmpty() ? QStringLiteral("rehabctl ") + group : QStringLiteral("rehabctl %1 %2").arg(group, name); }
};

struct Group {
    QString name;
    QString summary;
};

/// The whole table, in the order help lists it.
const std::vector<Command> &commandTable();
const std::vector<Group> &groupTable();

/// `rehabctl GROUP COMMAND --help`: usage, description, every option with unit, default and range, an example.
QString commandHelp(const Command &c);
/// `rehabctl --help`: every group and its commands.
QString topHelp();
/// `rehabctl GROUP --help`.
QString groupHelp(const Group &g);
/// roff man page rehabctl(1), made from the table.
QString manPage(const QString &version, const QString &date);
/// bash completion for rehabctl, made from the table.
QString bashCompletion();
/// roff man page rehab-workbench(1).
QString workbenchManPage(const QString &version, const QString &date);

/// Parses and runs args (args[0] is the group); the one place of help, --version, errors and dispatch.
int dispatch(const QStringList &args);

// The tables of the command files.
std::vector<Command> eenmCommands();
std::vector<Command> deviceCommands();
std::vector<Command> devsimCommands();
std::vector<Command> reportCommands();
std::vector<Command> wheelchairCommands();
std::vector<Command> controlCommands();

} // namespace rehab::cli
