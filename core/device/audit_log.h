// SPDX-License-Identifier: GPL-3.0-or-later
// The device audit log: one JSON object per line (time, port, patient, values, result) in the user's data folder.
#pragma once

#include "core/device/pic18_protocol.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace rehab::device {

struct AuditEntry {
    QDateTime time;  ///< written in UTC, ISO 8601 with milliseconds
    QString action;  ///< "push" or "read"
    QString port;
    QString patient; ///< id or name of the patient the configuration was designed for
    Pic18Config values;
    QString result;  ///< outcomeKey() of a push, or "read" / "read-failed"
    QString message; ///< the text the user saw
    QJsonObject details; ///< differing fields, readout, timings
};

/// <AppDataLocation>/device-audit.jsonl (QStandardPaths; the folder is created when written).
QString defaultAuditLogPath();

QJsonObject auditEntryToJson(const AuditEntry &e);
/// An entry for a finished push.
AuditEntry auditEntryForPush(const QString &port, const QString &patient, const Pic18PushResult &r);

/// Appends one line; returns an error message when the file cannot be written.
std::optional<QString> appendAuditEntry(const AuditEntry &e, const QString &path = defaultAuditLogPath());

} // namespace rehab::device
