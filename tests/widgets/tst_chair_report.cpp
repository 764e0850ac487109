// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair PDF report: pdftotext finds the chair, motors, gains, stable Kp sets and hash; vector plots; pt_BR; CLI; menu.
#include "core/control/stability_region.h"
#include "core/device/dsp_protocol.h"
#include "core/io/chair_file.h"
#include "widget_test_util.h"
#include "widgets/main_window.h"
#include "core/wheelchair/speed_loop_margins.h"
#include "widgets/plot/frequency_view.h"
#include "core/wheelchair/chair_study.h"
#include "widgets/report/chair_report.h"
#include "widgets/report/report_details_dialog.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QAction>
#include <QDateEdit>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QSettings>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <functional>

using namespace rehab;
using rehab::test::runProgram;
using rehab::test::pdfText;
using rehab::test::pageCount;

namespace {

wheelchair::ChairSetup testChair()
{
    wheelchair::ChairSetup s = wheelchair::defaultChairSetup();
    s.name = QStringLiteral("Ward 3 chair");
    s.rightLoop.controller = control::ControllerKind::PID;
    s.rightLoop.gains.kd = 0.002;
    return s;
}

QString hashText(const wheelchair::ChairSetup &s)
{
    return QStringLiteral("0x")
        + QString::number(device::dsp::paramSetHash(io::chairConfigOf(s).values), 16).toUpper().rightJustified(8, QLatin1Char('0'));
}

/// The upper bound of the digital loop's stable Kp interval as the report prints it.
QString digitalKpTop(const wheelchair::ChairSetup &s, wheelchair::MotorSide side)
{
    const control::KpSetResult r = control::stableKpSet(s.motor(side).transferFunction(), s.loop(side).family(true));
    return QLocale().toString(r.kp.intervals.back().hi, 'g', 6);
}

QProcessEnvironment headless()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        env.remove(QLatin1String(v));
    return env;
}

/// Fills and accepts the next report details dialog (polls until it appears).
void acceptNextReportDetails(const QString &preparedBy, const QString &clinic, const QDate &date, int triesLeft = 1500)
{
    QTimer::singleShot(20, qApp, [=] {
        auto *d = qobject_cast<QDialog *>(QApplication::activeModalWidget());
        if (!d || d->objectName() != QLatin1String("reportDetailsDialog")) {
            if (triesLeft > 0)
                acceptNextReportDetails(preparedBy, clinic, date, triesLeft - 1);
            else
                test::closeModalGivingUp("report details dialog");
            return;
        }
        d->findChild<QLineEdit *>(QStringLiteral("preparedByEdit"))->setText(preparedBy);
        d->findChild<QLineEdit *>(QStringLiteral("clinicEdit"))->setText(clinic);
        d->findChild<QDateEdit *>(QStringLiteral("sessionDateEdit"))->setDate(date);
        d->accept();
    });
}

} // namespace

class TestChairReport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void init() { widgets::installTranslations(QStringLiteral("en")); }

    /// The stopping distances of the chair study's braking test, forward and in reverse, with their times; with a
    /// limit the report says whether the chair is within it.
    void reportHasTheStoppingDistance_data()
    {
        QTest::addColumn<double>("limit"); // 0: none given
        QTest::addColumn<QString>("verdict");
        QTest::newRow("no limit") << 0.0 << QString();
        QTest::newRow("within 1 m") << 1.0 << QStringLiteral("Within the allowed braking distance of 1 m.");
        QTest::newRow("over 10 cm") << 0.1 << QStringLiteral("Over the allowed braking distance of 0.1 m:");
    }
    void reportHasTheStoppingDistance()
    {
        QFETCH(double, limit);
        QFETCH(QString, verdict);
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("stops.pdf"));
        const wheelchair::ChairSetup s = testChair();
        widgets::ChairReportOptions o;
        if (limit > 0.0)
            o.brakingLimitM = limit;
        QCOMPARE(widgets::writeChairReport(pdf, s, o), std::nullopt);
        const QString text = pdfText(pdf).simplified();
        const wheelchair::BrakingCheckResult b = wheelchair::brakingCheck(s, wheelchair::brakingSpecFor([&] { wheelchair::ChairStudySpec sp; sp.setup = s; return sp; }()));
        QVERIFY(b.ok());
        QVERIFY2(text.contains(QStringLiteral("Stopping distance")), qPrintable(text.right(3000)));
        for (const wheelchair::StopDistance *d : {&b.forward, &b.reverse}) {
            const QString row = QStringLiteral("%1 m/s %2 m %3 s")
                                    .arg(QLocale().toString(std::abs(d->speedAtCommandMS), 'g', 3),
                                         QLocale().toString(d->stoppingDistanceM, 'g', 3), QLocale().toString(d->stoppingTimeS, 'g', 3));
            QVERIFY2(text.contains(row), qPrintable(row));
        }
        if (verdict.isEmpty())
            QVERIFY(!text.contains(QStringLiteral("allowed braking distance")));
        else
            QVERIFY2(text.contains(verdict), qPrintable(verdict));
    }

    /// The report lists the chair's driving profiles with their braking checks; one over its limit is named in red
    /// words with its distance and limit.
    void reportListsTheProfiles()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("profiles.pdf"));
        wheelchair::ChairSetup s = testChair();
        wheelchair::DrivingProfile slow = wheelchair::defaultDrivingProfile();
        slow.name = QStringLiteral("Gentle stop");
        slow.decelerationMS2 = 0.15;
        slow.tremorDampingPercent = 30.0;
        s.profiles.profiles.push_back(slow);
        s.profiles.attendant = 1;
        QCOMPARE(widgets::writeChairReport(pdf, s, {}), std::nullopt);
        const QString text = pdfText(pdf).simplified();
        QVERIFY2(text.contains(QStringLiteral("Driving profiles")), qPrintable(text.right(2000)));
        QVERIFY(text.contains(s.profiles.profiles[0].name + QStringLiteral(" (active)")));
        QVERIFY(text.contains(QStringLiteral("Gentle stop (attendant)")));
        const wheelchair::BrakingCheckResult b = wheelchair::profileBrakingCheck(s, slow);
        QVERIFY(b.overLimit());
        const QString over = QStringLiteral("Profile “Gentle stop” needs %1 m to stop, more than its limit of 1 m.")
                                 .arg(QLocale().toString(b.worstDistanceM, 'g', 3));
        QVERIFY2(text.contains(over), qPrintable(over));
        QVERIFY(!text.contains(QStringLiteral("Profile “%1” needs").arg(s.profiles.profiles[0].name)));
    }

    void reportHasTheChairAndRenders()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("chair.pdf"));
        const wheelchair::ChairSetup s = testChair();
        QCOMPARE(widgets::writeChairReport(pdf, s), std::nullopt);
        QVERIFY(QFile::exists(pdf));

        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Ward 3 chair")), qPrintable(text.left(500)));
        QVERIFY(text.contains(QStringLiteral("318.7 / (s + 10.09)"))); // the paper's left motor, pole form
        QVERIFY(text.contains(QStringLiteral("135.4 / (s + 9.835)")));
        QVERIFY(text.contains(QStringLiteral("PID (proportional-integral-derivative)")));
        for (const wheelchair::MotorSide side : {wheelchair::MotorSide::Left, wheelchair::MotorSide::Right}) {
            const control::PidGains g = s.loop(side).effectiveGains();
            for (double v : {g.kp, g.ki})
                QVERIFY2(text.contains(QLocale().toString(v, 'g', 6)), qPrintable(QLocale().toString(v, 'g', 6)));
            QVERIFY2(text.contains(QStringLiteral("< Kp < ") + digitalKpTop(s, side)), qPrintable(digitalKpTop(s, side)));
        }
        QVERIFY(text.contains(QStringLiteral("0.002 V·s/rad"))); // the right loop's Kd
        // The DSP's speed-loop interrupt for each loop's law on both motors at 1 ms (docs/dsp-protocol.md section 11):
        // PI 292 cycles at 150 MHz, PID 356.
        QVERIFY2(text.contains(QStringLiteral("DSP speed-loop interrupt (both motors, this law) 1.95 µs, 0.19 % of Ts")),
                 qPrintable(text.left(4000)));
        QVERIFY(text.contains(QStringLiteral("DSP speed-loop interrupt (both motors, this law) 2.37 µs, 0.24 % of Ts")));
        QVERIFY(text.contains(hashText(s)));
        QVERIFY(text.contains(QStringLiteral(REHAB_VERSION)));
        QVERIFY(text.contains(QStringLiteral("sp_medium_ms"))); // the DSP set, keyed as the protocol
        QVERIFY(text.contains(QStringLiteral("Linear response to “forward”")));
        QVERIFY(text.contains(QStringLiteral("Angular response to “right”")));
        QVERIFY(text.contains(QStringLiteral("every sample stays within"))); // the metrics are defined
        QVERIFY(text.contains(QStringLiteral("positive when the left wheel is faster")));
        QVERIFY(text.contains(QStringLiteral("Figure 8")));

        const int pages = pageCount(pdf);
        QVERIFY2(pages >= 4 && pages <= 12, qPrintable(QString::number(pages)));
        QVERIFY(text.contains(QStringLiteral("Page %1").arg(pages)));
        int code = -1;
        runProgram(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("40"), QStringLiteral("-png"), pdf,
                                         dir.filePath(QStringLiteral("page"))},
            &code);
        QCOMPARE(code, 0);
        const QStringList pngs = QDir(dir.path()).entryList({QStringLiteral("page*.png")});
        QCOMPARE(pngs.size(), pages);
        for (const QString &png : pngs) {
            const QImage page(dir.filePath(png));
            QVERIFY(!page.isNull());
            int dark = 0;
            for (int y = 0; y < page.height(); y += 2)
                for (int x = 0; x < page.width(); x += 2)
                    dark += qGray(page.pixel(x, y)) < 160;
            QVERIFY2(dark > 150, qPrintable(png)); // every page has content
        }
    }

    /// Each speed loop's margins with the computation delay used, and the rule each breaks in the loop's own words:
    /// the numbers are speedLoopMargins' (the right loop, P at Kp = 6 with 1.5 periods of delay, breaks all three rules).
    void reportHasTheMarginsAndTheRulesBroken()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("margins.pdf"));
        wheelchair::ChairSetup s = testChair();
        s.leftLoop.computationDelayS = 0.00025;
        s.rightLoop.controller = control::ControllerKind::P;
        s.rightLoop.computationDelayS = 0.0015;
        s.rightLoop.gains.kp = 6.0; // stable, but GM 0.25 dB, PM 2.3 deg, Ms 43 (rehabctl wheelchair margins)
        QCOMPARE(widgets::writeChairReport(pdf, s), std::nullopt);
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Computation delay 250 µs")), qPrintable(text.left(3000)));
        QVERIFY(text.contains(QStringLiteral("Computation delay 1500 µs")));
        QVERIFY(text.contains(QStringLiteral("with a computation delay of 250 µs")));
        for (const auto side : {wheelchair::MotorSide::Left, wheelchair::MotorSide::Right}) {
            const auto m = wheelchair::speedLoopMargins(s.motor(side), s.loop(side),
                                                        side == wheelchair::MotorSide::Left
                                                            ? control::LoopSubject::LeftMotorSpeedLoop
                                                            : control::LoopSubject::RightMotorSpeedLoop);
            QVERIFY(m.ok());
            for (const widgets::MarginRow &row : widgets::marginRows(m.margins))
                QVERIFY2(text.contains(row.value.simplified()), qPrintable(row.code + QLatin1Char(' ') + row.value));
            if (side == wheelchair::MotorSide::Right) {
                QVERIFY(!m.findings.empty());
                for (const control::Diagnostic &d : m.findings)
                    QVERIFY2(text.contains(d.message.simplified()), qPrintable(d.message));
                QVERIFY(m.findings.front().message.startsWith(QStringLiteral("The right motor's speed loop")));
            } else {
                QVERIFY(m.findings.empty());
                QVERIFY(text.contains(QStringLiteral("Every margin meets the usual rules")));
            }
        }
        const QString grab = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!grab.isEmpty())
            QFile::copy(pdf, grab + QStringLiteral("/chair_margins.pdf"));
    }

    void plotsAreVector()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("chair.pdf"));
        QCOMPARE(widgets::writeChairReport(pdf, testChair()), std::nullopt);
        const QString images = runProgram(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QCOMPARE(images.split(QLatin1Char('\n'), Qt::SkipEmptyParts).size(), 2); // the two header lines only
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Shaft speed ω [rad/s]"))); // axis labels are text
        QVERIFY(text.contains(QStringLiteral("Ki [V/rad]")));             // the region figure's too
        QVERIFY(text.contains(QStringLiteral("digital loop stable at Ts = 1 ms")));
    }

    void portugueseReport()
    {
        QVERIFY(widgets::installTranslations(QStringLiteral("pt_BR")));
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("cadeira.pdf"));
        const wheelchair::ChairSetup s = testChair();
        QCOMPARE(widgets::writeChairReport(pdf, s), std::nullopt);
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Relatório da cadeira de rodas")), qPrintable(text.left(300)));
        QVERIFY(text.contains(QStringLiteral("Malha de velocidade esquerda")));
        QVERIFY(text.contains(QStringLiteral("Decodificador de sopro e sucção")));
        QVERIFY(text.contains(QStringLiteral("regiões de estabilidade no plano (Kp, Ki)")));
        QVERIFY(text.contains(QStringLiteral("Em torno dos ganhos atuais")));
        QVERIFY(text.contains(QStringLiteral("318,7 / (s + 10,09)"))); // decimal commas
        QVERIFY(text.contains(QStringLiteral("< Kp < ") + digitalKpTop(s, wheelchair::MotorSide::Left)));
        QVERIFY(digitalKpTop(s, wheelchair::MotorSide::Left).contains(QLatin1Char(',')));
        QVERIFY(text.contains(QStringLiteral("Página 2")));
        QVERIFY(!text.contains(QStringLiteral("Settling time")));
        QVERIFY(!text.contains(QStringLiteral("Speed loop")));
    }

    void refusesAnInvalidSetupAndAnUnwritablePath()
    {
        wheelchair::ChairSetup bad = testChair();
        bad.leftLoop.samplingTimeS = 0.0;
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("bad.pdf"));
        const auto invalid = widgets::writeChairReport(pdf, bad);
        QVERIFY(invalid.has_value());
        QVERIFY2(invalid->contains(QStringLiteral("sampling period")), qPrintable(*invalid));
        QVERIFY(!QFile::exists(pdf));
        const auto e = widgets::writeChairReport(QStringLiteral("/nonexistent-dir/c.pdf"), testChair());
        QVERIFY(e.has_value());
        QVERIFY(e->contains(QStringLiteral("/nonexistent-dir/c.pdf")));
    }

    void rehabctlChairReport()
    {
        QTemporaryDir dir;
        const QString chairPath = dir.filePath(QStringLiteral("chair.json"));
        const wheelchair::ChairSetup s = testChair();
        QCOMPARE(io::writeChairFile(chairPath, io::chairConfigOf(s)), std::nullopt);
        const QString pdf = dir.filePath(QStringLiteral("cli.pdf"));
        QProcess proc;
        proc.setProcessEnvironment(headless()); // rehabctl must pick offscreen by itself
        proc.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                   {QStringLiteral("report"), QStringLiteral("--chair"), chairPath, QStringLiteral("--lang"),
                    QStringLiteral("pt_BR"), QStringLiteral("--out"), pdf});
        QVERIFY(proc.waitForFinished(60000));
        QCOMPARE(proc.exitCode(), 0);
        QVERIFY(QString::fromUtf8(proc.readAllStandardOutput()).contains(pdf));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Ward 3 chair")));
        QVERIFY(text.contains(QStringLiteral("Relatório da cadeira de rodas")));
        QVERIFY(text.contains(hashText(io::chairSetupOf(io::chairConfigOf(s)))));
        QVERIFY(text.contains(chairPath));

        const QString missing = dir.filePath(QStringLiteral("missing.json"));
        for (const QStringList &args : {QStringList{QStringLiteral("--chair"), missing},
                                        QStringList{QStringLiteral("--chair")},
                                        QStringList{QStringLiteral("--chair"), chairPath, QStringLiteral("--preset"),
                                                    QStringLiteral("p4")}}) {
            QProcess bad;
            bad.setProcessEnvironment(headless());
            bad.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                      QStringList{QStringLiteral("report"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.pdf"))} + args);
            QVERIFY(bad.waitForFinished(60000));
            QCOMPARE(bad.exitCode(), 2);
            QStringList lines = QString::fromUtf8(bad.readAllStandardError()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            lines.removeIf([](const QString &l) { return l.startsWith(QStringLiteral("QStandardPaths:")); }); // Qt's own
            QCOMPARE(lines.size(), 1);
            const QString err = lines.first();
            QVERIFY2(err.startsWith(QStringLiteral("rehabctl: ")), qPrintable(err));
            QVERIFY2(err.contains(QStringLiteral("chair")) || err.contains(QStringLiteral("--preset")), qPrintable(err));
        }
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("x.pdf"))));
    }

    void fileMenuExportsTheWheelchairTabsChair()
    {
        QTemporaryDir dir;
        widgets::MainWindow w;
        auto *action = w.findChild<QAction *>(QStringLiteral("actionExportChairReport"));
        QVERIFY(action);
        QVERIFY(!action->toolTip().isEmpty());
        wheelchair::ChairSetup s = testChair();
        s.name = QStringLiteral("Chair from the tab");
        w.wheelchairTab()->document()->setSetup(s);
        const QString pdf = dir.filePath(QStringLiteral("menu.pdf"));
        acceptNextReportDetails(QStringLiteral("Eng. Paulo Lima"), QStringLiteral("Oficina de Tecnologia Assistiva"),
                                QDate(2026, 11, 30));
        test::acceptNextFileDialog(pdf);
        action->trigger();
        QVERIFY(QFile::exists(pdf));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Chair from the tab")));
        QVERIFY(text.contains(QStringLiteral("Eng. Paulo Lima")));
        QVERIFY(text.contains(QStringLiteral("Oficina de Tecnologia Assistiva")));
        QVERIFY(text.contains(QStringLiteral("November 30, 2026")));
        // the names are remembered for the next report; the date is not
        const widgets::ClinicianFields next = widgets::clinicianFieldsFromSettings();
        QCOMPARE(next.preparedBy, QStringLiteral("Eng. Paulo Lima"));
        QCOMPARE(next.clinic, QStringLiteral("Oficina de Tecnologia Assistiva"));
        QCOMPARE(next.sessionDate, QDate::currentDate());
    }

    /// REHAB_GRAB_DIR keeps PNGs of the export dialog over the window (1280x800, 1920x1080, en and pt_BR).
    void reportDetailsDialogRenders_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("preparedBy");
        for (const char *lang : {"en", "pt_BR"})
            for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)})
                QTest::addRow("%s %dx%d", lang, size.width(), size.height())
                    << QString::fromLatin1(lang) << size
                    << (QLatin1String(lang) == QLatin1String("en") ? QStringLiteral("Prepared by:") : QStringLiteral("Elaborado por:"));
    }

    void reportDetailsDialogRenders()
    {
        QFETCH(QString, lang);
        QFETCH(QSize, size);
        QFETCH(QString, preparedBy);
        QVERIFY(widgets::installTranslations(lang));
        widgets::saveClinicianFields({QStringLiteral("Dra. Helena Costa"), QStringLiteral("Clínica Escola"), {}});
        widgets::MainWindow w;
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        widgets::ReportDetailsDialog d(widgets::clinicianFieldsFromSettings(), &w);
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        QCOMPARE(d.findChild<QLineEdit *>(QStringLiteral("preparedByEdit"))->text(), QStringLiteral("Dra. Helena Costa"));
        QCOMPARE(d.fields().sessionDate, QDate::currentDate());
        bool labelled = false;
        for (const QLabel *l : d.findChildren<QLabel *>())
            labelled |= l->text().remove(QLatin1Char('&')) == preparedBy;
        QVERIFY(labelled);
        QVERIFY(d.width() < size.width() && d.height() < size.height());
        QImage image = w.grab().toImage();
        {
            QPainter p(&image);
            const QImage dialog = d.grab().toImage();
            p.drawImage((image.width() - dialog.width()) / 2, (image.height() - dialog.height()) / 3, dialog);
        }
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!dir.isEmpty())
            QVERIFY(image.save(dir + QStringLiteral("/report_details_%1_%2x%3.png").arg(lang).arg(size.width()).arg(size.height())));
        QVERIFY(widgets::installTranslations(QStringLiteral("en")));
    }

    void documentForTheRecord_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("sessionDate");
        QTest::newRow("en") << "en" << "December 17, 2026";
        QTest::newRow("pt_BR") << "pt_BR" << "17 de dezembro de 2026";
    }

    void documentForTheRecord()
    {
        QFETCH(QString, lang);
        QFETCH(QString, sessionDate);
        QTemporaryDir dir;
        const QString chairPath = dir.filePath(QStringLiteral("chair.json"));
        QCOMPARE(io::writeChairFile(chairPath, io::chairConfigOf(testChair())), std::nullopt);
        const QString pdf = dir.filePath(QStringLiteral("record.pdf"));
        QProcess proc;
        proc.setProcessEnvironment(headless());
        proc.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                   {QStringLiteral("report"), QStringLiteral("--chair"), chairPath, QStringLiteral("--lang"), lang,
                    QStringLiteral("--prepared-by"), QStringLiteral("Eng. Paulo Lima"), QStringLiteral("--clinic"),
                    QStringLiteral("Oficina 2"), QStringLiteral("--session-date"), QStringLiteral("2026-12-17"),
                    QStringLiteral("--out"), pdf});
        QVERIFY(proc.waitForFinished(60000));
        QCOMPARE(proc.exitCode(), 0);
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Eng. Paulo Lima")));
        QVERIFY(text.contains(QStringLiteral("Oficina 2")));
        QVERIFY(text.contains(lang == QLatin1String("en") ? QStringLiteral("Signature") : QStringLiteral("Assinatura")));
        // the session date in words in the clinician's table and in every footer, never "12/17/26"
        QVERIFY2(text.count(sessionDate) >= pageCount(pdf) + 1, qPrintable(text.right(800)));
        const QRegularExpressionMatch shortDate = QRegularExpression(QStringLiteral("\\b\\d{1,2}/\\d{1,2}/\\d{2,4}\\b")).match(text);
        QVERIFY2(!shortDate.hasMatch(), qPrintable(shortDate.captured(0)));
        for (const char *developer : {"docs/", ".md", "as printed", "eq. 5", "% of Kp", "1 sensor units", "sensor units)"})
            QVERIFY2(!text.contains(QLatin1String(developer)), developer);
        // the stability margin is told as the boundary's Kp, with its unit
        QVERIFY2(text.contains(QRegularExpression(QStringLiteral("Kp = [-\\d.,]+ V/\\(rad/s\\)[;,.] "))), qPrintable(text));
    }
};

QTEST_MAIN(TestChairReport)
#include "tst_chair_report.moc"
