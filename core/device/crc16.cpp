// SPDX-License-Identifier: GPL-3.0-or-later
// CRC-16/CCITT-FALSE and CRC-32/ISO-HDLC, bitwise (the same few lines a firmware engineer writes on the DSP).
#include "core/device/crc16.h"

namespace rehab::device {

std::uint16_t crc16CcittFalse(QByteArrayView bytes, std::uint16_t crc)
{
    for (const char c : bytes) {
        crc ^= std::uint16_t(std::uint16_t(std::uint8_t(c)) << 8);
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 0x8000) ? std::uint16_t((crc << 1) ^ 0x1021) : std::uint16_t(crc << 1);
    }
    return crc;
}

std::uint32_t crc32IsoHdlc(QByteArrayView bytes)
{
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char c : bytes) {
        crc ^= std::uint8_t(c);
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return crc ^ 0xFFFFFFFFu;
}

} // namespace rehab::device
