// SPDX-License-Identifier: GPL-3.0-or-later
// The DSP engine without a port: bytes and a clock fed by hand to a scripted chair; retries, NACKs, link loss, cancel.
#include "core/device/dsp_engine.h"

#include <QtTest>

#include <map>

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {

/// What the scripted chair does with the N-th request it receives (0-based; a retry is a new request).
enum class Fault { None, Silent, NackCrc, Refuse, Garbled };

/// docs/dsp-protocol.md's answers, written from the document with the protocol's codecs (not the virtual chair).
struct ScriptedChair {
    ParamValues ram = defaultParamValues();
    ParamValues flash = defaultParamValues();
    std::map<int, Fault> faults;
    int requests = 0;
    std::uint8_t protocolMajor = ProtocolMajor;

    QByteArray answer(const Frame &f)
    {
        const Fault fault = faults.count(requests) ? faults[requests] : Fault::None;
        ++requests;
        if (fault == Fault::Silent)
            return {};
        if (fault == Fault::NackCrc)
            return encodeFrame({std::uint8_t(MsgType::Nack), f.seq, QByteArray{1, char(f.type)} + char(NackCode::BadCrc)});
        if (fault == Fault::Refuse)
            return encodeFrame({std::uint8_t(MsgType::Nack), f.seq, QByteArray{1, char(f.type)} + char(NackCode::FlashError)});
        QByteArray out;
        switch (MsgType(f.type)) {
        case MsgType::Hello: {
            IdentityInfo id;
            id.protocolMajor = protocolMajor;
            id.serial = "TEST-1";
            id.capabilities = CapTelemetry | CapFlash;
            id.paramCount = std::uint8_t(paramTable().size());
            out = encodeFrame({std::uint8_t(MsgType::Identity), f.seq, encodeIdentity(id)});
            break;
        }
        case MsgType::Read: {
            const std::uint8_t id = std::uint8_t(f.payload[0]);
            const ParamSpec *p = findParam(id);
            const std::size_t i = std::size_t(p - paramTable().data());
            out = encodeFrame({std::uint8_t(MsgType::Value), f.seq, encodeValueReply({id, 0, p->type, ram[i]})});
            break;
        }
        case MsgType::Write: {
            const std::uint8_t id = std::uint8_t(f.payload[0]);
            const ParamSpec *p = findParam(id);
            const std::size_t i = std::size_t(p - paramTable().data());
            const WriteOutcome o = applyWriteRule(ram, i, decodeValue(p->type, QByteArrayView(f.payload).sliced(1, 4)));
            ram[i] = o.value;
            out = encodeFrame({std::uint8_t(MsgType::Value), f.seq, encodeValueReply({id, std::uint8_t(o.status), p->type, o.value})});
            break;
        }
        case MsgType::Commit: {
            flash = ram;
            const std::uint32_t h = paramSetHash(flash);
            QByteArray pl;
            for (int b = 0; b < 4; ++b)
                pl += char((h >> (8 * b)) & 0xff);
            out = encodeFrame({std::uint8_t(MsgType::Committed), f.seq, pl});
            break;
        }
        case MsgType::GetHash: {
            QByteArray pl;
            for (std::uint32_t h : {paramSetHash(ram), paramSetHash(flash)})
                for (int b = 0; b < 4; ++b)
                    pl += char((h >> (8 * b)) & 0xff);
            pl += char(ram != flash ? 1 : 0);
            out = encodeFrame({std::uint8_t(MsgType::Hash), f.seq, pl});
            break;
        }
        case MsgType::Telemetry:
            out = encodeFrame({std::uint8_t(MsgType::Ack), f.seq, QByteArray(1, char(f.type))});
            break;
        default:
            break;
        }
        if (fault == Fault::Garbled && !out.isEmpty())
            out[out.size() - 1] = char(out[out.size() - 1] ^ 0x01); // bad CRC: the engine drops it and waits
        return out;
    }
};

/// Runs the engine against the chair with a simulated clock: each request is answered `latencyMs` later; ticks of
/// 5 ms in between. Stops when the operation ends or after `limitMs`.
struct Harness {
    DspEngine engine;
    ScriptedChair chair;
    qint64 now = 0;
    int latencyMs = 3;
    int framesSent = 0;
    std::vector<std::pair<qint64, QByteArray>> inFlight; ///< (due time, bytes) on the way to the host
    std::vector<TelemetrySample> telemetry;
    FrameDecoder chairSide;

    std::optional<DspOpResult> run(const DspRequest &q, qint64 limitMs = 60000, const std::function<void()> &each = {})
    {
        if (!engine.start(q, now))
            return std::nullopt;
        const qint64 end = now + limitMs;
        while (now < end) {
            for (const auto &ev : chairSide.feed(engine.takeOutgoing()))
                if (ev.frame) {
                    ++framesSent;
                    inFlight.emplace_back(now + latencyMs, chair.answer(*ev.frame));
                }
            if (auto r = engine.takeResult())
                return r;
            if (each)
                each();
            now += 1;
            for (auto it = inFlight.begin(); it != inFlight.end();) {
                if (it->first <= now) {
                    engine.onBytes(it->second, now);
                    it = inFlight.erase(it);
                } else {
                    ++it;
                }
            }
            if (now % 5 == 0)
                engine.onTick(now);
            for (const auto &s : engine.takeTelemetry())
                telemetry.push_back(s);
        }
        return engine.takeResult();
    }
};

DspRequest pushOf(const ParamValues &v)
{
    DspRequest q;
    q.op = DspRequest::Op::Push;
    q.values = v;
    return q;
}

ParamValues changedSet()
{
    ParamValues v = defaultParamValues();
    v[0] = 0.2;    // wheel radius
    v[3] *= 1.5;   // left Kp
    return v;
}

const int N = int(paramTable().size());
} // namespace

class TstDspEngine : public QObject {
    Q_OBJECT
private slots:
    void pushSequenceAndRetries_data()
    {
        QTest::addColumn<int>("faultAt");      // request index, -1: none
        QTest::addColumn<int>("fault");
        QTest::addColumn<int>("retries");
        QTest::addColumn<int>("minElapsedMs"); // from the first request to the result
        QTest::addColumn<int>("maxElapsedMs");
        // Request 0 turns the hard level off (docs/dsp-protocol.md section 9), 1..N write, N + 1 commits, then N reads
        // and the hash: 2 N + 3 requests.
        const int clean = (2 * N + 3) * 3;
        QTest::newRow("clean") << -1 << int(Fault::None) << 0 << clean << clean + 10;
        // A write that gets no answer is sent again after exactly the reply timeout.
        QTest::newRow("silent write") << 2 << int(Fault::Silent) << 1 << clean + ReplyTimeoutMs << clean + ReplyTimeoutMs + 10;
        // A damaged frame reported by the chair: sent again at once.
        QTest::newRow("nack crc on commit") << N + 1 << int(Fault::NackCrc) << 1 << clean + 3 << clean + 13;
        // A damaged answer (bad CRC on the way back) is dropped; the request is sent again on its timeout.
        QTest::newRow("garbled re-read") << N + 5 << int(Fault::Garbled) << 1 << clean + ReplyTimeoutMs - 3 << clean + ReplyTimeoutMs + 10;
    }
    void pushSequenceAndRetries()
    {
        QFETCH(int, faultAt);
        QFETCH(int, fault);
        QFETCH(int, retries);
        QFETCH(int, minElapsedMs);
        QFETCH(int, maxElapsedMs);
        Harness h;
        if (faultAt >= 0)
            h.chair.faults[faultAt] = Fault(fault);
        const auto r = h.run(pushOf(changedSet()));
        QVERIFY(r);
        QVERIFY2(r->push.verified, qPrintable(r->push.error));
        QVERIFY(r->ok);
        QCOMPARE(r->push.retries, retries);
        QCOMPARE(r->retries, retries);
        QCOMPARE(h.framesSent, 2 * N + 3 + retries);
        QCOMPARE(int(r->push.checks.size()), N);
        ParamValues intended;
        for (int i = 0; i < N; ++i)
            intended.push_back(representable(paramTable()[std::size_t(i)].type, changedSet()[std::size_t(i)]));
        QCOMPARE(h.chair.flash, intended);
        QCOMPARE(r->push.expectedHash, paramSetHash(intended));
        QCOMPARE(r->push.flashHash, r->push.expectedHash);
        QVERIFY2(h.now >= minElapsedMs && h.now <= maxElapsedMs, qPrintable(QString::number(h.now)));
        QVERIFY(h.engine.deviceStateText().contains(QLatin1String("verified")));
    }

    void noAnswerGivesUpAfterTheNamedTries()
    {
        Harness h;
        for (int i = 0; i < 10; ++i)
            h.chair.faults[i] = Fault::Silent;
        DspRequest q;
        q.op = DspRequest::Op::Hello;
        q.portLabel = QStringLiteral("/dev/ttyTEST");
        const auto r = h.run(q);
        QVERIFY(r && !r->ok);
        QCOMPARE(h.framesSent, DspTimeouts::MaxRetries + 1);
        QCOMPARE(h.now, qint64((DspTimeouts::MaxRetries + 1) * DspTimeouts::ReplyMs));
        QVERIFY2(r->error.contains(QLatin1String("/dev/ttyTEST")) && r->error.contains(QLatin1String("no answer within 250 ms after 4 tries")),
                 qPrintable(r->error));
    }

    void refusalAndWrongProtocolEndAtOnce()
    {
        Harness h;
        h.chair.faults[2] = Fault::Refuse; // the second parameter's write (request 0 turns the hard level off)
        auto r = h.run(pushOf(changedSet()));
        QVERIFY(r && !r->push.verified && !r->push.committed);
        QCOMPARE(h.framesSent, 3);
        QVERIFY2(r->push.error.contains(QLatin1String("refused")) && r->push.error.contains(QLatin1String("Nothing was committed")),
                 qPrintable(r->push.error));
        QVERIFY2(h.engine.deviceStateText().contains(QStringLiteral("1 of %1").arg(N)), qPrintable(h.engine.deviceStateText()));

        Harness old;
        old.chair.protocolMajor = ProtocolMajor + 1;
        r = old.run(DspRequest{});
        QVERIFY(r && !r->ok && !r->identity);
        QVERIFY2(r->error.contains(QStringLiteral("speaks protocol %1.").arg(ProtocolMajor + 1)), qPrintable(r->error));
    }

    void valuesTheChairClampsAreNotCommitted()
    {
        Harness h;
        ParamValues v = defaultParamValues();
        v[0] = 1e6; // far above the wheel radius's range: clamped
        const auto r = h.run(pushOf(v));
        QVERIFY(r && !r->push.verified && !r->push.committed);
        QCOMPARE(h.framesSent, N + 1); // the hard level off, every write, no commit
        QVERIFY2(r->push.error.contains(QLatin1String("wheel_radius_m")), qPrintable(r->push.error));
        QCOMPARE(h.chair.flash, defaultParamValues());
    }

    void linkLostAndCancelSayWhatTheChairHolds_data()
    {
        QTest::addColumn<int>("atFrame");
        QTest::addColumn<bool>("cancel"); // else the link is lost
        QTest::addColumn<QString>("error");
        QTest::addColumn<QString>("state");
        QTest::newRow("lost while writing") << 6 << false << QStringLiteral("Writing ") << QStringLiteral("5 of %1 values").arg(N);
        QTest::newRow("cancelled while writing") << 4 << true << QStringLiteral("Cancelled") << QStringLiteral("3 of %1 values").arg(N);
        QTest::newRow("cancelled at the commit") << N + 1 << true << QStringLiteral("Cancelled") << QStringLiteral("commit was sent");
        QTest::newRow("lost while re-reading") << N + 4 << false << QStringLiteral("Committed, but the re-read failed")
                                               << QStringLiteral("Committed to flash");
    }
    void linkLostAndCancelSayWhatTheChairHolds()
    {
        QFETCH(int, atFrame);
        QFETCH(bool, cancel);
        QFETCH(QString, error);
        QFETCH(QString, state);
        Harness h;
        h.chair.faults[atFrame] = Fault::Silent;
        bool stopped = false;
        const auto r = h.run(pushOf(changedSet()), 60000, [&] {
            if (!stopped && h.framesSent == atFrame + 1 && h.engine.busy()) {
                stopped = true;
                if (cancel)
                    h.engine.cancel(h.now);
                else
                    h.engine.onLinkLost(QStringLiteral("cable pulled"), h.now);
            }
        });
        QVERIFY(r && !r->push.verified && !r->ok);
        QCOMPARE(r->cancelled, cancel);
        QVERIFY2(r->push.error.startsWith(error), qPrintable(r->push.error));
        if (!cancel)
            QVERIFY2(r->push.error.contains(QLatin1String("cable pulled")), qPrintable(r->push.error));
        QVERIFY2(h.engine.deviceStateText().contains(state), qPrintable(h.engine.deviceStateText()));
        QVERIFY(!h.engine.busy());
        QVERIFY(h.engine.takeOutgoing().isEmpty()); // nothing more is sent
    }

    void telemetryBetweenAnswersAndSplitReads()
    {
        DspEngine e;
        DspRequest q;
        q.op = DspRequest::Op::ReadParam;
        q.id = paramTable()[2].id;
        QVERIFY(e.start(q, 0));
        QVERIFY(!e.start(q, 0)); // one operation at a time
        FrameDecoder d;
        const auto sent = d.feed(e.takeOutgoing());
        QCOMPARE(int(sent.size()), 1);
        TelemetrySample t;
        t.counter = 7;
        t.flow = 0.5f;
        QByteArray bytes = encodeFrame({std::uint8_t(MsgType::TelemetryData), 0, encodeTelemetry(t)});
        bytes += encodeFrame({std::uint8_t(MsgType::Value), sent[0].frame->seq, encodeValueReply({q.id, 0, paramTable()[2].type, 2.5})});
        t.counter = 8;
        bytes += encodeFrame({std::uint8_t(MsgType::TelemetryData), 0, encodeTelemetry(t)});
        for (int i = 0; i < bytes.size(); i += 3) // three bytes per read
            e.onBytes(QByteArrayView(bytes).sliced(i, std::min<qsizetype>(3, bytes.size() - i)), 1);
        const auto r = e.takeResult();
        QVERIFY(r && r->ok && r->value);
        QCOMPARE(r->value->value, representable(paramTable()[2].type, 2.5));
        const auto got = e.takeTelemetry();
        QCOMPARE(int(got.size()), 2);
        QCOMPARE(int(got[1].counter), 8);
    }
};

QTEST_GUILESS_MAIN(TstDspEngine)
#include "tst_dsp_engine.moc"
