// SPDX-License-Identifier: GPL-3.0-or-later
// The DSP protocol without a line: CRC vectors, framing on split and merged reads, every decoder error, parameters, payloads, chair files.
#include "core/device/crc16.h"
#include "core/device/dsp_protocol.h"
#include "core/io/chair_file.h"

#include <QFile>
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
        // docs/dsp-protocol.md, "Example frames": HELLO 2.0 (and 1.0) with sequence 1, and READ of parameter 1 with sequence 2.
        QCOMPARE(encodeFrame(Frame{0x01, 0x01, QByteArray::fromHex("0200")}).toHex(' '),
                 QByteArray("a5 02 01 01 02 00 72 69"));
        QCOMPARE(encodeFrame(Frame{0x01, 0x01, QByteArray::fromHex("0100")}).toHex(' '), QByteArray("a5 02 01 01 01 00 27 3a"));
        QCOMPARE(encodeFrame(Frame{0x7F, 1, QByteArray::fromHex("0107")}).toHex(' '), QByteArray("a5 02 7f 01 01 07 b7 f2"));
        QCOMPARE(encodeFrame(Frame{0x03, 7, QByteArray(1, '\x1c') + encodeValue(ParamType::F32, 0.4)}).toHex(' '),
                 QByteArray("a5 05 03 07 1c cd cc cc 3e bb 22"));
        QCOMPARE(encodeFrame(Frame{0x82, 7, encodeValueReply({28, 0, ParamType::F32, 0.4})}).toHex(' '),
                 QByteArray("a5 07 82 07 1c 00 01 cd cc cc 3e d1 5f"));
        QCOMPARE(encodeFrame(Frame{0x03, 8, QByteArray(1, '\x1f') + encodeValue(ParamType::U32, 1.0)}).toHex(' '),
                 QByteArray("a5 05 03 08 1f 01 00 00 00 bb 57"));
        QCOMPARE(encodeFrame(Frame{0x82, 8, encodeValueReply({31, 0, ParamType::U32, 1.0})}).toHex(' '),
                 QByteArray("a5 07 82 08 1f 00 02 01 00 00 00 15 69"));
        QCOMPARE(findParam(28)->key, "decel_m_s2");
        QCOMPARE(findParam(31)->key, "turn_while_moving");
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
        QCOMPARE(int(paramTable().size()), 31);
        QCOMPARE(int(ProtocolMajor), 2); // new parameters: a major version (docs/dsp-protocol.md section 4)
        QVERIFY(!rehab::wheelchair::validateSipPuffParams(sipPuffParams(defaultParamValues())));
        QVERIFY(!sipPuffProblem(defaultParamValues()));
        // Ids 1-27 keep their meaning: the 1.0 set's hash is the hash of the first 27 values.
        const ParamValues v = defaultParamValues();
        QCOMPARE(paramSetHash(ParamValues(v.begin(), v.begin() + Protocol1ParamCount)), 0xa2b6af61u);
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
        // The hard threshold: 0 (none) or above sp_threshold (0.2).
        const std::size_t hard = std::size_t(findParam(QStringLiteral("sp_hard_threshold")) - paramTable().data());
        QCOMPARE(applyWriteRule(v, hard, 0.5).status, WriteStatus::Ok);
        QCOMPARE(applyWriteRule(v, hard, 0.15).status, WriteStatus::RefusedInconsistent);
        QCOMPARE(applyWriteRule(v, hard, 0.0).status, WriteStatus::Ok);
        const std::size_t turn = std::size_t(findParam(QStringLiteral("turn_while_moving")) - paramTable().data());
        QCOMPARE(applyWriteRule(v, turn, 2.0).status, WriteStatus::Clamped);
        QCOMPARE(applyWriteRule(v, turn, 2.0).value, 1.0);
    }
    // docs/dsp-protocol.md section 5: every limit and default in the table is the device's float32 (9 significant
    // digits for the defaults), and the default set's CRC-32 printed under it is the device's.
    void documentedParameterTable()
    {
        QFile doc(QStringLiteral(REHAB_TEST_DATA_DIR "/../../docs/dsp-protocol.md"));
        QVERIFY(doc.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(doc.readAll()).split(QLatin1Char('\n'));
        const ParamValues defaults = defaultParamValues();
        QStringList missing;
        for (std::size_t i = 0; i < paramTable().size(); ++i) {
            const ParamSpec &p = paramTable()[i];
            const bool f32 = p.type == ParamType::F32;
            // Limits: the decimal whose nearest float32 is the limit; defaults: the float32 itself, 9 digits.
            auto limit = [&](double x) {
                if (representable(p.type, x) != (x == p.minValue ? paramMin(p) : paramMax(p)))
                    missing << QStringLiteral("%1: a limit is not the float32 of its decimal").arg(QLatin1String(p.key));
                return QString::number(x, 'f', QLocale::FloatingPointShortest);
            };
            const QString row = QStringLiteral("| %1 | `%2` | %3 | %4 | %5 | %6 | %7 | %8 |")
                                    .arg(p.id)
                                    .arg(QLatin1String(p.key), f32 ? QStringLiteral("f32") : QStringLiteral("u32"), QLatin1String(p.unit),
                                         limit(p.minValue), limit(p.maxValue),
                                         f32 ? QString::number(defaults[i], 'g', 9) : QString::number(qint64(defaults[i])),
                                         QLatin1String(p.description));
            if (!lines.contains(row))
                missing << row;
        }
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("rows missing from the doc:\n") + missing.join(QLatin1Char('\n'))));
        const QString crc = QStringLiteral("CRC-32 of the default set: `0x%1`").arg(paramSetHash(defaults), 8, 16, QLatin1Char('0'));
        QVERIFY2(lines.filter(crc).size() == 1, qPrintable(crc));
        // The worked example of "9 significant digits give back every bit".
        const QString example = QStringLiteral("`left_kp`'s default %1 is `%2` on the wire")
                                    .arg(QString::number(defaults[3], 'g', 9),
                                         QString::fromLatin1(encodeValue(ParamType::F32, defaults[3]).toHex(' ')));
        QVERIFY2(lines.join(QLatin1Char(' ')).contains(example), qPrintable(example));
    }

    // "Ranges are inclusive" at the float32 limits: the float nearest a limit is inside; the next float is clamped.
    void float32LimitsAreInclusive_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<float>("value");
        QTest::addColumn<int>("status");
        QTest::addColumn<float>("held");
        const float above = std::nextafter(1.2f, 2.0f);
        QTest::newRow("track_width_m = f32(1.2)") << "track_width_m" << 1.2f << int(WriteStatus::Ok) << 1.2f;
        QTest::newRow("track_width_m above f32(1.2)") << "track_width_m" << above << int(WriteStatus::Clamped) << 1.2f;
        QTest::newRow("track_width_m = f32(0.2)") << "track_width_m" << 0.2f << int(WriteStatus::Ok) << 0.2f;
        QTest::newRow("wheel_radius_m = f32(0.05)") << "wheel_radius_m" << 0.05f << int(WriteStatus::Ok) << 0.05f;
        QTest::newRow("sp_threshold = f32(0.01)") << "sp_threshold" << 0.01f << int(WriteStatus::Ok) << 0.01f;
        QTest::newRow("sp_threshold below f32(0.01)") << "sp_threshold" << std::nextafter(0.01f, 0.0f) << int(WriteStatus::Clamped) << 0.01f;
        QTest::newRow("left_ts_s = f32(0.0005)") << "left_ts_s" << 0.0005f << int(WriteStatus::Ok) << 0.0005f;
    }
    void float32LimitsAreInclusive()
    {
        QFETCH(QString, key);
        QFETCH(float, value);
        QFETCH(int, status);
        QFETCH(float, held);
        ParamValues v = defaultParamValues();
        v[std::size_t(findParam(QStringLiteral("sp_hysteresis")) - paramTable().data())] = 0.0; // below any threshold
        const std::size_t i = std::size_t(findParam(key) - paramTable().data());
        // As on the wire: the f32 the host sent.
        const double sent = decodeValue(ParamType::F32, encodeValue(ParamType::F32, double(value)));
        const WriteOutcome o = applyWriteRule(v, i, sent);
        QCOMPARE(int(o.status), status);
        QCOMPARE(encodeValue(ParamType::F32, o.value).toHex(), encodeValue(ParamType::F32, double(held)).toHex());
    }

    // Decided in docs/dsp-protocol.md section 5: the rules apply to the value after clamping; -0.0 is held as sent.
    void clampIntoAnInconsistentSetIsRefused()
    {
        const ParamValues v = defaultParamValues(); // hysteresis 0.05
        const std::size_t thr = std::size_t(findParam(QStringLiteral("sp_threshold")) - paramTable().data());
        const WriteOutcome o = applyWriteRule(v, thr, 0.001); // clamped to 0.01 would be below the hysteresis
        QCOMPARE(o.status, WriteStatus::RefusedInconsistent);
        QCOMPARE(o.value, v[thr]);
    }
    void negativeZeroIsHeldAsSent()
    {
        const ParamValues v = defaultParamValues();
        const std::size_t kd = std::size_t(findParam(QStringLiteral("left_kd")) - paramTable().data());
        const WriteOutcome o = applyWriteRule(v, kd, -0.0);
        QCOMPARE(o.status, WriteStatus::Ok);
        QCOMPARE(encodeValue(ParamType::F32, o.value).toHex(' '), QByteArray("00 00 00 80"));
        ParamValues w = v;
        w[kd] = o.value;
        QVERIFY(paramSetHash(w) != paramSetHash(v)); // the hash covers the bytes: -0.0 is not +0.0
    }

    // A stray 0xA5 before a request: the inter-byte timeout drops only it, and the request behind it is found.
    void strayStartByteDoesNotSwallowTheRequest()
    {
        FrameDecoder d;
        const QByteArray read = encodeFrame(Frame{0x02, 9, QByteArray::fromHex("01")});
        QVERIFY(d.feed(QByteArray(1, char(0xA5)) + read).empty()); // LEN = 0xA5: waiting for 169 more bytes
        const auto ev = d.expirePartial();
        QCOMPARE(ev.size(), std::size_t(1));
        QVERIFY(ev[0].frame);
        QCOMPARE(ev[0].frame->type, std::uint8_t(0x02));
        QCOMPARE(ev[0].frame->seq, std::uint8_t(9));
        QCOMPARE(d.buffered(), 0);
    }

    // The boot check: what a write would refuse or clamp takes its default; a valid set passes untouched.
    void bootCheck_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        QTest::addColumn<QList<int>>("replaced");
        QTest::newRow("valid") << "left_kp" << 0.5 << QList<int>{};
        QTest::newRow("wheel radius 5.0") << "wheel_radius_m" << 5.0 << QList<int>{1};
        QTest::newRow("NaN left_kp") << "left_kp" << std::numeric_limits<double>::quiet_NaN() << QList<int>{4};
        QTest::newRow("hysteresis above the threshold") << "sp_hysteresis" << 0.3 << QList<int>{22};
        QTest::newRow("zero window") << "sp_tolerance_ms" << 0.0 << QList<int>{26};
        QTest::newRow("zero short window") << "sp_short_ms" << 0.0 << QList<int>{23};
    }
    void bootCheck()
    {
        QFETCH(QString, key);
        QFETCH(double, value);
        QFETCH(QList<int>, replaced);
        ParamValues v = defaultParamValues();
        const std::size_t i = std::size_t(findParam(key) - paramTable().data());
        v[i] = value;
        const BootCheck c = checkBootSet(v);
        QCOMPARE(QList<int>(c.replacedIds.begin(), c.replacedIds.end()), replaced);
        QCOMPARE(c.values[i], replaced.isEmpty() ? value : defaultParamValues()[i]);
        QVERIFY(!rehab::wheelchair::validateSipPuffParams(sipPuffParams(c.values)));
    }
    // docs/dsp-protocol.md section 9: the push writes in ascending id, never reordered; a set whose id-order path
    // breaks a sip-and-puff rule is refused at that write (and the push commits nothing).
    void idOrderPushRefusesAnUnreachableSet()
    {
        ParamValues target = defaultParamValues();
        target[std::size_t(findParam(QStringLiteral("sp_short_ms")) - paramTable().data())] = 1000;
        target[std::size_t(findParam(QStringLiteral("sp_medium_ms")) - paramTable().data())] = 2000;
        target[std::size_t(findParam(QStringLiteral("sp_long_ms")) - paramTable().data())] = 3000;
        QVERIFY(!rehab::wheelchair::validateSipPuffParams(sipPuffParams(target))); // valid as a whole
        ParamValues device = defaultParamValues();
        int refusedId = 0;
        for (std::size_t i = 0; i < paramTable().size() && !refusedId; ++i) {
            const WriteOutcome o = applyWriteRule(device, i, target[i]);
            if (o.status != WriteStatus::Ok)
                refusedId = paramTable()[i].id;
            device[i] = o.value;
        }
        QCOMPARE(refusedId, 23); // sp_short_ms = 1000 lands on the old medium window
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
        id.paramCount = 31;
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
        QByteArray newer = rehab::io::chairToJson(c).replace("\"version\": 3", "\"version\": 4");
        const auto rn = rehab::io::chairFromJson(newer);
        QVERIFY(!rn.config);
        QVERIFY(rn.error.contains(QLatin1String("version 4")));
        const auto ru = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"warp":1}})");
        QVERIFY(!ru.config);
        QVERIFY(ru.error.contains(QLatin1String("warp")));
        const auto rr = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"gear_ratio":1000}})");
        QVERIFY(!rr.config);
        const auto rd = rehab::io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"gear_ratio":20}})");
        QVERIFY(rd.config);
        QCOMPARE(rd.defaulted.size(), 30);
    }
};

QTEST_GUILESS_MAIN(TstDspProtocol)
#include "tst_dsp_protocol.moc"
