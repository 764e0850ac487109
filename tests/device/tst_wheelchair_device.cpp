// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual wheelchair DSP over real pseudo-terminals: handshake, push with verify, faults, bad frames, flash, telemetry.
#include "core/device/dsp_session.h"
#include "core/device/virtual/wheelchair_device.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {
/// A configuration different from the defaults in every parameter that can move freely.
ParamValues changedValues()
{
    ParamValues v = defaultParamValues();
    const auto &t = paramTable();
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (QByteArray(t[i].key).startsWith("sp_"))
            continue;
        v[i] = representable(t[i].type, std::min(t[i].maxValue, v[i] * 1.1 + 0.001));
    }
    v[std::size_t(findParam(QStringLiteral("sp_threshold")) - t.data())] = representable(ParamType::F32, 0.25);
    return v;
}

/// Sends raw bytes to the link and collects the frames that come back within ms.
std::vector<Frame> rawExchange(const QString &link, const QByteArray &bytes, int ms)
{
    std::vector<Frame> out;
    const int fd = ::open(QFile::encodeName(link).constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0)
        return out;
    termios t{};
    ::tcgetattr(fd, &t);
    cfmakeraw(&t);
    ::tcsetattr(fd, TCSANOW, &t);
    if (::write(fd, bytes.constData(), size_t(bytes.size())) != bytes.size()) {
        ::close(fd);
        return out;
    }
    FrameDecoder d;
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 10) > 0 && (p.revents & POLLIN)) {
            char buf[256];
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n > 0)
                for (const auto &e : d.feed(QByteArrayView(buf, n)))
                    if (e.frame)
                        out.push_back(*e.frame);
        }
    }
    ::close(fd);
    return out;
}
} // namespace

class TstWheelchairDevice : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString link() const { return m_dir.filePath(QStringLiteral("chair")); }
    QString flash() const { return m_dir.filePath(QStringLiteral("flash.bin")); }

    std::optional<QString> startDevice(WheelchairVirtualDevice &dev, WheelchairDeviceFault fault = {})
    {
        WheelchairDeviceParams p;
        p.linkPath = link();
        p.flashPath = flash();
        p.fault = fault;
        return dev.start(p);
    }

private slots:
    void init() { QFile::remove(flash()); }

    void handshake()
    {
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        DspSession s;
        const auto e = s.open(link());
        QVERIFY2(!e, e ? qPrintable(*e) : "");
        QCOMPARE(int(s.identity().protocolMajor), int(ProtocolMajor));
        QCOMPARE(s.identity().serial, QByteArray("VWC-0001"));
        QVERIFY(s.identity().capabilities & CapFlash);
        QCOMPARE(int(s.identity().paramCount), int(paramTable().size()));
        QString error;
        const auto values = s.readAll(&error);
        QVERIFY2(values, qPrintable(error));
        QCOMPARE(*values, defaultParamValues());
    }

    void pushVerifiesAndCommitSurvivesRestart()
    {
        const ParamValues wanted = changedValues();
        {
            WheelchairVirtualDevice dev;
            QVERIFY(!startDevice(dev));
            DspSession s;
            QVERIFY(!s.open(link()));
            QElapsedTimer clock;
            clock.start();
            const DspPushResult r = s.push(wanted);
            qInfo("push of %d parameters: %lld ms, %d retries", int(r.checks.size()), clock.elapsed(), r.retries);
            QVERIFY2(r.verified, qPrintable(r.error));
            QCOMPARE(r.flashHash, paramSetHash(wanted));
            QCOMPARE(dev.status().commits, 1);
        }
        WheelchairVirtualDevice again;
        QVERIFY(!startDevice(again));
        DspSession s;
        QVERIFY(!s.open(link()));
        QString error;
        const auto values = s.readAll(&error);
        QVERIFY2(values, qPrintable(error));
        QCOMPARE(*values, wanted);
        const auto h = s.hashes(&error);
        QVERIFY(h);
        QCOMPARE(h->flash, paramSetHash(wanted));
        QVERIFY(!h->dirty);
    }

    void uncommittedWritesAreLostAtPowerOff()
    {
        {
            WheelchairVirtualDevice dev;
            QVERIFY(!startDevice(dev));
            DspSession s;
            QVERIFY(!s.open(link()));
            const auto w = s.writeParam(3, 50.0);
            QVERIFY(w.value);
            QCOMPARE(w.value->value, 50.0);
            QString error;
            const auto h = s.hashes(&error);
            QVERIFY(h && h->dirty);
        }
        WheelchairVirtualDevice again;
        QVERIFY(!startDevice(again));
        DspSession s;
        QVERIFY(!s.open(link()));
        const auto r = s.readParam(3);
        QVERIFY(r.value);
        QCOMPARE(r.value->value, defaultParamValues()[2]);
    }

    void writeAnswersTheHeldValue()
    {
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        DspSession s;
        QVERIFY(!s.open(link()));
        auto r = s.writeParam(1, 3.0); // wheel radius above 0.5 m
        QVERIFY(r.value);
        QCOMPARE(int(r.value->status), int(WriteStatus::Clamped));
        QCOMPARE(r.value->value, double(0.5f));
        r = s.writeParam(24, 10000.0); // medium window clamped to 5000 ms: beyond long -> refused? no: long is 1500
        QVERIFY(r.value);
        QCOMPARE(int(r.value->status), int(WriteStatus::RefusedInconsistent));
        QCOMPARE(r.value->value, 1000.0);
        // A push with a value out of range is not committed.
        ParamValues v = defaultParamValues();
        v[0] = 0.9;
        const DspPushResult p = s.push(v);
        QVERIFY(!p.verified);
        QVERIFY(!p.committed);
        QVERIFY(p.error.contains(QLatin1String("wheel_radius_m")));
        QCOMPARE(dev.status().commits, 0);
    }

    void badFramesAreAnsweredAndNeverApplied()
    {
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        QByteArray badCrc = encodeFrame(Frame{0x03, 5, QByteArray(1, '\x03') + encodeValue(ParamType::F32, 50.0)});
        badCrc[6] = char(badCrc[6] ^ 0x10);
        const QByteArray unknown = encodeFrame(Frame{0x42, 6, {}});
        const QByteArray badPayload = encodeFrame(Frame{0x03, 7, QByteArray(2, '\x03')});
        const QByteArray unknownParam = encodeFrame(Frame{0x02, 8, QByteArray(1, '\x63')});
        const QByteArray badLength = QByteArray::fromHex("a5f0");
        const auto frames = rawExchange(link(), badCrc + unknown + badPayload + unknownParam + badLength, 300);
        std::map<int, int> codeBySeq;
        int badLengthNacks = 0;
        for (const Frame &f : frames) {
            QCOMPARE(int(f.type), int(MsgType::Nack));
            QCOMPARE(int(f.payload.size()), 2);
            if (std::uint8_t(f.payload[1]) == std::uint8_t(NackCode::BadLength))
                ++badLengthNacks;
            else
                codeBySeq[f.seq] = std::uint8_t(f.payload[1]);
        }
        QCOMPARE(codeBySeq[5], int(NackCode::BadCrc));
        QCOMPARE(codeBySeq[6], int(NackCode::UnknownType));
        QCOMPARE(codeBySeq[7], int(NackCode::BadPayload));
        QCOMPARE(codeBySeq[8], int(NackCode::UnknownParam));
        QCOMPARE(badLengthNacks, 1);
        DspSession s;
        QVERIFY(!s.open(link()));
        const auto r = s.readParam(3);
        QVERIFY(r.value);
        QCOMPARE(r.value->value, defaultParamValues()[2]); // the damaged write was not applied
    }

    void faults_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<bool>("verified");
        QTest::addColumn<QString>("message");
        QTest::newRow("drop") << QStringLiteral("drop:5") << true << QString();
        QTest::newRow("corrupt") << QStringLiteral("corrupt:5") << true << QString();
        QTest::newRow("stop") << QStringLiteral("stop:5") << false << QStringLiteral("no answer");
        QTest::newRow("disconnect") << QStringLiteral("disconnect:5") << false << QStringLiteral("link failed");
    }
    void faults()
    {
        QFETCH(QString, fault);
        QFETCH(bool, verified);
        QFETCH(QString, message);
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev, *parseWheelchairDeviceFault(fault)));
        DspSession s;
        QVERIFY(!s.open(link()));
        const ParamValues wanted = changedValues();
        const DspPushResult r = s.push(wanted);
        QCOMPARE(r.verified, verified);
        if (verified) {
            QVERIFY(r.retries >= 1); // the damaged or lost frame was sent again
            QCOMPARE(r.flashHash, paramSetHash(wanted));
        } else {
            QVERIFY2(r.error.contains(message), qPrintable(r.error));
            QVERIFY(r.error.contains(QLatin1String("Nothing was committed")));
            QVERIFY(!r.committed);
            QVERIFY(!QFile::exists(flash())); // no partial apply: the flash was never written
        }
    }

    void telemetryRate()
    {
        WheelchairDeviceParams p;
        p.linkPath = link();
        p.flowScript = parseFlowScript(QStringLiteral("0.2 forward\n"));
        QVERIFY(p.flowScript.error.isEmpty());
        WheelchairVirtualDevice dev;
        QVERIFY(!dev.start(p));
        DspSession s;
        QVERIFY(!s.open(link()));
        std::vector<TelemetrySample> got;
        connect(&s, &DspSession::telemetryReceived, this, [&](const TelemetrySample &t) { got.push_back(t); });
        QVERIFY(!s.setTelemetry(true));
        QElapsedTimer clock;
        clock.start();
        QTest::qWait(2000);
        const double seconds = clock.elapsed() / 1000.0;
        QVERIFY(!s.setTelemetry(false));
        const double rate = got.size() / seconds;
        qInfo("telemetry: %d samples in %.3f s = %.1f Hz (stated %d Hz)", int(got.size()), seconds, rate, 1000 / TelemetryPeriodMs);
        QVERIFY(rate > 0.9 * 1000.0 / TelemetryPeriodMs && rate < 1.1 * 1000.0 / TelemetryPeriodMs);
        for (std::size_t i = 1; i < got.size(); ++i)
            QCOMPARE(got[i].counter, got[i - 1].counter + 1);
        // The scripted puff (1 s: forward) was decoded and the wheels follow the reference.
        QVERIFY(!got.empty());
        const TelemetrySample &last = got.back();
        QCOMPARE(int(last.command), 1);
        QCOMPARE(int(last.commandCount), 1);
        QVERIFY(last.refLeftRadS > 0.5f);
        QVERIFY(std::abs(last.wheelLeftRadS - last.refLeftRadS) < 0.3f * last.refLeftRadS);
        QVERIFY(std::abs(last.wheelRightRadS - last.refRightRadS) < 0.3f * last.refRightRadS);
    }

    void liveFlowAndPulsesAreDecoded()
    {
        WheelchairDeviceParams p;
        p.linkPath = link();
        p.flowScript = parseFlowScript(QStringLiteral("0 0\n")); // the live flow overrides the script
        WheelchairVirtualDevice dev;
        QVERIFY(!dev.start(p));
        QTRY_VERIFY(dev.status().pulseFlow > 0.0); // published once the device's thread has loaded its parameters
        const double height = dev.status().pulseFlow;
        DspSession s;
        QVERIFY(!s.open(link()));
        std::vector<TelemetrySample> got;
        connect(&s, &DspSession::telemetryReceived, this, [&](const TelemetrySample &t) { got.push_back(t); });
        QVERIFY(!s.setTelemetry(true));
        QTest::qWait(300);
        // A held puff of about the medium window (1 s): forward.
        dev.setLiveFlow(height);
        QTest::qWait(1000);
        QVERIFY(!got.empty());
        QCOMPARE(double(got.back().flow), double(float(height))); // the sensor reads the live value, not the script
        dev.setLiveFlow(std::nullopt);
        QTRY_COMPARE_WITH_TIMEOUT(int(got.back().commandCount), 1, 2000);
        QCOMPARE(int(got.back().command), int(rehab::wheelchair::DriveCommand::Forward));
        QCOMPARE(double(got.back().flow), 0.0);
        // The exact pulse of "left" (a sip of the medium window).
        dev.sendPulse(rehab::wheelchair::DriveCommand::Left);
        QTRY_COMPARE_WITH_TIMEOUT(int(got.back().commandCount), 2, 3000);
        QCOMPARE(int(got.back().command), int(rehab::wheelchair::DriveCommand::Left));
        QCOMPARE(dev.status().commandsDecoded, 2);
        QVERIFY(!s.setTelemetry(false));
    }

    void flowScriptErrors()
    {
        QVERIFY(!parseFlowScript(QStringLiteral("1 0.5\n0.5 0.1\n")).error.isEmpty());
        QVERIFY(!parseFlowScript(QStringLiteral("1 sideways\n")).error.isEmpty());
        QVERIFY(parseFlowScript(QStringLiteral("# comment\n0 0\n1, 0.5\n2 left\n")).error.isEmpty());
        QVERIFY(!parseWheelchairDeviceFault(QStringLiteral("explode:3")));
    }

    void damagedFlashFallsBackToDefaults()
    {
        QFile f(flash());
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("RWCF garbage");
        f.close();
        QString why;
        QVERIFY(!WheelchairVirtualDevice::readFlashFile(flash(), &why));
        QVERIFY(!why.isEmpty());
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        DspSession s;
        QVERIFY(!s.open(link()));
        QString error;
        const auto v = s.readAll(&error);
        QVERIFY(v);
        QCOMPARE(*v, defaultParamValues());
    }
};

QTEST_GUILESS_MAIN(TstWheelchairDevice)
#include "tst_wheelchair_device.moc"
