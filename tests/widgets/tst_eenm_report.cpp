// SPDX-License-Identifier: GPL-3.0-or-later
// The PDF report, rendered offscreen: pdftotext finds the patient, gains and digest; pdftoppm renders every page.
#include "widget_test_util.h"

#include "core/eenm/firmware_format.h"
#include "core/io/patient_file.h"
#include "core/io/study_json.h"
#include "widgets/eenm/robustness_plots.h"
#include "widgets/eenm/stimulation_view.h"
#include "widgets/eenm/timing_view.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using rehab::test::runProgram;
using rehab::test::pdfText;
using rehab::test::pageCount;

namespace {

/// The configuration's SHA-256 as the report prints it (two halves of 32 hex digits).
QString printedSha(const QString &text)
{
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("\\b([0-9a-f]{32}) ([0-9a-f]{32})\\b")).match(text);
    return m.hasMatch() ? m.captured(1) + m.captured(2) : QString();
}

/// What is left of the text once the numbers that keep their point in every language are taken out: the
/// 11-character firmware fields (the stimulator's own notation) and the software version.
QString withoutFirmwareNotation(QString text)
{
    text.remove(QRegularExpression(QStringLiteral("[-+]?\\d\\.\\d{4}e[-+]\\d{3}")));
    text.remove(QStringLiteral(REHAB_VERSION));
    return text;
}

/// For every page but the last: how far down the page the content reaches (0 .. 1 of the space above the footer).
QList<double> contentDepths(const QString &pdf, const QString &dir)
{
    QProcess p;
    p.start(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("40"), QStringLiteral("-png"), pdf,
                                         dir + QStringLiteral("/depth")});
    p.waitForFinished(60000);
    QStringList pngs = QDir(dir).entryList({QStringLiteral("depth*.png")}, QDir::Files, QDir::Name);
    QList<double> depths;
    for (int i = 0; i + 1 < pngs.size(); ++i) {
        const QImage page(dir + QLatin1Char('/') + pngs[i]);
        const int usable = page.height() - page.height() * 46 / 297; // the bottom margin and the footer: 46 mm of A4
        int last = 0;
        for (int y = 0; y < usable; ++y)
            for (int x = 0; x < page.width(); ++x)
                if (qGray(page.pixel(x, y)) < 200) {
                    last = y;
                    break;
                }
        depths.append(double(last) / usable);
    }
    return depths;
}

/// The raster images of the PDF (pdfimages -list prints two header lines first).
int pdfImagesCount(const QString &pdf)
{
    return int(runProgram(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf}).split(QLatin1Char('\n'), Qt::SkipEmptyParts).size()) - 2;
}

} // namespace

class TestEenmReport : public QObject {
    Q_OBJECT

    eenm::StudySpec patient4()
    {
        eenm::StudySpec spec;
        spec.patient = *eenm::presetPatient(QStringLiteral("p4"));
        spec.patient.name = QStringLiteral("Ana Ribeiro");
        spec.patient.id = QStringLiteral("HC-77");
        spec.patient.notes = QStringLiteral("Quadriceps, electrodes 5 cm apart.");
        return spec;
    }

private slots:
    void init() { widgets::installTranslations(QStringLiteral("en")); }

    void reportHasTheStudyAndRenders()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        const eenm::StudySpec spec = patient4();
        const eenm::StudyResult r = eenm::runStudy(spec);
        QVERIFY(r.ok());
        QCOMPARE(widgets::writeEenmReport(pdf, spec, r), std::nullopt);
        QVERIFY(QFile::exists(pdf));

        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Ana Ribeiro")), qPrintable(text.left(500)));
        QVERIFY(text.contains(QStringLiteral("HC-77")));
        QVERIFY(text.contains(QStringLiteral("Quadriceps")));
        for (double g : {r.design.design->gains.kp, r.design.design->gains.ki, r.design.design->gains.kd})
            QVERIFY2(text.contains(*eenm::formatFirmwareFloat(g)), qPrintable(*eenm::formatFirmwareFloat(g)));
        const QString sha = io::studySpecSha256(spec);
        QVERIFY(text.contains(sha.left(32)) && text.contains(sha.mid(32)));
        QVERIFY(text.contains(QStringLiteral(REHAB_VERSION)));
        QVERIFY(text.contains(QStringLiteral("every sample stays within"))); // definitions are stated
        QVERIFY(text.contains(QStringLiteral("Timer 0 increments N")));
        QVERIFY(text.contains(QStringLiteral("Figure 1")));
        QVERIFY(text.contains(QStringLiteral("Page 2")));

        // every page renders, A4 at 50 dpi is 414 x 585 px
        const int pages = pageCount(pdf);
        QVERIFY(pages >= 2 && pages <= 5);
        int code = -1;
        runProgram(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("50"), QStringLiteral("-png"), pdf,
                                         dir.filePath(QStringLiteral("page"))},
            &code);
        QCOMPARE(code, 0);
        const QStringList pngs = QDir(dir.path()).entryList({QStringLiteral("page*.png")});
        QCOMPARE(pngs.size(), pages);
        const QImage first(dir.filePath(pngs.first()));
        QCOMPARE(first.width(), 414);
        QVERIFY(std::abs(first.height() - 585) <= 1);
        // not blank: a good part of the first page is ink
        int dark = 0;
        for (int y = 0; y < first.height(); y += 2)
            for (int x = 0; x < first.width(); x += 2)
                dark += qGray(first.pixel(x, y)) < 128;
        QVERIFY(dark > 500);
    }

    void verdictIsTheFirmwaresWhateverThePreset_data()
    {
        QTest::addColumn<bool>("firmwarePreset");
        QTest::addColumn<double>("te");
        QTest::addColumn<bool>("canBeSent");
        QTest::newRow("ideal te=0.01") << false << 0.01 << false;
        QTest::newRow("firmware te=0.01") << true << 0.01 << false;
        QTest::newRow("ideal te=4") << false << 4.0 << true;
        QTest::newRow("firmware te=4") << true << 4.0 << true;
    }

    void verdictIsTheFirmwaresWhateverThePreset()
    {
        // The ideal preset at te = 0.01 s asks for -11 .. 45.6 V: the report used to say "No warnings".
        QFETCH(bool, firmwarePreset);
        QFETCH(double, te);
        QFETCH(bool, canBeSent);
        eenm::StudySpec spec;
        spec.patient = *eenm::presetPatient(QStringLiteral("avg"));
        spec.design.settlingTimeS = te;
        if (firmwarePreset)
            spec.simulation = eenm::firmwareSimulation();
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("verdict.pdf"));
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec)), std::nullopt);
        const QString text = pdfText(pdf);
        QCOMPARE(text.contains(QStringLiteral("Do not send this design to the stimulator.")), !canBeSent);
        QCOMPARE(text.contains(QStringLiteral("DANGER")), !canBeSent);
        QVERIFY(text.contains(QStringLiteral("can be sent to the stimulator")) == canBeSent);
        if (!canBeSent)
            QVERIFY(!text.contains(QStringLiteral("No warnings")));
    }

    void plotsAreVector()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        const eenm::StudySpec spec = patient4();
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec)), std::nullopt);
        // pdfimages lists raster images: the plots must not be among them
        const QString images = runProgram(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QCOMPARE(images.split(QLatin1Char('\n'), Qt::SkipEmptyParts).size(), 2); // the two header lines only
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Force signal y [V]"))); // the axis label is text, not pixels
    }

    void portugueseReport()
    {
        QVERIFY(widgets::installTranslations(QStringLiteral("pt_BR")));
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("relatorio.pdf"));
        const eenm::StudySpec spec = patient4();
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec)), std::nullopt);
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Relatório EENM-PID")), qPrintable(text.left(300)));
        QVERIFY(text.contains(QStringLiteral("Ganhos do PID")));
        QVERIFY(text.contains(QStringLiteral("Página 2")));
        QVERIFY(!text.contains(QStringLiteral("Settling time")));
    }

    void clinicianFieldsAndDates_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("sessionDate");
        QTest::addColumn<QStringList>("labels");
        QTest::newRow("en") << "en" << "March 5, 2026" << QStringList{"Prepared by", "Clinic", "Session date", "Signature"};
        QTest::newRow("pt_BR") << "pt_BR" << "5 de março de 2026"
                               << QStringList{"Elaborado por", "Clínica", "Data da sessão", "Assinatura"};
    }

    void clinicianFieldsAndDates()
    {
        QFETCH(QString, lang);
        QFETCH(QString, sessionDate);
        QFETCH(QStringList, labels);
        QVERIFY(widgets::installTranslations(lang));
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("record.pdf"));
        const eenm::StudySpec spec = patient4();
        widgets::ReportOptions options;
        options.generatedAt = QDateTime(QDate(2026, 12, 17), QTime(9, 30));
        options.clinician = {QStringLiteral("Dra. Helena Costa"), QStringLiteral("Clínica Escola de Fisioterapia"),
                             QDate(2026, 3, 5)};
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec), options), std::nullopt);
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Dra. Helena Costa")), qPrintable(text.left(600)));
        QVERIFY(text.contains(QStringLiteral("Clínica Escola de Fisioterapia")));
        for (const QString &label : labels)
            QVERIFY2(text.contains(label), qPrintable(label));
        // the session date in words on the first page and in every page's footer, which is never cut off
        QVERIFY2(text.count(sessionDate) >= pageCount(pdf) + 1, qPrintable(text));
        // no short numeric date such as 12/17/26 or 17/12/2026
        const QRegularExpressionMatch shortDate = QRegularExpression(QStringLiteral("\\b\\d{1,2}/\\d{1,2}/\\d{2,4}\\b")).match(text);
        QVERIFY2(!shortDate.hasMatch(), qPrintable(shortDate.captured(0)));
        QVERIFY(text.contains(widgets::reportDateText(options.generatedAt.date()))); // the report's own date, in words
    }

    /// The margins of the study's digital loop, each with its value as the window shows it, and the Bode figures.
    void reportHasTheMargins_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("heading");
        QTest::addColumn<QString>("figure");
        QTest::newRow("en") << "en" << "Stability margins" << "Figure 3. Bode magnitude";
        QTest::newRow("pt_BR") << "pt_BR" << "Margens de estabilidade" << "Figura 3. Módulo de Bode";
    }
    void reportHasTheMargins()
    {
        QFETCH(QString, lang);
        QFETCH(QString, heading);
        QFETCH(QString, figure);
        QVERIFY(widgets::installTranslations(lang));
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("margins.pdf"));
        const eenm::StudySpec spec = patient4();
        const eenm::StudyResult r = eenm::runStudy(spec);
        QVERIFY(r.margins.gainMargin && r.margins.phaseMarginDeg && r.margins.delayMarginS && r.margins.bandwidthRadS);
        QCOMPARE(widgets::writeEenmReport(pdf, spec, r), std::nullopt);
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains(heading), qPrintable(text));
        const std::vector<widgets::MarginRow> rows = widgets::marginRows(r.margins);
        QCOMPARE(int(rows.size()), 9);
        for (const widgets::MarginRow &row : rows) {
            QVERIFY2(text.contains(row.name), qPrintable(row.name));
            QVERIFY2(text.contains(row.value), qPrintable(row.value));
        }
        // the gain margin as a ratio and in dB, in the language's numbers
        const QLocale loc;
        QVERIFY(text.contains(loc.toString(*r.margins.gainMarginDb, 'f', 2) + QStringLiteral(" dB")));
        QVERIFY(text.contains(loc.toString(*r.margins.phaseMarginDeg, 'f', 1) + QStringLiteral("°")));
        QVERIFY2(text.contains(figure), qPrintable(text));
        QCOMPARE(pdfImagesCount(pdf), 0); // the Bode figures are vector too
    }

    void patientDocumentHasNoDeveloperText_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << "en";
        QTest::newRow("pt_BR") << "pt_BR";
    }

    void patientDocumentHasNoDeveloperText()
    {
        QFETCH(QString, lang);
        QVERIFY(widgets::installTranslations(lang));
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("full.pdf"));
        eenm::StudySpec spec = patient4();
        spec.simulation.outputLimitV = 0.08;
        eenm::RobustnessSpec family = eenm::robustnessAroundNominal(spec, 20.0, 20.0, 20.0);
        family.samples = 40;
        const widgets::RobustnessRun robustness = widgets::computeRobustnessRun(family, 20.0, 20.0, 20.0);
        eenm::FatigueSpec fatigue;
        fatigue.nominal = spec;
        fatigue.durationS = 30.0;
        fatigue.overTimeS = 20.0;
        const widgets::FatigueRun tiring = widgets::computeFatigueRun(fatigue);
        eenm::TimingSpec timingSpec;
        timingSpec.study = spec;
        timingSpec.jitterS = eenm::ParameterRange{0.0, 0.9 * spec.design.samplingTimeS};
        timingSpec.jitterRuns = 20;
        const widgets::TimingRun timing = widgets::computeTimingRun(timingSpec);
        QVERIFY2(timing.result.ok(), qPrintable(timing.result.error));
        widgets::ReportOptions options;
        options.robustness = &robustness;
        options.fatigue = &tiring;
        options.timing = &timing;
        eenm::StimulationSettings stimulation;
        stimulation.envelope.maxChargePerPhaseUc = 15.0; // the law's largest pulse, 20 uC, is refused
        stimulation.envelope.setBy = QStringLiteral("Dra. Ana Prado");
        spec.stimulation = stimulation;
        const widgets::StimulationRun pulses = widgets::computeStimulationRun(spec, stimulation);
        options.stimulation = &pulses;
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec), options), std::nullopt);
        const QString text = pdfText(pdf);
        // the stimulation section: who set the limits, every limit's margin, the refusal in words
        QVERIFY2(text.contains(QStringLiteral("Dra. Ana Prado")), qPrintable(text));
        QVERIFY2(text.contains(lang == QLatin1String("en") ? QStringLiteral("charge per phase 20 uC exceeds its limit of 15 uC")
                                                           : QStringLiteral("carga por fase de 20 uC excede o limite de 15 uC")),
                 qPrintable(text));
        QVERIFY2(text.contains(lang == QLatin1String("en") ? QStringLiteral("recruitment curve") : QStringLiteral("curva de recrutamento")),
                 qPrintable(text));
        QVERIFY(text.contains(lang == QLatin1String("en") ? QStringLiteral("Worst patient") : QStringLiteral("Pior paciente")));
        // the timing section, with the largest delay and the jitter runs
        QVERIFY2(text.contains(lang == QLatin1String("en") ? QStringLiteral("Largest delay that keeps it")
                                                           : QStringLiteral("Maior atraso que a mantém")),
                 qPrintable(text));
        QVERIFY(text.contains(lang == QLatin1String("en") ? QStringLiteral("20 runs, seed 1")
                                                          : QStringLiteral("20 simulações, semente 1")));
        for (const char *developer : {"docs/", ".md", "thesis eq.", "eq. 2.", "as printed", "% of Kp", "sensor units",
                                      "beta ", " xi ", " wn "})
            QVERIFY2(!text.contains(QLatin1String(developer)), developer);
        // units on the numbers that had none
        QVERIFY2(text.contains(QRegularExpression(QStringLiteral("\\d V (at|em) \\d"))), qPrintable(text)); // worst tracking error
        // the family's patients are named with the symbols and the language's numbers
        const QString decimal = lang == QLatin1String("en") ? QStringLiteral("\\.") : QStringLiteral(",");
        QVERIFY2(text.contains(QRegularExpression(QStringLiteral("β \\d+%1\\d+ N·s, ξ 0%1\\d+, ωn \\d+(%1\\d+)? rad/s")
                                                      .arg(decimal))),
                 qPrintable(text));
        if (lang == QLatin1String("pt_BR")) {
            // decimal commas everywhere but in the characters the stimulator receives
            const QRegularExpressionMatch point = QRegularExpression(QStringLiteral(".{30}\\d\\.\\d.{30}"))
                                                      .match(withoutFirmwareNotation(text));
            QVERIFY2(!point.hasMatch(), qPrintable(point.captured(0)));
        }
    }

    void configurationDigestIsTheSameInEveryLanguage()
    {
        // the preset's name is translated, the digest is not: the same configuration, the same SHA-256
        QStringList digests;
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("pt_BR")}) {
            QVERIFY(widgets::installTranslations(lang));
            eenm::StudySpec spec;
            spec.patient = *eenm::presetPatient(QStringLiteral("p4"));
            spec.simulation = eenm::firmwareSimulation();
            QTemporaryDir dir;
            const QString pdf = dir.filePath(QStringLiteral("p4.pdf"));
            QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec)), std::nullopt);
            const QString text = pdfText(pdf);
            QVERIFY(text.contains(spec.patient.name)); // the report shows the translated name
            digests.append(printedSha(text));
            QCOMPARE(digests.last().size(), 64);
        }
        QCOMPARE(digests[1], digests[0]);
    }

    void sectionsFlowWithoutHalfEmptyPages()
    {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("flow.pdf"));
        const eenm::StudySpec spec = patient4();
        QCOMPARE(widgets::writeEenmReport(pdf, spec, eenm::runStudy(spec)), std::nullopt);
        const QList<double> depths = contentDepths(pdf, dir.path());
        QVERIFY(!depths.isEmpty());
        for (int i = 0; i < depths.size(); ++i)
            QVERIFY2(depths[i] > 0.8, qPrintable(QStringLiteral("page %1 ends at %2 of its height").arg(i + 1).arg(depths[i])));
    }

    void unwritablePathIsExplained()
    {
        const eenm::StudySpec spec = patient4();
        const auto e = widgets::writeEenmReport(QStringLiteral("/nonexistent-dir/r.pdf"), spec, eenm::runStudy(spec));
        QVERIFY(e.has_value());
        QVERIFY(e->contains(QStringLiteral("/nonexistent-dir/r.pdf")));
    }

    void rehabctlReport()
    {
        QTemporaryDir dir;
        const QString patientPath = dir.filePath(QStringLiteral("p.json"));
        eenm::Patient p = patient4().patient;
        QCOMPARE(io::writePatientFile(patientPath, p), std::nullopt);
        const QString pdf = dir.filePath(QStringLiteral("cli.pdf"));
        QProcess proc;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM")); // rehabctl must pick offscreen by itself
        proc.setProcessEnvironment(env);
        proc.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                   {QStringLiteral("report"), QStringLiteral("--patient"), patientPath, QStringLiteral("--firmware"),
                    QStringLiteral("--lang"), QStringLiteral("pt_BR"), QStringLiteral("--out"), pdf});
        QVERIFY(proc.waitForFinished(60000));
        QCOMPARE(proc.exitCode(), 0);
        QVERIFY(QString::fromUtf8(proc.readAllStandardOutput()).contains(pdf));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Ana Ribeiro")));
        QVERIFY(text.contains(QStringLiteral("Relatório EENM-PID")));

        // the clinician's fields from the command line
        const QString signedPdf = dir.filePath(QStringLiteral("signed.pdf"));
        QProcess clinician;
        clinician.setProcessEnvironment(env);
        clinician.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                        {QStringLiteral("report"), QStringLiteral("--patient"), patientPath, QStringLiteral("--lang"),
                         QStringLiteral("pt_BR"), QStringLiteral("--prepared-by"), QStringLiteral("Dra. Helena Costa"),
                         QStringLiteral("--clinic"), QStringLiteral("Clínica Escola"), QStringLiteral("--session-date"),
                         QStringLiteral("2026-03-05"), QStringLiteral("--out"), signedPdf});
        QVERIFY(clinician.waitForFinished(60000));
        QCOMPARE(clinician.exitCode(), 0);
        const QString signedText = pdfText(signedPdf);
        QVERIFY2(signedText.contains(QStringLiteral("Elaborado por")), qPrintable(signedText.left(600)));
        QVERIFY(signedText.contains(QStringLiteral("Dra. Helena Costa")));
        QVERIFY(signedText.contains(QStringLiteral("Clínica Escola")));
        QVERIFY(signedText.contains(QStringLiteral("5 de março de 2026")));
        // the same file in English: the same configuration digest
        const QString englishPdf = dir.filePath(QStringLiteral("english.pdf"));
        QProcess english;
        english.setProcessEnvironment(env);
        english.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                      {QStringLiteral("report"), QStringLiteral("--patient"), patientPath, QStringLiteral("--lang"),
                       QStringLiteral("en"), QStringLiteral("--out"), englishPdf});
        QVERIFY(english.waitForFinished(60000));
        QCOMPARE(english.exitCode(), 0);
        QCOMPARE(printedSha(pdfText(englishPdf)), printedSha(signedText));
        QCOMPARE(printedSha(signedText).size(), 64);

        QProcess badDate;
        badDate.setProcessEnvironment(env);
        badDate.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"),
                      {QStringLiteral("report"), QStringLiteral("--preset"), QStringLiteral("p4"), QStringLiteral("--session-date"),
                       QStringLiteral("17/12/26"), QStringLiteral("--out"), dir.filePath(QStringLiteral("bad.pdf"))});
        QVERIFY(badDate.waitForFinished(60000));
        QCOMPARE(badDate.exitCode(), 2);
        QVERIFY(QString::fromUtf8(badDate.readAllStandardError()).contains(QStringLiteral("--session-date")));

        QProcess bad;
        bad.setProcessEnvironment(env);
        bad.start(QStringLiteral(REHAB_BIN_DIR "/rehabctl"), {QStringLiteral("report"), QStringLiteral("--preset"),
                                                              QStringLiteral("p4")});
        QVERIFY(bad.waitForFinished(60000));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains(QStringLiteral("--out")));
    }

    void workbenchWithoutDisplayWritesTheAverageReport()
    {
        QTemporaryDir dir;
        QProcess proc;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char *v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(QLatin1String(v));
        proc.setProcessEnvironment(env);
        proc.setWorkingDirectory(dir.path());
        proc.start(QStringLiteral(REHAB_BIN_DIR "/rehab-workbench"), {QStringLiteral("--lang"), QStringLiteral("en")});
        QVERIFY(proc.waitForFinished(60000));
        QCOMPARE(proc.exitCode(), 0);
        const QString pdf = dir.filePath(QStringLiteral("eenm-report-average-patient.pdf"));
        QVERIFY(QString::fromUtf8(proc.readAllStandardOutput()).contains(pdf));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("Average patient (EENM-PID program)")));
        QVERIFY(text.contains(QStringLiteral("3.5716e-003"))); // Kp of the average patient, te = 4 s
    }
};

QTEST_MAIN(TestEenmReport)
#include "tst_eenm_report.moc"
