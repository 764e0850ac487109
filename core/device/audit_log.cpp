// SPDX-License-Identifier: GPL-3.0-or-later
// The device audit log: one JSON object per line (time, port, patient, values, result) in the user's data folder.
#include "core/device/audit_log.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStandardPaths>

namespace rehab::device {

namespace {
QJsonObject configToJson(const Pic18Config &c)
{
    QJsonObject o;
    for (Pic18Field f : Pic18Fields)
        o.insert(fieldName(f), printableValue(c[f]));
    return o;
}
} // namespace

QString defaultAuditLogPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/device-audit.jsonl");
}

QJsonObject auditEntryToJson(const AuditEntry &e)
{
    QJsonObject o;
    o.insert(QStringLiteral("time"), e.time.toUTC().toString(Qt::ISODateWithMs));
    o.insert(QStringLiteral("action"), e.action);
    o.insert(QStringLiteral("port"), e.port);
    o.insert(QStringLiteral("patient"), e.patient);
    o.insert(QStringLiteral("values"), configToJson(e.values));
    o.insert(QStringLiteral("result"), e.result);
    o.insert(QStringLiteral("message"), e.message);
    if (!e.details.isEmpty())
        o.insert(QStringLiteral("details"), e.details);
    return o;
}

AuditEntry auditEntryForPush(const QString &port, const QString &patient, const Pic18PushResult &r)
{
    AuditEntry e;
    e.time = QDateTime::currentDateTimeUtc();
    e.action = QStringLiteral("push");
    e.port = port;
    e.patient = patient;
    e.values = r.sent;
    e.result = outcomeKey(r.outcome);
    e.message = r.message;
    e.details.insert(QStringLiteral("confirmedChars"), r.confirmedChars);
    if (r.verification) {
        QJsonArray diffs;
        for (const FieldDifference &d : r.verification->differences)
            diffs.append(QJsonObject{{QStringLiteral("field"), fieldName(d.field)},
                                     {QStringLiteral("sent"), printableValue(d.sent)},
                                     {QStringLiteral("stored"), d.stored},
                                     {QStringLiteral("board"), printableValue(d.reported)}});
        e.details.insert(QStringLiteral("differences"), diffs);
    }
    if (r.readout)
        e.details.insert(QStringLiteral("readout"), configToJson(r.readout->effective()));
    return e;
}

std::optional<QString> appendAuditEntry(const AuditEntry &e, const QString &path)
{
    const QFileInfo info(path);
    if (!QDir().mkpath(info.absolutePath()))
        return QCoreApplication::translate("rehab::device::AuditLog", "Cannot create the folder of the audit log %1.").arg(path);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append))
        return QCoreApplication::translate("rehab::device::AuditLog", "Cannot write the audit log %1: %2.").arg(path, f.errorString());
    QByteArray line = QJsonDocument(auditEntryToJson(e)).toJson(QJsonDocument::Compact);
    line.append('\n');
    if (f.write(line) != line.size() || !f.flush())
        return QCoreApplication::translate("rehab::device::AuditLog", "Cannot write the audit log %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

} // namespace rehab::device
