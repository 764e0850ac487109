// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's parameter flash: two sectors (A/B) with a generation counter, as docs/dsp-protocol.md section 7 says.
#include "virtual/chair_flash.h"

#include "core/device/crc16.h"

#include <QCoreApplication>
#include <QFile>

#include <unistd.h>

namespace rehab::device {

using namespace rehab::device::dsp;

namespace {
QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::device::WheelchairVirtualDevice", s);
}

constexpr char Magic[] = "RWCF";

void putU32(QByteArray &b, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b.append(char((v >> (8 * i)) & 0xFF));
}
std::uint32_t getU32(QByteArrayView b, qsizetype at)
{
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= std::uint32_t(std::uint8_t(b[at + i])) << (8 * i);
    return v;
}

int paramCountOf(std::uint8_t format)
{
    return format == ChairFlashFormat1 ? Protocol1ParamCount : int(paramTable().size());
}

int recordBytesOf(std::uint8_t format)
{
    return ChairFlashHeaderBytes + paramCountOf(format) * 6 + 4;
}

/// The set in one sector (a format-2 record migrated to today's table), or why not.
std::optional<ParamValues> decodeSector(QByteArrayView s, std::uint32_t *generation, std::uint8_t *format, QString *why)
{
    const auto &table = paramTable();
    if (s.size() < ChairFlashHeaderBytes || !s.startsWith(QByteArrayView(Magic, 4))) {
        *why = tr("blank");
        return std::nullopt;
    }
    const std::uint8_t f = std::uint8_t(s[4]);
    const int count = paramCountOf(f);
    if ((f != ChairFlashFormat && f != ChairFlashFormat1) || std::uint8_t(s[5]) != count) {
        *why = tr("not a format-%1 record of %2 parameters (nor a format-%3 record of %4)")
                   .arg(ChairFlashFormat)
                   .arg(table.size())
                   .arg(ChairFlashFormat1)
                   .arg(Protocol1ParamCount);
        return std::nullopt;
    }
    const qsizetype want = recordBytesOf(f);
    if (s.size() < want || crc32IsoHdlc(s.first(want - 4)) != getU32(s, want - 4)) {
        *why = tr("its CRC-32 does not match (a torn or damaged record)");
        return std::nullopt;
    }
    ParamValues v = defaultParamValues();
    for (int i = 0; i < count; ++i) {
        const qsizetype at = ChairFlashHeaderBytes + qsizetype(i) * 6;
        if (std::uint8_t(s[at]) != table[std::size_t(i)].id || std::uint8_t(s[at + 1]) != std::uint8_t(table[std::size_t(i)].type)) {
            *why = tr("entry %1 is not parameter %2").arg(i).arg(table[std::size_t(i)].id);
            return std::nullopt;
        }
        v[std::size_t(i)] = decodeValue(table[std::size_t(i)].type, s.sliced(at + 2, 4));
    }
    if (f == ChairFlashFormat1) {
        // A 1.x chair braked on its one V ramp: the migrated set keeps that braking.
        const auto index = [&](const char *key) { return std::size_t(findParam(QString::fromLatin1(key)) - table.data()); };
        v[index("decel_m_s2")] = v[index("max_accel_m_s2")];
    }
    *generation = getU32(s, 6);
    *format = f;
    return v;
}
} // namespace

int chairFlashRecordBytes()
{
    return recordBytesOf(ChairFlashFormat);
}

int chairFlashFormat1RecordBytes()
{
    return recordBytesOf(ChairFlashFormat1);
}

QByteArray encodeChairFlashRecord(const ParamValues &values, std::uint32_t generation, std::uint8_t format)
{
    const auto &table = paramTable();
    const std::size_t count = std::size_t(paramCountOf(format));
    QByteArray b(Magic, 4);
    b.append(char(format));
    b.append(char(count));
    putU32(b, generation);
    for (std::size_t i = 0; i < count; ++i) {
        b.append(char(table[i].id));
        b.append(char(table[i].type));
        b.append(encodeValue(table[i].type, values.at(i)));
    }
    putU32(b, crc32IsoHdlc(b));
    return b;
}

ChairFlashContent readChairFlash(const QString &path)
{
    ChairFlashContent c;
    QFile f(path);
    if (!f.exists()) {
        c.error = tr("no flash file yet");
        return c;
    }
    if (!f.open(QIODevice::ReadOnly)) {
        c.error = f.errorString();
        return c;
    }
    QByteArray image = f.read(ChairFlashSectors * ChairFlashSectorBytes);
    image.append(QByteArray(ChairFlashSectors * ChairFlashSectorBytes - image.size(), char(0xFF)));
    QStringList why;
    for (int s = 0; s < ChairFlashSectors; ++s) {
        std::uint32_t generation = 0;
        std::uint8_t format = 0;
        QString w;
        const auto v = decodeSector(QByteArrayView(image).sliced(s * ChairFlashSectorBytes, ChairFlashSectorBytes), &generation, &format, &w);
        if (!v) {
            why << tr("sector %1: %2").arg(QString(QLatin1Char(char('A' + s))), w);
            continue;
        }
        if (!c.values || generation > c.generation) {
            c.values = v;
            c.generation = generation;
            c.sector = s;
            c.format = format;
        }
    }
    if (!c.values)
        c.error = tr("no valid record (%1)").arg(why.join(QStringLiteral("; ")));
    return c;
}

ChairFlashCommit commitChairFlash(const QString &path, const ParamValues &values, int powerCutAfterBytes)
{
    ChairFlashCommit r;
    const ChairFlashContent now = readChairFlash(path);
    const int target = now.sector == 0 ? 1 : 0;
    const QByteArray record = encodeChairFlashRecord(values, now.generation + 1);
    QFile f(path);
    if (!f.open(QIODevice::ReadWrite)) {
        r.error = tr("Cannot open the flash file %1: %2.").arg(path, f.errorString());
        return r;
    }
    if (f.size() < ChairFlashSectors * ChairFlashSectorBytes) {
        // A new flash: both sectors erased.
        if (!f.seek(f.size()) || f.write(QByteArray(ChairFlashSectors * ChairFlashSectorBytes - f.size(), char(0xFF))) < 0) {
            r.error = tr("Cannot write the flash file %1: %2.").arg(path, f.errorString());
            return r;
        }
    }
    const QByteArray programmed = powerCutAfterBytes >= 0 ? record.left(powerCutAfterBytes) : record;
    // Erase, then program: each step reaches the file before the next, as it reaches the flash cells.
    const bool ok = f.seek(qint64(target) * ChairFlashSectorBytes) && f.write(QByteArray(ChairFlashSectorBytes, char(0xFF))) == ChairFlashSectorBytes
                    && f.flush() && ::fsync(f.handle()) == 0 && f.seek(qint64(target) * ChairFlashSectorBytes)
                    && f.write(programmed) == programmed.size() && f.flush() && ::fsync(f.handle()) == 0;
    f.close();
    if (!ok) {
        r.error = tr("Cannot write the flash file %1: %2.").arg(path, f.errorString());
        return r;
    }
    if (powerCutAfterBytes >= 0 && powerCutAfterBytes < record.size()) {
        r.error = tr("power cut while programming the flash");
        return r;
    }
    // Verify: what the next boot will load.
    ChairFlashContent back = readChairFlash(path);
    if (!back.values || back.sector != target || *back.values != values) {
        r.error = tr("the flash does not read back what was programmed");
        return r;
    }
    r.current = back;
    return r;
}

} // namespace rehab::device
