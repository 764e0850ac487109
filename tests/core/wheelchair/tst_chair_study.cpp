// SPDX-License-Identifier: GPL-3.0-or-later
// The chair study equals the numbers the report and rehabctl printed before it (tests/data/wheelchair/chair_study_before).
#include "core/wheelchair/chair_study.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace rehab::wheelchair;

namespace {
const QString Before = QStringLiteral(REHAB_SOURCE_DIR "/tests/data/wheelchair/chair_study_before/");

QByteArray readAll(const QString &name)
{
    QFile f(Before + name);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(f.fileName()));
    return f.readAll();
}

QJsonObject jsonFile(const QString &name)
{
    return QJsonDocument::fromJson(readAll(name)).object();
}

/// The study of the example chair (the default chair), with the drive of the recorded `wheelchair simulate`.
const ChairStudyResult &exampleStudy()
{
    static const ChairStudyResult r = [] {
        ChairStudySpec spec;
        spec.commands = {{0.0, DriveCommand::Forward}, {3.0, DriveCommand::Left}, {5.0, DriveCommand::Stop}};
        return runChairStudy(spec);
    }();
    return r;
}

/// The report's table lines (pdftotext -layout) that start with `label`, in order; a plot legend ("Peak 113.9 rad/s",
/// one space then the number) is not a table line.
QStringList reportLines(const QString &label)
{
    QStringList out;
    static const QRegularExpression legend(QStringLiteral("^ \\d"));
    for (const QString &line : QString::fromUtf8(readAll(QStringLiteral("before.txt"))).split(QLatin1Char('\n'))) {
        const QString t = line.trimmed();
        if (t.startsWith(label) && !legend.match(t.mid(label.size())).hasMatch())
            out << t;
    }
    return out;
}

/// A printed number and half its last digit: "0.08769" -> (0.08769, 0.000005); "-7.09E-05" -> (-7.09e-5, 5e-8).
std::pair<double, double> printed(const QString &token)
{
    static const QRegularExpression re(QStringLiteral("^(-?)(\\d*)\\.?(\\d*)(?:[eE]([-+]?\\d+))?$"));
    const QRegularExpressionMatch m = re.match(token);
    if (!m.hasMatch())
        return {std::numeric_limits<double>::quiet_NaN(), 0.0};
    const int decimals = int(m.captured(3).size());
    const int exponent = m.captured(4).isEmpty() ? 0 : m.captured(4).toInt();
    return {token.toDouble(), 0.5 * std::pow(10.0, exponent - decimals)};
}
} // namespace

class TstChairStudy : public QObject {
    Q_OBJECT
private slots:
    void studyRuns()
    {
        const ChairStudyResult &r = exampleStudy();
        QVERIFY2(r.ok(), qPrintable(r.error));
        QVERIFY(r.left.region && r.right.region);
        QCOMPARE(r.motions.size(), std::size_t(2));
        QVERIFY(r.drive && r.drive->error.isEmpty());
    }

    /// Every value the report printed, from the study, to the report's last printed digit.
    void equalsTheReportsNumbers_data()
    {
        QTest::addColumn<QString>("label");
        QTest::addColumn<int>("occurrence"); // which line with that label (left loop, right loop, forward, right turn)
        QTest::addColumn<int>("token");      // which number on the line
        QTest::addColumn<double>("value");
        const ChairStudyResult &r = exampleStudy();
        const auto digital = [](const LoopStudy &l, bool hi) { return hi ? l.digitalKp.kp.intervals.at(0).hi : l.digitalKp.kp.intervals.at(0).lo; };
        int side = 0;
        for (const LoopStudy *l : {&r.left, &r.right}) {
            const QByteArray s = side == 0 ? "left " : "right ";
            QTest::newRow(s + "continuous Kp lower bound") << "Stable Kp [V/(rad/s)], continuous loop" << side << 0
                                                          << l->continuousKp.kp.intervals.at(0).lo;
            QTest::newRow(s + "digital Kp lower bound") << "Stable Kp [V/(rad/s)], digital loop at Ts" << side << 0 << digital(*l, false);
            QTest::newRow(s + "digital Kp upper bound") << "Stable Kp [V/(rad/s)], digital loop at Ts" << side << 1 << digital(*l, true);
            QTest::newRow(s + "gain margin") << "Gain margin" << side << 0 << *l->margins.margins.gainMargin;
            QTest::newRow(s + "gain margin dB") << "Gain margin" << side << 1 << *l->margins.margins.gainMarginDb;
            QTest::newRow(s + "phase margin") << "Phase margin" << side << 0 << *l->margins.margins.phaseMarginDeg;
            QTest::newRow(s + "delay margin") << "Delay margin" << side << 0 << *l->margins.margins.delayMarginS;
            QTest::newRow(s + "bandwidth") << "Closed-loop bandwidth" << side << 0 << *l->margins.margins.bandwidthRadS;
            QTest::newRow(s + "DSP interrupt") << "DSP speed-loop interrupt" << side << 0 << l->budget.totalUs;
            QTest::newRow(s + "step rise") << "Rise time (10-90 %)" << side << 0 << l->step.metrics.riseTimeS;
            QTest::newRow(s + "step settling") << "Settling time (±2 %)" << side << 0 << l->step.metrics.settlingTimeS;
            QTest::newRow(s + "step overshoot") << "Overshoot" << side << 0 << l->step.metrics.overshootPct;
            QTest::newRow(s + "step peak") << "Peak" << side << 0 << l->step.metrics.peak;
            QTest::newRow(s + "step peak time") << "Peak" << side << 1 << l->step.metrics.peakTimeS;
            QTest::newRow(s + "step steady-state error") << "Steady-state error" << side << 0 << l->step.metrics.steadyStateError;
            const auto v = std::minmax_element(l->step.voltageV.begin(), l->step.voltageV.end());
            QTest::newRow(s + "voltage min") << "Armature voltage range" << side << 0 << *v.first;
            QTest::newRow(s + "voltage max") << "Armature voltage range" << side << 1 << *v.second;
            ++side;
        }
        for (int m = 0; m < 2; ++m) {
            const MotionStepResult &x = r.motions.at(std::size_t(m));
            const QByteArray s = m == 0 ? "forward " : "right turn ";
            QTest::newRow(s + "target") << (m == 0 ? "Target V" : "Target W") << 0 << 0 << (m == 0 ? x.targetVMS : x.targetWRadS);
            QTest::newRow(s + "rise") << "Rise time (10-90 %)" << 2 + m << 0 << x.metrics.riseTimeS;
            QTest::newRow(s + "settling") << "Settling time (±2 %)" << 2 + m << 0 << x.metrics.settlingTimeS;
            QTest::newRow(s + "overshoot") << "Overshoot" << 2 + m << 0 << x.metrics.overshootPct;
            QTest::newRow(s + "peak") << "Peak" << 2 + m << 0 << x.metrics.peak;
            QTest::newRow(s + "peak time") << "Peak" << 2 + m << 1 << x.metrics.peakTimeS;
            QTest::newRow(s + "cross motion") << (m == 0 ? "Largest |W|" : "Largest |V|") << 0 << 0 << x.crossMotionPeak;
        }
    }
    void equalsTheReportsNumbers()
    {
        QFETCH(QString, label);
        QFETCH(int, occurrence);
        QFETCH(int, token);
        QFETCH(double, value);
        const QStringList lines = reportLines(label);
        QVERIFY2(occurrence < lines.size(), qPrintable(label));
        const QString rest = lines[occurrence].mid(label.size());
        static const QRegularExpression number(QStringLiteral("-?\\d+(?:\\.\\d+)?(?:[eE][-+]?\\d+)?"));
        QStringList tokens;
        for (auto it = number.globalMatch(rest); it.hasNext();)
            tokens << it.next().captured(0);
        QVERIFY2(token < tokens.size(), qPrintable(lines[occurrence]));
        const auto [shown, halfDigit] = printed(tokens[token]);
        QVERIFY2(std::abs(value - shown) <= halfDigit * (1 + 1e-9),
                 qPrintable(QStringLiteral("%1: study %2, report %3").arg(lines[occurrence]).arg(value, 0, 'g', 17).arg(tokens[token])));
    }

    /// The Kp sets and margins equal `rehabctl wheelchair stability|margins --json` of before (17 digits).
    void equalsTheCliJson_data()
    {
        QTest::addColumn<int>("side");
        QTest::newRow("left") << 0;
        QTest::newRow("right") << 1;
    }
    void equalsTheCliJson()
    {
        QFETCH(int, side);
        const LoopStudy &l = side == 0 ? exampleStudy().left : exampleStudy().right;
        const QString s = side == 0 ? QStringLiteral("L") : QStringLiteral("R");
        const auto sameSet = [](const rehab::control::GainSet &set, const QJsonArray &json) {
            if (std::size_t(json.size()) != set.intervals.size())
                return false;
            for (qsizetype i = 0; i < json.size(); ++i) {
                const QJsonArray iv = json[i].toArray();
                const auto end = [](const QJsonValue &v, double inf) { return v.isNull() || v.isString() ? inf : v.toDouble(); };
                const double lo = end(iv[0], -std::numeric_limits<double>::infinity());
                const double hi = end(iv[1], std::numeric_limits<double>::infinity());
                const auto near = [](double a, double b) { return a == b || std::abs(a - b) <= 1e-12 * std::abs(b); };
                if (!near(set.intervals[std::size_t(i)].lo, lo) || !near(set.intervals[std::size_t(i)].hi, hi))
                    return false;
            }
            return true;
        };
        QVERIFY(sameSet(l.continuousKp.kp, jsonFile(QStringLiteral("stability_cont_%1.json").arg(s)).value(QStringLiteral("kpIntervals")).toArray()));
        QVERIFY(sameSet(l.digitalKp.kp, jsonFile(QStringLiteral("stability_dig_%1.json").arg(s)).value(QStringLiteral("kpIntervals")).toArray()));
        const QJsonObject m = jsonFile(QStringLiteral("margins_%1.json").arg(s));
        const auto &mm = l.margins.margins;
        QCOMPARE(l.gains.kp, m.value(QStringLiteral("kp")).toDouble());
        QCOMPARE(l.gains.ki, m.value(QStringLiteral("ki")).toDouble());
        QCOMPARE(*mm.gainMargin, m.value(QStringLiteral("gainMargin")).toDouble());
        QCOMPARE(*mm.phaseMarginDeg, m.value(QStringLiteral("phaseMarginDeg")).toDouble());
        QCOMPARE(*mm.delayMarginS, m.value(QStringLiteral("delayMarginS")).toDouble());
        QCOMPARE(mm.sensitivityPeak, m.value(QStringLiteral("sensitivityPeak")).toDouble());
        QCOMPARE(*mm.bandwidthRadS, m.value(QStringLiteral("bandwidthRadS")).toDouble());
        QCOMPARE(mm.stable, m.value(QStringLiteral("stable")).toBool());
    }

    /// The drive equals `rehabctl wheelchair simulate --commands "forward@0,left@3,stop@5" --json --csv` of before.
    void equalsTheRecordedTrajectory()
    {
        const DriveSimResult &d = *exampleStudy().drive;
        const QJsonObject j = jsonFile(QStringLiteral("sim.json"));
        QCOMPARE(d.distanceM, j.value(QStringLiteral("distanceM")).toDouble());
        const QJsonObject pose = j.value(QStringLiteral("finalPose")).toObject();
        QCOMPARE(d.finalPose.xM, pose.value(QStringLiteral("x")).toDouble());
        QCOMPARE(d.finalPose.yM, pose.value(QStringLiteral("y")).toDouble());
        QCOMPARE(d.finalPose.headingRad, pose.value(QStringLiteral("heading")).toDouble());
        QCOMPARE(qint64(d.trace.size()), j.value(QStringLiteral("samples")).toInteger());
        const QStringList rows = QString::fromUtf8(readAll(QStringLiteral("sim.csv"))).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(qsizetype(d.trace.size()), rows.size() - 1);
        for (qsizetype i = 1; i < rows.size(); ++i) {
            const QStringList c = rows[i].split(QLatin1Char(','));
            const DriveSample &s = d.trace[std::size_t(i - 1)];
            QCOMPARE(s.tS, c[0].toDouble());
            QCOMPARE(s.pose.xM, c[1].toDouble());
            QCOMPARE(s.pose.yM, c[2].toDouble());
            QCOMPARE(s.measured.vMS, c[6].toDouble());
        }
    }

    /// The Ki limit the report bisected for its region figure: just above it no Kp stabilizes, just below some does.
    void digitalKiLimitBounds()
    {
        for (const LoopStudy *l : {&exampleStudy().left, &exampleStudy().right}) {
            const double limit = l->region->digitalKiLimit;
            QVERIFY(std::isfinite(limit) && limit > l->gains.ki);
            const auto plant = rehab::control::preparePlant(
                (l->side == MotorSide::Left ? rehab::wheelchair::paperLeftMotor() : rehab::wheelchair::paperRightMotor()).transferFunction(), 1e-3);
            const auto stable = [&](double ki) {
                return !rehab::control::stableKpSet(plant, {rehab::control::ControllerKind::PI, ki, 0.0, 1e-3}).kp.empty();
            };
            QVERIFY(stable(limit * (1 - 1e-6)));
            QVERIFY(!stable(limit * (1 + 1e-6)));
            QVERIFY(l->region->whole.kiHi >= 1.12 * limit * (1 - 1e-12));
            QCOMPARE(l->region->whole.digital.rowSets.size(), std::size_t(161));
            QCOMPARE(l->region->near.digital.rowSets.size(), std::size_t(121));
        }
    }

    /// The braking check of a profile: the worst stopping distance from its top speed, forward and in reverse, against
    /// the clinician's limit; over it, the confirmation names the distance, the speed and the limit.
    void brakingCheckAgainstTheLimit_data()
    {
        QTest::addColumn<double>("forward");
        QTest::addColumn<double>("reverse");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("limit");
        QTest::addColumn<bool>("forwardOver");
        QTest::addColumn<bool>("reverseOver");
        // From 1.2 m/s at 0.6 m/s2 the ramp alone is 1.2 m; from 0.3 m/s it is 0.075 m.
        QTest::newRow("both within 2 m") << 1.2 << 0.3 << 0.6 << 2.0 << false << false;
        QTest::newRow("forward over 1 m") << 1.2 << 0.3 << 0.6 << 1.0 << true << false;
        QTest::newRow("reverse faster, over 1 m") << 0.3 << 1.2 << 0.6 << 1.0 << false << true;
        QTest::newRow("both over 5 cm") << 0.6 << 0.6 << 1.0 << 0.05 << true << true;
        QTest::newRow("hard braking within 1 m") << 1.2 << 1.2 << 2.0 << 1.0 << false << false;
    }
    void brakingCheckAgainstTheLimit()
    {
        QFETCH(double, forward);
        QFETCH(double, reverse);
        QFETCH(double, decel);
        QFETCH(double, limit);
        QFETCH(bool, forwardOver);
        QFETCH(bool, reverseOver);
        BrakingCheckSpec spec;
        spec.forwardTopSpeedMS = forward;
        spec.reverseTopSpeedMS = reverse;
        spec.decelerationMS2 = decel;
        spec.limitM = limit;
        const BrakingCheckResult r = brakingCheck(defaultChairSetup(), spec);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QVERIFY(std::abs(r.forward.speedAtCommandMS - forward) < 1e-6);
        QVERIFY(std::abs(r.reverse.speedAtCommandMS + reverse) < 1e-6);
        for (const auto &[d, v] : {std::pair{r.forward, forward}, std::pair{r.reverse, reverse}}) {
            QVERIFY(d.reached);
            QVERIFY(d.stoppingDistanceM > v * v / (2 * decel));
            QVERIFY(d.stoppingDistanceM < v * v / (2 * decel) + v * 0.1); // the loops lag the ramp by about 40 ms
        }
        QCOMPARE(r.worstDistanceM, std::max(r.forward.stoppingDistanceM, r.reverse.stoppingDistanceM));
        QCOMPARE(r.forwardOverLimit, forwardOver);
        QCOMPARE(r.reverseOverLimit, reverseOver);
        QCOMPARE(r.overLimit(), forwardOver || reverseOver);
        const QString text = r.confirmationText();
        QCOMPARE(text.isEmpty(), !r.overLimit());
        if (r.overLimit()) {
            const bool fwd = forwardOver && (!reverseOver || r.forward.stoppingDistanceM >= r.reverse.stoppingDistanceM);
            const double d = fwd ? r.forward.stoppingDistanceM : r.reverse.stoppingDistanceM;
            QVERIFY2(text.contains(QLocale().toString(d, 'f', 2) + QStringLiteral(" m")), qPrintable(text));
            QVERIFY2(text.contains(QLocale().toString(limit, 'f', 2) + QStringLiteral(" m allowed")), qPrintable(text));
            QVERIFY(text.contains(fwd ? QStringLiteral("forward") : QStringLiteral("reverse")));
        }
    }

    void brakingCheckRefusesBadInput_data()
    {
        QTest::addColumn<double>("top");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("limit");
        QTest::newRow("no top speed") << 0.0 << 0.6 << 1.0;
        QTest::newRow("no deceleration") << 0.6 << 0.0 << 1.0;
        QTest::newRow("no limit") << 0.6 << 0.6 << 0.0;
        QTest::newRow("NaN limit") << 0.6 << 0.6 << std::nan("");
    }
    void brakingCheckRefusesBadInput()
    {
        QFETCH(double, top);
        QFETCH(double, decel);
        QFETCH(double, limit);
        BrakingCheckSpec spec;
        spec.forwardTopSpeedMS = top;
        spec.decelerationMS2 = decel;
        spec.limitM = limit;
        const BrakingCheckResult r = brakingCheck(defaultChairSetup(), spec);
        QVERIFY(!r.ok());
        QVERIFY(!r.overLimit());
    }

    /// The study's braking test of the setup (what the Motion view and the report show) is brakingCheck's.
    void studyBrakingIsTheSetupsBrakingCheck()
    {
        ChairStudySpec spec;
        spec.loops = false;
        spec.braking = brakingSpecFor(spec);
        const ChairStudyResult r = runChairStudy(spec);
        QVERIFY(r.braking && r.braking->ok());
        const BrakingCheckResult direct = brakingCheck(spec.setup, *spec.braking);
        QCOMPARE(r.braking->forward.stoppingDistanceM, direct.forward.stoppingDistanceM);
        QCOMPARE(r.braking->reverse.stoppingDistanceM, direct.reverse.stoppingDistanceM);
        QVERIFY(std::abs(r.braking->forward.speedAtCommandMS - spec.setup.speeds.cruiseSpeedMS) < 1e-6);
        QVERIFY(std::abs(r.braking->reverse.speedAtCommandMS + spec.setup.speeds.reverseSpeedMS) < 1e-6);
        QVERIFY(!r.braking->overLimit());
    }

    /// The braking test follows the study's drive options (what `wheelchair simulate --decel-mps2 --tremor-damping`
    /// drives): half the chair's ramp and tremor damping stop later than the chair's own ramp.
    void brakingFollowsTheStudysDriveOptions()
    {
        ChairStudySpec spec;
        spec.loops = false;
        const BrakingCheckSpec own = brakingSpecFor(spec);
        QCOMPARE(own.decelerationMS2, spec.setup.chair.maxAccelerationMS2);
        QCOMPARE(own.tremorDampingPercent, 0.0);
        spec.decelerationMS2 = spec.setup.chair.maxAccelerationMS2 / 2.0;
        spec.tremorDampingPercent = 40.0;
        const BrakingCheckSpec gentle = brakingSpecFor(spec);
        QCOMPARE(gentle.decelerationMS2, *spec.decelerationMS2);
        QCOMPARE(gentle.tremorDampingPercent, 40.0);
        const BrakingCheckResult a = brakingCheck(spec.setup, own);
        const BrakingCheckResult b = brakingCheck(spec.setup, gentle);
        QVERIFY(a.ok() && b.ok());
        QVERIFY2(b.forward.stoppingDistanceM > 1.5 * a.forward.stoppingDistanceM,
                 qPrintable(QStringLiteral("%1 m against %2 m").arg(b.forward.stoppingDistanceM).arg(a.forward.stoppingDistanceM)));
    }

    void invalidSetupIsAnError()
    {
        ChairStudySpec spec;
        spec.setup.leftLoop.samplingTimeS = 0.0;
        const ChairStudyResult r = runChairStudy(spec);
        QVERIFY(!r.ok());
        QVERIFY(r.error.contains(QStringLiteral("sampling period")));
    }
};

QTEST_GUILESS_MAIN(TstChairStudy)
#include "tst_chair_study.moc"
