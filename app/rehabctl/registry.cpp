// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl's one command table: dispatch, help, --version, the man pages and the bash completion.
#include "registry.h"

#include "cli_common.h"

#include <QCoreApplication>
#include <QSet>

#include <algorithm>

#include <cstdio>

namespace rehab::cli {

Option opt(const char *name, const char *help, const char *valueName, const char *parserDefault)
{
    Option o;
    o.name = QString::fromLatin1(name);
    o.help = QString::fromUtf8(help);
    if (valueName)
        o.valueName = QString::fromLatin1(valueName);
    if (parserDefault)
        o.parserDefault = QString::fromLatin1(parserDefault);
    return o;
}

Option flag(const char *name, const char *help)
{
    return opt(name, help);
}

Options &operator<<(Options &to, const Options &more)
{
    to.insert(to.end(), more.begin(), more.end());
    return to;
}

#ifndef REHAB_CLI_WITH_GUI
std::vector<Command> reportCommands()
{
    return {}; // built without the GUI libraries: no PDF reports
}
#endif

const std::vector<Group> &groupTable()
{
    static const std::vector<Group> groups = [] {
        std::vector<Group> all = {
        {QStringLiteral("eenm"), QStringLiteral("the stimulator's PID: design, simulate, robustness, fatigue, timing, identify, stimulation, recruitment")},
        {QStringLiteral("control"), QStringLiteral("any loop given as a plant: stability (the exact stable Kp set), region (over a grid of Ki and Kd)")},
        {QStringLiteral("device"), QStringLiteral("the boards on a serial port: push, read (the PIC18F4520 stimulator, or the wheelchair DSP with --device wheelchair), ports")},
        {QStringLiteral("devsim"), QStringLiteral("virtual devices on a pseudo-terminal: pic18f4520, wheelchair")},
        {QStringLiteral("report"), QStringLiteral("the EENM-PID PDF report, or the chair's with --chair FILE.json")},
        {QStringLiteral("wheelchair"), QStringLiteral("the chair: identify, decode, simulate, margins, budget; stability and region (aliases of control)")},
        };
        std::erase_if(all, [](const Group &g) {
            return std::none_of(commandTable().begin(), commandTable().end(), [&g](const Command &c) { return c.group == g.name; });
        });
        return all;
    }();
    return groups;
}

const std::vector<Command> &commandTable()
{
    static const std::vector<Command> table = [] {
        std::vector<Command> all;
        for (auto part : {eenmCommands(), controlCommands(), deviceCommands(), devsimCommands(), reportCommands(), wheelchairCommands()})
            all.insert(all.end(), part.begin(), part.end());
        return all;
    }();
    return table;
}

namespace {
const Group *findGroup(const QString &name)
{
    for (const Group &g : groupTable())
        if (g.name == name)
            return &g;
    return nullptr;
}

std::vector<const Command *> commandsOf(const QString &group)
{
    std::vector<const Command *> out;
    for (const Command &c : commandTable())
        if (c.group == group)
            out.push_back(&c);
    return out;
}

/// The command names of a group, each once, in table order.
QStringList commandNames(const QString &group)
{
    QStringList names;
    for (const Command *c : commandsOf(group))
        if (!c->name.isEmpty() && !names.contains(c->name))
            names << c->name;
    return names;
}

QString listWords(const QStringList &words)
{
    if (words.size() < 2)
        return words.join(QString());
    return words.mid(0, words.size() - 1).join(QStringLiteral(", ")) + QStringLiteral(" or ") + words.last();
}

Option helpOption()
{
    return flag("help", "Show this help and exit.");
}

QString optionHead(const Option &o)
{
    QString head = o.name == QLatin1String("help") ? QStringLiteral("-h, --help") : QStringLiteral("--") + o.name;
    if (!o.isFlag())
        head += QLatin1Char(' ') + o.valueName;
    return head;
}

/// "unit: s; default: 0.001; range: above 0" for a value option, empty for a flag.
QString optionFacts(const Option &o)
{
    if (o.isFlag())
        return {};
    return QStringLiteral("unit: %1; default: %2; range: %3")
        .arg(o.unitText.isEmpty() ? QStringLiteral("none") : o.unitText,
             o.shownDefault().isEmpty() ? QStringLiteral("none") : o.shownDefault(),
             o.rangeText.isEmpty() ? QStringLiteral("any") : o.rangeText);
}

QString usageLine(const Command &c)
{
    QString line = QStringLiteral("usage: ") + c.path();
    if (!c.selectorOption.isEmpty())
        line += QStringLiteral(" --%1 %2").arg(c.selectorOption, c.selectorValue);
    return line + QStringLiteral(" [options]");
}

void configure(QCommandLineParser &p, const Options &options)
{
    p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    QSet<QString> seen;
    for (const Option &o : options) {
        if (seen.contains(o.name))
            continue;
        seen.insert(o.name);
        QCommandLineOption q(o.name, o.help);
        if (!o.isFlag()) {
            q.setValueName(o.valueName);
            if (!o.parserDefault.isEmpty())
                q.setDefaultValue(o.parserDefault);
        }
        p.addOption(q);
    }
}

bool asksForHelp(const QStringList &rest)
{
    for (const QString &a : rest) {
        if (a == QLatin1String("--"))
            return false;
        if (a == QLatin1String("--help") || a == QLatin1String("-h") || a == QLatin1String("-help"))
            return true;
    }
    return false;
}

void out(const QString &s)
{
    const QByteArray b = s.toUtf8();
    std::fwrite(b.constData(), 1, static_cast<std::size_t>(b.size()), stdout);
    std::fflush(stdout);
}

QString roff(QString s)
{
    s.replace(QLatin1Char('\\'), QStringLiteral("\\e"));
    s.replace(QLatin1Char('-'), QStringLiteral("\\-"));
    if (s.startsWith(QLatin1Char('.')) || s.startsWith(QLatin1Char('\'')))
        s.prepend(QStringLiteral("\\&"));
    return s;
}

bool takesFile(const Option &o)
{
    return o.unitText == QLatin1String("path");
}
} // namespace

QString commandHelp(const Command &c)
{
    QString s;
    const std::vector<const Command *> variants = [&] {
        std::vector<const Command *> v;
        for (const Command *x : commandsOf(c.group))
            if (x->name == c.name)
                v.push_back(x);
        return v;
    }();
    for (const Command *v : variants) {
        if (!s.isEmpty())
            s += QLatin1Char('\n');
        s += usageLine(*v) + QStringLiteral("\n\n") + v->summary + QStringLiteral("\n\nOptions:\n");
        Options options = v->options;
        options.push_back(helpOption());
        QSet<QString> seen;
        for (const Option &o : options) {
            if (seen.contains(o.name))
                continue;
            seen.insert(o.name);
            s += QStringLiteral("  %1\n      %2\n").arg(optionHead(o), o.help);
            if (!o.isFlag())
                s += QStringLiteral("      %1\n").arg(optionFacts(o));
        }
        s += QStringLiteral("\nExample:\n  %1\n").arg(v->example);
    }
    return s;
}

QString groupHelp(const Group &g)
{
    QString s = QStringLiteral("usage: rehabctl %1 <command> [options]   (rehabctl %1 <command> --help)\n\n%2\n\nCommands:\n")
                    .arg(g.name, g.summary);
    for (const Command *c : commandsOf(g.name)) {
        const QString name = c->name.isEmpty() ? g.name : c->name;
        const QString sel = c->selectorOption.isEmpty() ? QString() : QStringLiteral(" --%1 %2").arg(c->selectorOption, c->selectorValue);
        s += QStringLiteral("  %1\n      %2\n").arg(name + sel, c->summary);
    }
    return s;
}

QString topHelp()
{
    QString s = QStringLiteral("usage: rehabctl <group> <command> [options]   (rehabctl <group> --help, rehabctl <group> <command> --help)\n\n"
                               "Groups and commands:\n");
    for (const Group &g : groupTable()) {
        s += QStringLiteral("  %1  %2\n").arg(g.name, -11).arg(g.summary);
        for (const Command *c : commandsOf(g.name)) {
            if (c->name.isEmpty())
                continue;
            const QString sel = c->selectorOption.isEmpty() ? QString() : QStringLiteral(" --%1 %2").arg(c->selectorOption, c->selectorValue);
            s += QStringLiteral("      %1  %2\n").arg(c->name + sel, -30).arg(c->summary);
        }
    }
    s += QStringLiteral("\nOther options:\n"
                        "  -h, --help           this list\n"
                        "  --version            the version\n"
                        "  --man [rehabctl|rehab-workbench]   the man page (roff)\n"
                        "  --completion bash    the bash completion script\n"
                        "  --commands           every command, one \"group command\" a line\n"
                        "\nExit status: 0 done, 1 the command ran but the outcome is negative (not verified, poor fit), "
                        "2 bad input (one line on stderr naming the field).\n");
    return s;
}

QString manPage(const QString &version, const QString &date)
{
    QString m;
    m += QStringLiteral(".\\\" Generated by `rehabctl --man` from rehabctl's command table; do not edit.\n");
    m += QStringLiteral(".TH REHABCTL 1 \"%1\" \"rehabctl %2\" \"User Commands\"\n").arg(date, version);
    m += QStringLiteral(".SH NAME\nrehabctl \\- the headless command line of Rehab Control Workbench\n");
    m += QStringLiteral(".SH SYNOPSIS\n.B rehabctl\n.I group command\n.RI [ options ]\n.br\n.B rehabctl\n.RB [ \\-\\-help | \\-\\-version ]\n");
    m += QStringLiteral(".SH DESCRIPTION\nDesign and simulate the EENM/FES PID of the PIC18F4520 stimulator, tune the speed loops "
                        "of the sip-and-puff wheelchair, configure both devices over a serial port, run virtual devices on "
                        "pseudo-terminals and write PDF reports. Every command answers \\fB\\-\\-help\\fR.\n");
    for (const Group &g : groupTable()) {
        m += QStringLiteral(".SH \"%1\"\n%2\n").arg(roff(g.name.toUpper()), roff(g.summary));
        for (const Command *c : commandsOf(g.name)) {
            QString title = c->path();
            if (!c->selectorOption.isEmpty())
                title += QStringLiteral(" --%1 %2").arg(c->selectorOption, c->selectorValue);
            m += QStringLiteral(".SS \"%1\"\n%2\n").arg(roff(title), roff(c->summary));
            for (const Option &o : c->options) {
                if (o.isFlag())
                    m += QStringLiteral(".TP\n.B \\-\\-%1").arg(roff(o.name));
                else
                    m += QStringLiteral(".TP\n.BI \"\\-\\-%1 \" %2").arg(roff(o.name), roff(o.valueName));
                m += QStringLiteral("\n%1\n").arg(roff(o.help));
                if (!o.isFlag())
                    m += QStringLiteral(".br\n%1\n").arg(roff(optionFacts(o)));
            }
            m += QStringLiteral(".PP\nExample:\n.PP\n.RS\n.nf\n%1\n.fi\n.RE\n").arg(roff(c->example));
        }
    }
    m += QStringLiteral(".SH \"EXIT STATUS\"\n.TP\n0\ndone\n.TP\n1\nthe command ran but the outcome is negative (not verified, "
                        "a poor fit, a device error)\n.TP\n2\nbad input: one line on standard error names the field and "
                        "the accepted values\n");
    m += QStringLiteral(".SH \"SEE ALSO\"\n.BR rehab\\-workbench (1)\n");
    return m;
}

QString workbenchManPage(const QString &version, const QString &date)
{
    QString m;
    m += QStringLiteral(".\\\" Generated by `rehabctl --man rehab-workbench`; do not edit.\n");
    m += QStringLiteral(".TH REHAB\\-WORKBENCH 1 \"%1\" \"rehab\\-workbench %2\" \"User Commands\"\n").arg(date, version);
    m += QStringLiteral(".SH NAME\nrehab\\-workbench \\- Rehab Control Workbench, the window\n");
    m += QStringLiteral(".SH SYNOPSIS\n.B rehab\\-workbench\n.RB [ \\-\\-lang\n.IR code ]\n.RB [ \\-\\-patient\n.IR file ]\n");
    m += QStringLiteral(".SH DESCRIPTION\nThe workbench of rehabilitation engineering: the EENM/FES PID design of the "
                        "PIC18F4520 stimulator and the speed loops of the sip\\-and\\-puff wheelchair, their simulation, "
                        "the devices on a serial port and the PDF reports, in English or Brazilian Portuguese. Without a "
                        "display it writes the EENM\\-PID report of the average patient to the current folder.\n");
    m += QStringLiteral(".SH OPTIONS\n.TP\n.BI \"\\-\\-lang \" code\nInterface language: en or pt_BR (default: the last one "
                        "chosen, or the system's).\n.TP\n.BI \"\\-\\-patient \" file\nPatient file to open.\n.TP\n"
                        ".B \\-h, \\-\\-help\nShow the options.\n.TP\n.B \\-\\-help\\-all\nShow the options and Qt's own "
                        "(\\fB\\-platform\\fR, \\fB\\-style\\fR, ...).\n.TP\n.B \\-v, \\-\\-version\nShow the version.\n");
    m += QStringLiteral(".SH \"EXIT STATUS\"\n0 on success, 1 when the headless report cannot be written, 2 for a bad "
                        "\\fB\\-\\-lang\\fR.\n");
    m += QStringLiteral(".SH \"SEE ALSO\"\n.BR rehabctl (1)\n");
    return m;
}

QString bashCompletion()
{
    QString s = QStringLiteral("# bash completion for rehabctl; generated by `rehabctl --completion bash` from its command table.\n"
                               "_rehabctl()\n{\n"
                               "    local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
                               "    local group=\"${COMP_WORDS[1]}\" command=\"${COMP_WORDS[2]}\" words=\"\" files=\"\"\n"
                               "    if [[ $COMP_CWORD -eq 1 ]]; then\n");
    QStringList groups;
    for (const Group &g : groupTable())
        groups << g.name;
    s += QStringLiteral("        COMPREPLY=($(compgen -W \"%1 --help --version\" -- \"$cur\"))\n        return\n    fi\n").arg(groups.join(QLatin1Char(' ')));
    s += QStringLiteral("    case \"$group\" in\n");
    for (const Group &g : groupTable()) {
        const QStringList names = commandNames(g.name);
        s += QStringLiteral("    %1)\n").arg(g.name);
        if (!names.isEmpty())
            s += QStringLiteral("        if [[ $COMP_CWORD -eq 2 ]]; then\n"
                                "            COMPREPLY=($(compgen -W \"%1 --help\" -- \"$cur\"))\n            return\n        fi\n")
                     .arg(names.join(QLatin1Char(' ')));
        else
            s += QStringLiteral("        command=\"\"\n");
        s += QStringLiteral("        case \"$command\" in\n");
        const QStringList keys = names.isEmpty() ? QStringList{QString()} : names;
        for (const QString &name : keys) {
            QStringList words{QStringLiteral("--help")}, files;
            for (const Command *c : commandsOf(g.name)) {
                if (c->name != name)
                    continue;
                for (const Option &o : c->options) {
                    const QString w = QStringLiteral("--") + o.name;
                    if (!words.contains(w))
                        words << w;
                    if (takesFile(o) && !files.contains(w))
                        files << w;
                }
            }
            s += QStringLiteral("        %1)\n            words=\"%2\"\n            files=\"%3\"\n            ;;\n")
                     .arg(name.isEmpty() ? QStringLiteral("\"\"") : name, words.join(QLatin1Char(' ')), files.join(QLatin1Char(' ')));
        }
        s += QStringLiteral("        esac\n        ;;\n");
    }
    s += QStringLiteral("    esac\n"
                        "    if [[ \" $files \" == *\" $prev \"* ]]; then\n"
                        "        COMPREPLY=($(compgen -f -- \"$cur\"))\n        return\n    fi\n"
                        "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n}\n"
                        "complete -o default -F _rehabctl rehabctl\n");
    return s;
}

int dispatch(const QStringList &args)
{
    if (args.isEmpty()) {
        std::fputs(qPrintable(topHelp()), stderr);
        return ExitUsage;
    }
    const QString first = args[0];
    if (first == QLatin1String("--help") || first == QLatin1String("-h")) {
        out(topHelp());
        return ExitOk;
    }
    if (first == QLatin1String("--version")) {
        out(QStringLiteral("rehabctl %1\n").arg(QCoreApplication::applicationVersion()));
        return ExitOk;
    }
    if (first == QLatin1String("--man")) {
        const QString which = args.value(1, QStringLiteral("rehabctl"));
        const QString date = QStringLiteral(REHAB_MAN_DATE);
        if (which == QLatin1String("rehabctl"))
            out(manPage(QCoreApplication::applicationVersion(), date));
        else if (which == QLatin1String("rehab-workbench"))
            out(workbenchManPage(QCoreApplication::applicationVersion(), date));
        else
            throw UsageError(QStringLiteral("--man: \"%1\" is not rehabctl or rehab-workbench").arg(which));
        return ExitOk;
    }
    if (first == QLatin1String("--completion")) {
        if (args.value(1) != QLatin1String("bash"))
            throw UsageError(QStringLiteral("--completion: \"%1\" is not a shell this knows; use bash").arg(args.value(1)));
        out(bashCompletion());
        return ExitOk;
    }
    if (first == QLatin1String("--commands")) {
        for (const Command &c : commandTable())
            out(QStringLiteral("%1 %2\n").arg(c.group, c.name).trimmed() + QLatin1Char('\n'));
        return ExitOk;
    }
    const Group *group = findGroup(first);
    if (!group) {
        std::fprintf(stderr, "rehabctl: unknown command group \"%s\"\n", qPrintable(first));
        std::fputs(qPrintable(topHelp()), stderr);
        return ExitUsage;
    }
    const std::vector<const Command *> all = commandsOf(group->name);
    const bool single = all.size() == 1 && all.front()->name.isEmpty();
    const QString sub = single ? QString() : args.value(1);
    const QStringList rest = args.mid(single ? 1 : 2);
    if (!single && (sub == QLatin1String("--help") || sub == QLatin1String("-h"))) {
        out(groupHelp(*group));
        return ExitOk;
    }
    std::vector<const Command *> variants;
    for (const Command *c : all)
        if (c->name == sub)
            variants.push_back(c);
    if (variants.empty())
        throw UsageError(QStringLiteral("%1: unknown %2 \"%3\"; use %4")
                             .arg(group->name, group->name == QLatin1String("devsim") ? QStringLiteral("device") : QStringLiteral("command"), sub,
                                  listWords(commandNames(group->name))));
    if (asksForHelp(rest)) {
        out(commandHelp(*variants.front()));
        return ExitOk;
    }
    const Command *chosen = variants.front();
    if (variants.size() > 1) {
        // the selector (device push --device NAME) picks the variant; the union of their options parses first
        Options everything;
        for (const Command *v : variants)
            everything << v->options;
        QCommandLineParser any;
        configure(any, everything);
        parseOrThrow(any, QStringList{chosen->path()} + rest);
        const QString value = any.value(chosen->selectorOption);
        chosen = nullptr;
        QStringList values;
        for (const Command *v : variants) {
            values << v->selectorValue;
            if (v->selectorValue == value)
                chosen = v;
        }
        if (!chosen)
            throw UsageError(QStringLiteral("--%1: unknown device \"%2\"; use %3").arg(variants.front()->selectorOption, value, listWords(values)));
    }
    QCommandLineParser p;
    configure(p, chosen->options);
    try {
        parseOrThrow(p, QStringList{chosen->path()} + rest);
    } catch (const UsageError &e) {
        throw UsageError(QStringLiteral("%1 (%2 --help lists the options)").arg(e.message(), chosen->path()));
    }
    return chosen->run(p);
}

} // namespace rehab::cli
