// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper: the bytes the appendix-F firmware prints (Latin-1), written out independently of the virtual board.
#pragma once

#include "core/device/pic18_config.h"

#include <QByteArray>
#include <QString>

#include <array>

namespace rehab::device::test {

inline QByteArray latin1(const char *utf8)
{
    return QString::fromUtf8(utf8).toLatin1();
}

/// configura_parametros(): a header then "LABEL = value" (no end of line), or the "not stored" line.
inline QByteArray firmwareReadout(const Pic18Config &c, std::array<bool, Pic18FieldCount> stored = {true, true, true, true, true, true, true})
{
    static const char *const names[] = {"TS", "Kp", "Ki", "Kd", "Y", "N", "0"};
    static const char *const labels[] = {"TS", "Kp", "Ki", "Kd", "Y", "Y", "T0CON"};
    QByteArray out;
    for (int i = 0; i < Pic18FieldCount; ++i) {
        if (stored[i]) {
            out += latin1("\rIniciando leitura do parâmetro ") + names[i] + " da EEPROM\r";
            out += QByteArray(labels[i]) + " = " + c.fields[i];
        } else {
            out += latin1("\rConfiguração ") + names[i] + latin1(" do controlador não está gravada na EEPROM\r");
        }
    }
    out += latin1("\rFinal da leitura dos parâmetros da EEPROM\r");
    return out;
}

inline QByteArray configPrompt()
{
    return latin1("Configuração do controlador PID.\r\r\rDigite 'C' caso realmente queira realizar a configuração do Controlador. ");
}

inline QByteArray fieldPrompt(Pic18Field f)
{
    switch (f) {
    case Pic18Field::Ts: return latin1("\rDigite o tempo de amostragem (TS): ");
    case Pic18Field::Kp: return latin1("\rDigite o ganho proporcional (Kp): ");
    case Pic18Field::Ki: return latin1("\rDigite o ganho integral (Ki): ");
    case Pic18Field::Kd: return latin1("\rDigite o ganho derivativo (Kd): ");
    case Pic18Field::Y: return latin1("\rDigite o saída desejada (Y): ");
    case Pic18Field::N: return latin1("\rDigite o número de incrementos (N): ");
    case Pic18Field::T0con:
        return latin1("\rDigite a configuração do registrador T0CON:\r(08) --> 16 bits sem divisor de frequência"
                      "\r(00) --> 16 bits com divisor de frequência igual a 2\r(07) --> 16 bits com divisor de "
                      "frequência igual a 256\r\r");
    }
    return {};
}

} // namespace rehab::device::test
