// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: round trip, atomic save, refusal of bad and newer files.
#include "core/io/patient_file.h"

#include <QtTest>

using namespace rehab::io;
using rehab::eenm::Patient;

class TestPatientFile : public QObject {
    Q_OBJECT
private slots:
    void roundTrip();
    void refusals_data();
    void refusals();
    void missingFile();
};

void TestPatientFile::roundTrip()
{
    QTemporaryDir dir;
    Patient p;
    p.id = QStringLiteral("HC-0042");
    p.name = QStringLiteral("João da Silva");
    p.notes = QStringLiteral("Sóleo esquerdo; joelho e tornozelo a 90°.");
    p.beta = 32.1;
    p.xi = 0.65;
    p.wnRadS = 14.5;
    const QString path = dir.filePath(QStringLiteral("p.json"));
    QVERIFY(!writePatientFile(path, p));
    const PatientFileResult r = readPatientFile(path);
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE(r.patient->name, p.name);
    QCOMPARE(r.patient->notes, p.notes);
    QCOMPARE(r.patient->id, p.id);
    QCOMPARE(r.patient->beta, p.beta);
    QCOMPARE(r.patient->xi, p.xi);
    QCOMPARE(r.patient->wnRadS, p.wnRadS);
    // Saving again replaces the file whole.
    p.beta = 20.0;
    QVERIFY(!writePatientFile(path, p));
    QCOMPARE(readPatientFile(path).patient->beta, 20.0);
}

void TestPatientFile::refusals_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("not JSON") << QByteArray("{beta: 3") << "malformed";
    QTest::newRow("other format") << QByteArray(R"({"format":"x","version":1})") << "not a patient file";
    QTest::newRow("newer version")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":7,"patient":{"beta":1,"xi":1,"wnRadS":1}})")
        << "newer version";
    QTest::newRow("missing beta")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"xi":1,"wnRadS":1}})") << "beta";
    QTest::newRow("negative xi")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"beta":1,"xi":-1,"wnRadS":1}})")
        << "xi";
    QTest::newRow("string number")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"beta":"3","xi":1,"wnRadS":1}})")
        << "beta";
}

void TestPatientFile::refusals()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, mentions);
    const PatientFileResult r = patientFromJson(json);
    QVERIFY(!r.patient);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

void TestPatientFile::missingFile()
{
    const PatientFileResult r = readPatientFile(QStringLiteral("/nonexistent/dir/p.json"));
    QVERIFY(!r.patient);
    QVERIFY(r.error.contains(QLatin1String("/nonexistent/dir/p.json")));
    QVERIFY(writePatientFile(QStringLiteral("/nonexistent/dir/p.json"), Patient{}));
}

QTEST_GUILESS_MAIN(TestPatientFile)
#include "tst_patient_file.moc"
