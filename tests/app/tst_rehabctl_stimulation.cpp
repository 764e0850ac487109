// SPDX-License-Identifier: GPL-3.0-or-later
// The `rehabctl eenm stimulation|recruitment` contract: JSON keys, hand-computed values, exit 2 for every limit.
#include "../support/cli_harness.h"

#include <QtTest>

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>

class TestRehabctlStimulation : public QObject {
    Q_OBJECT
private slots:
    void stimulationJson();
    void everyLimitExitsTwo_data();
    void everyLimitExitsTwo();
    void energyLimitAboveTheStandardRefused_data();
    void energyLimitAboveTheStandardRefused();
    void recruitmentFromTheExample();
    void recruitmentRefusals_data();
    void recruitmentRefusals();

private:
    static rehab::test::CliRun rehabctl(const QStringList &args) { return rehab::test::runRehabctl(args); }
    static QString example() { return QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/recruitment_ramp.csv"); }
};

void TestRehabctlStimulation::stimulationJson()
{
    const auto r = rehabctl({"eenm", "stimulation", "--preset", "avg", "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = r.json();
    // the law's largest pulse: 500 us x 40 mA biphasic: Q = 20 uC, E = 2 x 0.04^2 x 500 x 500e-6 J = 0.8 mJ,
    // 20 uC / 25 cm2 = 0.8 uC/cm2
    QVERIFY(std::abs(o.value("chargePerPhaseUc").toDouble() - 20.0) < 1e-9);
    QVERIFY(std::abs(o.value("energyPerPulseMj").toDouble() - 0.8) < 1e-9);
    QVERIFY(std::abs(o.value("chargeDensityUcPerCm2").toDouble() - 0.8) < 1e-9);
    const QJsonObject env = o.value("envelope").toObject();
    QCOMPARE(env.value("verdict").toString(), QStringLiteral("within"));
    const QJsonArray margins = env.value("margins").toArray();
    QCOMPARE(margins.size(), 6);
    QCOMPARE(margins[3].toObject().value("limit").toString(), QStringLiteral("chargePerPhase"));
    QVERIFY(std::abs(margins[3].toObject().value("margin").toDouble() - 45.0) < 1e-9);
    QVERIFY(std::abs(margins[5].toObject().value("max").toDouble() - 300.0) < 1e-9);
    const QJsonObject sim = o.value("simulation").toObject();
    QCOMPARE(sim.value("linearized").toBool(), true);
    QCOMPARE(sim.value("pulses").toInt(), 401);
    QCOMPARE(sim.value("samples").toInt(), 10001);
    QVERIFY(sim.value("settled").toBool());
    QVERIFY(std::abs(sim.value("meanForceLastSecond").toDouble() - 1.0) < 0.01);
    const QJsonObject direct = o.value("withoutLinearization").toObject();
    QCOMPARE(direct.value("linearized").toBool(), false);
    QVERIFY(direct.value("firstForceS").toDouble() > 0.1); // the deadband
    QVERIFY(sim.value("firstForceS").toDouble() < 0.03);
    // the stop
    const auto stopped = rehabctl({"eenm", "stimulation", "--preset", "avg", "--stop-at-s", "2", "--json"});
    QCOMPARE(stopped.exitCode, 0);
    QCOMPARE(stopped.json().value("simulation").toObject().value("stoppedAt").toDouble(), 2.0);
    QCOMPARE(stopped.json().value("simulation").toObject().value("pulses").toInt(), 80); // 0 .. 1.975 s
}

void TestRehabctlStimulation::everyLimitExitsTwo_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("limit");
    QTest::addColumn<QString>("words");
    // against the largest pulse 500 us x 40 mA at 40 Hz: 20 uC, 0.8 uC/cm2, 0.8 mJ
    QTest::newRow("pulse width") << QStringList{"--max-pw-us", "400"} << "pulseWidth" << "pulse width 500 us exceeds its limit of 400 us by 100 us (25.0 %)";
    QTest::newRow("current") << QStringList{"--max-current-ma", "30"} << "current" << "current 40 mA exceeds its limit of 30 mA by 10 mA";
    QTest::newRow("frequency") << QStringList{"--max-frequency-hz", "30"} << "frequency" << "frequency 40 Hz exceeds its limit of 30 Hz by 10 Hz";
    QTest::newRow("charge per phase") << QStringList{"--max-charge-uc", "15"} << "chargePerPhase" << "charge per phase 20 uC exceeds its limit of 15 uC by 5 uC (33.3 %)";
    QTest::newRow("charge density") << QStringList{"--max-density-uc-cm2", "0.5"} << "chargeDensity" << "charge density 0.8 uC/cm2 exceeds its limit of 0.5 uC/cm2 by 0.3 uC/cm2";
    QTest::newRow("charge density, small electrode") << QStringList{"--electrode-cm2", "4"} << "chargeDensity" << "charge density 5 uC/cm2 exceeds its limit of 2.6 uC/cm2 by 2.4 uC/cm2";
    QTest::newRow("energy") << QStringList{"--max-energy-mj", "0.5"} << "energyPerPulse" << "energy per pulse 0.8 mJ exceeds its limit of 0.5 mJ by 0.3 mJ (60.0 %)";
    QTest::newRow("energy, IEC 300 mJ at 1 A") << QStringList{"--current-range-ma", "1:2000", "--current-ma", "1000", "--max-current-ma", "2000", "--max-charge-uc", "1000", "--max-density-uc-cm2", "100"}
                                                << "energyPerPulse" << "energy per pulse 500 mJ exceeds its limit of 300 mJ by 200 mJ (66.7 %)";
}

void TestRehabctlStimulation::everyLimitExitsTwo()
{
    QFETCH(QStringList, args);
    QFETCH(QString, limit);
    QFETCH(QString, words);
    const auto r = rehabctl(QStringList{"eenm", "stimulation", "--preset", "avg", "--json"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(words), r.err.constData());
    const QJsonObject env = r.json().value("envelope").toObject();
    QCOMPARE(env.value("verdict").toString(), QStringLiteral("refused"));
    QStringList exceeded;
    for (const QJsonValue &m : env.value("margins").toArray())
        if (m.toObject().value("exceeded").toBool())
            exceeded << m.toObject().value("limit").toString();
    QCOMPARE(exceeded, QStringList{limit});
    QVERIFY(!r.json().contains("simulation")); // refused before any pulse
}

void TestRehabctlStimulation::energyLimitAboveTheStandardRefused_data()
{
    QTest::addColumn<QStringList>("args");
    // 1 A x 500 us biphasic into 500 ohm: a 500 mJ pulse, which a raised limit of 1000 mJ would let through
    const QStringList amp{"--current-range-ma", "1:2000", "--current-ma", "1000", "--max-current-ma", "2000",
                          "--max-charge-uc", "1000", "--max-density-uc-cm2", "100"};
    QTest::newRow("1000 mJ into 500 ohm") << amp + QStringList{"--max-energy-mj", "1000"};
    QTest::newRow("1000 mJ into 1000 ohm") << amp + QStringList{"--max-energy-mj", "1000", "--load-ohm", "1000"};
    QTest::newRow("300.5 mJ, small pulse") << QStringList{"--max-energy-mj", "300.5"};
}

/// IEC 60601-2-10's 300 mJ per pulse can be lowered, never raised: refused before any pulse, in words.
void TestRehabctlStimulation::energyLimitAboveTheStandardRefused()
{
    QFETCH(QStringList, args);
    const auto r = rehabctl(QStringList{"eenm", "stimulation", "--preset", "avg", "--json"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("IEC 60601-2-10")), r.err.constData());
    QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("300 mJ")), r.err.constData());
    QVERIFY(!QString::fromUtf8(r.out).contains(QStringLiteral("simulation")));
}

void TestRehabctlStimulation::recruitmentFromTheExample()
{
    // the example's truth (tests/data/eenm/make_recruitment_ramp.py): 100 us, 350 us, 25 N
    const auto r = rehabctl({"eenm", "recruitment", "--csv", example(), "--current-ma", "40", "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = r.json();
    QVERIFY2(std::abs(o.value("thresholdUs").toDouble() - 100.0) < 3.0, r.out.constData());
    QVERIFY2(std::abs(o.value("saturationUs").toDouble() - 350.0) < 0.03 * 350.0, r.out.constData());
    QVERIFY2(std::abs(o.value("maxForce").toDouble() - 25.0) < 0.02 * 25.0, r.out.constData());
    QVERIFY(o.value("nrmse").toDouble() > 0.0 && o.value("nrmse").toDouble() < 10.0);
    QCOMPARE(o.value("residuals").toArray().size(), o.value("samples").toInt());
    QVERIFY(std::abs(o.value("thresholdUc").toDouble() - 0.04 * o.value("thresholdUs").toDouble()) < 1e-9);
}

void TestRehabctlStimulation::recruitmentRefusals_data()
{
    QTest::addColumn<double>("fromUs"); // keep the example's rows with pulse width in [fromUs, toUs]
    QTest::addColumn<double>("toUs");
    QTest::addColumn<QString>("words");
    QTest::newRow("never the threshold") << 0.0 << 90.0 << "never reached the recruitment threshold";
    QTest::newRow("never the plateau") << 0.0 << 250.0 << "never reaches its plateau";
    QTest::newRow("starts above the threshold") << 150.0 << 501.0 << "starts above the recruitment threshold";
}

void TestRehabctlStimulation::recruitmentRefusals()
{
    QFETCH(double, fromUs);
    QFETCH(double, toUs);
    QFETCH(QString, words);
    QFile in(example());
    QVERIFY(in.open(QIODevice::ReadOnly));
    QTemporaryDir dir;
    const QString path = dir.filePath("part.csv");
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    int kept = 0;
    double t0 = -1.0;
    while (!in.atEnd()) {
        const QByteArray line = in.readLine();
        const QList<QByteArray> cells = line.trimmed().split(',');
        bool ok = false;
        const double pw = cells.size() == 3 ? cells[1].toDouble(&ok) : 0.0;
        if (!ok) {
            out.write(line);
        } else if (pw >= fromUs && pw <= toUs) { // times restart at 0 in equal steps
            const double t = cells[0].toDouble();
            if (t0 < 0.0)
                t0 = t;
            out.write(QByteArray::number(t - t0, 'g', 10) + ',' + cells[1] + ',' + cells[2] + '\n');
            ++kept;
        }
    }
    out.close();
    QVERIFY(kept > 100);
    const auto r = rehabctl({"eenm", "recruitment", "--csv", path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(words), r.err.constData());
}

QTEST_GUILESS_MAIN(TestRehabctlStimulation)
#include "tst_rehabctl_stimulation.moc"
