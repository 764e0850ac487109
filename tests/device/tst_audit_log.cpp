// SPDX-License-Identifier: GPL-3.0-or-later
// The device audit log: JSON lines appended in a file whose path tests can override.
#include "core/device/audit_log.h"

#include <QFile>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace rehab::device;

class TstAuditLog : public QObject {
    Q_OBJECT
private slots:
    void appendsJsonLines()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/audit.jsonl"));
        Pic18PushResult r;
        r.outcome = Pic18PushResult::Outcome::Failed;
        r.sent = firmwareDefaults();
        r.message = QStringLiteral("No echo for Kp character 3 of 11.");
        r.confirmedChars = 13;
        QVERIFY(!appendAuditEntry(auditEntryForPush(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("p4"), r), path));
        r.outcome = Pic18PushResult::Outcome::Verified;
        QVERIFY(!appendAuditEntry(auditEntryForPush(QStringLiteral("/dev/ttyUSB0"), QStringLiteral("p4"), r), path));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines.size(), 3); // two lines and the final newline
        const QJsonObject first = QJsonDocument::fromJson(lines[0]).object();
        QCOMPARE(first.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
        QCOMPARE(first.value(QStringLiteral("port")).toString(), QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(first.value(QStringLiteral("patient")).toString(), QStringLiteral("p4"));
        QCOMPARE(first.value(QStringLiteral("values")).toObject().value(QStringLiteral("Kp")).toString(), QStringLiteral("6.3668e-003"));
        QCOMPARE(first.value(QStringLiteral("details")).toObject().value(QStringLiteral("confirmedChars")).toInt(), 13);
        QVERIFY(QDateTime::fromString(first.value(QStringLiteral("time")).toString(), Qt::ISODateWithMs).isValid());
        QCOMPARE(QJsonDocument::fromJson(lines[1]).object().value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
    }

    void unwritablePathIsAnError()
    {
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("file")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const auto e = appendAuditEntry(AuditEntry{}, dir.filePath(QStringLiteral("file/audit.jsonl")));
        QVERIFY(e.has_value());
        QVERIFY(e->contains(QLatin1String("audit log")));
    }

    void defaultIsInAppData()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(defaultAuditLogPath().startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
        QVERIFY(defaultAuditLogPath().endsWith(QLatin1String("device-audit.jsonl")));
    }
};

QTEST_GUILESS_MAIN(TstAuditLog)
#include "tst_audit_log.moc"
