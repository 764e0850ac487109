// SPDX-License-Identifier: GPL-3.0-or-later
// The seven configuration fields of the PIC18F4520 firmware (appendix F): widths, markers, defaults, formatting.
#pragma once

#include <QByteArray>
#include <QString>

#include <array>
#include <optional>

namespace rehab::device {

/// In the order the firmware asks for them and stores them in EEPROM.
enum class Pic18Field { Ts = 0, Kp, Ki, Kd, Y, N, T0con };
constexpr int Pic18FieldCount = 7;
constexpr std::array<Pic18Field, Pic18FieldCount> Pic18Fields{Pic18Field::Ts, Pic18Field::Kp, Pic18Field::Ki,
                                                             Pic18Field::Kd, Pic18Field::Y,  Pic18Field::N,
                                                             Pic18Field::T0con};
/// 5 x 11 + 5 + 2: the characters of a full push.
constexpr int Pic18TotalChars = 62;

/// 11, 11, 11, 11, 11, 5, 2.
int fieldWidth(Pic18Field f);
/// "TS", "Kp", "Ki", "Kd", "Y", "N", "T0CON" (the names the UI shows).
QString fieldName(Pic18Field f);
/// The letter the firmware writes in EEPROM before the field: T P I D Y N 0 (a zero for T0CON).
char fieldMarker(Pic18Field f);
/// Offset of the first character of the field in the firmware's EEPROM layout (marker at offset - 1).
int fieldEepromOffset(Pic18Field f);
/// Bytes of the layout: 7 markers + 62 characters + the terminating 0.
constexpr int Pic18EepromLayoutBytes = 70;
/// Index of the first character of the field in the 62-character push.
int fieldPushOffset(Pic18Field f);

/// The exact strings sent to (and stored by) the board.
struct Pic18Config {
    std::array<QByteArray, Pic18FieldCount> fields;

    QByteArray &operator[](Pic18Field f) { return fields[static_cast<int>(f)]; }
    const QByteArray &operator[](Pic18Field f) const { return fields[static_cast<int>(f)]; }
    /// The 62 characters in the order they are sent.
    QByteArray pushBytes() const;
    bool operator==(const Pic18Config &o) const { return fields == o.fields; }
};

/// The firmware's built-in defaults (the #define ..._constante of appendix F).
Pic18Config firmwareDefaults();

/// Numbers a design produces, before formatting.
struct Pic18Values {
    double tsS = 1e-3;
    double kp = 0.0;
    double ki = 0.0;
    double kd = 0.0;
    double setpoint = 1.0;
    long increments = 10000;
    QString t0conCode = QStringLiteral("08");
};

struct Pic18ConfigResult {
    std::optional<Pic18Config> config;
    QString error; ///< names the field that cannot be represented and what to do
};

/// Formats the values as the firmware reads them; refuses (before anything is sent) what does not fit.
Pic18ConfigResult makePic18Config(const Pic18Values &v);

/// Null when every field has its exact width and characters the firmware can read back; else the problem.
std::optional<QString> validatePic18Config(const Pic18Config &c);

/// What the firmware computes from the strings (atof, atol, atoi as the C library does).
struct Pic18Parsed {
    double tsS = 0.0, kp = 0.0, ki = 0.0, kd = 0.0, setpoint = 0.0;
    long increments = 0;
    int t0conDivisor = 0;
    /// Timer 0 period for the clock: increments x 4 / f x prescaler (T0CON = 0x80 + divisor; bit 3 bypasses it).
    double timerPeriodS(double clockMHz) const;
};
Pic18Parsed parsePic18Config(const Pic18Config &c);

/// "TS = 1.0000e-003, Kp = ..." for messages and logs.
QString describeConfig(const Pic18Config &c);

} // namespace rehab::device
