// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's A/B flash: the newer valid sector wins, a power cut in mid-commit leaves the older set.
#include "core/device/crc16.h"
#include "virtual/chair_flash.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {
ParamValues setWithGear(double gear)
{
    ParamValues v = defaultParamValues();
    v[std::size_t(findParam(QStringLiteral("gear_ratio")) - paramTable().data())] = gear;
    return v;
}
} // namespace

class TstChairFlash : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_n = 0;
    QString freshPath() { return m_dir.filePath(QStringLiteral("flash-%1.bin").arg(++m_n)); }

private slots:
    void blankFlashHasNoSet()
    {
        const ChairFlashContent c = readChairFlash(freshPath());
        QVERIFY(!c.values);
        QCOMPARE(c.sector, -1);
        QVERIFY(!c.error.isEmpty());
    }

    void commitsAlternateSectorsAndCountGenerations()
    {
        const QString path = freshPath();
        for (int k = 1; k <= 4; ++k) {
            const ChairFlashCommit c = commitChairFlash(path, setWithGear(10.0 * k));
            QVERIFY2(c.current, qPrintable(c.error));
            QCOMPARE(c.current->generation, std::uint32_t(k));
            QCOMPARE(c.current->sector, (k - 1) % 2); // A, B, A, B
            const ChairFlashContent back = readChairFlash(path);
            QCOMPARE(*back.values, setWithGear(10.0 * k));
        }
        QCOMPARE(QFile(path).size(), qint64(ChairFlashSectors * ChairFlashSectorBytes));
    }

    void recordLayout()
    {
        // docs/dsp-protocol.md section 7: magic, format, count, generation, 31 x 6 bytes, CRC-32 of what precedes it.
        const QByteArray r = encodeChairFlashRecord(defaultParamValues(), 7);
        QCOMPARE(r.size(), chairFlashRecordBytes());
        QCOMPARE(r.size(), 200);
        QVERIFY(r.size() <= ChairFlashSectorBytes);
        QCOMPARE(r.left(4), QByteArray("RWCF"));
        QCOMPARE(int(r[4]), 3);
        QCOMPARE(int(r[4]), int(ChairFlashFormat));
        QCOMPARE(int(r[5]), 31);
        QCOMPARE(r.mid(6, 4).toHex(), QByteArray("07000000"));
        std::uint32_t crc = 0;
        for (int i = 0; i < 4; ++i)
            crc |= std::uint32_t(std::uint8_t(r[196 + i])) << (8 * i);
        QCOMPARE(crc, crc32IsoHdlc(QByteArrayView(r).first(196)));
        // A protocol-1.x record: format 2, 27 parameters, 176 bytes.
        const QByteArray old = encodeChairFlashRecord(defaultParamValues(), 7, ChairFlashFormat1);
        QCOMPARE(old.size(), 176);
        QCOMPARE(old.size(), chairFlashFormat1RecordBytes());
        QCOMPARE(int(old[4]), 2);
        QCOMPARE(int(old[5]), 27);
    }

    /// A record a 1.x firmware committed (format 2) loads after the update: ids 1-27 from it, decel_m_s2 = its
    /// max_accel_m_s2 (the chair brakes as before), 29-31 at their defaults; the next COMMIT writes format 3 over the
    /// other sector.
    void protocolOneRecordLoadsWithTheNewIdsDecided()
    {
        const QString path = freshPath();
        ParamValues v = setWithGear(25.0);
        const auto index = [](const char *key) { return std::size_t(findParam(QString::fromLatin1(key)) - paramTable().data()); };
        v[index("max_accel_m_s2")] = double(0.4f);
        v[index("decel_m_s2")] = double(2.5f); // not in a format-2 record: must not come back
        v[index("tremor_damping_pct")] = 50.0;
        QByteArray image = encodeChairFlashRecord(v, 5, ChairFlashFormat1);
        image.append(QByteArray(2 * ChairFlashSectorBytes - image.size(), char(0xFF)));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QCOMPARE(f.write(image), image.size());
        }
        const ChairFlashContent c = readChairFlash(path);
        QVERIFY2(c.values, qPrintable(c.error));
        QCOMPARE(int(c.format), int(ChairFlashFormat1));
        QCOMPARE(c.generation, 5u);
        QCOMPARE((*c.values)[index("gear_ratio")], 25.0);
        QCOMPARE((*c.values)[index("decel_m_s2")], double(0.4f));
        QCOMPARE((*c.values)[index("tremor_damping_pct")], 0.0);
        QCOMPARE((*c.values)[index("sp_hard_threshold")], 0.0);
        QCOMPARE((*c.values)[index("turn_while_moving")], 0.0);
        const ChairFlashCommit next = commitChairFlash(path, *c.values);
        QVERIFY2(next.current, qPrintable(next.error));
        QCOMPARE(int(next.current->format), int(ChairFlashFormat));
        QCOMPARE(next.current->sector, 1);
        QCOMPARE(next.current->generation, 6u);
    }

    // A power cut at any point of COMMIT's programming: the next boot loads the older set.
    void powerCutInMidCommit_data()
    {
        QTest::addColumn<int>("cutAfterBytes");
        QTest::newRow("right after the erase") << 0;
        QTest::newRow("inside the header") << 5;
        QTest::newRow("half the record") << 88;
        QTest::newRow("all but the CRC's last byte") << 199;
    }
    void powerCutInMidCommit()
    {
        QFETCH(int, cutAfterBytes);
        const QString path = freshPath();
        QVERIFY(commitChairFlash(path, setWithGear(20.0)).current);
        QVERIFY(commitChairFlash(path, setWithGear(30.0)).current); // generation 2 in sector B
        const ChairFlashCommit torn = commitChairFlash(path, setWithGear(40.0), cutAfterBytes); // would go to A
        QVERIFY(!torn.current);
        const ChairFlashContent boot = readChairFlash(path);
        QVERIFY(boot.values);
        QCOMPARE(*boot.values, setWithGear(30.0));
        QCOMPARE(boot.generation, std::uint32_t(2));
        QCOMPARE(boot.sector, 1);
        // The next commit after the cut goes to the damaged sector again, with the next generation.
        const ChairFlashCommit next = commitChairFlash(path, setWithGear(50.0));
        QVERIFY(next.current);
        QCOMPARE(next.current->sector, 0);
        QCOMPARE(next.current->generation, std::uint32_t(3));
    }

    void damagedNewerSectorFallsBackToTheOlder()
    {
        const QString path = freshPath();
        QVERIFY(commitChairFlash(path, setWithGear(20.0)).current);
        QVERIFY(commitChairFlash(path, setWithGear(30.0)).current);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.seek(ChairFlashSectorBytes + 20)); // a value byte of sector B
        QVERIFY(f.write("\x55", 1) == 1);
        f.close();
        const ChairFlashContent boot = readChairFlash(path);
        QVERIFY(boot.values);
        QCOMPARE(*boot.values, setWithGear(20.0));
        QCOMPARE(boot.sector, 0);
    }
};

QTEST_GUILESS_MAIN(TstChairFlash)
#include "tst_chair_flash.moc"
