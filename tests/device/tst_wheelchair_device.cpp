// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual wheelchair DSP over real pseudo-terminals: handshake, push with verify, faults, bad frames, flash, telemetry.
#include "core/device/dsp_session.h"
#include "core/wheelchair/drive_simulator.h"
#include "virtual/chair_drive.h"
#include "virtual/chair_flash.h"
#include "virtual/wheelchair_device.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <numbers>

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

/// A raw client on the link: frames out, frames in, no session logic.
class RawClient {
public:
    explicit RawClient(const QString &link)
    {
        m_fd = ::open(QFile::encodeName(link).constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (m_fd >= 0) {
            termios t{};
            ::tcgetattr(m_fd, &t);
            cfmakeraw(&t);
            ::tcsetattr(m_fd, TCSANOW, &t);
        }
    }
    ~RawClient()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    bool ok() const { return m_fd >= 0; }
    bool send(const QByteArray &bytes) { return ::write(m_fd, bytes.constData(), size_t(bytes.size())) == bytes.size(); }
    bool send(MsgType type, std::uint8_t seq, const QByteArray &payload = {})
    {
        return send(encodeFrame(Frame{std::uint8_t(type), seq, payload}));
    }
    /// Reads for up to ms; stops early at the first non-telemetry frame when stopAtAnswer.
    void pump(int ms, bool stopAtAnswer = false)
    {
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < ms) {
            pollfd p{m_fd, POLLIN, 0};
            if (::poll(&p, 1, 2) > 0 && (p.revents & POLLIN)) {
                char buf[512];
                const ssize_t n = ::read(m_fd, buf, sizeof buf);
                bool answered = false;
                if (n > 0)
                    for (const auto &e : m_decoder.feed(QByteArrayView(buf, n)))
                        if (e.frame) {
                            if (e.frame->type == std::uint8_t(MsgType::TelemetryData)) {
                                telemetry.push_back(*decodeTelemetry(e.frame->payload));
                            } else {
                                answers.push_back(*e.frame);
                                answered = true;
                            }
                        }
                if (answered && stopAtAnswer)
                    return;
            }
        }
    }
    /// One request and its answer (nullopt after 250 ms of silence).
    std::optional<Frame> request(MsgType type, std::uint8_t seq, const QByteArray &payload = {})
    {
        answers.clear();
        if (!send(type, seq, payload))
            return std::nullopt;
        pump(250, true);
        if (answers.empty())
            return std::nullopt;
        return answers.front();
    }
    std::vector<Frame> answers;
    std::vector<TelemetrySample> telemetry;

private:
    int m_fd = -1;
    FrameDecoder m_decoder;
};

std::size_t indexOf(const char *key)
{
    return std::size_t(findParam(QString::fromLatin1(key)) - paramTable().data());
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

    /// HELLO negotiation (docs/dsp-protocol.md section 4): a 2.0 host facing a 1.0 chair (the virtual chair with
    /// `--protocol 1.0`) gets NACK VERSION_MISMATCH and says in words what is wrong and what to do; a 1.0 host's HELLO
    /// is answered by IDENTITY 1.0 with 27 parameters, and the new ids are unknown there.
    void olderChairIsRefusedInWords()
    {
        WheelchairVirtualDevice dev;
        WheelchairDeviceParams p;
        p.linkPath = link();
        p.protocolMajor = 1;
        QVERIFY(!dev.start(p));
        {
            DspSession s;
            const auto e = s.open(link());
            QVERIFY(e);
            QVERIFY2(e->contains(QStringLiteral("refused HELLO 2.0")) && e->contains(QStringLiteral("Update the chair's firmware"))
                         && e->contains(QStringLiteral("deceleration")),
                     qPrintable(*e));
        }
        RawClient raw(link());
        QVERIFY(raw.ok());
        const auto nack = raw.request(MsgType::Hello, 1, QByteArray::fromHex("0200"));
        QVERIFY(nack);
        QCOMPARE(int(nack->type), int(MsgType::Nack));
        QCOMPARE(nack->payload, QByteArray::fromHex("0107"));
        const auto hello = raw.request(MsgType::Hello, 2, QByteArray::fromHex("0100"));
        QVERIFY(hello && hello->type == std::uint8_t(MsgType::Identity));
        const auto id = decodeIdentity(hello->payload);
        QVERIFY(id);
        QCOMPARE(int(id->protocolMajor), 1);
        QCOMPARE(int(id->paramCount), 27);
        const auto unknown = raw.request(MsgType::Read, 3, QByteArray(1, char(28)));
        QVERIFY(unknown && unknown->type == std::uint8_t(MsgType::Nack));
        QCOMPARE(int(std::uint8_t(unknown->payload[1])), int(NackCode::UnknownParam));
        QCOMPARE(dev.status().ramHash, 0xa2b6af61u); // the 1.0 default set's hash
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

    /// A profile switch that raises the soft threshold above the chair's current hard level: the push turns the hard
    /// level off first, so the ascending writes are never refused on the way (soft 0.15 / hard 0.4 -> 0.6 / 0.8).
    void pushRaisesTheThresholdAboveTheOldHardLevel()
    {
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        DspSession s;
        QVERIFY(!s.open(link()));
        QVERIFY(s.writeParam(21, 0.15).value);
        const auto hard = s.writeParam(30, 0.4);
        QVERIFY(hard.value && hard.value->status == std::uint8_t(WriteStatus::Ok));
        ParamValues wanted = defaultParamValues();
        wanted[indexOf("sp_threshold")] = double(0.6f);
        wanted[indexOf("sp_hard_threshold")] = double(0.8f);
        const DspPushResult r = s.push(wanted);
        QVERIFY2(r.verified, qPrintable(r.error));
        QCOMPARE(r.flashHash, paramSetHash(wanted));
    }

    /// A chair updated to 2.0 boots its 1.x (format-2) record: the flash hash is the record's own, over its 27
    /// parameters, so HASH says dirty until the next COMMIT writes the 31 of 2.0 (docs/dsp-protocol.md section 7).
    void formerRecordBootsDirty()
    {
        const ParamValues v = defaultParamValues();
        QByteArray image = encodeChairFlashRecord(v, 3, ChairFlashFormat1);
        image.append(QByteArray(2 * ChairFlashSectorBytes - image.size(), char(0xFF)));
        {
            QFile f(flash());
            QVERIFY(f.open(QIODevice::WriteOnly));
            QCOMPARE(f.write(image), image.size());
        }
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        DspSession s;
        QVERIFY(!s.open(link()));
        QString error;
        const auto h = s.hashes(&error);
        QVERIFY2(h, qPrintable(error));
        QCOMPARE(h->flash, paramSetHash(ParamValues(v.begin(), v.begin() + 27)));
        QVERIFY(h->dirty);
        const auto c = s.commit(&error);
        QVERIFY2(c, qPrintable(error));
        const auto after = s.hashes(&error);
        QVERIFY(after && !after->dirty);
        QCOMPARE(after->flash, paramSetHash(v));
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

    /// sp_hard_threshold (protocol 2.0): a puff above it stops the chair at that sample, long before its window
    /// ends, and the pulse is not decoded again (a medium puff would otherwise be "forward").
    void hardPuffStopsAtOnce_data()
    {
        QTest::addColumn<double>("hard");
        QTest::newRow("hard level below the pulse: stop at once") << 0.5;
        QTest::newRow("no hard level: forward") << 0.0;
    }
    void hardPuffStopsAtOnce()
    {
        QFETCH(double, hard);
        WheelchairDeviceParams p;
        p.linkPath = link();
        p.flowScript = parseFlowScript(QStringLiteral("0 0\n"));
        WheelchairVirtualDevice dev;
        QVERIFY(!dev.start(p));
        DspSession s;
        QVERIFY(!s.open(link()));
        const auto w = s.writeParam(30, hard);
        QVERIFY2(w.error.isEmpty(), qPrintable(w.error));
        QVERIFY(w.value);
        QCOMPARE(w.value->value, double(float(hard)));
        std::vector<TelemetrySample> got;
        connect(&s, &DspSession::telemetryReceived, this, [&](const TelemetrySample &t) { got.push_back(t); });
        QVERIFY(!s.setTelemetry(true));
        QTRY_VERIFY(!got.empty());
        QTest::qWait(300); // the decoder's history before the pulse
        QElapsedTimer clock;
        clock.start();
        dev.sendPulse(rehab::wheelchair::DriveCommand::Forward); // a puff of 1 s at 0.6 of full scale
        QTRY_COMPARE_WITH_TIMEOUT(int(got.back().commandCount), 1, 3000);
        if (hard > 0.0) {
            QCOMPARE(int(got.back().command), int(rehab::wheelchair::DriveCommand::Stop));
            QVERIFY2(clock.elapsed() < 800, qPrintable(QString::number(clock.elapsed()))); // before the window could end
            QTest::qWait(1500); // the pulse ends: no "forward" after it
            QCOMPARE(int(got.back().commandCount), 1);
        } else {
            QCOMPARE(int(got.back().command), int(rehab::wheelchair::DriveCommand::Forward));
        }
        QVERIFY(!s.setTelemetry(false));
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

    // The virtual chair runs wheelchair::SpeedLoop: after a commanded step its telemetry (encoder speeds, references,
    // duties) follows `rehabctl wheelchair simulate`'s drive simulation within the encoder's resolution.
    void driveFollowsTheWorkbenchSimulation_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("pwmLimit");
        QTest::addColumn<double>("counts");   // tolerance on the wheel speeds, in encoder counts per period
        QTest::addColumn<double>("duty");     // tolerance on the duties
        QTest::addColumn<double>("decel");    // protocol 2.0's driving-profile parameters
        QTest::addColumn<double>("tremor");
        QTest::addColumn<bool>("turnWhileMoving");
        QTest::newRow("forward, defaults") << "forward@0" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 0.0 << false;
        QTest::newRow("backward") << "backward@0" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 0.0 << false;
        QTest::newRow("left turn") << "left@0" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 0.0 << false;
        // In and out of saturation the encoder's half-period lag moves the switching of the anti-windup by a period.
        QTest::newRow("forward, hard ramp, saturating 8 V PWM") << "forward@0" << 3.0 << 8.0 << 5.0 << 0.1 << 0.6 << 0.0 << false;
        QTest::newRow("stop on a gentle deceleration") << "forward@0,stop@1.5" << 0.6 << 24.0 << 2.0 << 0.02 << 0.2 << 0.0 << false;
        QTest::newRow("stop with 40 % tremor damping") << "forward@0,stop@1.5" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 40.0 << false;
        QTest::newRow("left while moving: stop, then turn") << "forward@0,left@1.5" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 0.0 << false;
        QTest::newRow("left while moving, allowed") << "forward@0,left@1.5" << 0.6 << 24.0 << 2.0 << 0.02 << 0.6 << 0.0 << true;
    }
    void driveFollowsTheWorkbenchSimulation()
    {
        QFETCH(QString, command);
        QFETCH(double, accel);
        QFETCH(double, pwmLimit);
        QFETCH(double, counts);
        QFETCH(double, duty);
        QFETCH(double, decel);
        QFETCH(double, tremor);
        QFETCH(bool, turnWhileMoving);
        ParamValues v = defaultParamValues();
        v[indexOf("max_accel_m_s2")] = representable(ParamType::F32, accel);
        v[indexOf("pwm_limit_v")] = representable(ParamType::F32, pwmLimit);
        v[indexOf("decel_m_s2")] = representable(ParamType::F32, decel);
        v[indexOf("tremor_damping_pct")] = representable(ParamType::F32, tremor);
        v[indexOf("turn_while_moving")] = turnWhileMoving ? 1.0 : 0.0;
        const auto commands = rehab::wheelchair::parseCommandList(command);
        QVERIFY2(commands.error.isEmpty(), qPrintable(commands.error));
        VirtualChairDrive drive(v);

        rehab::wheelchair::DriveSimParams sim;
        sim.chair.geometry = {paramValue(v, "wheel_radius_m"), paramValue(v, "track_width_m")};
        sim.chair.gearRatio = paramValue(v, "gear_ratio");
        sim.chair.pwmLimitV = paramValue(v, "pwm_limit_v");
        sim.chair.maxSpeedMS = paramValue(v, "max_speed_m_s");
        sim.chair.maxTurnRateRadS = paramValue(v, "max_turn_rate_rad_s");
        sim.chair.maxAccelerationMS2 = paramValue(v, "max_accel_m_s2");
        sim.chair.maxAngularAccelerationRadS2 = paramValue(v, "max_ang_accel_rad_s2");
        sim.speeds = {paramValue(v, "cruise_speed_m_s"), paramValue(v, "reverse_speed_m_s"), paramValue(v, "turn_rate_rad_s"),
                      turnWhileMoving};
        sim.decelerationMS2 = paramValue(v, "decel_m_s2");
        sim.tremorDampingPercent = paramValue(v, "tremor_damping_pct");
        sim.leftGains = rehab::control::PidGains{paramValue(v, "left_kp"), paramValue(v, "left_ki"), paramValue(v, "left_kd")};
        sim.rightGains = rehab::control::PidGains{paramValue(v, "right_kp"), paramValue(v, "right_ki"), paramValue(v, "right_kd")};
        sim.samplingTimeS = paramValue(v, "left_ts_s"); // the float32 period the DSP runs
        sim.durationS = 4.0;
        sim.recordEveryS = 0.02;
        const auto r = rehab::wheelchair::simulateDrive(sim, commands.commands);
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        // One encoder count per period, at the wheel: the resolution of the chair's measured speed.
        const double countRadS = 2.0 * std::numbers::pi / ChairEncoderCountsPerRev / 1e-3 / sim.chair.gearRatio;
        double worstSpeed = 0.0, worstDuty = 0.0, worstRef = 0.0;
        std::size_t next = 0;
        for (const auto &s : r.trace) {
            // A command at t reaches the loop period at or after t, as in the simulation.
            for (; next < commands.commands.size() && commands.commands[next].tS <= s.tS + 1e-9; ++next) {
                drive.advanceTo(commands.commands[next].tS - 0.5 * sim.samplingTimeS);
                drive.command(commands.commands[next].command);
            }
            drive.advanceTo(s.tS);
            const VirtualChairDrive::State d = drive.state();
            worstSpeed = std::max({worstSpeed, std::abs(d.wheelLeftRadS - s.wheel.leftRadS), std::abs(d.wheelRightRadS - s.wheel.rightRadS)});
            worstRef = std::max({worstRef, std::abs(d.refLeftRadS - s.wheelReference.leftRadS),
                                 std::abs(d.refRightRadS - s.wheelReference.rightRadS)});
            worstDuty = std::max({worstDuty, std::abs(d.dutyLeft - s.leftVoltage / sim.chair.pwmLimitV),
                                  std::abs(d.dutyRight - s.rightVoltage / sim.chair.pwmLimitV)});
        }
        qInfo("worst differences: wheel speed %.4f rad/s (%.2f counts), reference %.2g rad/s, duty %.4f", worstSpeed,
              worstSpeed / countRadS, worstRef, worstDuty);
        QVERIFY(worstRef < 1e-9);
        QVERIFY2(worstSpeed < counts * countRadS, qPrintable(QString::number(worstSpeed)));
        QVERIFY2(worstDuty < duty, qPrintable(QString::number(worstDuty)));
    }

    // A DSP timer does not skip samples: under a READ every 20 ms the counter has no gaps, it counts 20 ms ticks from
    // power-up (not from TELEMETRY(1)), and the device time is on the 20 ms grid.
    void telemetryHasNoGapsUnderRequests()
    {
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        RawClient c(link());
        QVERIFY(c.ok());
        QTest::qWait(400);
        QVERIFY(c.request(MsgType::Telemetry, 1, QByteArray(1, '\x01')));
        int reads = 0;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 2500) {
            const auto a = c.request(MsgType::Read, std::uint8_t(2 + reads % 200), QByteArray(1, char(1 + reads % 27)));
            QVERIFY(a);
            QCOMPARE(a->type, std::uint8_t(MsgType::Value));
            ++reads;
            c.pump(20);
        }
        QVERIFY(c.request(MsgType::Telemetry, 250, QByteArray(1, '\x00')));
        const auto &t = c.telemetry;
        QVERIFY2(t.size() > 100, qPrintable(QString::number(t.size())));
        QVERIFY2(t.front().counter >= 15, qPrintable(QString::number(t.front().counter))); // >= 400 ms after power-up
        int gaps = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            QCOMPARE(t[i].timeMs, t[i].counter * 20u);
            if (i > 0 && t[i].counter != t[i - 1].counter + 1)
                ++gaps;
        }
        qInfo("%d READs, %zu samples, %d gaps", reads, t.size(), gaps);
        QCOMPARE(gaps, 0);
        // While off, the counter keeps counting: the next sample after TELEMETRY(1) again jumps ahead.
        const std::uint32_t last = t.back().counter;
        c.telemetry.clear();
        QTest::qWait(200);
        QVERIFY(c.request(MsgType::Telemetry, 251, QByteArray(1, '\x01')));
        c.pump(100);
        QVERIFY(!c.telemetry.empty());
        QVERIFY(c.telemetry.front().counter >= last + 10);
    }

    // A flash record with a good CRC but values a write would refuse: the boot check runs the defaults for them, and
    // says so in HASH (flag 0x02) and the status; a COMMIT of a good set clears it.
    void bootCheckRepairsInvalidFlash()
    {
        ParamValues bad = defaultParamValues();
        bad[indexOf("wheel_radius_m")] = 5.0;
        bad[indexOf("left_kp")] = std::numeric_limits<double>::quiet_NaN();
        bad[indexOf("sp_hysteresis")] = representable(ParamType::F32, 0.3);
        bad[indexOf("right_ki")] = representable(ParamType::F32, 2.5); // valid: kept
        QFile::remove(flash());
        {
            QFile f(flash());
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.write(encodeChairFlashRecord(bad, 1).leftJustified(2 * ChairFlashSectorBytes, char(0xFF))) > 0);
        }
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        QTRY_COMPARE(int(dev.status().bootRepaired.size()), 3);
        RawClient c(link());
        auto readOne = [&](const char *key) {
            const auto a = c.request(MsgType::Read, 9, QByteArray(1, char(findParam(QString::fromLatin1(key))->id)));
            return a ? decodeValueReply(a->payload) : std::nullopt;
        };
        for (const char *key : {"wheel_radius_m", "left_kp", "sp_hysteresis"}) {
            const auto v = readOne(key);
            QVERIFY(v);
            QCOMPARE(v->value, defaultParamValues()[indexOf(key)]);
        }
        QCOMPARE(readOne("right_ki")->value, double(2.5f));
        auto flags = [&] {
            const auto h = c.request(MsgType::GetHash, 10);
            return h && h->payload.size() == 9 ? int(std::uint8_t(h->payload[8])) : -1;
        };
        QCOMPARE(flags(), int(HashFlagDirty | HashFlagBootRepaired));
        QVERIFY(c.request(MsgType::Commit, 11));
        QCOMPARE(flags(), 0);
        QVERIFY(dev.status().bootRepaired.empty());
    }

    // The behaviours docs/dsp-protocol.md decides (section 3 and 4), on the wire.
    void documentedEdgeCases()
    {
        QFile::remove(flash());
        WheelchairVirtualDevice dev;
        QVERIFY(!startDevice(dev));
        RawClient c(link());
        // READ before HELLO is answered: HELLO only identifies the device.
        auto a = c.request(MsgType::Read, 3, QByteArray(1, '\x03'));
        QVERIFY(a);
        QCOMPARE(a->type, std::uint8_t(MsgType::Value));
        // Dirty after a blank flash: RAM holds the defaults, the flash nothing (hash 0).
        a = c.request(MsgType::GetHash, 4);
        QVERIFY(a);
        QCOMPARE(a->payload.mid(4, 4).toHex(), QByteArray("00000000"));
        QCOMPARE(int(a->payload[8]), int(HashFlagDirty));
        // TELEMETRY(2): BAD_PAYLOAD, telemetry stays off.
        a = c.request(MsgType::Telemetry, 5, QByteArray(1, '\x02'));
        QVERIFY(a);
        QCOMPARE(a->type, std::uint8_t(MsgType::Nack));
        QCOMPARE(a->payload.toHex(), QByteArray("0604"));
        c.pump(100);
        QVERIFY(c.telemetry.empty());
        // BAD_LENGTH: type 0, SEQ 0 (neither byte is trusted).
        c.answers.clear();
        QVERIFY(c.send(QByteArray::fromHex("a5c90307")));
        c.pump(150, true);
        QCOMPARE(c.answers.size(), std::size_t(1));
        QCOMPARE(c.answers[0].seq, std::uint8_t(0));
        QCOMPARE(c.answers[0].payload.toHex(), QByteArray("0002"));
        c.pump(100); // the rest of that junk times out
        // A stray 0xA5 before a request: answered after the 50 ms inter-byte timeout, without a retry.
        c.answers.clear();
        QElapsedTimer clock;
        clock.start();
        QVERIFY(c.send(QByteArray(1, char(0xA5)) + encodeFrame(Frame{std::uint8_t(MsgType::Read), 12, QByteArray(1, '\x01')})));
        c.pump(240, true);
        QCOMPARE(c.answers.size(), std::size_t(1));
        QCOMPARE(c.answers[0].type, std::uint8_t(MsgType::Value));
        QCOMPARE(c.answers[0].seq, std::uint8_t(12));
        QVERIFY2(clock.elapsed() < ReplyTimeoutMs, qPrintable(QString::number(clock.elapsed())));
        // -0.0 is held as sent.
        a = c.request(MsgType::Write, 13, QByteArray(1, char(findParam(QStringLiteral("left_kd"))->id)) + QByteArray::fromHex("00000080"));
        QVERIFY(a);
        QCOMPARE(a->payload.toHex(' '), QByteArray("06 00 01 00 00 00 80"));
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
