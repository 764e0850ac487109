// SPDX-License-Identifier: GPL-3.0-or-later
// Plausibility of a valid patient: the Law & Shields presets pass, values outside the bands are warned about.
#include "core/eenm/patient.h"

#include <QtTest>

using namespace rehab::eenm;

class TestPatientPlausibility : public QObject {
    Q_OBJECT

private slots:
    void presetsArePlausible()
    {
        for (const PatientPreset &p : patientPresets()) {
            const Patient patient = *presetPatient(QLatin1String(p.key));
            QVERIFY2(patientPlausibilityWarnings(patient).isEmpty(), p.key);
        }
    }

    void outsideABandIsWarned_data()
    {
        QTest::addColumn<double>("beta");
        QTest::addColumn<double>("xi");
        QTest::addColumn<double>("wn");
        QTest::addColumn<QString>("warning"); // empty: none
        QTest::newRow("band edges") << 10.0 << 0.3 << 40.0 << QString();
        QTest::newRow("other edges") << 100.0 << 1.5 << 5.0 << QString();
        QTest::newRow("beta low") << 9.9 << 0.69 << 14.4 << QStringLiteral("β = 9.9 N·s");
        QTest::newRow("beta high") << 300.0 << 0.69 << 14.4 << QStringLiteral("β = 300 N·s");
        QTest::newRow("xi low") << 30.5 << 0.1 << 14.4 << QStringLiteral("ξ = 0.1 ");
        QTest::newRow("xi high") << 30.5 << 2.0 << 14.4 << QStringLiteral("ξ = 2 ");
        QTest::newRow("wn in Hz") << 30.5 << 0.69 << 2.29 << QStringLiteral("rad/s, not Hz");
        QTest::newRow("wn high") << 30.5 << 0.69 << 90.0 << QStringLiteral("ωn = 90 rad/s");
    }

    void outsideABandIsWarned()
    {
        QFETCH(double, beta);
        QFETCH(double, xi);
        QFETCH(double, wn);
        QFETCH(QString, warning);
        Patient p;
        p.beta = beta;
        p.xi = xi;
        p.wnRadS = wn;
        QVERIFY(!validatePatient(p)); // valid: warned, not refused
        const QStringList w = patientPlausibilityWarnings(p);
        if (warning.isEmpty()) {
            QVERIFY2(w.isEmpty(), qPrintable(w.join(QLatin1Char('|'))));
        } else {
            QCOMPARE(w.size(), 1);
            QVERIFY2(w.front().contains(warning), qPrintable(w.front()));
        }
    }
};

QTEST_MAIN(TestPatientPlausibility)
#include "tst_patient_plausibility.moc"
