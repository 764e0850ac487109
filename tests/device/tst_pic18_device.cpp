// SPDX-License-Identifier: GPL-3.0-or-later
// Integration over real pseudo-terminals: pushes to the virtual PIC18F4520, faults, the FIFO model, the next boot.
#include "core/device/pic18_session.h"
#include "virtual/pic18_device.h"
#include "firmware_text.h"

#include <QElapsedTimer>
#include <QSerialPort>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace rehab::device;
using namespace rehab::device::test;

namespace {
constexpr double FastScale = 0.1; ///< 10 times faster than the real board

Pic18Config designConfig() // patient 4, te = 4 s (as `rehabctl eenm design --preset p4` gives it)
{
    Pic18Values v;
    v.kp = 3.1725e-3;
    v.ki = 3.5784e-2;
    v.kd = 1.6860e-4;
    return *makePic18Config(v).config;
}
} // namespace

class TstPic18Device : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_n = 0;

    Pic18DeviceParams params(Pic18DeviceParams::Mode mode, double scale, const QString &eeprom)
    {
        Pic18DeviceParams p;
        p.linkPath = m_dir.filePath(QStringLiteral("pic%1").arg(++m_n));
        p.eepromPath = eeprom;
        p.mode = mode;
        p.timeScale = scale;
        p.powerUpWhenOpened = true;
        p.powerUpDelayMs = 50;
        p.simulateS = 1.0;
        return p;
    }
    static SerialSettings port(const Pic18DeviceParams &p)
    {
        SerialSettings s;
        s.portName = p.linkPath;
        return s;
    }
    /// Powers the board up in normal mode on the same EEPROM and reads its boot readout.
    Pic18ReadResult nextBoot(const QString &eeprom, double scale)
    {
        Pic18VirtualDevice board;
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Normal, scale, eeprom);
        if (auto e = board.start(p))
            return Pic18ReadResult{std::nullopt, *e};
        return Pic18Session::read(port(p), 10000);
    }

private slots:
    void pushVerifiedInRealTimeThenNextBoot()
    {
        const QString eeprom = m_dir.filePath(QStringLiteral("realtime.eeprom"));
        Pic18VirtualDevice board;
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, 1.0, eeprom);
        QVERIFY(!board.start(p));
        QElapsedTimer clock;
        clock.start();
        const Pic18PushResult r = Pic18Session::push(port(p), designConfig());
        const qint64 totalMs = clock.elapsed();
        QVERIFY2(r.verified(), qPrintable(r.message));
        QCOMPARE(r.confirmedChars, 62);
        const qint64 charsMs = r.timing.lastEchoMs - r.timing.firstCharMs;
        qInfo("real-time push: %lld ms in all (C at %lld ms; first character to last echo %lld ms, with the prompts; "
              "echo wait %.1f ms per character on average, %lld ms at most, %lld ms for the 62; 62 x 40 ms = 2480 ms); "
              "verified %lld ms after the last echo",
              totalMs, r.timing.cSentMs, charsMs, r.timing.echoWaitTotalMs / 62.0, r.timing.echoWaitMaxMs,
              r.timing.echoWaitTotalMs, r.timing.finishedMs - r.timing.lastEchoMs);
        QVERIFY2(r.timing.echoWaitTotalMs >= 62 * 40, "echoes came faster than the firmware's delay_ms(20) twice allows");
        QVERIFY2(charsMs >= 61 * 40, "the echoes came faster than the firmware's delay_ms(20) twice allows");
        QVERIFY(charsMs < 62 * 40 * 2);
        board.stop();

        // The exact byte layout of the firmware's EEPROM.
        const QByteArray image = Pic18VirtualDevice::readEepromFile(eeprom);
        const Pic18Config c = designConfig();
        QByteArray expected;
        for (Pic18Field f : Pic18Fields)
            expected += fieldMarker(f) + c[f];
        expected += '\0';
        QCOMPARE(image.left(Pic18EepromLayoutBytes), expected);
        QCOMPARE(image.at(Pic18EepromLayoutBytes), char(0xFF));

        // The next boot, in normal mode, shows the same configuration.
        const Pic18ReadResult next = nextBoot(eeprom, 1.0);
        QVERIFY2(next.ok(), qPrintable(next.error));
        QVERIFY(verifyReadout(designConfig(), *next.readout).verified);
        QCOMPARE((*next.readout)[Pic18Field::N].label, QStringLiteral("Y")); // the firmware's quirk
    }

    // The reset button: with resetOnOpen every new open of the link is a power-up, so push after push works on one
    // board (without it the second push never sees a prompt); reset() presses the button from any thread.
    void resetOnOpenAllowsPushAfterPush()
    {
        const QString eeprom = m_dir.filePath(QStringLiteral("reset.eeprom"));
        Pic18VirtualDevice board;
        Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, FastScale, eeprom);
        p.resetOnOpen = true;
        QVERIFY(!board.start(p));
        for (int k = 0; k < 2; ++k) {
            const Pic18PushResult r = Pic18Session::push(port(p), designConfig());
            QVERIFY2(r.verified(), qPrintable(QStringLiteral("push %1: %2").arg(k + 1).arg(r.message)));
        }
        QCOMPARE(board.status().powerUps, 2); // the first open powered it up, the second reset it
    }

    void resetButtonRestartsTheFirmware()
    {
        Pic18VirtualDevice board;
        Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Normal, FastScale, m_dir.filePath(QStringLiteral("button.eeprom")));
        p.powerUpWhenOpened = false;
        QVERIFY(!board.start(p));
        QTRY_VERIFY(board.status().booted);
        QCOMPARE(board.status().powerUps, 1);
        board.reset();
        QTRY_COMPARE(board.status().powerUps, 2);
        QTRY_VERIFY(board.status().booted);
    }

    void freshBoardRunsDefaults()
    {
        const Pic18ReadResult r = nextBoot(m_dir.filePath(QStringLiteral("fresh.eeprom")), FastScale);
        QVERIFY2(r.ok(), qPrintable(r.error));
        for (Pic18Field f : Pic18Fields)
            QVERIFY(!(*r.readout)[f].stored);
        QCOMPARE(r.readout->effective(), firmwareDefaults());
    }

    void faultGivesClearErrorAndPartialWarning_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<QString>("error");
        QTest::newRow("drop") << "drop:20" << "No echo for Kp character 10 of 11";
        QTest::newRow("corrupt") << "corrupt:20" << "Echo mismatch at Kp character 10 of 11";
        QTest::newRow("stop") << "stop:45" << "No echo for Y character 2 of 11";
        QTest::newRow("disconnect") << "disconnect:30" << "connection to the board was lost";
    }
    void faultGivesClearErrorAndPartialWarning()
    {
        QFETCH(QString, fault);
        QFETCH(QString, error);
        const QString eeprom = m_dir.filePath(QStringLiteral("fault-%1.eeprom").arg(QString(QTest::currentDataTag())));
        {
            Pic18VirtualDevice board;
            Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, FastScale, eeprom);
            p.fault = *parsePic18DeviceFault(fault);
            QVERIFY(!board.start(p));
            const Pic18PushResult r = Pic18Session::push(port(p), designConfig(), Pic18ProtocolOptions{}.scaled(FastScale));
            QCOMPARE(r.outcome, Pic18PushResult::Outcome::Failed);
            QVERIFY2(r.error.contains(error), qPrintable(r.error));
            QVERIFY2(r.boardState.contains(QLatin1String("PARTIAL")), qPrintable(r.boardState));
            QVERIFY(r.boardState.contains(QLatin1String("push again")));
        }
        // After a reset the board really holds a partial configuration, and verification says so.
        const Pic18ReadResult next = nextBoot(eeprom, FastScale);
        QVERIFY2(next.ok(), qPrintable(next.error));
        const VerificationResult v = verifyReadout(designConfig(), *next.readout);
        QVERIFY(!v.verified);
        QVERIFY(v.message.contains(QLatin1String("partial or different configuration")));
        QVERIFY(v.message.contains(QLatin1String("defaults")));
        QCOMPARE(v.differences.front().field, fault.startsWith(QLatin1String("stop")) ? Pic18Field::Y
                                              : fault.startsWith(QLatin1String("disconnect")) ? Pic18Field::Ki
                                                                                              : Pic18Field::Kp);
    }

    void unpacedSenderLosesCharacters()
    {
        Pic18VirtualDevice board;
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, FastScale, m_dir.filePath(QStringLiteral("unpaced.eeprom")));
        QVERIFY(!board.start(p));
        QSerialPort sp;
        sp.setPortName(p.linkPath);
        QVERIFY2(sp.open(QIODevice::ReadWrite), qPrintable(sp.errorString()));
        QByteArray in;
        const auto readUntil = [&](QByteArrayView anchor) {
            QElapsedTimer t;
            t.start();
            while (!in.contains(anchor) && t.elapsed() < 5000)
                if (sp.waitForReadyRead(50))
                    in += sp.readAll();
            return in.contains(anchor);
        };
        QVERIFY(readUntil("Controlador. "));
        sp.write("C");
        QVERIFY(readUntil("(TS): "));
        in.clear();
        sp.write("1.0000e-003"); // all 11 at once, no pacing
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 1500) // 11 characters would need 11 x 41 ms x 0.1 = 0.45 s
            if (sp.waitForReadyRead(50))
                in += sp.readAll();
        // The first is read at once, two wait in the FIFO, the fourth overruns it and the receiver stops.
        const Pic18DeviceStatus st = board.status();
        QVERIFY2(in == "1.0", qPrintable(QStringLiteral("echoes \"%1\", %2 lost, %3 stored").arg(QString::fromLatin1(in)).arg(st.bytesLost).arg(st.configCharsStored)));
        QVERIFY(st.overrun);
        QCOMPARE(st.bytesLost, 8);
        QCOMPARE(st.configCharsStored, 3);
    }

    void missedPromptIsRecoveredWithC()
    {
        Pic18VirtualDevice board;
        Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, FastScale, m_dir.filePath(QStringLiteral("missed.eeprom")));
        p.powerUpWhenOpened = false;
        p.powerUpDelayMs = 0; // the board is already waiting at its prompt when the port opens
        QVERIFY(!board.start(p));
        QTRY_VERIFY_WITH_TIMEOUT(board.status().booted, 2000);
        QTest::qWait(200);
        const Pic18PushResult r = Pic18Session::push(port(p), designConfig(), Pic18ProtocolOptions{}.scaled(FastScale));
        QVERIFY2(r.verified(), qPrintable(r.message));
        QVERIFY(r.timing.cSentMs >= Pic18ProtocolOptions{}.scaled(FastScale).missedPromptMs);
    }

    void normalModeIsReported()
    {
        Pic18VirtualDevice board;
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Normal, FastScale, m_dir.filePath(QStringLiteral("normal.eeprom")));
        QVERIFY(!board.start(p));
        const Pic18PushResult r = Pic18Session::push(port(p), designConfig(), Pic18ProtocolOptions{}.scaled(FastScale));
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY(r.error.contains(QLatin1String("SW1")));
        QVERIFY(r.boardState.contains(QLatin1String("Nothing was sent")));
    }

    void cancelMidPush()
    {
        Pic18VirtualDevice board;
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Config, FastScale, m_dir.filePath(QStringLiteral("cancel.eeprom")));
        QVERIFY(!board.start(p));
        Pic18Session session;
        std::optional<Pic18PushResult> result;
        connect(&session, &Pic18Session::pushFinished, this, [&](const Pic18PushResult &r) { result = r; });
        connect(&session, &Pic18Session::progress, this, [&](int done, int, const QString &) {
            if (done == 15)
                session.cancel();
        });
        session.startPush(port(p), designConfig(), Pic18ProtocolOptions{}.scaled(FastScale));
        QTRY_VERIFY_WITH_TIMEOUT(result.has_value(), 5000);
        QCOMPARE(result->outcome, Pic18PushResult::Outcome::Cancelled);
        QCOMPARE(result->confirmedChars, 15);
        QVERIFY2(result->boardState.contains(QLatin1String("Stored as sent: TS.")), qPrintable(result->boardState));
        QVERIFY(result->boardState.contains(QLatin1String("Kp is partly written (4 of 11")));
        QVERIFY(result->boardState.contains(QLatin1String("one more sent without its echo")));
        QTest::qWait(100);
        // The 16th was written to the port as the user cancelled: the board may or may not have got it.
        const int stored = board.status().configCharsStored;
        QVERIFY2(stored == 15 || stored == 16, qPrintable(QString::number(stored)));
    }

    void serialLinkReportsOneErrorPerConnection()
    {
        SerialLink link;
        QSignalSpy errors(&link, &SerialLink::errorOccurred);
        QSignalSpy connected(&link, &SerialLink::connected);
        SerialSettings missing;
        missing.portName = m_dir.filePath(QStringLiteral("no-such-port"));
        QVERIFY(!link.open(missing));
        QCOMPARE(errors.count(), 1);
        QCOMPARE(connected.count(), 0);
        QVERIFY(errors.at(0).at(0).toString().contains(QLatin1String("Cannot open")));

        auto board = std::make_unique<Pic18VirtualDevice>();
        const Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Normal, FastScale, QString());
        QVERIFY(!board->start(p));
        errors.clear();
        QVERIFY(link.open(port(p)));
        QCOMPARE(connected.count(), 1);
        QCOMPARE(link.settings().baudRate, 9600);
        board.reset(); // powered off: the pseudo-terminal goes away
        QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 1, 3000);
        QTest::qWait(200);
        QCOMPARE(errors.count(), 1);
        QVERIFY(!link.isOpen());
    }

    void refusesToReplaceAFile()
    {
        QFile f(m_dir.filePath(QStringLiteral("plainfile")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        Pic18VirtualDevice board;
        Pic18DeviceParams p = params(Pic18DeviceParams::Mode::Normal, 1.0, QString());
        p.linkPath = f.fileName();
        const auto e = board.start(p);
        QVERIFY(e.has_value());
        QVERIFY(e->contains(QLatin1String("not a link")));
    }
};

QTEST_GUILESS_MAIN(TstPic18Device)
#include "tst_pic18_device.moc"
