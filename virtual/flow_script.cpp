// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's flow script: "time flow" and "time command" lines, and the flow sensor's value it gives over time.
#include "virtual/flow_script.h"

#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/flow_synthesis.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>

namespace rehab::device {

namespace {
QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::device::WheelchairVirtualDevice", s);
}
constexpr double PulseEdgeS = wheelchair::FlowSynthesisParams{}.edgeS;
} // namespace

FlowScript parseFlowScript(const QString &text)
{
    FlowScript s;
    const QStringList lines = text.split(QLatin1Char('\n'));
    static const QRegularExpression sep(QStringLiteral("[\\s,;]+"));
    double lastT = 0.0;
    for (int i = 0; i < lines.size(); ++i) {
        QString line = lines[i];
        const qsizetype hash = line.indexOf(QLatin1Char('#'));
        if (hash >= 0)
            line.truncate(hash);
        const QStringList parts = line.trimmed().split(sep, Qt::SkipEmptyParts);
        if (parts.isEmpty())
            continue;
        bool ok = false;
        FlowScriptPoint p;
        p.tS = parts[0].toDouble(&ok);
        if (!ok || !std::isfinite(p.tS) || p.tS < 0.0 || parts.size() != 2) {
            s.error = tr("Line %1 of the flow script: write \"time_s flow\" or \"time_s command\" (e.g. \"1.5 0.4\" or \"2 forward\").")
                          .arg(i + 1);
            s.points.clear();
            return s;
        }
        if (p.tS < lastT) {
            s.error = tr("Line %1 of the flow script: the times must not decrease.").arg(i + 1);
            s.points.clear();
            return s;
        }
        lastT = p.tS;
        const double flow = parts[1].toDouble(&ok);
        if (ok && std::isfinite(flow)) {
            p.flow = flow;
        } else if (const auto c = wheelchair::driveCommandFromKey(parts[1])) {
            p.command = int(*c);
        } else {
            s.error = tr("Line %1 of the flow script: \"%2\" is neither a number nor a command (stop, forward, backward, left, right).")
                          .arg(i + 1)
                          .arg(parts[1]);
            s.points.clear();
            return s;
        }
        s.points.push_back(p);
    }
    return s;
}

FlowScript readFlowScriptFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        FlowScript s;
        s.error = tr("Cannot read the flow script %1: %2.").arg(path, f.errorString());
        return s;
    }
    return parseFlowScript(QString::fromUtf8(f.readAll()));
}

double flowScriptValueAt(const FlowScript &script, double t, const wheelchair::SipPuffParams &decoder)
{
    double value = 0.0;
    const FlowScriptPoint *prev = nullptr;
    for (const FlowScriptPoint &p : script.points) {
        if (p.command) {
            // The pulse a user makes for the command, as the sip-and-puff view synthesizes it.
            const auto pulse = wheelchair::commandPulse(wheelchair::DriveCommand(*p.command), p.tS, decoder, FlowScriptPulseAmplitude);
            if (t >= pulse.startS && t < pulse.startS + pulse.durationS + PulseEdgeS)
                return wheelchair::flowPulseAt(pulse, PulseEdgeS, t);
            continue;
        }
        if (p.tS > t) {
            if (prev && p.tS > prev->tS)
                return *prev->flow + (*p.flow - *prev->flow) * (t - prev->tS) / (p.tS - prev->tS);
            return prev ? *prev->flow : value;
        }
        prev = &p;
        value = *p.flow;
    }
    return value;
}

} // namespace rehab::device
