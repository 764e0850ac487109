// SPDX-License-Identifier: GPL-3.0-or-later
// How a running `rehabctl devsim` announces its link: one small JSON file per link, read by the window's port lists.
#include "core/device/devsim_registry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>
#include <cerrno>
#include <csignal>

namespace rehab::device {

namespace {
bool processRuns(qint64 pid)
{
    if (pid <= 0)
        return false;
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}
} // namespace

QString devsimRegistryDir()
{
    const QString env = qEnvironmentVariable("REHAB_DEVSIM_DIR");
    if (!env.isEmpty())
        return env;
    QString base = QStandardPaths::writableLocation(QStandardPaths::RuntimeLocation);
    if (base.isEmpty())
        base = QDir::tempPath();
    return QDir(base).filePath(QStringLiteral("rehab-devsim"));
}

std::optional<QString> announceDevsimLink(const DevsimLink &link, QString *error)
{
    const QDir dir(devsimRegistryDir());
    if (!QDir().mkpath(dir.path())) {
        if (error)
            *error = QCoreApplication::translate("rehab::device::DevsimRegistry", "Cannot create %1.").arg(dir.path());
        return std::nullopt;
    }
    const QString path = dir.filePath(QStringLiteral("devsim-%1-%2.json").arg(link.pid).arg(link.device));
    QSaveFile f(path);
    const QJsonObject o{{QStringLiteral("device"), link.device},
                        {QStringLiteral("link"), QFileInfo(link.linkPath).absoluteFilePath()},
                        {QStringLiteral("slave"), link.slave},
                        {QStringLiteral("pid"), double(link.pid)}};
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson(QJsonDocument::Compact)) < 0 || !f.commit()) {
        if (error)
            *error = QCoreApplication::translate("rehab::device::DevsimRegistry", "Cannot write %1: %2.").arg(path, f.errorString());
        return std::nullopt;
    }
    return path;
}

void withdrawDevsimLink(const QString &announceFile)
{
    if (!announceFile.isEmpty())
        QFile::remove(announceFile);
}

std::vector<DevsimLink> runningDevsimLinks(const QString &device)
{
    std::vector<DevsimLink> out;
    const QDir dir(devsimRegistryDir());
    const QStringList files = dir.entryList({QStringLiteral("devsim-*.json")}, QDir::Files, QDir::Name);
    for (const QString &name : files) {
        const QString path = dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const QJsonObject o = QJsonDocument::fromJson(f.read(4096)).object();
        f.close();
        DevsimLink l;
        l.device = o.value(QStringLiteral("device")).toString();
        l.linkPath = o.value(QStringLiteral("link")).toString();
        l.slave = o.value(QStringLiteral("slave")).toString();
        l.pid = qint64(o.value(QStringLiteral("pid")).toDouble());
        if (l.device.isEmpty() || l.linkPath.isEmpty() || !processRuns(l.pid) || !QFileInfo::exists(l.linkPath)) {
            QFile::remove(path); // its process is gone (killed without cleaning up)
            continue;
        }
        if (device.isEmpty() || l.device == device)
            out.push_back(l);
    }
    std::sort(out.begin(), out.end(), [](const DevsimLink &a, const DevsimLink &b) { return a.linkPath < b.linkPath; });
    return out;
}

} // namespace rehab::device
