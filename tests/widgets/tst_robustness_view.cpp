// SPDX-License-Identifier: GPL-3.0-or-later
// The Robustness and Fatigue views, the output limit, identification from a recording and the report's sections.
#include "widget_test_util.h"

#include "core/eenm/patient_identification.h"
#include "core/eenm/robustness.h"
#include "core/io/csv.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/identify_dialog.h"
#include "widgets/eenm/output_limit_editor.h"
#include "widgets/eenm/robustness_view.h"
#include "widgets/main_window.h"
#include "widgets/plot/response_plot.h"
#include "widgets/translations.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>

using namespace rehab;
using rehab::test::child;
using rehab::test::seriesStarting;
using rehab::test::pdfText;
using namespace rehab::widgets;

namespace {

/// A recorded stimulation step of a known patient with 1 % noise (time, stimulus, force).
QString writeRecording(const QString &dir, const eenm::Patient &p)
{
    const double dt = 0.005;
    std::vector<double> t, u;
    for (int k = 0; k < 800; ++k) {
        t.push_back(k * dt);
        u.push_back(k < 20 ? 0.0 : 1.0);
    }
    std::vector<double> f = eenm::simulatePatientResponse(p, u, dt);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.01 * p.beta);
    for (double &v : f)
        v += noise(rng);
    const QString path = dir + QStringLiteral("/recording.csv");
    if (auto e = io::writeCsvFile(path, {QStringLiteral("time"), QStringLiteral("stimulus"), QStringLiteral("force")},
                                  {&t, &u, &f}))
        qFatal("cannot write %s", qPrintable(*e));
    return path;
}

/// Makes `view` the shown page of the tab's views (the tab shown first): a live view computes only when shown.
void showView(EenmTab &tab, QWidget *view)
{
    tab.resize(1280, 800);
    tab.show();
    for (QWidget *w = view->parentWidget(); w; w = w->parentWidget())
        if (auto *tabs = qobject_cast<QTabWidget *>(w)) {
            tabs->setCurrentWidget(view);
            break;
        }
    if (!view->isVisible())
        qFatal("the view is not shown");
}

/// The median of a few measured times.
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}
} // namespace

class TestRobustnessView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }

    void outputLimitFeedsTheSimulation()
    {
        EenmTab tab;
        auto *limitOn = child<QCheckBox>(&tab, "outputLimitCheck");
        auto *limit = child<QDoubleSpinBox>(&tab, "outputLimitSpin");
        auto *mode = child<QComboBox>(&tab, "antiWindupCombo");
        QVERIFY(!tab.studySpec().simulation.outputLimitV.has_value());
        QVERIFY(!limit->isEnabled());
        limitOn->setChecked(true);
        QVERIFY(limit->isEnabled());
        limit->setValue(0.05);
        mode->setCurrentIndex(OutputLimitEditor::BackCalculation);
        eenm::SimulationOptions o = tab.studySpec().simulation;
        QVERIFY(o.outputLimitV.has_value());
        QCOMPARE(*o.outputLimitV, 0.05);
        QCOMPARE(o.antiWindup, control::AntiWindup::BackCalculation);
        QVERIFY(!o.limitOutsideController);
        mode->setCurrentIndex(OutputLimitEditor::ConditionalIntegration);
        QCOMPARE(tab.studySpec().simulation.antiWindup, control::AntiWindup::ConditionalIntegration);

        // the firmware preset: no anti-windup, the limit after the D/A, said in words; the clinician's limit stays
        auto *preset = child<QComboBox>(&tab, "simPresetCombo");
        preset->setCurrentIndex(1);
        emit preset->activated(1);
        o = tab.studySpec().simulation;
        QCOMPARE(mode->currentIndex(), int(OutputLimitEditor::LimitAfterDac));
        QVERIFY(o.limitOutsideController);
        QCOMPARE(o.antiWindup, control::AntiWindup::None);
        QVERIFY(o.outputLimitV.has_value());
        auto *note = child<QLabel>(&tab, "antiWindupNote");
        QVERIFY(note->text().contains(QStringLiteral("no anti-windup")));
        // and the study sees the same options
        tab.designNow();
        QVERIFY(tab.result().ok());
    }

    void robustnessRunMatchesTheCore()
    {
        EenmTab tab;
        auto *view = tab.robustnessView();
        child<QDoubleSpinBox>(view, "robustnessBetaSpin")->setValue(30.0);
        child<QDoubleSpinBox>(view, "robustnessXiSpin")->setValue(15.0);
        child<QDoubleSpinBox>(view, "robustnessWnSpin")->setValue(25.0);
        child<QComboBox>(view, "robustnessSamplingCombo")->setCurrentIndex(0);
        child<QDoubleSpinBox>(view, "robustnessSamplesSpin")->setValue(120);
        child<QDoubleSpinBox>(view, "robustnessSeedSpin")->setValue(42);
        QSignalSpy done(view, &RobustnessView::finished);
        QTest::mouseClick(child<QPushButton>(view, "robustnessRunButton"), Qt::LeftButton);
        QVERIFY(done.wait(30000) || done.count() == 1);
        QVERIFY(!view->isRunning());
        const RobustnessRun *run = view->currentRun();
        QVERIFY(run);

        eenm::RobustnessSpec spec = eenm::robustnessAroundNominal(tab.studySpec(), 30.0, 15.0, 25.0);
        spec.samples = 120;
        spec.seed = 42;
        const eenm::RobustnessResult direct = eenm::runRobustness(spec);
        QVERIFY(direct.ok());
        const eenm::RobustnessResult &shown = run->result;
        QCOMPARE(shown.members.size(), std::size_t(120));
        QCOMPARE(shown.shareMeetingSpec, direct.shareMeetingSpec);
        QCOMPARE(shown.unstable, direct.unstable);
        QCOMPARE(shown.settlingTimeS.median, direct.settlingTimeS.median);
        QCOMPARE(shown.overshootPct.max, direct.overshootPct.max);

        const QString summary = child<QLabel>(view, "robustnessSummary")->text();
        QVERIFY2(summary.contains(QString::number(direct.shareMeetingSpec * 100.0, 'f', 1) + QStringLiteral(" %")),
                 qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("120 patients")));
        QVERIFY(summary.contains(QStringLiteral("seed 42")));
        const QString verdict = child<QTextBrowser>(view, "robustnessVerdict")->toPlainText();
        QVERIFY(!direct.verdict.empty());
        QVERIFY(verdict.contains(direct.verdict.back().message.left(30)));

        // the plotted envelope is the core's envelope
        const PlotSeriesData *high = nullptr, *low = nullptr;
        for (const PlotSeriesData &s : view->envelopePlot()->series()) {
            if (s.name == QStringLiteral("Envelope of 120 patients (min .. max)"))
                high = &s;
            if (s.name == QStringLiteral("Envelope of 120 patients (min .. max) (low)"))
                low = &s;
        }
        QVERIFY(high && low);
        QVERIFY(!direct.envelope.t.empty());
        QVERIFY(high->y == direct.envelope.yMax);
        QVERIFY(high->x == direct.envelope.t);
        QVERIFY(low->y == direct.envelope.yMin);
        // individual responses lie inside the band
        QVERIFY(run->examples.size() >= 3);
        const OverlayTrace &nominal = run->examples.front();
        QCOMPARE(nominal.y.size(), direct.envelope.yMax.size());
        for (std::size_t k = 0; k < nominal.y.size(); k += 50) {
            QVERIFY(nominal.y[k] <= direct.envelope.yMax[k] + 1e-9);
            QVERIFY(nominal.y[k] >= direct.envelope.yMin[k] - 1e-9);
        }
        // the scatter has one point per patient, settled or not
        std::size_t points = 0;
        for (const PlotSeriesData &s : view->scatterPlot()->series())
            if (s.name.startsWith(QStringLiteral("Meets")) || s.name.startsWith(QStringLiteral("Does not")) ||
                s.name.startsWith(QStringLiteral("Not settled")))
                points += s.x.size();
        QCOMPARE(points, direct.members.size());

        // a change of the patient makes the run out of date
        tab.setStudySpec([&] {
            eenm::StudySpec s = tab.studySpec();
            s.patient.beta *= 1.5;
            return s;
        }());
        QVERIFY(!view->currentRun());
        QVERIFY(view->lastRun());
    }

    void scatterDrawsEveryPatient_data()
    {
        QTest::addColumn<int>("patients");
        QTest::addColumn<double>("spreadPct");
        QTest::newRow("200 patients, ±20 %") << 200 << 20.0;
        QTest::newRow("60 patients, ±50 %") << 60 << 50.0;
    }

    void scatterDrawsEveryPatient()
    {
        QFETCH(int, patients);
        QFETCH(double, spreadPct);
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        auto *view = tab.robustnessView();
        // before a run: no axes that mean nothing and no empty legend, and a hint that reads as a sentence
        for (const char *name : {"robustnessEnvelopePlot", "robustnessScatterPlot"}) {
            QVERIFY2(!child<ResponsePlot>(view, name)->axesVisible(), name);
            QVERIFY2(!child<ResponsePlot>(view, name)->legendVisible(), name);
        }
        for (const char *name : {"fatigueForcePlot", "fatigueStimulusPlot", "fatigueBetaPlot"}) {
            QVERIFY2(!child<ResponsePlot>(tab.fatigueView(), name)->axesVisible(), name);
            QVERIFY2(!child<ResponsePlot>(tab.fatigueView(), name)->legendVisible(), name);
        }
        child<QTabWidget>(&tab, "eenmViews")->setCurrentIndex(1);
        QTest::qWait(50);
        auto *status = child<QLabel>(view, "robustnessStatus");
        QVERIFY2(status->width() >= status->fontMetrics().horizontalAdvance(status->text()),
                 qPrintable(QStringLiteral("hint %1 px wide").arg(status->width())));
        child<QTabWidget>(&tab, "eenmViews")->setCurrentIndex(2);
        QTest::qWait(50);
        auto *fstatus = child<QLabel>(tab.fatigueView(), "fatigueStatus");
        QVERIFY2(fstatus->width() >= fstatus->fontMetrics().horizontalAdvance(fstatus->text()),
                 qPrintable(QStringLiteral("hint %1 px wide").arg(fstatus->width())));

        view->setRanges(spreadPct, spreadPct, spreadPct);
        view->setMonteCarlo(patients, 7);
        QSignalSpy done(view, &RobustnessView::finished);
        view->run();
        QVERIFY(done.wait(30000) || done.count() == 1);
        const RobustnessRun *run = view->currentRun();
        QVERIFY(run);
        QCOMPARE(int(run->result.members.size()), patients);
        child<QTabWidget>(&tab, "eenmViews")->setCurrentIndex(1);
        QTest::qWait(50);
        const ResponsePlot &scatter = *view->scatterPlot();
        QVERIFY(scatter.axesVisible());
        // every patient is a dot that the plot really draws in its view, not hidden under the legend
        int drawn = 0;
        double leftmost = std::numeric_limits<double>::infinity();
        for (const PlotSeriesData &s : scatter.series()) {
            if (!(s.name.startsWith(QStringLiteral("Meets")) || s.name.startsWith(QStringLiteral("Does not")) ||
                  s.name.startsWith(QStringLiteral("Not settled"))))
                continue;
            const int n = scatter.drawnPointCount(s.name);
            QCOMPARE(n, int(s.x.size()));
            drawn += n;
            for (double x : s.x)
                leftmost = std::min(leftmost, x);
        }
        QCOMPARE(drawn, patients);
        // the fastest patient marked is the leftmost dot and the summary's minimum
        QVERIFY(!scatter.markers().empty());
        QVERIFY(scatter.markers().front().label.startsWith(QStringLiteral("Fastest")));
        QCOMPARE(scatter.markers().front().x, leftmost);
        QCOMPARE(run->result.settlingTimeS.min, leftmost);
        // the requested settling time and the accepted limit are both drawn and explained
        const double te = tab.studySpec().design.settlingTimeS;
        const PlotSeriesData *requested = seriesStarting(scatter, QStringLiteral("Requested settling time te = "));
        const PlotSeriesData *accepted = seriesStarting(scatter, QStringLiteral("Accepted up to "));
        QVERIFY(requested && accepted);
        QCOMPARE(requested->x.front(), te);
        QCOMPARE(accepted->x.front(), te * 1.1);
        QVERIFY2(accepted->name.contains(QStringLiteral("te + 10 % tolerance")), qPrintable(accepted->name));
    }

    void gridAndDangerFirst()
    {
        EenmTab tab;
        auto *view = tab.robustnessView();
        view->setRanges(60.0, 60.0, 60.0);
        view->setGrid(3);
        QSignalSpy done(view, &RobustnessView::finished);
        QTest::mouseClick(child<QPushButton>(view, "robustnessRunButton"), Qt::LeftButton);
        QVERIFY(done.wait(30000) || done.count() == 1);
        QVERIFY(view->currentRun());
        QCOMPARE(view->currentRun()->result.members.size(), std::size_t(27));
        // DANGER lines come first and in red
        std::vector<eenm::Diagnostic> v = {{QStringLiteral("family-share"), QStringLiteral("share")},
                                           {QStringLiteral("family-unstable"), QStringLiteral("DANGER: unstable")}};
        const auto ordered = orderedVerdict(v);
        QCOMPARE(ordered.front().code, QStringLiteral("family-unstable"));
        const QString html = verdictHtml(v);
        QVERIFY(html.indexOf(QStringLiteral("DANGER")) < html.indexOf(QStringLiteral("share")));
        QVERIFY(html.contains(QStringLiteral("#c02020")));
    }

    void fatigueRunMatchesTheCore()
    {
        EenmTab tab;
        auto *view = tab.fatigueView();
        child<QComboBox>(view, "fatigueProfileCombo")->setCurrentIndex(1); // linear
        child<QDoubleSpinBox>(view, "fatigueFinalSpin")->setValue(50.0);
        child<QDoubleSpinBox>(view, "fatigueTimeSpin")->setValue(20.0);
        child<QDoubleSpinBox>(view, "fatigueDurationSpin")->setValue(30.0);
        child<QLineEdit>(view, "fatigueStepsEdit")->setText(QStringLiteral("15:0.8"));
        QSignalSpy done(view, &FatigueView::finished);
        QTest::mouseClick(child<QPushButton>(view, "fatigueRunButton"), Qt::LeftButton);
        QVERIFY(done.wait(30000) || done.count() == 1);
        const FatigueRun *run = view->currentRun();
        QVERIFY(run);

        eenm::FatigueSpec f;
        f.nominal = tab.studySpec();
        f.profile = eenm::FatigueProfile::Linear;
        f.finalFraction = 0.5;
        f.overTimeS = 20.0;
        f.durationS = 30.0;
        f.setpointSteps = {{15.0, 0.8}};
        const eenm::FatigueResult direct = eenm::runFatigue(f);
        QVERIFY(direct.ok());
        QCOMPARE(run->result.worstTrackingError, direct.worstTrackingError);
        QCOMPARE(run->result.holdsForce, direct.holdsForce);
        const PlotSeriesData *y = seriesStarting(*view->forcePlot(), QStringLiteral("Force y(t)"));
        QVERIFY(y);
        QVERIFY(y->y == direct.loop.trace.y);
        const PlotSeriesData *r = seriesStarting(*view->forcePlot(), QStringLiteral("Setpoint r(t)"));
        QVERIFY(r);
        QCOMPARE(r->y.back(), 0.8);
        const PlotSeriesData *beta = seriesStarting(*view->betaPlot(), QStringLiteral("Muscle gain fraction"));
        QVERIFY(beta);
        QCOMPARE(beta->y.back(), 0.5);
        QVERIFY(seriesStarting(*view->stimulusPlot(), QStringLiteral("u(t)")));
        QVERIFY(!child<QTextBrowser>(view, "fatigueVerdict")->toPlainText().isEmpty());

        // a step that cannot be read is refused in words, nothing runs
        child<QLineEdit>(view, "fatigueStepsEdit")->setText(QStringLiteral("15-0.8"));
        QTest::mouseClick(child<QPushButton>(view, "fatigueRunButton"), Qt::LeftButton);
        QVERIFY(!view->isRunning());
        QVERIFY(child<QLabel>(view, "fatigueStatus")->text().contains(QStringLiteral("15-0.8")));
    }

    void identificationAppliesOnlyOnConfirmation()
    {
        QTemporaryDir dir;
        EenmTab tab;
        eenm::StudySpec s = tab.studySpec();
        s.patient.name = QStringLiteral("Rita");
        s.patient.id = QStringLiteral("ID-9");
        s.patient.notes = QStringLiteral("left quadriceps");
        tab.setStudySpec(s);
        const eenm::Patient before = tab.studySpec().patient;
        eenm::Patient truth = before;
        truth.beta = 2.4;
        truth.xi = 0.7;
        truth.wnRadS = 9.0;
        const QString path = writeRecording(dir.path(), truth);

        // declined: nothing changes
        bool shown = false;
        QVERIFY(!tab.identifyFromRecording(path, [&](IdentifyDialog &d) {
            shown = true;
            const PlotSeriesData *fit = seriesStarting(*d.plot(), QStringLiteral("Fitted model"));
            const PlotSeriesData *data = seriesStarting(*d.plot(), QStringLiteral("Recorded force"));
            if (!fit || !data || fit->y != d.identification().model || data->y != d.recording().force)
                qFatal("the dialog does not show the data and the fit");
            if (!d.applyButton()->isEnabled())
                qFatal("apply disabled on a good fit");
            if (!child<QLabel>(&d, "identifySummary")->text().contains(QStringLiteral("NRMSE")))
                qFatal("no NRMSE shown");
            return false;
        }));
        QVERIFY(shown);
        QCOMPARE(tab.studySpec().patient.beta, before.beta);
        QCOMPARE(tab.studySpec().patient.wnRadS, before.wnRadS);

        // confirmed: beta, xi, wn fitted within 2 %, identity kept
        QVERIFY(!tab.identifyFromRecording(path, [](IdentifyDialog &) { return true; }));
        const eenm::Patient after = tab.studySpec().patient;
        QVERIFY2(std::abs(after.beta / truth.beta - 1.0) < 0.02, qPrintable(QString::number(after.beta)));
        QVERIFY2(std::abs(after.xi / truth.xi - 1.0) < 0.02, qPrintable(QString::number(after.xi)));
        QVERIFY2(std::abs(after.wnRadS / truth.wnRadS - 1.0) < 0.02, qPrintable(QString::number(after.wnRadS)));
        QCOMPARE(after.name, QStringLiteral("Rita"));
        QCOMPARE(after.id, QStringLiteral("ID-9"));
        QCOMPARE(after.notes, QStringLiteral("left quadriceps"));
        QVERIFY(tab.isModified());

        // a file that cannot be read: an error, the patient stays
        QFile bad(dir.filePath(QStringLiteral("bad.csv")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("time,stimulus,force\n0,0,0\n");
        bad.close();
        bool asked = false;
        const auto e = tab.identifyFromRecording(bad.fileName(), [&](IdentifyDialog &) { return asked = true; });
        QVERIFY(e.has_value());
        QVERIFY(!asked);
        QCOMPARE(tab.studySpec().patient.beta, after.beta);
    }

    /// Grabs the views in English and Portuguese; REHAB_GRAB_DIR keeps the PNGs (and a screenshot of the
    /// whole screen when REHAB_GRAB_SCREEN is set, under Xvfb) for a person to look at.
    void robustnessNumbersInTheInterfaceLanguage()
    {
        QVERIFY(installTranslations(QStringLiteral("pt_BR")));
        {
            EenmTab tab;
            auto *view = tab.robustnessView();
            view->setRanges(30.0, 30.0, 30.0);
            view->setMonteCarlo(40, 3);
            QSignalSpy done(view, &RobustnessView::finished);
            view->run();
            QVERIFY(done.wait(30000) || done.count() == 1);
            const RobustnessRun *run = view->currentRun();
            QVERIFY(run && run->result.worst);
            // "Pior: β 24,66, ξ 0,649, ωn 14,4": the symbols and decimal commas, in the legend and the summary
            const QRegularExpression name(QStringLiteral("β \\d+(,\\d+)?( N·s)?, ξ \\d+(,\\d+)?, ωn \\d+(,\\d+)?( rad/s)?"));
            const PlotSeriesData *worst = seriesStarting(*view->envelopePlot(), QStringLiteral("Pior: "));
            QVERIFY(worst);
            QVERIFY2(name.match(worst->name).hasMatch(), qPrintable(worst->name));
            QVERIFY2(worst->name.contains(QLatin1Char(',')) && !worst->name.contains(QStringLiteral("beta")),
                     qPrintable(worst->name));
            const QString summary = child<QLabel>(view, "robustnessSummary")->text();
            QVERIFY2(name.match(summary).hasMatch(), qPrintable(summary));
            QVERIFY2(!summary.contains(QRegularExpression(QStringLiteral("\\d\\.\\d"))), qPrintable(summary));
        }
        QVERIFY(installTranslations(QStringLiteral("en")));
    }

    void grabAtTheSizesUsersHave_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        for (const char *language : {"en", "pt_BR"})
            for (const QSize &size : {QSize(1280, 800), QSize(1920, 1080)})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2x%3").arg(QLatin1String(language)).arg(size.width()).arg(size.height())))
                    << QString::fromLatin1(language) << size;
    }

    void grabAtTheSizesUsersHave()
    {
        // the default (firmware) step response with the ideal overlay, the empty then run Robustness and Fatigue
        // views; saved as PNG when REHAB_GRAB_DIR is set, for people to look at
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QVERIFY(installTranslations(language));
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        {
            MainWindow window;
            window.resize(size);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window) || QGuiApplication::platformName() == QStringLiteral("offscreen"));
            EenmTab &tab = *window.eenmTab();
            child<QTabWidget>(&window, "mainTabs")->setCurrentWidget(&tab);
            auto *views = child<QTabWidget>(&tab, "eenmViews");
            const QString tag = QStringLiteral("%1_%2x%3").arg(language).arg(size.width()).arg(size.height());
            auto grab = [&](const QString &name) {
                QTest::qWait(50);
                const QImage img = window.grab().toImage();
                QVERIFY(!img.isNull());
                if (!dir.isEmpty())
                    QVERIFY(img.save(QStringLiteral("%1/%2_%3.png").arg(dir, name, tag)));
            };
            views->setCurrentIndex(0);
            grab(QStringLiteral("step"));
            views->setCurrentIndex(1);
            grab(QStringLiteral("robustness_empty"));
            views->setCurrentIndex(2);
            grab(QStringLiteral("fatigue_empty"));
            auto *rv = tab.robustnessView();
            rv->setRanges(20.0, 20.0, 20.0);
            rv->setMonteCarlo(200, 1);
            rv->setRecruitmentSpread(20.0, 10.0, 10.0); // the recruitment curve's fields in use
            QSignalSpy done(rv, &RobustnessView::finished);
            rv->run();
            QVERIFY(done.wait(30000) || done.count() == 1);
            views->setCurrentIndex(1);
            grab(QStringLiteral("robustness"));
            // the hint and status lines read as sentences at every size
            auto *status = child<QLabel>(rv, "robustnessStatus");
            QVERIFY2(status->width() >= status->fontMetrics().horizontalAdvance(status->text()) ||
                         status->height() <= 3 * status->fontMetrics().height(),
                     qPrintable(status->text()));
        }
        QVERIFY(installTranslations(QStringLiteral("en")));
    }

    void viewsRenderInBothLanguages_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }

    void viewsRenderInBothLanguages()
    {
        QFETCH(QString, language);
        QVERIFY(installTranslations(language));
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        {
            MainWindow window; // at the size the views must be readable in
            window.resize(1600, 1000);
            EenmTab &tab = *window.eenmTab();
            auto *views = child<QTabWidget>(&tab, "eenmViews");
            QCOMPARE(views->count(), 6); // step response, robustness, fatigue, frequency, timing, stimulator
            if (language == QStringLiteral("pt_BR"))
                QCOMPARE(views->tabText(1), QStringLiteral("Robustez"));
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window) || QGuiApplication::platformName() == QStringLiteral("offscreen"));
            child<QTabWidget>(&window, "mainTabs")->setCurrentWidget(&tab);
            auto *limitOn = child<QCheckBox>(&tab, "outputLimitCheck");
            limitOn->setChecked(true);
            child<QComboBox>(&tab, "antiWindupCombo")->setCurrentIndex(OutputLimitEditor::NoAntiWindup);
            tab.designNow();
            auto *rv = tab.robustnessView();
            rv->setRanges(40.0, 40.0, 40.0);
            QSignalSpy done(rv, &RobustnessView::finished);
            rv->run();
            QVERIFY(done.wait(30000) || done.count() == 1);
            auto *fv = tab.fatigueView();
            child<QLineEdit>(fv, "fatigueStepsEdit")->setText(QStringLiteral("60:0.7"));
            QSignalSpy doneF(fv, &FatigueView::finished);
            fv->run();
            QVERIFY(doneF.wait(30000) || doneF.count() == 1);
            // the plots get most of the window; the settings stay a compact block above them (four rows of two
            // fields: with three fields a row the view needed 599 px and the window more than a 1280 px screen)
            views->setCurrentIndex(1);
            QTest::qWait(50);
            const QSize envelope = child<ResponsePlot>(rv, "robustnessEnvelopePlot")->size();
            const QSize scatter = child<ResponsePlot>(rv, "robustnessScatterPlot")->size();
            QVERIFY2(envelope.width() >= rv->width() * 9 / 10 && envelope.height() >= 250,
                     qPrintable(QStringLiteral("envelope %1 x %2").arg(envelope.width()).arg(envelope.height())));
            QVERIFY2(scatter.width() >= rv->width() * 9 / 10 && scatter.height() >= 200,
                     qPrintable(QStringLiteral("scatter %1 x %2").arg(scatter.width()).arg(scatter.height())));
            QVERIFY(child<QWidget>(rv, "robustnessRunButton")->geometry().bottom() < rv->height() / 5);
            views->setCurrentIndex(2);
            QTest::qWait(50);
            QVERIFY(child<ResponsePlot>(fv, "fatigueForcePlot")->width() >= fv->width() * 9 / 10);
            QVERIFY(child<ResponsePlot>(fv, "fatigueForcePlot")->height() >= 250);
            // the core's verdict writes its numbers as the interface language does
            const QString share = child<QTextBrowser>(rv, "robustnessVerdict")->toPlainText();
            QVERIFY2(share.contains(QRegularExpression(language == QStringLiteral("pt_BR")
                                                           ? QStringLiteral("\\d+,\\d % dos \\d+ pacientes")
                                                           : QStringLiteral("\\d+\\.\\d % of the \\d+ patients"))),
                     qPrintable(share));
            const char *names[] = {"step", "robustness", "fatigue"};
            for (int i = 0; i < 3; ++i) {
                views->setCurrentIndex(i);
                QTest::qWait(50);
                const QImage img = window.grab().toImage();
                QVERIFY(!img.isNull());
                // something is drawn: more than a handful of colours
                QSet<QRgb> colours;
                for (int y = 0; y < img.height(); y += 7)
                    for (int x = 0; x < img.width(); x += 7)
                        colours.insert(img.pixel(x, y));
                QVERIFY(colours.size() > 20);
                if (!dir.isEmpty()) {
                    img.save(QStringLiteral("%1/%2_%3.png").arg(dir, QLatin1String(names[i]), language));
                    if (qEnvironmentVariableIsSet("REHAB_GRAB_SCREEN"))
                        QProcess::execute(QStringLiteral("import"),
                                          {QStringLiteral("-window"), QStringLiteral("root"),
                                           QStringLiteral("%1/screen_%2_%3.png").arg(dir, QLatin1String(names[i]), language)});
                }
            }
        }
        QTemporaryDir tmp;
        eenm::Patient truth = *eenm::presetPatient(QStringLiteral("avg"));
        truth.beta *= 1.3;
        const QString path = writeRecording(tmp.path(), truth);
        EenmTab tab;
        QVERIFY(!tab.identifyFromRecording(path, [&](IdentifyDialog &d) {
            d.show();
            if (!QTest::qWaitForWindowExposed(&d))
                QTest::qWait(50);
            QTest::qWait(50);
            const QImage img = d.grab().toImage();
            if (!dir.isEmpty()) {
                img.save(QStringLiteral("%1/identify_%2.png").arg(dir, language));
                if (qEnvironmentVariableIsSet("REHAB_GRAB_SCREEN"))
                    QProcess::execute(QStringLiteral("import"), {QStringLiteral("-window"), QStringLiteral("root"),
                                                                 QStringLiteral("%1/screen_identify_%2.png").arg(dir, language)});
            }
            return img.isNull();
        }));
        QVERIFY(installTranslations(QStringLiteral("en")));
    }

    void editOfTheDesignRecomputesByItself()
    {
        EenmTab tab;
        auto *view = tab.robustnessView();
        view->setMonteCarlo(300, 5);
        QVERIFY(!view->isRunning()); // hidden: nothing computed yet
        QVERIFY(!view->lastRun());
        showView(tab, view); // shown: the family is simulated without pressing anything
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QCOMPARE(view->currentRun()->result.members.size(), std::size_t(300));
        QVERIFY(view->envelopePlot()->isEnabled());
        const double medianBefore = view->currentRun()->result.settlingTimeS.median;

        // the patient (the nominal design follows) changes: the shown run greys at once, the new one replaces it
        eenm::StudySpec spec = tab.studySpec();
        spec.patient.beta *= 1.6;
        spec.patient.xi *= 0.7;
        tab.setStudySpec(spec);
        QVERIFY(view->isStale());
        QVERIFY(!view->envelopePlot()->isEnabled());
        QVERIFY(!view->currentRun()); // the report would leave it out
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QVERIFY(view->envelopePlot()->isEnabled());
        const RobustnessRun *run = view->currentRun();
        QCOMPARE(nominalKey(run->spec.nominal), nominalKey(tab.studySpec()));
        eenm::RobustnessSpec direct = eenm::robustnessAroundNominal(tab.studySpec(), 20.0, 20.0, 20.0);
        direct.samples = 300;
        direct.seed = 5;
        const eenm::RobustnessResult core = eenm::runRobustness(direct);
        QVERIFY(core.ok());
        QCOMPARE(run->result.members.size(), core.members.size());
        QCOMPARE(run->result.shareMeetingSpec, core.shareMeetingSpec);
        QCOMPARE(run->result.settlingTimeS.median, core.settlingTimeS.median);
        QVERIFY(run->result.envelope.yMax == core.envelope.yMax); // the chunked run draws the same envelope
        QVERIFY(run->result.envelope.uMin == core.envelope.uMin);
        QVERIFY(run->result.settlingTimeS.median != medianBefore); // a new family, not the old one shown again
    }

    void coreStopsWhenCancelled()
    {
        eenm::RobustnessSpec spec = eenm::robustnessAroundNominal(EenmTab().studySpec(), 20.0, 20.0, 20.0);
        spec.samples = 600;
        std::atomic<bool> cancel{true};
        const eenm::RobustnessResult stopped = eenm::runRobustness(spec, &cancel);
        QVERIFY(!stopped.ok());
        QVERIFY(stopped.members.empty());
        cancel = false; // not set: the chunked run gives the numbers of the single batch
        const eenm::RobustnessResult chunked = eenm::runRobustness(spec, &cancel);
        const eenm::RobustnessResult whole = eenm::runRobustness(spec);
        QVERIFY(chunked.ok() && whole.ok());
        QVERIFY(spec.samples > int(eenm::CancelChunk) * 4);
        QCOMPARE(chunked.members.size(), whole.members.size());
        QCOMPARE(chunked.shareMeetingSpec, whole.shareMeetingSpec);
        QVERIFY(chunked.envelope.t == whole.envelope.t);
        QVERIFY(chunked.envelope.yMin == whole.envelope.yMin);
        QVERIFY(chunked.envelope.yMax == whole.envelope.yMax);
        QVERIFY(chunked.envelope.uMax == whole.envelope.uMax);
        QCOMPARE(chunked.worst, whole.worst);
    }

    void twoQuickEditsGiveOneRunOfTheLast_data()
    {
        QTest::addColumn<bool>("duringRun"); // the second edit while the first one computes, not in the quiet time
        QTest::newRow("within the quiet time") << false;
        QTest::newRow("while the first computes") << true;
    }

    void twoQuickEditsGiveOneRunOfTheLast()
    {
        QFETCH(bool, duringRun);
        EenmTab tab;
        auto *view = tab.robustnessView();
        view->setMonteCarlo(600, 1); // more than the first 100 and several cancel chunks
        showView(tab, view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);

        QSignalSpy started(view, &RobustnessView::started);
        QList<double> previews, wholes; // the β range of what was shown
        connect(view, &RobustnessView::previewShown, this, [&] { previews << view->lastRun()->betaPct; });
        connect(view, &RobustnessView::finished, this, [&] { wholes << view->lastRun()->betaPct; });
        auto *beta = child<QDoubleSpinBox>(view, "robustnessBetaSpin");
        if (duringRun) // the second edit as the first edit's first patients appear: its whole family is computing
            connect(view, &RobustnessView::previewShown, this, [&] {
                if (view->lastRun()->betaPct == 25.0)
                    beta->setValue(35.0);
            });
        beta->setValue(25.0);
        if (!duringRun)
            beta->setValue(35.0);
        QTRY_COMPARE_WITH_TIMEOUT(wholes, QList<double>{35.0}, 30000); // the first edit's family never shown
        QVERIFY(!view->isRunning());
        QCOMPARE(started.count(), duringRun ? 2 : 1);
        QCOMPARE(previews.size(), duringRun ? 2 : 1);
        QCOMPARE(previews.back(), 35.0);
        const RobustnessRun *run = view->currentRun();
        QVERIFY(run);
        QCOMPARE(run->betaPct, 35.0);
        QCOMPARE(run->result.members.size(), std::size_t(600));
        const double nominalBeta = tab.studySpec().patient.beta;
        QCOMPARE(run->spec.beta.hi, nominalBeta * 1.35);
    }

    void firstPatientsThenTheWholeFamily_data()
    {
        QTest::addColumn<int>("sampling");
        QTest::addColumn<int>("size");
        QTest::addColumn<int>("first");
        QTest::newRow("Monte Carlo 1000") << 0 << 1000 << 100;
        QTest::newRow("grid 10^3") << 1 << 10 << 64;
        QTest::newRow("Monte Carlo 80: no preview") << 0 << 80 << 0;
    }

    void firstPatientsThenTheWholeFamily()
    {
        QFETCH(int, sampling);
        QFETCH(int, size);
        QFETCH(int, first);
        EenmTab tab;
        auto *view = tab.robustnessView();
        if (sampling == 0)
            view->setMonteCarlo(size, 11);
        else
            view->setGrid(size);
        showView(tab, view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        const std::size_t whole = sampling == 0 ? std::size_t(size) : std::size_t(size * size * size);

        QStringList arrivals;
        QElapsedTimer clock;
        std::vector<double> toFirst, toWhole, computeFirst, computeWhole;
        connect(view, &RobustnessView::previewShown, this, [&] {
            arrivals << QStringLiteral("first %1").arg(view->lastRun()->result.members.size());
            QVERIFY(view->isPreview());
            QVERIFY(!view->currentRun()); // the report waits for the whole family
            QVERIFY(view->envelopePlot()->isEnabled());
            QVERIFY(child<QLabel>(view, "robustnessStatus")->text().contains(QStringLiteral("whole family")));
            toFirst.push_back(double(clock.nsecsElapsed()) / 1e6);
            computeFirst.push_back(view->lastRun()->elapsedMs);
        });
        connect(view, &RobustnessView::finished, this, [&] {
            arrivals << QStringLiteral("all %1").arg(view->lastRun()->result.members.size());
            toWhole.push_back(double(clock.nsecsElapsed()) / 1e6);
            computeWhole.push_back(view->lastRun()->elapsedMs);
        });
        auto *xi = child<QDoubleSpinBox>(view, "robustnessXiSpin");
        const QStringList expected = first ? QStringList{QStringLiteral("first %1").arg(first),
                                                         QStringLiteral("all %1").arg(whole)}
                                           : QStringList{QStringLiteral("all %1").arg(whole)};
        // Two edits: the second proves the first left nothing behind (the times are bench_workbench's to measure: under
        // the sanitizers five edits of 1,000 patients took 78 s of this test's 137).
        constexpr int Edits = 2;
        for (int edit = 0; edit < Edits; ++edit) {
            arrivals.clear();
            clock.start();
            xi->setValue(10.0 + edit); // one edit of a field: no button pressed
            QTRY_COMPARE_WITH_TIMEOUT(arrivals, expected, 30000);
            QVERIFY(view->currentRun());
            QCOMPARE(view->currentRun()->xiPct, 10.0 + edit);
            QVERIFY(child<QLabel>(view, "robustnessStatus")->text().startsWith(QString::number(whole) + QStringLiteral(" patients")));
        }
        if (first)
            qInfo("%zu patients: edit to the first %d shown %.1f ms (median of %d; computed in %.1f ms, debounce %d ms)",
                  whole, first, median(toFirst), Edits, median(computeFirst), RobustnessView::DebounceMs);
        qInfo("%zu patients: edit to the whole family shown %.1f ms (median of %d; computed in %.1f ms)", whole,
              median(toWhole), Edits, median(computeWhole));
    }

    void wrongFieldsStillRefuse_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("entry");
        QTest::addColumn<QString>("name");
        QTest::newRow("patients") << QStringLiteral("robustnessSamplesSpin") << QStringLiteral("0") << QStringLiteral("Patients");
        QTest::newRow("β range") << QStringLiteral("robustnessBetaSpin") << QStringLiteral("120") << QStringLiteral("β range");
        QTest::newRow("threshold spread") << QStringLiteral("robustnessThresholdSpin") << QStringLiteral("120")
                                          << QStringLiteral("Threshold spread");
    }

    void recruitmentSpreadIsLive()
    {
        // The recruitment curve's spreads recompute the family by themselves, as the core runs it; a weak plateau
        // loses the force and says so first.
        EenmTab tab;
        auto *view = tab.robustnessView();
        view->setMonteCarlo(120, 4);
        showView(tab, view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QCOMPARE(view->currentRun()->result.neverReachSetpoint, std::size_t{0});
        QVERIFY(!view->currentRun()->result.members.front().inputMap);
        auto *threshold = child<QDoubleSpinBox>(view, "robustnessThresholdSpin");
        QCOMPARE(threshold->value(), 0.0);
        threshold->setFocus();
        test::typeInto(threshold, QStringLiteral("30"));
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun() && view->currentRun()->spec.recruitment.thresholdPct == 30.0, 30000);
        eenm::RobustnessSpec direct = eenm::robustnessAroundNominal(tab.studySpec(), 20.0, 20.0, 20.0);
        direct.samples = 120;
        direct.seed = 4;
        direct.recruitment.thresholdPct = 30.0;
        const eenm::RobustnessResult core = eenm::runRobustness(direct);
        QVERIFY2(core.ok(), qPrintable(core.error));
        QCOMPARE(view->currentRun()->result.settlingTimeS.max, core.settlingTimeS.max);
        QVERIFY(view->currentRun()->result.envelope.yMin == core.envelope.yMin);
        QVERIFY(view->currentRun()->result.members.front().inputMap);
        QVERIFY(child<QLabel>(view, "robustnessSummary")->text().contains(QStringLiteral("Never reaching the setpoint: 0")));
        QVERIFY(child<QLabel>(view, "robustnessSummary")->text().contains(QStringLiteral("recruitment threshold ±30 %")));

        view->setRecruitmentSpread(30.0, 0.0, 70.0);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun() && view->currentRun()->spec.recruitment.plateauPct == 70.0, 30000);
        const eenm::RobustnessResult &weak = view->currentRun()->result;
        QCOMPARE_GT(weak.neverReachSetpoint, std::size_t{0});
        QVERIFY(child<QLabel>(view, "robustnessSummary")
                    ->text()
                    .contains(QStringLiteral("Never reaching the setpoint: %1").arg(weak.neverReachSetpoint)));
        QVERIFY(child<QTextBrowser>(view, "robustnessVerdict")->toPlainText().startsWith(QStringLiteral("DANGER")));
        QVERIFY(child<QTextBrowser>(view, "robustnessVerdict")->toPlainText().contains(QStringLiteral("never come within")));
    }

    void wrongFieldsStillRefuse()
    {
        QFETCH(QString, field);
        QFETCH(QString, entry);
        QFETCH(QString, name);
        EenmTab tab;
        auto *view = tab.robustnessView();
        view->setMonteCarlo(150, 2);
        showView(tab, view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QSignalSpy started(view, &RobustnessView::started);
        auto *status = child<QLabel>(view, "robustnessStatus");
        auto *box = view->findChild<QAbstractSpinBox *>(field);
        QVERIFY(box);
        box->setFocus();
        test::typeInto(box, entry);
        QTRY_VERIFY(status->text().contains(QStringLiteral("Not computed")));
        QVERIFY2(status->text().contains(name), qPrintable(status->text()));
        QVERIFY(status->text().contains(QStringLiteral("c02020"))); // red
        QCOMPARE(started.count(), 0);
        QVERIFY(!view->isRunning());
        QVERIFY(view->isStale()); // the last run stays, greyed, and out of the report
        QVERIFY(!view->envelopePlot()->isEnabled());
        QVERIFY(!view->currentRun());
        QVERIFY(view->lastRun());
        // a change of the design while the field is wrong still computes nothing
        eenm::StudySpec spec = tab.studySpec();
        spec.patient.beta *= 1.2;
        tab.setStudySpec(spec);
        QTRY_VERIFY(!view->isRunning() && status->text().contains(QStringLiteral("Not computed")));
        QCOMPARE(started.count(), 0);
        // pressing the button refuses too
        QTest::mouseClick(child<QPushButton>(view, "robustnessRunButton"), Qt::LeftButton);
        QCOMPARE(started.count(), 0);
        QVERIFY(status->text().contains(name));
    }

    void fatigueRecomputesByItself()
    {
        EenmTab tab;
        auto *view = tab.fatigueView();
        auto *duration = child<QDoubleSpinBox>(view, "fatigueDurationSpin");
        duration->setValue(20.0);
        QVERIFY(!view->lastRun());
        showView(tab, view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QCOMPARE(view->currentRun()->spec.durationS, 20.0);

        // two quick edits: one run, of the last
        QSignalSpy started(view, &FatigueView::started);
        QSignalSpy done(view, &FatigueView::finished);
        duration->setValue(25.0);
        duration->setValue(30.0);
        QVERIFY(view->isStale());
        QVERIFY(!view->forcePlot()->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 30000);
        QCOMPARE(started.count(), 1);
        QVERIFY(view->currentRun());
        QCOMPARE(view->currentRun()->spec.durationS, 30.0);
        QVERIFY(view->forcePlot()->isEnabled());

        // the design changes: recomputed on the new patient
        eenm::StudySpec spec = tab.studySpec();
        spec.patient.beta *= 1.4;
        tab.setStudySpec(spec);
        QVERIFY(!view->currentRun());
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun(), 30000);
        QCOMPARE(nominalKey(view->currentRun()->spec.nominal), nominalKey(tab.studySpec()));
        QCOMPARE(started.count(), 2);
        eenm::FatigueSpec f = *view->fatigueSpec();
        const eenm::FatigueResult core = eenm::runFatigue(f);
        QCOMPARE(view->currentRun()->result.worstTrackingError, core.worstTrackingError);

        // a wrong field refuses: nothing computed, the field named in red
        auto *steps = child<QLineEdit>(view, "fatigueStepsEdit");
        steps->setText(QStringLiteral("40:x"));
        auto *status = child<QLabel>(view, "fatigueStatus");
        QTRY_VERIFY(status->text().contains(QStringLiteral("40:x")));
        QVERIFY(status->text().contains(QStringLiteral("c02020")));
        QCOMPARE(started.count(), 2);
        QVERIFY(!view->currentRun());
        QVERIFY(view->lastRun());
    }

    void reportHasTheRobustnessSection()
    {
        QTemporaryDir dir;
        EenmTab tab;
        const QString plain = dir.filePath(QStringLiteral("plain.pdf"));
        QVERIFY(!tab.exportReport(plain));
        QString text = pdfText(plain);
        QVERIFY(text.contains(QStringLiteral("Anti-windup")));
        QVERIFY(text.contains(QStringLiteral("Clinical output limit")));
        QVERIFY(!text.contains(QStringLiteral("Share meeting the specification")));

        auto *view = tab.robustnessView();
        view->setMonteCarlo(80, 3);
        view->setRecruitmentSpread(30.0, 0.0, 10.0);
        QSignalSpy done(view, &RobustnessView::finished);
        view->run();
        QVERIFY(done.wait(30000) || done.count() == 1);
        QSignalSpy doneF(tab.fatigueView(), &FatigueView::finished);
        child<QDoubleSpinBox>(tab.fatigueView(), "fatigueDurationSpin")->setValue(20.0);
        tab.fatigueView()->run();
        QVERIFY(doneF.wait(30000) || doneF.count() == 1);
        const QString pdf = dir.filePath(QStringLiteral("robust.pdf"));
        QVERIFY(!tab.exportReport(pdf));
        if (qEnvironmentVariableIsSet("REHAB_GRAB_DIR"))
            QFile::copy(pdf, qEnvironmentVariable("REHAB_GRAB_DIR") + QStringLiteral("/report.pdf"));
        text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Robustness")));
        QVERIFY(text.contains(QStringLiteral("Share meeting the specification")));
        const double share = view->currentRun()->result.shareMeetingSpec * 100.0;
        QVERIFY2(text.contains(QString::number(share, 'f', 1) + QStringLiteral(" %")), qPrintable(text.right(2000)));
        QVERIFY(text.contains(QStringLiteral("Monte Carlo, 80 patients, seed 3")));
        QVERIFY2(text.contains(QStringLiteral("threshold 4 µC ±30 %, saturation 16 µC ±0 %, plateau 3.05 N ±10 %")),
                 qPrintable(text.right(3000)));
        QVERIFY(text.contains(QStringLiteral("Never reaching the setpoint")));
        QVERIFY(text.contains(QStringLiteral("Figure 3.")));
        QVERIFY(text.contains(QStringLiteral("Worst tracking error")));
        // the envelope is vector graphics: the PDF holds no image for it (pdfimages lists none)
        QProcess p;
        p.start(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QVERIFY(p.waitForFinished(60000));
        const QStringList lines = QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2); // the header lines only
    }
};

QTEST_MAIN(TestRobustnessView)
#include "tst_robustness_view.moc"
