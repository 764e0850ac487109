// SPDX-License-Identifier: GPL-3.0-or-later
// The PDF report, rendered offscreen: pdftotext finds the patient, gains and digest; pdftoppm renders every page.
#include "core/eenm/firmware_format.h"
#include "core/io/patient_file.h"
#include "core/io/study_json.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;

namespace {
QString run(const QString &program, const QStringList &args, int *exitCode = nullptr)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000))
        qFatal("%s did not finish", qPrintable(program));
    if (exitCode)
        *exitCode = p.exitCode();
    return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
}

QString pdfText(const QString &pdf)
{
    // one line of words: a phrase is found wherever the page wrapped it
    return run(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")}).simplified();
}

int pageCount(const QString &pdf)
{
    const QString info = run(QStringLiteral("pdfinfo"), {pdf});
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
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
        run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("50"), QStringLiteral("-png"), pdf,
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
        const QString images = run(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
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
