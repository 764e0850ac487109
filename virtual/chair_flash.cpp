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

/// The set in one sector, or why not.
std::optional<ParamValues> decodeSector(QByteArrayView s, std::uint32_t *generation, QString *why)
{
    const auto &table = paramTable();
    const qsizetype want = chairFlashRecordBytes();
    if (s.size() < want || !s.startsWith(QByteArrayView(Magic, 4))) {
        *why = tr("blank");
        return std::nullopt;
    }
    if (std::uint8_t(s[4]) != ChairFlashFormat || std::uint8_t(s[5]) != table.size()) {
        *why = tr("not a format-%1 record of %2 parameters").arg(ChairFlashFormat).arg(table.size());
        return std::nullopt;
    }
    if (crc32IsoHdlc(s.first(want - 4)) != getU32(s, want - 4)) {
        *why = tr("its CRC-32 does not match (a torn or damaged record)");
        return std::nullopt;
    }
    ParamValues v;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const qsizetype at = ChairFlashHeaderBytes + qsizetype(i) * 6;
        if (std::uint8_t(s[at]) != table[i].id || std::uint8_t(s[at + 1]) != std::uint8_t(table[i].type)) {
            *why = tr("entry %1 is not parameter %2").arg(i).arg(table[i].id);
            return std::nullopt;
        }
        v.push_back(decodeValue(table[i].type, s.sliced(at + 2, 4)));
    }
    *generation = getU32(s, 6);
    return v;
}
} // namespace

int chairFlashRecordBytes()
{
    return ChairFlashHeaderBytes + int(paramTable().size()) * 6 + 4;
}

QByteArray encodeChairFlashRecord(const ParamValues &values, std::uint32_t generation)
{
    const auto &table = paramTable();
    QByteArray b(Magic, 4);
    b.append(char(ChairFlashFormat));
    b.append(char(table.size()));
    putU32(b, generation);
    for (std::size_t i = 0; i < table.size(); ++i) {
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
        QString w;
        const auto v = decodeSector(QByteArrayView(image).sliced(s * ChairFlashSectorBytes, ChairFlashSectorBytes), &generation, &w);
        if (!v) {
            why << tr("sector %1: %2").arg(QString(QLatin1Char(char('A' + s))), w);
            continue;
        }
        if (!c.values || generation > c.generation) {
            c.values = v;
            c.generation = generation;
            c.sector = s;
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
