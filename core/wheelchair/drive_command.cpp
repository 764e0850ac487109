// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's five commands, their (V, W) set points, and the "forward@0,left@3" command-list syntax.
#include "core/wheelchair/drive_command.h"

#include <QCoreApplication>
#include <QStringList>

#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}
} // namespace

QString driveCommandName(DriveCommand c)
{
    switch (c) {
    case DriveCommand::Forward:
        return tr("forward");
    case DriveCommand::Backward:
        return tr("backward");
    case DriveCommand::Left:
        return tr("left");
    case DriveCommand::Right:
        return tr("right");
    case DriveCommand::Stop:
        break;
    }
    return tr("stop");
}

QString driveCommandKey(DriveCommand c)
{
    switch (c) {
    case DriveCommand::Stop:
        return QStringLiteral("stop");
    case DriveCommand::Forward:
        return QStringLiteral("forward");
    case DriveCommand::Backward:
        return QStringLiteral("backward");
    case DriveCommand::Left:
        return QStringLiteral("left");
    case DriveCommand::Right:
        break;
    }
    return QStringLiteral("right");
}

std::optional<DriveCommand> driveCommandFromKey(const QString &key)
{
    for (DriveCommand c : {DriveCommand::Stop, DriveCommand::Forward, DriveCommand::Backward, DriveCommand::Left, DriveCommand::Right})
        if (key == driveCommandKey(c))
            return c;
    return std::nullopt;
}

BodySpeed setPointFor(DriveCommand command, const CommandSpeeds &s, const BodySpeed &previous)
{
    const double keepV = s.turnWhileMoving ? previous.vMS : 0.0;
    switch (command) {
    case DriveCommand::Stop:
        return {0.0, 0.0};
    case DriveCommand::Forward:
        return {s.cruiseSpeedMS, 0.0};
    case DriveCommand::Backward:
        return {-s.reverseSpeedMS, 0.0};
    case DriveCommand::Left:
        return {keepV, -s.turnRateRadS};
    case DriveCommand::Right:
        break;
    }
    return {keepV, s.turnRateRadS};
}

CommandListResult parseCommandList(const QString &text)
{
    CommandListResult r;
    const QStringList items = text.split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (items.isEmpty()) {
        r.error = tr("The command list is empty; write it as forward@0,left@3,stop@5.");
        return r;
    }
    double last = 0.0;
    for (const QString &raw : items) {
        const QString item = raw.trimmed();
        const QStringList parts = item.split(QLatin1Char('@'));
        const auto cmd = parts.size() == 2 ? driveCommandFromKey(parts[0].trimmed().toLower()) : std::nullopt;
        bool ok = false;
        const double t = parts.size() == 2 ? parts[1].trimmed().toDouble(&ok) : 0.0;
        if (!cmd || !ok || !std::isfinite(t) || t < 0.0) {
            r.error = tr("\"%1\" is not COMMAND@SECONDS with COMMAND one of stop, forward, backward, left, right "
                         "and SECONDS >= 0.")
                          .arg(item);
            r.commands.clear();
            return r;
        }
        if (t < last) {
            r.error = tr("The command times must not decrease (\"%1\" comes after %2 s).").arg(item).arg(last);
            r.commands.clear();
            return r;
        }
        last = t;
        r.commands.push_back({t, *cmd});
    }
    return r;
}

} // namespace rehab::wheelchair
