// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's parameter flash: two sectors (A/B) with a generation counter, as docs/dsp-protocol.md section 7 says.
#pragma once

#include "core/device/dsp_protocol.h"

#include <QString>

#include <cstdint>
#include <optional>

namespace rehab::device {

constexpr int ChairFlashSectorBytes = 256;              ///< one sector, erased to 0xFF
constexpr int ChairFlashSectors = 2;                    ///< A at offset 0, B at offset 256
constexpr std::uint8_t ChairFlashFormat = 3;            ///< protocol 2.0: 31 parameters
constexpr std::uint8_t ChairFlashFormat1 = 2;           ///< protocol 1.x: 27 parameters, still loaded at boot
constexpr int ChairFlashHeaderBytes = 4 + 1 + 1 + 4;    ///< magic "RWCF", u8 format, u8 count, u32 generation
/// The record a COMMIT programs: header, 6 bytes per parameter, u32 CRC-32 over everything before it (200 bytes).
int chairFlashRecordBytes();
/// A protocol-1.x record (format 2, 27 parameters, 176 bytes).
int chairFlashFormat1RecordBytes();

/// What the flash holds at boot: the newer valid sector's set, or nothing (blank or both sectors damaged).
struct ChairFlashContent {
    std::optional<dsp::ParamValues> values;
    std::uint32_t generation = 0;  ///< of the record in use (0 when none)
    int sector = -1;               ///< 0 (A) or 1 (B); -1 when none
    /// The record's format: ChairFlashFormat, or ChairFlashFormat1 for a record a 1.x firmware committed. Such a record
    /// loads with decel_m_s2 = its max_accel_m_s2 (a 1.x chair braked on that ramp) and ids 29-31 at their defaults.
    std::uint8_t format = 0;
    QString error;                 ///< why there is no valid set
};
ChairFlashContent readChairFlash(const QString &path);

/// One sector's record: the bytes COMMIT programs (format 1: the record a 1.x firmware programs, the first 27 values).
QByteArray encodeChairFlashRecord(const dsp::ParamValues &values, std::uint32_t generation, std::uint8_t format = ChairFlashFormat);

/// COMMIT: erases the sector that does not hold the current record, programs the new record there with
/// generation + 1 and reads it back. `powerCutAfterBytes` (tests) stops programming after that many bytes of the
/// record, as a power cut would: the older sector then still wins at the next boot. The set now current, or the
/// error (the previous set is still valid then).
struct ChairFlashCommit {
    std::optional<ChairFlashContent> current;
    QString error;
};
ChairFlashCommit commitChairFlash(const QString &path, const dsp::ParamValues &values, int powerCutAfterBytes = -1);

} // namespace rehab::device
