// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab's Motion view: V and W reach their targets, follow the document, overlay and compare a recording.
#include "widget_test_util.h"

#include "core/io/csv.h"
#include "widgets/plot/response_plot.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/motion_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace rehab;
using rehab::test::child;
using rehab::test::seriesStarting;
using namespace rehab::widgets;

namespace {
const QString ExamplePath = QStringLiteral(REHAB_TEST_DATA_DIR "/../../resources/examples/chair_forward_measured.csv");

double lastOf(const ResponsePlot *plot, const QString &prefix)
{
    const PlotSeriesData *s = seriesStarting(plot, prefix);
    return s && !s->y.empty() ? s->y.back() : std::nan("");
}

QStringList seriesNames(const ResponsePlot *plot)
{
    QStringList names;
    for (const PlotSeriesData &s : plot->series())
        names << s.name;
    return names;
}

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    f.write(text);
    return path;
}
} // namespace

class TestMotionView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }

    void reachesCruiseAndTurnRate()
    {
        ChairDocument doc;
        MotionView view(&doc);
        const wheelchair::ChairSetup &s = doc.setup();
        QVERIFY(std::abs(lastOf(view.linearPlot(), QStringLiteral("V(t)")) - s.speeds.cruiseSpeedMS) < 1e-3);
        QVERIFY(std::abs(lastOf(view.angularPlot(), QStringLiteral("W(t)")) - s.speeds.turnRateRadS) < 1e-3);
        QVERIFY(seriesStarting(view.linearPlot(), QStringLiteral("V reference")));
        auto *metrics = child<QTableWidget>(&view, "motionMetrics");
        QVERIFY2(metrics->item(0, 0)->text().contains(QLocale().toString(s.speeds.cruiseSpeedMS)),
                 qPrintable(metrics->item(0, 0)->text()));
        QVERIFY(metrics->item(2, 0)->text().contains(QLocale().toString(view.linear().metrics.settlingTimeS, 'g', 3)));
        QVERIFY(metrics->item(5, 1)->text().startsWith(QStringLiteral("|V| ")));
        // A left turn: W < 0 (the paper's sign convention).
        child<QComboBox>(&view, "motionTurnCommand")->setCurrentIndex(0);
        QVERIFY(std::abs(lastOf(view.angularPlot(), QStringLiteral("W(t)")) + s.speeds.turnRateRadS) < 1e-3);
        child<QComboBox>(&view, "motionLinearCommand")->setCurrentIndex(1);
        QVERIFY(std::abs(lastOf(view.linearPlot(), QStringLiteral("V(t)")) + s.speeds.reverseSpeedMS) < 1e-3);
        // Wheel speeds on request.
        auto *wheels = child<QCheckBox>(&view, "motionShowWheels");
        auto *wheelPlot = child<ResponsePlot>(&view, "motionLinearWheelPlot");
        QVERIFY(wheelPlot->isHidden());
        wheels->click();
        QVERIFY(!wheelPlot->isHidden());
        QVERIFY(std::abs(lastOf(wheelPlot, QStringLiteral("Left wheel")) + s.speeds.reverseSpeedMS / s.chair.geometry.wheelRadiusM) < 1e-2);
    }

    void followsTheDocument()
    {
        ChairDocument doc;
        MotionView view(&doc);
        QSignalSpy spy(&view, &MotionView::recomputed);
        wheelchair::ChairSetup s = doc.setup();
        s.speeds.cruiseSpeedMS = 0.9;
        doc.setSetup(s);
        QVERIFY(view.recomputePending()); // debounced
        QTRY_VERIFY(std::abs(lastOf(view.linearPlot(), QStringLiteral("V(t)")) - 0.9) < 1e-3);
        QCOMPARE(spy.count(), 1);
        // A loop change (the cheap path of a gains drag) also redraws: a weaker right loop turns the chair.
        wheelchair::MotorLoopSetup loop = s.rightLoop;
        loop.gains.ki *= 0.1;
        const double before = view.linear().crossMotionPeak;
        doc.setLoop(wheelchair::MotorSide::Right, loop);
        QTRY_COMPARE(spy.count(), 2);
        QVERIFY(view.linear().crossMotionPeak > 2.0 * before);
    }

    /// Under the plots: the stopping distance and time after "stop" from the cruise and reverse speeds, the chair
    /// study's braking test of the setup; a harder ramp stops shorter, and the label follows it.
    void showsTheStoppingDistance()
    {
        ChairDocument doc;
        MotionView view(&doc);
        auto *label = child<QLabel>(&view, "motionStoppingDistance");
        QVERIFY(view.braking() && view.braking()->ok());
        const wheelchair::BrakingCheckResult expected =
            wheelchair::brakingCheck(doc.setup(), wheelchair::brakingSpecFor([&] { wheelchair::ChairStudySpec sp; sp.setup = doc.setup(); return sp; }()));
        QCOMPARE(view.braking()->forward.stoppingDistanceM, expected.forward.stoppingDistanceM);
        QCOMPARE(view.braking()->reverse.stoppingDistanceM, expected.reverse.stoppingDistanceM);
        const auto shown = [](double v) { return QLocale().toString(v, 'g', 3); };
        QVERIFY2(label->text().contains(shown(expected.forward.stoppingDistanceM)), qPrintable(label->text()));
        QVERIFY2(label->text().contains(shown(expected.reverse.stoppingDistanceM)), qPrintable(label->text()));
        QVERIFY(label->text().contains(shown(expected.forward.stoppingTimeS)));
        // 0.6 m/s at 0.6 m/s2: 0.3 m of ramp and about 24 mm of loop lag.
        QVERIFY(expected.forward.stoppingDistanceM > 0.3 && expected.forward.stoppingDistanceM < 0.35);
        wheelchair::ChairSetup s = doc.setup();
        s.profiles.activeProfile().decelerationMS2 = 1.2; // the active driving profile's braking ramp
        doc.setSetup(s);
        QTRY_VERIFY(view.braking() && view.braking()->forward.stoppingDistanceM < 0.2);
        QVERIFY(label->text().contains(shown(view.braking()->forward.stoppingDistanceM)));
    }

    void importsAndComparesTheExample()
    {
        ChairDocument doc;
        MotionView view(&doc);
        child<QComboBox>(&view, "motionLinearCommand")->setCurrentIndex(1); // backward: the import picks forward
        const QStringList angularBefore = seriesNames(view.angularPlot());
        QSignalSpy status(&view, &MotionView::statusMessage);
        const auto e = view.importMeasured(ExamplePath);
        QVERIFY2(!e, qPrintable(e.value_or(QString())));
        QVERIFY(view.hasMeasured());
        QCOMPARE(child<QComboBox>(&view, "motionLinearCommand")->currentIndex(), 0);
        const PlotSeriesData *measured = seriesStarting(view.linearPlot(), QStringLiteral("Measured: chair_forward_measured.csv"));
        QVERIFY(measured);
        QCOMPARE(measured->x.size(), std::size_t(201));
        QVERIFY(std::abs(measured->y.back() - 0.6) < 0.02);
        QCOMPARE(seriesNames(view.angularPlot()), angularBefore); // a forward run is not drawn on the turn
        QVERIFY(view.comparison() && view.comparison()->error.isEmpty());
        const double nrmse = view.comparison()->v.nrmsePercent;
        QVERIFY(nrmse > 0.5 && nrmse < 10.0);
        auto *table = child<QTableWidget>(&view, "motionComparisonTable");
        QVERIFY(!table->isHidden());
        QCOMPARE(table->item(0, 1)->text(), QLocale().toString(nrmse, 'g', 3) + QStringLiteral(" %"));
        QVERIFY(table->item(1, 1)->text().contains(QStringLiteral("should stay at 0")));
        QVERIFY(child<QLabel>(&view, "motionComparisonCaption")->text().contains(QStringLiteral("201 samples")));
        QCOMPARE(status.count(), 1);
        QVERIFY(status.first().first().toString().contains(QStringLiteral("NRMSE")));
        // The comparison follows the chair: a slower cruise speed makes it worse.
        wheelchair::ChairSetup s = doc.setup();
        s.speeds.cruiseSpeedMS = 0.5;
        doc.setSetup(s);
        QTRY_VERIFY(!view.recomputePending());
        QVERIFY(view.comparison()->v.nrmsePercent > 2.0 * nrmse);

        auto *clear = child<QPushButton>(&view, "motionClearMeasuredButton");
        QVERIFY(clear->isEnabled());
        clear->click();
        QVERIFY(!view.hasMeasured());
        QVERIFY(!seriesStarting(view.linearPlot(), QStringLiteral("Measured")));
        QVERIFY(table->isHidden());
        QVERIFY(!clear->isEnabled());
    }

    void brokenFilesLeaveThePlots_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("says");
        QTest::newRow("time goes back") << QByteArray("t,v\n0,0\n0.1,0.1\n0.2,0.2\n0.15,0.3\n0.4,0.4\n0.5,0.5\n0.6,0.6\n0.7,0.6\n0.8,0.6\n0.9,0.6\n")
                                        << "The time does not increase at data row 4";
        QTest::newRow("no time") << QByteArray("speed,w\n0,0\n0.1,0.1\n") << "no time column";
        QTest::newRow("not numbers") << QByteArray("t,v\n0,0\n0.1,fast\n") << "not a finite number";
        QTest::newRow("empty") << QByteArray("") << "no data rows";
    }
    void brokenFilesLeaveThePlots()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, says);
        ChairDocument doc;
        MotionView view(&doc);
        QVERIFY(!view.importMeasured(ExamplePath));
        const QStringList linearBefore = seriesNames(view.linearPlot());
        const QStringList angularBefore = seriesNames(view.angularPlot());
        const double nrmse = view.comparison()->v.nrmsePercent;
        QTemporaryDir dir;
        const auto e = view.importMeasured(writeFile(dir, QStringLiteral("broken.csv"), text));
        QVERIFY(e.has_value());
        QVERIFY2(e->contains(says) && e->startsWith(QStringLiteral("broken.csv")), qPrintable(*e));
        QCOMPARE(seriesNames(view.linearPlot()), linearBefore);
        QCOMPARE(seriesNames(view.angularPlot()), angularBefore);
        QVERIFY(view.hasMeasured());
        QCOMPARE(view.comparison()->v.nrmsePercent, nrmse);
    }

    void exportsBothResponses()
    {
        ChairDocument doc;
        MotionView view(&doc);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("motion.csv"));
        QVERIFY(!view.exportCsv(path));
        const io::CsvReadResult back = io::readCsvFile(path);
        QVERIFY2(back.table, qPrintable(back.error));
        QCOMPARE(back.table->header.first(), QStringLiteral("t"));
        QCOMPARE(back.table->rowCount(), view.linear().t.size());
        QCOMPARE(back.table->columns[2].back(), view.linear().vMS.back());
    }

    void isTheMotionTabOfTheWheelchair()
    {
        WheelchairTab tab;
        auto *views = child<QTabWidget>(&tab, "wheelchairViews");
        auto *view = child<MotionView>(&tab, "motionView");
        const int index = views->indexOf(view);
        QVERIFY(index >= 0);
        QCOMPARE(views->tabText(index), QStringLiteral("Motion"));
        QSignalSpy status(&tab, &WheelchairTab::statusMessage);
        QVERIFY(!view->importMeasured(ExamplePath));
        QCOMPARE(status.count(), 1);
    }

    /// REHAB_GRAB_DIR keeps PNGs of the tab at 1600x1000, with and without the overlay, for a person to look at.
    void rendersInBothLanguages_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }
    void rendersInBothLanguages()
    {
        QFETCH(QString, language);
        QVERIFY(installTranslations(language));
        if (language == QLatin1String("pt_BR"))
            QLocale::setDefault(QLocale(QLocale::Portuguese, QLocale::Brazil));
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        {
            WheelchairTab tab;
            tab.resize(1600, 1000);
            auto *views = child<QTabWidget>(&tab, "wheelchairViews");
            auto *view = child<MotionView>(&tab, "motionView");
            views->setCurrentWidget(view);
            if (language == QLatin1String("pt_BR"))
                QCOMPARE(views->tabText(views->indexOf(view)), QStringLiteral("Movimento"));
            tab.show();
            QVERIFY(QTest::qWaitForWindowExposed(&tab) || QGuiApplication::platformName() == QStringLiteral("offscreen"));
            for (const char *state : {"plain", "measured", "wheels"}) {
                if (QByteArray(state) == "measured")
                    QVERIFY(!view->importMeasured(ExamplePath));
                if (QByteArray(state) == "wheels")
                    child<QCheckBox>(view, "motionShowWheels")->click();
                QTest::qWait(30);
                const QImage img = tab.grab().toImage();
                QSet<QRgb> colours;
                for (int y = 0; y < img.height(); y += 7)
                    for (int x = 0; x < img.width(); x += 7)
                        colours.insert(img.pixel(x, y));
                QVERIFY(colours.size() > 20);
                if (!dir.isEmpty())
                    img.save(QStringLiteral("%1/motion_%2_%3.png").arg(dir, QLatin1String(state), language));
            }
            if (language == QLatin1String("pt_BR"))
                QVERIFY(child<QTableWidget>(view, "motionComparisonTable")->item(0, 1)->text().contains(QLatin1Char(',')));
        }
        QLocale::setDefault(QLocale::c());
        QVERIFY(installTranslations(QStringLiteral("en")));
    }
};

QTEST_MAIN(TestMotionView)
#include "tst_motion_view.moc"
