// SPDX-License-Identifier: GPL-3.0-or-later
// Fails when a user-visible source string has no finished pt_BR translation, and checks the compiled-in one loads.
#include "core/device/pic18_config.h"
#include "core/eenm/pid_design.h"
#include "widgets/translations.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

class TestTranslations : public QObject {
    Q_OBJECT

    /// Sources of the messages lupdate leaves unfinished (or empty) in `ts`.
    static QStringList untranslated(const QString &ts, int *total)
    {
        QFile f(ts);
        if (!f.open(QIODevice::ReadOnly))
            return {QStringLiteral("cannot open ") + ts};
        QXmlStreamReader xml(&f);
        QStringList missing;
        QString context, source;
        *total = 0;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            if (xml.name() == QLatin1String("name"))
                context = xml.readElementText();
            else if (xml.name() == QLatin1String("source"))
                source = xml.readElementText();
            else if (xml.name() == QLatin1String("translation")) {
                ++*total;
                const QString type = xml.attributes().value(QLatin1String("type")).toString();
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                if (type == QLatin1String("unfinished") || text.trimmed().isEmpty())
                    missing << context + QStringLiteral(": ") + source;
            }
        }
        if (xml.hasError())
            missing << QStringLiteral("XML error: ") + xml.errorString();
        return missing;
    }

private slots:
    void everySourceStringIsTranslated()
    {
        // lupdate the committed translation against today's sources in a copy; new strings come out unfinished
        QTemporaryDir dir;
        const QString copy = dir.filePath(QStringLiteral("rehab_pt_BR.ts"));
        QVERIFY(QFile::copy(QStringLiteral(REHAB_SOURCE_DIR "/translations/rehab_pt_BR.ts"), copy));
        QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
        QProcess lupdate;
        lupdate.setWorkingDirectory(QStringLiteral(REHAB_SOURCE_DIR));
        lupdate.start(QStringLiteral(REHAB_LUPDATE), {QStringLiteral("-no-obsolete"), QStringLiteral("-locations"),
                                                      QStringLiteral("none"), QStringLiteral("-silent"), QStringLiteral("-I"), QStringLiteral("."),
                                                      QStringLiteral("core"), QStringLiteral("widgets"),
                                                      QStringLiteral("app"), QStringLiteral("-ts"), copy});
        QVERIFY(lupdate.waitForFinished(120000));
        QCOMPARE(lupdate.exitCode(), 0);
        int total = 0;
        const QStringList missing = untranslated(copy, &total);
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("%1 strings without pt_BR translation:\n  ")
                                                   .arg(missing.size()) +
                                               missing.join(QStringLiteral("\n  "))));
        QVERIFY(total > 300); // the whole UI, core and report were scanned
    }

    void committedFileHasNoUnfinishedEntries()
    {
        int total = 0;
        const QStringList missing = untranslated(QStringLiteral(REHAB_SOURCE_DIR "/translations/rehab_pt_BR.ts"), &total);
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QLatin1Char('\n'))));
    }

    void compiledTranslationLoads()
    {
        QVERIFY(rehab::widgets::installTranslations(QStringLiteral("pt_BR")));
        QCOMPARE(QCoreApplication::translate("rehab::eenm", "Average patient (EENM-PID program)"),
                 QStringLiteral("Paciente médio (programa EENM-PID)"));
        QCOMPARE(QCoreApplication::translate("rehab::widgets::MainWindow", "&File"), QStringLiteral("&Arquivo"));
        QVERIFY(rehab::widgets::installTranslations(QStringLiteral("en")));
        QCOMPARE(QCoreApplication::translate("rehab::widgets::MainWindow", "&File"), QStringLiteral("&File"));
        QVERIFY(!rehab::widgets::installTranslations(QStringLiteral("xx_YY")));
    }

    void coreMessagesComeOutTranslated()
    {
        // Core files call a file-local tr(); lupdate files those strings under the class or namespace around
        // each call, and the lookup must find them there.
        QVERIFY(rehab::widgets::installTranslations(QStringLiteral("pt_BR")));
        rehab::device::Pic18Values v;
        v.kp = -1e-3;
        const QString device = rehab::device::makePic18Config(v).error;
        rehab::eenm::DesignSpec spec;
        spec.samplingTimeS = 0.0;
        const QString design = rehab::eenm::designPid(rehab::eenm::Patient{}, spec).error;
        QVERIFY(rehab::widgets::installTranslations(QStringLiteral("en")));
        QVERIFY2(device.contains(QStringLiteral("Nada foi enviado")), qPrintable(device));
        QVERIFY2(design.contains(QStringLiteral("amostragem")) || design.contains(QStringLiteral("Ts deve")), qPrintable(design));
    }

    void languageResolution()
    {
        QCOMPARE(rehab::widgets::resolveLanguage(QStringLiteral("pt_BR")), QStringLiteral("pt_BR"));
        QCOMPARE(rehab::widgets::resolveLanguage(QStringLiteral("en")), QStringLiteral("en"));
        QLocale::setDefault(QLocale(QLocale::Portuguese, QLocale::Brazil));
        QCOMPARE(rehab::widgets::resolveLanguage(QString()), QStringLiteral("pt_BR"));
        QLocale::setDefault(QLocale::c());
        QCOMPARE(rehab::widgets::resolveLanguage(QString()), QStringLiteral("en"));
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
