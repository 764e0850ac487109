// SPDX-License-Identifier: GPL-3.0-or-later
// The Stimulation view of the EENM-PID tab: the law within the envelope simulated, a limit exceeded refused in words.
#include "widget_test_util.h"

#include "core/io/patient_file.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/stimulation_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"

#include <QCheckBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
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

    /// A law that cannot be checked (here an invalid stimulator from the settings) is never "within" in the report.
    void reportNeverWithinUnchecked()
    {
        QTemporaryDir dir;
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        eenm::StimulationSettings bad;
        // an input range of no width: no field holds it (a fixed value outside the stimulator's range is flagged in
        // its field instead, see fixedFieldsFollowTheStimulatorAndTheEnvelope)
        bad.stimulator.inputMaxV = bad.stimulator.inputMinV;
        view->setSettings(bad);
        QVERIFY(view->isAcceptable());
        QVERIFY(!view->currentRun().law.checked);
        QVERIFY(!view->currentRun().law.within());
        QVERIFY(view->currentRun().error.contains(QStringLiteral("input range")));
        const QString pdf = dir.filePath(QStringLiteral("r.pdf"));
        const auto e = tab.exportReport(pdf);
        QVERIFY2(!e, e ? qPrintable(*e) : "");
        const QString text = test::pdfText(pdf).simplified();
        QVERIFY2(text.contains(QStringLiteral("NOT CHECKED")), qPrintable(text.right(3000)));
        QVERIFY(text.contains(QStringLiteral("input range")));
        QVERIFY(!text.contains(QStringLiteral("within every limit")));
    }

    /// A recruitment curve that cannot be used still has the law checked: the margins, and why nothing was simulated.
    void lawCheckedWithoutACurve()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        test::typeInto(view->findChild<widgets::CheckedSpinBox *>(QStringLiteral("stimThresholdSpin")), QStringLiteral("20"));
        QTRY_VERIFY(!view->currentRun().error.isEmpty());
        QVERIFY(view->currentRun().law.checked);
        QCOMPARE(int(view->currentRun().law.margins.size()), 6);
        QVERIFY(!view->currentRun().linearized);
        QCOMPARE(view->findChild<QTableWidget *>(QStringLiteral("stimMarginsTable"))->rowCount(), 6);
    }

    /// Open and save keep every stimulation setting of the file exactly, the ones the view has no field for too.
    void openSaveKeepsTheFileExactly()
    {
        QTemporaryDir dir;
        const QString in = dir.filePath(QStringLiteral("in.json")), out = dir.filePath(QStringLiteral("out.json"));
        eenm::StudySpec spec;
        spec.patient = *eenm::presetPatient(QStringLiteral("avg"));
        eenm::StimulationSettings st;
        st.stimulator.inputMinV = 0.01;
        st.stimulator.inputMaxV = 0.09;
        st.stimulator.pulseWidthMinUs = 30.0;
        st.stimulator.pulseWidthMaxUs = 450.0;
        st.stimulator.currentMinMa = 2.0;
        st.stimulator.currentMaxMa = 100.0;
        st.stimulator.frequencyMinHz = 15.0;
        st.stimulator.frequencyMaxHz = 80.0;
        st.stimulator.biphasic = false;
        st.stimulator.interphaseGapUs = 50.0;
        st.recruitment.thresholdUc = 3.99;
        st.recruitment.saturationUc = 15.5;
        st.envelope.maxChargePerPhaseUc = 6.55; // the largest pulse is refused: kept all the same
        st.envelope.loadOhm = 1000.0;
        st.envelope.maxCurrentStepMa = 5.0;
        st.envelope.maxFrequencyStepHz = 3.0;
        st.envelope.maxPulseWidthStepUs = 12.5;
        st.envelope.setBy = QStringLiteral("Dra. Ana Prado");
        spec.stimulation = st;
        QVERIFY(!io::writePatientFile(in, spec));
        EenmTab tab;
        tab.show();
        QVERIFY(shownView(tab));
        const auto opened = tab.openPatient(in);
        QVERIFY2(!opened, opened ? qPrintable(*opened) : "");
        QVERIFY(!tab.isModified());
        const auto saved = tab.savePatient(out);
        QVERIFY2(!saved, saved ? qPrintable(*saved) : "");
        const auto stimulationOf = [](const QString &path) {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("stimulation")).toObject()
                                               : QJsonObject();
        };
        QVERIFY(!stimulationOf(in).isEmpty());
        QCOMPARE(stimulationOf(out), stimulationOf(in));
    }

    void fileValueTheFieldCannotHoldIsFlagged_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("entry");
        QTest::newRow("current below the field's range") << 0 << "stimCurrentSpin" << "0.5";
        QTest::newRow("pulse width finer than the field") << 1 << "stimPulseWidthSpin" << "99.8";
        QTest::newRow("charge finer than the field") << 2 << "stimMaxChargeSpin" << "6.555";
    }

    /// Kept and flagged, never clamped or rounded; the value stays the file's, and it blocks the save.
    void fileValueTheFieldCannotHoldIsFlagged()
    {
        QFETCH(int, which);
        QFETCH(QString, field);
        QFETCH(QString, entry);
        eenm::StimulationSettings st;
        double expected = 0.0;
        switch (which) {
        case 0: st.stimulator.currentMa = expected = 0.5; break; // below the stimulator's 1 mA
        case 1: st.stimulator.pulseWidthUs = expected = 99.8; break;
        default: st.envelope.maxChargePerPhaseUc = expected = 6.555; break;
        }
        EenmTab tab;
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        eenm::StudySpec spec = tab.studySpec();
        spec.stimulation = st;
        tab.setStudySpec(spec);
        auto *box = view->findChild<widgets::CheckedSpinBox *>(field);
        QVERIFY(box);
        QCOMPARE(box->entry(), entry);
        QVERIFY(!box->isAcceptable());
        QVERIFY(!view->isAcceptable());
        const eenm::StimulationSettings got = view->settings();
        QCOMPARE(which == 0 ? got.stimulator.currentMa : which == 1 ? got.stimulator.pulseWidthUs : got.envelope.maxChargePerPhaseUc,
                 expected);
        QTemporaryDir dir;
        const auto saved = tab.savePatient(dir.filePath(QStringLiteral("p.json")));
        QVERIFY(saved && saved->contains(box->fieldName()));
    }

    void fixedFieldsFollowTheStimulatorAndTheEnvelope_data()
    {
        QTest::addColumn<int>("setup");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed"); // empty: the file's value
        QTest::addColumn<QString>("named");
        QTest::newRow("pulse width above the envelope, from the file")
            << 0 << "stimPulseWidthSpin" << "" << "is above the safety envelope's largest pulse width, 250 µs";
        QTest::newRow("current above the envelope, typed")
            << 1 << "stimCurrentSpin" << "70" << "is above the safety envelope's largest current, 60 mA";
        QTest::newRow("frequency below the stimulator's, typed")
            << 2 << "stimFrequencySpin" << "15" << "is below the stimulator's lowest frequency, 20 Hz";
        QTest::newRow("modulated pulse width above the stimulator's, from the file")
            << 3 << "stimPulseWidthSpin" << "" << "is above the stimulator's longest pulse width, 400 µs";
    }

    /// The fixed pulse width, current and frequency accept what the stimulator makes and the envelope allows; a value
    /// outside is kept, flagged in red naming the limit, and blocks the run; a limit moved to admit it accepts it.
    void fixedFieldsFollowTheStimulatorAndTheEnvelope()
    {
        QFETCH(int, setup);
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, named);
        eenm::StimulationSettings st;
        double kept = 0.0;
        QString limitField, admitting;
        switch (setup) {
        case 0:
            st.stimulator.modulation = eenm::Modulation::Amplitude;
            st.envelope.maxPulseWidthUs = 250.0;
            kept = st.stimulator.pulseWidthUs = 300.0;
            limitField = QStringLiteral("stimMaxPulseWidthSpin");
            admitting = QStringLiteral("350");
            break;
        case 1:
            st.envelope.maxCurrentMa = 60.0;
            kept = 70.0;
            limitField = QStringLiteral("stimMaxCurrentSpin");
            admitting = QStringLiteral("80");
            break;
        case 2: st.stimulator.frequencyMinHz = 20.0; kept = 15.0; break;
        default:
            st.stimulator.pulseWidthMaxUs = 400.0;
            kept = st.stimulator.pulseWidthUs = 450.0;
            break;
        }
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        eenm::StudySpec spec = tab.studySpec();
        spec.stimulation = st;
        tab.setStudySpec(spec);
        auto *box = view->findChild<widgets::CheckedSpinBox *>(field);
        QVERIFY(box);
        QVERIFY(view->isAcceptable() == !typed.isEmpty());
        if (!typed.isEmpty())
            test::typeInto(box, typed);
        QVERIFY(!box->isAcceptable());
        QCOMPARE(box->property("invalid").toBool(), true); // red
        QVERIFY2(box->problem() && box->problem()->contains(named), qPrintable(box->problem().value_or(QString())));
        QVERIFY2(box->problem()->startsWith(field == QLatin1String("stimPulseWidthSpin") ? QStringLiteral("Pulse width: ")
                                            : field == QLatin1String("stimCurrentSpin") ? QStringLiteral("Current: ")
                                                                                        : QStringLiteral("Frequency: ")),
                 qPrintable(*box->problem())); // the field's label, not its object name
        QCOMPARE(box->entry(), QLocale().toString(kept)); // as it was: never clamped
        QVERIFY(!view->isAcceptable());
        QVERIFY(!view->currentRun().linearized);
        auto *verdict = view->findChild<QLabel *>(QStringLiteral("stimVerdictLabel"));
        QVERIFY2(verdict->text().contains(named.toHtmlEscaped()), qPrintable(verdict->text()));
        if (const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR"); !dir.isEmpty()) // for a person to look at
            QVERIFY(tab.grab().save(QStringLiteral("%1/stimulation_flagged_%2.png").arg(dir).arg(setup)));
        if (typed.isEmpty()) { // the file's value stays the file's
            const eenm::StimulationSettings got = view->settings();
            QCOMPARE(field == QLatin1String("stimPulseWidthSpin") ? got.stimulator.pulseWidthUs : got.stimulator.currentMa, kept);
        }
        if (limitField.isEmpty())
            return;
        // the clinician widens the envelope: the same value is accepted, and runs
        test::typeInto(view->findChild<widgets::CheckedSpinBox *>(limitField), admitting);
        QTRY_VERIFY(box->isAcceptable());
        QCOMPARE(box->value(), kept);
        QVERIFY(view->isAcceptable());
        QTRY_VERIFY(view->currentRun().law.within());
        QVERIFY(view->currentRun().linearized.has_value());
        // ... and the run is of the value shown, not of the field's last value before it was flagged
        const QString key = field == QLatin1String("stimPulseWidthSpin") ? QStringLiteral("pulseWidth") : QStringLiteral("current");
        bool found = false;
        for (const eenm::LimitMargin &m : view->currentRun().law.margins)
            if (m.key == key) {
                QCOMPARE(m.value, kept);
                found = true;
            }
        QVERIFY(found);
    }

    void nextPatientStartsFromTheDefaults_data()
    {
        QTest::addColumn<bool>("newPatient");
        QTest::newRow("new patient") << true;
        QTest::newRow("a file without stimulation settings") << false;
    }

    /// Patient A's limits and who set them never reach patient B.
    void nextPatientStartsFromTheDefaults()
    {
        QFETCH(bool, newPatient);
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.json")), b = dir.filePath(QStringLiteral("b.json"));
        eenm::StudySpec spec;
        spec.patient = *eenm::presetPatient(QStringLiteral("avg"));
        QVERIFY(!io::writePatientFile(b, spec)); // no stimulation section
        eenm::StimulationSettings st;
        st.envelope.maxCurrentMa = 60.0;
        st.envelope.setBy = QStringLiteral("Dr. Silva");
        spec.stimulation = st;
        QVERIFY(!io::writePatientFile(a, spec));
        EenmTab tab;
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        QVERIFY(!tab.openPatient(a));
        QCOMPARE(view->settings().envelope.setBy, QStringLiteral("Dr. Silva"));
        if (newPatient)
            tab.newPatient();
        else
            QVERIFY(!tab.openPatient(b));
        QVERIFY(!view->hasSettings());
        QVERIFY(!tab.studySpec().stimulation);
        QCOMPARE(view->settings().envelope.maxCurrentMa, eenm::SafetyEnvelope{}.maxCurrentMa);
        QVERIFY(view->settings().envelope.setBy.isEmpty());
        QCOMPARE(view->findChild<widgets::CheckedSpinBox *>(QStringLiteral("stimMaxCurrentSpin"))->value(), 130.0);
        QVERIFY(view->findChild<QLineEdit *>(QStringLiteral("stimSetByEdit"))->text().isEmpty());
    }

    void invalidEntryBlocksAndModifies_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("name");
        QTest::newRow("charge above its range") << "stimMaxChargeSpin" << "5000" << "Largest charge per phase";
        QTest::newRow("energy above IEC's 300 mJ") << "stimMaxEnergySpin" << "1000" << "Largest energy per pulse";
        QTest::newRow("current, too many decimals") << "stimCurrentSpin" << "40.55" << "Current";
    }

    /// A red field is never used as its last valid number: the verdict, the save and the report name it.
    void invalidEntryBlocksAndModifies()
    {
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, name);
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        QVERIFY(!tab.isModified());
        test::typeInto(view->findChild<widgets::CheckedSpinBox *>(field), typed);
        QVERIFY(tab.isModified());
        QVERIFY(!view->isAcceptable());
        QVERIFY(!view->problems().isEmpty() && view->problems().front().contains(name));
        QVERIFY(!view->currentRun().law.within());
        QVERIFY(!view->currentRun().linearized);
        auto *verdict = view->findChild<QLabel *>(QStringLiteral("stimVerdictLabel"));
        QVERIFY2(verdict->text().contains(name) && !verdict->text().contains(QStringLiteral("Within")), qPrintable(verdict->text()));
        QTemporaryDir dir;
        const auto saved = tab.savePatient(dir.filePath(QStringLiteral("p.json")));
        QVERIFY(saved && saved->contains(name));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("p.json"))));
        const auto report = tab.exportReport(dir.filePath(QStringLiteral("r.pdf")));
        QVERIFY(report && report->contains(name));
    }

    /// The patient's curve is kept as identified, in charge per phase: the stimulator's current does not rescale it.
    void currentDoesNotRescaleTheCurve()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        StimulationView *view = shownView(tab);
        QVERIFY(view);
        const eenm::RecruitmentCurve before = view->settings().recruitment;
        test::typeInto(view->findChild<widgets::CheckedSpinBox *>(QStringLiteral("stimCurrentSpin")), QStringLiteral("20"));
        QTRY_COMPARE(view->settings().stimulator.currentMa, 20.0);
        QCOMPARE(view->settings().recruitment.thresholdUc, before.thresholdUc);
        QCOMPARE(view->settings().recruitment.saturationUc, before.saturationUc);
        QCOMPARE(tab.studySpec().stimulation->recruitment.thresholdUc, before.thresholdUc);
        // shown in the pulse widths the clinician reads at this current: 4 uC at 20 mA is 200 us
        auto *hint = view->findChild<QLabel *>(QStringLiteral("stimCurveHintLabel"));
        QVERIFY2(hint && hint->text().contains(QStringLiteral("200 µs")), hint ? qPrintable(hint->text()) : "");
    }
};

QTEST_MAIN(TestStimulationView)
#include "tst_stimulation_view.moc"
