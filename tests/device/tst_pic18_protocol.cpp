// SPDX-License-Identifier: GPL-3.0-or-later
// The push engine without a port: bytes and time in, bytes out, against a scripted board.
#include "core/device/pic18_protocol.h"
#include "firmware_text.h"

#include <QTest>

using namespace rehab::device;
using namespace rehab::device::test;

namespace {
Pic18Config thesisConfig() // figures 4.14 and 4.15
{
    Pic18Config c;
    c[Pic18Field::Ts] = "1.0000e-003";
    c[Pic18Field::Kp] = "7.1660e-003";
    c[Pic18Field::Ki] = "7.5563e-002";
    c[Pic18Field::Kd] = "3.6080e-004";
    c[Pic18Field::Y] = "1.0000e-000";
    c[Pic18Field::N] = "10000";
    c[Pic18Field::T0con] = "08";
    return c;
}

/// A scripted board: answers the engine as the firmware would, 41 ms per character.
struct Script {
    Pic18PushEngine engine;
    qint64 now = 0;
    QByteArray sent;

    explicit Script(Pic18ProtocolOptions o = {})
        : engine(o)
    {
    }
    QByteArray take()
    {
        const QByteArray out = engine.takeOutgoing();
        sent += out;
        return out;
    }
    void feed(const QByteArray &b, qint64 afterMs = 1)
    {
        now += afterMs;
        engine.onTick(now);
        engine.onBytes(b, now);
    }
    void wait(qint64 ms)
    {
        for (qint64 t = 0; t < ms; t += 5) {
            now += 5;
            engine.onTick(now);
        }
    }
    /// Prompt, `C`, then characters until `stopAt` have been echoed (all when -1).
    bool runTo(const Pic18Config &c, int stopAt = -1)
    {
        engine.start(c, now);
        feed(configPrompt());
        if (take() != "C")
            return false;
        feed(latin1("\rIniciando configuração do Controlador PID.\r"));
        const QByteArray push = c.pushBytes();
        for (int i = 0; i < Pic18TotalChars; ++i) {
            if (stopAt >= 0 && i == stopAt)
                return true;
            for (Pic18Field f : Pic18Fields)
                if (fieldPushOffset(f) == i) {
                    if (!take().isEmpty())
                        return false; // nothing may go out before the field's prompt
                    feed(fieldPrompt(f), 20);
                }
            const QByteArray ch = take();
            if (ch != push.mid(i, 1))
                return false; // exactly one character, the right one
            if (!take().isEmpty())
                return false;
            feed(ch, 21); // its echo
        }
        return true;
    }
};
} // namespace

class TstPic18Protocol : public QObject {
    Q_OBJECT
private slots:
    void verifiedPush()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig()));
        QCOMPARE(s.engine.confirmedChars(), Pic18TotalChars);
        QCOMPARE(s.engine.state(), Pic18PushEngine::State::WaitReadout);
        s.feed(firmwareReadout(thesisConfig()), 1500);
        QVERIFY(s.engine.finished());
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Verified);
        QCOMPARE(s.sent, QByteArray("C") + thesisConfig().pushBytes());
        QVERIFY(s.engine.result().timing.lastEchoMs > s.engine.result().timing.firstCharMs);
    }

    void readoutDiffers()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig()));
        Pic18Config board = thesisConfig();
        board[Pic18Field::Ki] = "7.5563e-003";
        s.feed(firmwareReadout(board, {true, true, true, true, true, true, false}));
        const Pic18PushResult &r = s.engine.result();
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::NotVerified);
        QCOMPARE(int(r.verification->differences.size()), 2);
        QVERIFY(r.message.contains(QLatin1String("Ki (sent 7.5563e-002, the board holds 7.5563e-003)")));
        QVERIFY(r.message.contains(QLatin1String("T0CON (sent 08, not stored")));
    }

    void echoMismatchStops()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig(), 13));
        const QByteArray ch = s.take(); // Kp = 7.1660e-003: its third character
        QCOMPARE(ch, QByteArray("1"));
        s.feed("0", 21);
        const Pic18PushResult &r = s.engine.result();
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY2(r.error.contains(QLatin1String("Echo mismatch at Kp character 3 of 11")), qPrintable(r.error));
        QVERIFY(r.boardState.contains(QLatin1String("PARTIAL")));
        QVERIFY(r.boardState.contains(QLatin1String("Stored as sent: TS.")));
        QVERIFY(r.boardState.contains(QLatin1String("Not written: Ki, Kd, Y, N, T0CON")));
        s.wait(1000);
        QVERIFY(s.take().isEmpty()); // nothing more is sent
    }

    void echoMismatchSaysWhatTheBoardStored_data()
    {
        QTest::addColumn<int>("at");
        QTest::addColumn<QByteArray>("echo");
        QTest::addColumn<QString>("error");
        QTest::addColumn<QString>("state");
        // The virtual board's corrupt:N flips the lowest bit: TS = 1.0000e-003, its 4th character '0' echoed '1'.
        QTest::newRow("TS char 4") << 3 << QByteArray("1")
                                   << "Echo mismatch at TS character 4 of 11: sent '0', the board echoed '1', which is "
                                      "what it stored in EEPROM; the push stopped there."
                                   << "TS is partly written (3 of 11 characters confirmed, then character 4 stored as "
                                      "'1' instead of '0'";
        QTest::newRow("Kp char 3") << 13 << QByteArray("0")
                                   << "Echo mismatch at Kp character 3 of 11: sent '1', the board echoed '0'"
                                   << "Kp is partly written (2 of 11 characters confirmed, then character 3 stored as "
                                      "'0' instead of '1'";
        QTest::newRow("T0CON char 2") << 61 << QByteArray("9") << "Echo mismatch at T0CON character 2 of 2: sent '8', the board echoed '9'"
                                      << "T0CON is partly written (1 of 2 characters confirmed, then character 2 stored "
                                         "as '9' instead of '8'";
    }
    void echoMismatchSaysWhatTheBoardStored()
    {
        QFETCH(int, at);
        QFETCH(QByteArray, echo);
        QFETCH(QString, error);
        QFETCH(QString, state);
        Script s;
        QVERIFY(s.runTo(thesisConfig(), at));
        QCOMPARE(s.take(), thesisConfig().pushBytes().mid(at, 1));
        s.feed(echo, 21);
        const Pic18PushResult &r = s.engine.result();
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY2(r.error.startsWith(error), qPrintable(r.error));
        QVERIFY2(r.boardState.contains(state), qPrintable(r.boardState));
        // Its echo came back: the message must not say the character went without one.
        QVERIFY2(!r.message.contains(QLatin1String("without its echo")), qPrintable(r.message));
        QVERIFY2(!r.message.contains(QLatin1String("may or may not")), qPrintable(r.message));
        QVERIFY(r.boardTouched);
    }

    void echoTimeout()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig(), 40));
        QCOMPARE(s.take().size(), 1);
        s.wait(Pic18Timeouts::EchoMs + 20);
        const Pic18PushResult &r = s.engine.result();
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY2(r.error.contains(QLatin1String("No echo for Kd character 8 of 11")), qPrintable(r.error));
        QVERIFY(r.boardState.contains(QLatin1String("one more sent without its echo")));
    }

    void cancelSaysWhatTheBoardHolds_data()
    {
        QTest::addColumn<int>("confirmed");
        QTest::addColumn<QString>("expected");
        QTest::newRow("before C") << -1 << "Nothing was sent";
        QTest::newRow("after C") << 0 << "TS is partly written (0 of 11";
        QTest::newRow("in TS") << 5 << "TS is partly written (5 of 11";
        QTest::newRow("after TS") << 11 << "Stored as sent: TS.";
        QTest::newRow("in N") << 57 << "Stored as sent: TS, Kp, Ki, Kd, Y. N is partly written (2 of 5";
        QTest::newRow("all echoed") << 62 << "readout was not checked";
    }
    void cancelSaysWhatTheBoardHolds()
    {
        QFETCH(int, confirmed);
        QFETCH(QString, expected);
        Script s;
        if (confirmed < 0) {
            s.engine.start(thesisConfig(), 0);
            s.wait(100);
        } else {
            QVERIFY(s.runTo(thesisConfig(), confirmed == Pic18TotalChars ? -1 : confirmed));
        }
        s.engine.cancel(s.now);
        const Pic18PushResult &r = s.engine.result();
        QCOMPARE(r.outcome, Pic18PushResult::Outcome::Cancelled);
        QVERIFY2(r.boardState.contains(expected), qPrintable(r.boardState));
        if (confirmed > 0 && confirmed < Pic18TotalChars)
            QVERIFY(r.boardState.contains(QLatin1String("PARTIAL")));
        s.take();
        s.feed(configPrompt());
        s.wait(Pic18Timeouts::MissedPromptMs + 100);
        QVERIFY(s.take().isEmpty()); // cancelled means silent
    }

    void normalModeBoot()
    {
        Script s;
        s.engine.start(thesisConfig(), 0);
        s.feed(firmwareReadout(thesisConfig()).left(60));
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY(s.engine.result().error.contains(QLatin1String("SW1")));
        QVERIFY(s.take().isEmpty());
    }

    void missedPromptSendsC()
    {
        Script s;
        s.engine.start(thesisConfig(), 0);
        s.wait(Pic18Timeouts::MissedPromptMs - 100);
        QVERIFY(s.take().isEmpty());
        s.wait(200);
        QCOMPARE(s.take(), QByteArray("C"));
        s.feed(latin1("\rIniciando configuração do Controlador PID.\r\rDigite o tempo de amostragem (TS): "));
        QCOMPARE(s.take(), QByteArray("1"));
    }

    void blindCLostThenPromptAnswered()
    {
        Script s;
        s.engine.start(thesisConfig(), 0);
        s.wait(Pic18Timeouts::MissedPromptMs + 10);
        QCOMPARE(s.take(), QByteArray("C"));
        s.wait(2000); // the board was off: the `C` was lost; now it boots
        s.feed(configPrompt());
        QVERIFY(s.take().isEmpty()); // give the first `C` time to be confirmed
        s.wait(Pic18Timeouts::RetryAfterPromptMs + 20);
        QCOMPARE(s.take(), QByteArray("C"));
        s.feed(latin1("\rIniciando configuração do Controlador PID.\r"));
        s.feed(fieldPrompt(Pic18Field::Ts), 20);
        QCOMPARE(s.take(), QByteArray("1"));
    }

    void blindCStoredAsACharacter()
    {
        Script s;
        s.engine.start(thesisConfig(), 0);
        s.wait(Pic18Timeouts::MissedPromptMs + 10);
        QCOMPARE(s.take(), QByteArray("C"));
        s.feed("C", 21); // an earlier, interrupted configuration took it as a character
        s.wait(300);
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY(s.engine.result().error.contains(QLatin1String("middle of an earlier configuration")));
    }

    void promptSplitAcrossReads()
    {
        Script s;
        s.engine.start(thesisConfig(), 0);
        const QByteArray prompt = configPrompt();
        for (char c : prompt.left(prompt.indexOf("'C'") + 1))
            s.feed(QByteArray(1, c), 1);
        QVERIFY(s.take().isEmpty());
        s.feed("C'");
        QCOMPARE(s.take(), QByteArray("C"));
    }

    void refusedConfigSendsNothing()
    {
        Script s;
        Pic18Config bad = thesisConfig();
        bad[Pic18Field::N] = "1000";
        s.engine.start(bad, 0);
        QVERIFY(s.engine.finished());
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY(s.engine.result().error.contains(QLatin1String("N must be exactly 5 characters")));
        QVERIFY(s.take().isEmpty());
    }

    void linkLost()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig(), 30));
        s.engine.onLinkLost(QStringLiteral("unplugged"), s.now);
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Failed);
        QVERIFY(s.engine.result().message.contains(QLatin1String("unplugged")));
        QVERIFY(s.engine.result().message.contains(QLatin1String("PARTIAL")));
    }

    void linkLostHasNoDoublePeriod()
    {
        Script s;
        QVERIFY(s.runTo(thesisConfig(), 5));
        s.engine.onLinkLost(QStringLiteral("Writing to /dev/ttyUSB0 failed: Input/output error."), s.now);
        const QString m = s.engine.result().message;
        QVERIFY2(m.startsWith(QLatin1String("The connection to the board was lost: Writing to /dev/ttyUSB0 failed: "
                                            "Input/output error. ")),
                 qPrintable(m));
        QVERIFY2(!m.contains(QLatin1String("..")), qPrintable(m));
        QVERIFY(s.engine.result().boardTouched);
    }

    void portThatDoesNotExist_data()
    {
        QTest::addColumn<QString>("port");
        QTest::addColumn<QString>("linkError");
        QTest::addColumn<QString>("expected");
        QTest::newRow("missing") << "/dev/no-such-tty-xyz"
                                 << "Cannot open /dev/no-such-tty-xyz: No such file or directory. Check the port name and "
                                    "that no other program uses it."
                                 << "Cannot open /dev/no-such-tty-xyz: no such port. Check the cable and the port name "
                                    "(rehabctl device ports, or ls /dev/ttyUSB*). Nothing was sent: the board keeps the "
                                    "configuration it had.";
        // It exists but cannot be opened (here: a directory): the link's reason, once, without "lost".
        QTest::newRow("exists") << "/tmp" << "Cannot open /tmp: Permission denied. Check that no other program uses it."
                                << "Cannot open /tmp: Permission denied. Check that no other program uses it. Nothing was "
                                   "sent: the board keeps the configuration it had.";
    }
    void portThatDoesNotExist()
    {
        QFETCH(QString, port);
        QFETCH(QString, linkError);
        QFETCH(QString, expected);
        Pic18PushEngine e;
        e.start(thesisConfig(), 0);
        e.onOpenFailed(port, linkError, 1);
        QVERIFY(e.finished());
        QCOMPARE(e.result().message, expected);
        QVERIFY(!e.result().boardTouched);

        Pic18ReadEngine r(1000);
        r.start(0);
        r.onOpenFailed(port, linkError, 1);
        QVERIFY(r.finished());
        QVERIFY(r.result().linkFailed);
        QCOMPARE(r.result().error + QStringLiteral(" Nothing was sent: the board keeps the configuration it had."), expected);
    }

    void thesisTranscript()
    {
        // The board's side of figures 4.13 to 4.15 as the thesis transcribes them (UTF-8, \n), echoes included.
        Script s;
        s.engine.start(thesisConfig(), 0);
        s.feed("Configuração do controlador PID.\n\nDigite 'C' caso realmente queira realizar a configuração do Controlador.");
        QCOMPARE(s.take(), QByteArray("C"));
        s.feed("\nIniciando configuração do Controlador PID.\n\n");
        const char *prompts[] = {"Digite o tempo de amostragem (TS): ", "\nDigite o ganho proporcional (Kp): ",
                                 "\nDigite o ganho integral (Ki): ", "\nDigite o ganho derivativo (Kd): ",
                                 "\nDigite o saída desejada (Y): ", "\nDigite o número de incrementos (N): ",
                                 "\nDigite a configuração do registrador TOCON:\n(08) --> 16 bits sem divisor de frequência\n"
                                 "(07) --> 16 bits com divisor de frequência igual a 256\n\n"};
        const QByteArray push = thesisConfig().pushBytes();
        int i = 0;
        for (Pic18Field f : Pic18Fields) {
            s.feed(prompts[static_cast<int>(f)], 20);
            for (int k = 0; k < fieldWidth(f); ++k, ++i) {
                const QByteArray ch = s.take();
                QCOMPARE(ch, push.mid(i, 1));
                s.feed(ch, 41);
            }
        }
        QCOMPARE(s.engine.state(), Pic18PushEngine::State::WaitReadout);
        s.feed(firmwareReadout(thesisConfig()));
        QCOMPARE(s.engine.result().outcome, Pic18PushResult::Outcome::Verified);
    }

    void readEngine()
    {
        Pic18ReadEngine e(1000);
        e.start(0);
        const QByteArray bytes = firmwareReadout(thesisConfig());
        e.onBytes(bytes.left(100), 10);
        QVERIFY(!e.finished());
        e.onTick(2000); // the readout has started: it may finish after the wait
        QVERIFY(!e.finished());
        e.onBytes(bytes.mid(100), 2100);
        QVERIFY(e.finished());
        QVERIFY(e.result().ok());
        QCOMPARE(e.result().readout->effective(), thesisConfig());

        Pic18ReadEngine silent(1000);
        silent.start(0);
        silent.onTick(1001);
        QVERIFY(silent.finished());
        QVERIFY(silent.result().error.contains(QLatin1String("No boot readout")));
    }
};

QTEST_GUILESS_MAIN(TstPic18Protocol)
#include "tst_pic18_protocol.moc"
