// SPDX-License-Identifier: GPL-3.0-or-later
// The boot readout parser on the thesis's own transcript (figure 4.12), the real firmware's quirks and damaged input.
#include "core/device/readout_parser.h"
#include "firmware_text.h"

#include <QTest>

using namespace rehab::device;
using namespace rehab::device::test;

namespace {
/// Figure 4.12 of the thesis as transcribed (UTF-8, \n line ends, "N =" and "TOCOM =", "parâmetro O").
const char *Figure412 = "Virtual Terminal\n"
                        "Iniciando leitura do parâmetro TS da EEPROM\n"
                        "TS = 1.0000e-003\n"
                        "Iniciando leitura do parâmetro Kp da EEPROM\n"
                        "Kp = 4.7605e-003\n"
                        "Iniciando leitura do parâmetro Ki da EEPROM\n"
                        "Ki = 5.0198e-002\n"
                        "Iniciando leitura do parâmetro Kd da EEPROM\n"
                        "Kd = 2.3969e-004\n"
                        "Iniciando leitura do parâmetro Y da EEPROM\n"
                        "Y = 1.0000e-000\n"
                        "Iniciando leitura do parâmetro N da EEPROM\n"
                        "N = 10000\n"
                        "Iniciando leitura do parâmetro O da EEPROM\n"
                        "TOCOM = 08\n"
                        "Final da leitura dos parâmetros da EEPROM\n";

Pic18Config figureConfig()
{
    Pic18Config c;
    c[Pic18Field::Ts] = "1.0000e-003";
    c[Pic18Field::Kp] = "4.7605e-003";
    c[Pic18Field::Ki] = "5.0198e-002";
    c[Pic18Field::Kd] = "2.3969e-004";
    c[Pic18Field::Y] = "1.0000e-000";
    c[Pic18Field::N] = "10000";
    c[Pic18Field::T0con] = "08";
    return c;
}
} // namespace

class TstReadoutParser : public QObject {
    Q_OBJECT
private slots:
    void thesisFigure_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("utf-8 as transcribed") << QByteArray(Figure412);
        QTest::newRow("latin-1 with CR") << QString::fromUtf8(Figure412).toLatin1().replace('\n', '\r');
        QTest::newRow("CRLF") << QByteArray(Figure412).replace("\n", "\r\n");
    }
    void thesisFigure()
    {
        QFETCH(QByteArray, bytes);
        const ReadoutParseResult r = parseBootReadout(bytes);
        QVERIFY2(r.complete(), qPrintable(r.error));
        QCOMPARE(r.readout->effective(), figureConfig());
        QVERIFY(r.readout->allStored());
        QCOMPARE((*r.readout)[Pic18Field::N].label, QStringLiteral("N"));
        QCOMPARE((*r.readout)[Pic18Field::T0con].label, QStringLiteral("TOCOM"));
        QVERIFY(verifyReadout(figureConfig(), *r.readout).verified);
    }

    void realFirmwareLabels()
    {
        // The listing prints "Y =" for N and "T0CON =", and no end of line after a value.
        const QByteArray bytes = firmwareReadout(figureConfig());
        QVERIFY(bytes.contains("Y = 10000\r"));
        const ReadoutParseResult r = parseBootReadout(bytes);
        QVERIFY2(r.complete(), qPrintable(r.error));
        QCOMPARE(r.readout->effective(), figureConfig());
        QCOMPARE((*r.readout)[Pic18Field::N].label, QStringLiteral("Y"));
        QCOMPARE((*r.readout)[Pic18Field::N].value, QByteArray("10000"));
        QCOMPARE(r.endOffset, bytes.size());
    }

    void missingParametersUseDefaults()
    {
        const QByteArray bytes = firmwareReadout(figureConfig(), {true, true, false, true, true, false, false});
        const ReadoutParseResult r = parseBootReadout(bytes);
        QVERIFY2(r.complete(), qPrintable(r.error));
        QVERIFY(!(*r.readout)[Pic18Field::Ki].stored);
        const Pic18Config eff = r.readout->effective();
        QCOMPARE(eff[Pic18Field::Ki], QByteArray("7.4033e-002")); // ki_constante
        QCOMPARE(eff[Pic18Field::N], QByteArray("10000"));
        QCOMPARE(eff[Pic18Field::Kp], QByteArray("4.7605e-003"));
        const VerificationResult v = verifyReadout(figureConfig(), *r.readout);
        QVERIFY(!v.verified);
        QCOMPARE(int(v.differences.size()), 3);
        QCOMPARE(v.differences[0].field, Pic18Field::Ki);
        QVERIFY(v.message.contains(QLatin1String("Ki (sent 5.0198e-002, not stored")));
        QVERIFY(v.message.contains(QLatin1String("defaults")));
    }

    void differentValueIsNamed()
    {
        Pic18Config board = figureConfig();
        board[Pic18Field::Kd] = "2.3969e-00\xff";
        const ReadoutParseResult r = parseBootReadout(firmwareReadout(board));
        QVERIFY2(r.complete(), qPrintable(r.error));
        const VerificationResult v = verifyReadout(figureConfig(), *r.readout);
        QVERIFY(!v.verified);
        QCOMPARE(int(v.differences.size()), 1);
        QCOMPARE(v.differences[0].field, Pic18Field::Kd);
        QVERIFY2(v.message.contains(QLatin1String("2.3969e-00\\xff")), qPrintable(v.message));
        QVERIFY(v.message.contains(QLatin1String("partial or different configuration")));
    }

    void valueShortenedByAZeroByte()
    {
        Pic18Config board = figureConfig();
        board[Pic18Field::Kp] = "4.76"; // the EEPROM held a 0: strlen() stops there
        const ReadoutParseResult r = parseBootReadout(firmwareReadout(board));
        QVERIFY(r.complete());
        QCOMPARE((*r.readout)[Pic18Field::Kp].value, QByteArray("4.76"));
        QVERIFY(!verifyReadout(figureConfig(), *r.readout).verified);
    }

    void everyPrefixIsIncomplete()
    {
        const QByteArray bytes = firmwareReadout(figureConfig(), {true, false, true, true, true, true, true});
        for (qsizetype n = 0; n < bytes.size(); ++n) {
            const ReadoutParseResult r = parseBootReadout(bytes.first(n));
            if (r.status != ReadoutParseResult::Status::Incomplete)
                QFAIL(qPrintable(QStringLiteral("prefix of %1 bytes: status %2 (%3)").arg(n).arg(int(r.status)).arg(r.error)));
        }
        QVERIFY(parseBootReadout(bytes).complete());
    }

    void damaged_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        const QByteArray good = firmwareReadout(figureConfig());
        QByteArray wrongName = good;
        wrongName.replace("metro Ki da", "metro Kx da");
        QTest::newRow("header name damaged") << wrongName;
        QTest::newRow("began in the middle") << good.mid(good.indexOf("\rIniciando leitura do par\xe2metro Kp"));
        QByteArray noEquals = good;
        noEquals.replace("Kd = ", "Kd - ");
        QTest::newRow("value line without =") << noEquals;
        const qsizetype y = good.indexOf("\rIniciando leitura do par\xe2metro Y ");
        const qsizetype n = good.indexOf("\rIniciando leitura do par\xe2metro N ");
        QTest::newRow("a parameter missing entirely") << QByteArray(good.left(y) + good.mid(n));
        QTest::newRow("final line too early") << QByteArray(good.left(n) + latin1("\rFinal da leitura dos parâmetros da EEPROM\r"));
    }
    void damaged()
    {
        QFETCH(QByteArray, bytes);
        const ReadoutParseResult r = parseBootReadout(bytes);
        QCOMPARE(r.status, ReadoutParseResult::Status::Malformed);
        QVERIFY(!r.error.isEmpty());
        QVERIFY(!r.readout);
    }

    void noiseAroundIsIgnored()
    {
        const QByteArray bytes = QByteArray("\x00\xff garbage\r\r", 12) + firmwareReadout(figureConfig()) + "trailing";
        const ReadoutParseResult r = parseBootReadout(bytes);
        QVERIFY2(r.complete(), qPrintable(r.error));
        QCOMPARE(r.readout->effective(), figureConfig());
    }

    void printable()
    {
        QCOMPARE(printableValue(QByteArray("1.0e\xff\x01", 6)), QStringLiteral("1.0e\\xff\\x01"));
    }
};

QTEST_GUILESS_MAIN(TstReadoutParser)
#include "tst_readout_parser.moc"
