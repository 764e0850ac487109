// SPDX-License-Identifier: GPL-3.0-or-later
// The Stimulation view of the EENM-PID tab: the law within the envelope simulated, a limit exceeded refused in words.
#include "widget_test_util.h"

#include "core/io/patient_file.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/stimulation_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"

#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using rehab::widgets::EenmTab;
using rehab::widgets::StimulationView;

namespace {
const widgets::PlotSeriesData *series(const widgets::ResponsePlot &p, const QString &prefix)
{
    for (const widgets::PlotSeriesData &s : p.series())
        if (s.name.startsWith(prefix))
            return &s;
    return nullptr;
}

StimulationView *shownView(EenmTab &tab)
{
    auto *views = tab.findChild<QTabWidget *>(QStringLiteral("eenmViews"));
    auto *stimulator = tab.findChild<QTabWidget *>(QStringLiteral("stimulatorViews"));
    StimulationView *view = tab.stimulationView();
    if (!views || !stimulator || !view || stimulator->tabText(stimulator->indexOf(view)) != QStringLiteral("Stimulation") ||
        views->tabText(views->indexOf(stimulator)) != QStringLiteral("Stimulator"))
        return nullptr;
    views->setCurrentWidget(stimulator);
    stimulator->setCurrentWidget(view);
    return view;
}
} // namespace

class TestStimulationView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }

    void withinTheEnvelopeItSimulates()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        QTRY_VERIFY(view->currentRun().linearized.has_value());
        const widgets::StimulationRun &run = view->currentRun();
        QVERIFY(run.law.within());
        QVERIFY(run.linearized->metrics.settled);
        QVERIFY(run.direct->firstForceS > 0.1); // the deadband without linearization
        auto *verdict = view->findChild<QLabel *>(QStringLiteral("stimVerdictLabel"));
        QVERIFY(verdict->text().contains(QStringLiteral("Within the safety envelope")));
        const widgets::PlotSeriesData *force = series(*view->forcePlot(), QStringLiteral("Force, linearized"));
        QVERIFY(force && force->x.size() == 10001);
        QVERIFY(series(*view->forcePlot(), QStringLiteral("Force, without linearization")));
        const widgets::PlotSeriesData *pulses = series(*view->pulsePlot(), QStringLiteral("Pulses"));
        QVERIFY(pulses && pulses->x.size() == 401); // 40 Hz over 10 s, not the 1 kHz of the loop
        QVERIFY(series(*view->recruitmentPlot(), QStringLiteral("Recruitment curve")));
        auto *table = view->findChild<QTableWidget *>(QStringLiteral("stimMarginsTable"));
        QCOMPARE(table->rowCount(), 6);
        // without linearization the force plot shows the direct loop first
        view->findChild<QCheckBox *>(QStringLiteral("stimLinearizeCheck"))->setChecked(false);
        QCOMPARE(view->forcePlot()->series().front().name, QStringLiteral("Force, without linearization"));
    }

    void limitExceededIsRefusedInWords()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        auto *charge = view->findChild<widgets::CheckedSpinBox *>(QStringLiteral("stimMaxChargeSpin"));
        QVERIFY(charge);
        test::typeInto(charge, QStringLiteral("15"));
        QTRY_VERIFY(!view->currentRun().law.within());
        auto *verdict = view->findChild<QLabel *>(QStringLiteral("stimVerdictLabel"));
        QVERIFY2(verdict->text().contains(QStringLiteral("Refused")), qPrintable(verdict->text()));
        QVERIFY2(verdict->text().contains(QStringLiteral("charge per phase 20 uC exceeds its limit of 15 uC by 5 uC")),
                 qPrintable(verdict->text()));
        QVERIFY(!view->currentRun().linearized); // no pulse simulated, nothing clamped
        QVERIFY(view->forcePlot()->series().empty());
        auto *table = view->findChild<QTableWidget *>(QStringLiteral("stimMarginsTable"));
        QCOMPARE(table->item(3, 0)->text(), QStringLiteral("charge per phase"));
        QCOMPARE(table->item(3, 0)->foreground().color(), QColor(0xc0, 0x20, 0x20));
    }

    /// The limits and who set them go into the patient file and come back.
    void limitsKeptInThePatientFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ana.json"));
        {
            EenmTab tab;
            tab.show();
            StimulationView *view = shownView(tab);
            QVERIFY(view);
            QVERIFY(!tab.studySpec().stimulation); // untouched: nothing written
            test::typeInto(view->findChild<widgets::CheckedSpinBox *>(QStringLiteral("stimMaxCurrentSpin")), QStringLiteral("60"));
            auto *setBy = view->findChild<QLineEdit *>(QStringLiteral("stimSetByEdit"));
            setBy->setFocus();
            QTest::keyClicks(setBy, QStringLiteral("Dr. Silva"));
            const eenm::StudySpec s = tab.studySpec();
            QVERIFY(s.stimulation);
            QCOMPARE(s.stimulation->envelope.maxCurrentMa, 60.0);
            QCOMPARE(s.stimulation->envelope.setBy, QStringLiteral("Dr. Silva"));
            QVERIFY(!io::writePatientFile(path, s));
        }
        const io::PatientFileResult file = io::readPatientFile(path);
        QVERIFY2(file.patient, qPrintable(file.error));
        EenmTab tab;
        tab.setStudySpec(file.session);
        StimulationView *view = shownView(tab);
        QCOMPARE(view->settings().envelope.maxCurrentMa, 60.0);
        QCOMPARE(view->settings().envelope.setBy, QStringLiteral("Dr. Silva"));
    }
};

QTEST_MAIN(TestStimulationView)
#include "tst_stimulation_view.moc"
