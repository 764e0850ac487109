// SPDX-License-Identifier: GPL-3.0-or-later
// CRC-16/CCITT-FALSE for the DSP frames and CRC-32/ISO-HDLC for the parameter-set hash (docs/dsp-protocol.md).
#pragma once

#include <QByteArrayView>

#include <cstdint>

namespace rehab::device {

/// CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, xorout 0x0000; "123456789" -> 0x29B1.
std::uint16_t crc16CcittFalse(QByteArrayView bytes, std::uint16_t crc = 0xFFFF);

/// CRC-32/ISO-HDLC (zlib): poly 0x04C11DB7 reflected (0xEDB88320), init and xorout 0xFFFFFFFF; "123456789" -> 0xCBF43926.
std::uint32_t crc32IsoHdlc(QByteArrayView bytes);

} // namespace rehab::device
