// SPDX-License-Identifier: GPL-3.0-or-later
// The DSP protocol without a line: CRC vectors, framing on split and merged reads, every decoder error, parameters, payloads, chair files.
#include "core/device/crc16.h"
#include "core/device/dsp_protocol.h"
#include "core/io/chair_file.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <set>

using namespace rehab::device;
using namespace rehab::device::dsp;

class TstDspProtocol : public QObject {
    Q_OBJECT
private slots:
    void crc16Vectors_data()
    {
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<int>("crc");
        QTest::newRow("check") << QByteArray("123456789") << 0x29B1;
        QTest::newRow("empty") << QByteArray() << 0xFFFF;
        QTest::newRow("A") << QByteArray("A") << 0xB915;
        QTest::newRow("zero byte") << QByteArray(1, '\0') << 0xE1F0;
    }
    void crc16Vectors()
    {
        QFETCH(QByteArray, input);
        QFETCH(int, crc);
        QCOMPARE(int(crc16CcittFalse(input)), crc);
    }
    void crc32Vector()
    {
        QCOMPARE(crc32IsoHdlc("123456789"), 0xCBF43926u);
        QCOMPARE(crc32IsoHdlc(""), 0u);
    }
    void documentedExampleFrame()
    {
        // docs/dsp-protocol.md, "Example frames": HELLO 1.0 with sequence 1, and READ of parameter 1 with sequence 2.
        QCOMPARE(encodeFrame(Frame{0x01, 0x01, QByteArray::fromHex("0100")}).toHex(' '), QByteArray("a5 02 01 01 01 00 27 3a"));
        QCOMPARE(encodeFrame(Frame{0x02, 0x02, QByteArray::fromHex("01")}).toHex(' '), QByteArray("a5 01 02 02 01 ea 57"));
        QCOMPARE(encodeFrame(Frame{0x03, 3, QByteArray(1, '\x03') + encodeValue(ParamType::F32, 25.0)}).toHex(' '),
                 QByteArray("a5 05 03 03 03 00 00 c8 41 46 28"));
        QCOMPARE(encodeFrame(Frame{0x82, 3, encodeValueReply({3, 0, ParamType::F32, 25.0})}).toHex(' '),
                 QByteArray("a5 07 82 03 03 00 01 00 00 c8 41 f9 a8"));
        QCOMPARE(encodeFrame(Frame{0x03, 4, QByteArray(1, '\x01') + encodeValue(ParamType::F32, 0.9)}).toHex(' '),
                 QByteArray("a5 05 03 04 01 66 66 66 3f 3c 42"));
        QCOMPARE(encodeFrame(Frame{0x82, 4, encodeValueReply({1, 1, ParamType::F32, 0.5})}).toHex(' '),
                 QByteArray("a5 07 82 04 01 01 01 00 00 00 3f 1b 57"));
        QCOMPARE(encodeFrame(Frame{0x04, 5, {}}).toHex(' '), QByteArray("a5 00 04 05 50 fd"));
        QCOMPARE(encodeFrame(Frame{0x7F, 5, QByteArray::fromHex("0301")}).toHex(' '), QByteArray("a5 02 7f 05 03 01 6d 96"));
        QCOMPARE(encodeFrame(Frame{0x06, 6, QByteArray::fromHex("01")}).toHex(' '), QByteArray("a5 01 06 06 01 fa 53"));
        QCOMPARE(encodeFrame(Frame{0x80, 6, QByteArray::fromHex("06")}).toHex(' '), QByteArray("a5 01 80 06 06 03 4e"));
    }
    void byteByByte()
    {
        const Frame f{0x03, 7, QByteArray::fromHex("0400001040")};
        const QByteArray wire = encodeFrame(f);
        FrameDecoder d;
        int frames = 0;
        for (qsizetype i = 0; i < wire.size(); ++i) {
            const auto ev = d.feed(wire.mid(i, 1));
            for (const auto &e : ev) {
                QVERIFY(e.frame);
                QCOMPARE(e.frame->type, f.type);
                QCOMPARE(e.frame->seq, f.seq);
                QCOMPARE(e.frame->payload, f.payload);
                ++frames;
            }
            QCOMPARE(frames, i == wire.size() - 1 ? 1 : 0);
        }
        QCOMPARE(d.buffered(), 0);
    }
    void mergedAndSplitReads()
    {
        QByteArray wire;
        for (int i = 0; i < 5; ++i)
            wire += encodeFrame(Frame{0x02, std::uint8_t(i), QByteArray(1, char(i + 1))});
        wire = QByteArray("\x00\x13garbage", 9) + wire; // garbage before the first frame
        for (int chunk : {1, 3, 7, int(wire.size())}) {
            FrameDecoder d;
            std::vector<Frame> got;
            for (qsizetype at = 0; at < wire.size(); at += chunk)
                for (const auto &e : d.feed(wire.mid(at, chunk))) {
                    QVERIFY(!e.error);
                    got.push_back(*e.frame);
                }
            QCOMPARE(int(got.size()), 5);
            for (int i = 0; i < 5; ++i)
                QCOMPARE(int(got[std::size_t(i)].seq), i);
            QCOMPARE(d.garbageBytes(), 9);
        }
    }
    void badCrcIsReportedAndTheNextFrameSurvives()
    {
        QByteArray bad = encodeFrame(Frame{0x02, 9, QByteArray(1, '\x01')});
        bad[4] = char(bad[4] ^ 0x40);
        const QByteArray good = encodeFrame(Frame{0x02, 10, QByteArray(1, '\x02')});
        FrameDecoder d;
        const auto ev = d.feed(bad + good);
        QCOMPARE(int(ev.size()), 2);
        QVERIFY(ev[0].error);
        QCOMPARE(ev[0].error->code, NackCode::BadCrc);
        QCOMPARE(int(ev[0].error->seq), 9);
        QVERIFY(ev[1].frame);
        QCOMPARE(int(ev[1].frame->seq), 10);
    }
    void oversizeLength()
    {
        // A length byte above MaxPayload: reported at once, without waiting for 255 bytes.
        FrameDecoder d;
        const auto ev = d.feed(QByteArray::fromHex("a5ff0203"));
        QCOMPARE(int(ev.size()), 1);
        QVERIFY(ev[0].error);
        QCOMPARE(ev[0].error->code, NackCode::BadLength);
        QCOMPARE(d.buffered(), 0);
        const auto next = d.feed(encodeFrame(Frame{0x05, 1, {}}));
        QCOMPARE(int(next.size()), 1);
        QVERIFY(next[0].frame);
    }
    void truncatedFrameStaysPartialAndIsDiscarded()
    {
        const QByteArray wire = encodeFrame(Frame{0x03, 3, QByteArray(5, 'x')});
        FrameDecoder d;
        QVERIFY(d.feed(wire.left(wire.size() - 1)).empty());
        QCOMPARE(d.buffered(), int(wire.size() - 1));
        QVERIFY(d.discardPartial());
        QCOMPARE(d.buffered(), 0);
        QVERIFY(!d.discardPartial());
        // A truncated frame followed by a whole one: a CRC error, then the whole frame (resync on its start byte).
        FrameDecoder d2;
        const QByteArray good = encodeFrame(Frame{0x05, 4, {}});
        const auto ev = d2.feed(wire.left(6) + good);
        bool gotGood = false, gotError = false;
        for (const auto &e : ev) {
            gotError |= bool(e.error);
            gotGood |= e.frame && e.frame->seq == 4;
        }
        QVERIFY(gotError);
        QVERIFY(gotGood);
    }
    void bufferIsBounded()
    {
        FrameDecoder d;
        QByteArray noise;
        for (int i = 0; i < 5000; ++i)
            noise.append(char(i % 3 == 0 ? 0xA5 : (i * 37) & 0xFF));
        d.feed(noise);
        QVERIFY(d.buffered() <= MaxFrameBytes);
    }
    void unknownTypeIsAFrameForTheDevice()
    {
        QVERIFY(!isKnownHostType(0x42));
        QVERIFY(isKnownHostType(0x03));
        QVERIFY(!nackCodeText(std::uint8_t(NackCode::UnknownType)).isEmpty());
    }
    void parameterTable()
    {
        std::set<int> ids;
        std::set<QString> keys;
        for (const ParamSpec &p : paramTable()) {
            QVERIFY(ids.insert(p.id).second);
            QVERIFY(keys.insert(QLatin1String(p.key)).second);
            QVERIFY2(p.defaultValue >= p.minValue && p.defaultValue <= p.maxValue, p.key);
        }
        QCOMPARE(int(paramTable().size()), 27);
        QVERIFY(!rehab::wheelchair::validateSipPuffParams(sipPuffParams(defaultParamValues())));
    }
    void writeRule()
    {
        const ParamValues v = defaultParamValues();
        const std::size_t radius = std::size_t(findParam(QStringLiteral("wheel_radius_m")) - paramTable().data());
        auto o = applyWriteRule(v, radius, 0.2);
        QCOMPARE(o.status, WriteStatus::Ok);
        QCOMPARE(o.value, double(0.2f));
        o = applyWriteRule(v, radius, 9.0);
        QCOMPARE(o.status, WriteStatus::Clamped);
        QCOMPARE(o.value, double(0.5f));
        o = applyWriteRule(v, radius, std::numeric_limits<double>::quiet_NaN());
        QCOMPARE(o.status, WriteStatus::RefusedNotFinite);
        QCOMPARE(o.value, v[radius]);
        const std::size_t shortMs = std::size_t(findParam(QStringLiteral("sp_short_ms")) - paramTable().data());
        o = applyWriteRule(v, shortMs, 450.4);
        QCOMPARE(o.status, WriteStatus::Rounded);
        QCOMPARE(o.value, 450.0);
        o = applyWriteRule(v, shortMs, 1000.0); // on top of the medium window
        QCOMPARE(o.status, WriteStatus::RefusedInconsistent);
        QCOMPARE(o.value, v[shortMs]);
    }
    void hashCoversEveryValue()
    {
        const ParamValues v = defaultParamValues();
        const std::uint32_t h = paramSetHash(v);
        for (std::size_t i = 0; i < v.size(); ++i) {
            ParamValues w = v;
            w[i] = representable(paramTable()[i].type, w[i] + 1.0);
            QVERIFY(paramSetHash(w) != h);
        }
    }
    void payloadRoundTrips()
    {
        IdentityInfo id;
        id.firmwareMajor = 2;
        id.firmwarePatch = 9;
        id.serial = "SN-42";
        id.capabilities = CapFlash | CapTelemetry;
        id.paramCount = 27;
        const auto back = decodeIdentity(encodeIdentity(id));
        QVERIFY(back);
        QCOMPARE(back->serial, QByteArray("SN-42"));
        QCOMPARE(back->capabilities, id.capabilities);
        QCOMPARE(int(back->firmwarePatch), 9);
        QVERIFY(!decodeIdentity(QByteArray(5, 'x')));
        const ValueReply v{23, 4, ParamType::U32, 450.0};
        const auto vb = decodeValueReply(encodeValueReply(v));
        QVERIFY(vb);
        QCOMPARE(vb->value, 450.0);
        QCOMPARE(int(vb->status), 4);
        QVERIFY(!decodeValueReply(QByteArray::fromHex("17000900000000"))); // type 9 does not exist
        TelemetrySample s;
        s.counter = 123456;
        s.flow = -0.25f;
        s.command = 3;
        s.commandCount = 7;
        const auto sb = decodeTelemetry(encodeTelemetry(s));
        QVERIFY(sb);
        QCOMPARE(sb->counter, 123456u);
        QCOMPARE(sb->flow, -0.25f);
        QCOMPARE(int(sb->commandCount), 7);
        QCOMPARE(int(encodeTelemetry(s).size()), TelemetryPayloadBytes);
    }
    void chairFile()
    {
        QTemporaryDir dir;
        rehab::io::ChairConfig c;
        c.name = QStringLiteral("Test chair");
        c.values[0] = double(0.18f);
        const QString path = dir.filePath(QStringLiteral("chair.json"));
        QVERIFY(!rehab::io::writeChairFile(path, c));
        const auto r = rehab::io::readChairFile(path);
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(r.config->values, c.values);
        QCOMPARE(r.config->name, c.name);
        QVERIFY(r.defaulted.isEmpty());
        QByteArray newer = rehab::io::chairToJson(c).replace("\"version\": 2", "\"version\": 3");
        const auto rn = rehab::io::chairFromJson(newer);
        QVERIFY(!rn.config);
        QVERIFY(rn.error.contains(QLatin1String("version 3")));
        const auto ru = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"warp":1}})");
        QVERIFY(!ru.config);
        QVERIFY(ru.error.contains(QLatin1String("warp")));
        const auto rr = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"gear_ratio":1000}})");
        QVERIFY(!rr.config);
        const auto rd = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"gear_ratio":20}})");
        QVERIFY(rd.config);
        QCOMPARE(rd.defaulted.size(), 26);
    }
};

QTEST_GUILESS_MAIN(TstDspProtocol)
#include "tst_dsp_protocol.moc"
