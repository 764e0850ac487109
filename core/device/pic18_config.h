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

/// The PIC18F4520's clock in the thesis (its maximum).
constexpr double Pic18DefaultClockMHz = 40.0;

/// What the board can hold and what a design for it produces; makePic18Config() refuses anything else.
struct Pic18Limits {
    /// mikroC's float is IEEE single precision without subnormals: 0, or FLT_MIN .. FLT_MAX in magnitude.
    static double floatMin();
    static double floatMax();
    /// Each coefficient of the law the firmware runs (Kp, Ki Ts, Kd / Ts, in its float) must stay within this of
    /// the requested one. The 5 significant digits of the 11-character field round by at most 5e-5 and the float
    /// adds 6e-8, so a value in the float's normal range passes; what does not is a coefficient the float
    /// flushes to 0 or rounds coarsely (Ki Ts or Kd / Ts near the underflow), i.e. another controller.
    static constexpr double LawRelTolerance = 1e-4;
    /// Gains: z-plane designs for the thesis's patients (table 4.1) at Ts = 0.1 .. 50 ms and settling times of
    /// 0.1 .. 1000 s give Kp 5.8e-6 .. 0.18, Ki 1.4e-4 .. 1.7 1/s, Kd 4.2e-7 .. 8.6e-3 s; the upper limits keep a
    /// factor of about 10 for weaker patients. Beyond Kp = 2 an error of 0.05 V (4 % of the A/D range) already
    /// drives the D/A (+-0.1 V) to full scale: on-off stimulation, not a design. 0 is allowed (PI, PD, I).
    static constexpr double KpMax = 2.0;
    static constexpr double KiMax = 20.0;  ///< [1/s]
    static constexpr double KdMax = 0.1;   ///< [s]
    /// Setpoint Y [V]: what the firmware's A/D scaling, (code - 0x55) x 1.2 / 1024, can measure: 0 .. code 1023.
    static constexpr double SetpointMax = (1023 - 0x55) * 1.2 / 1024.0;
    /// Shortest TS: 1000 instruction cycles (4 clocks each; 100 us at 40 MHz) for the timer interrupt's A/D
    /// conversion and software-float PID before the next interrupt (the thesis runs 1 ms).
    static constexpr double MinCyclesPerSample = 1000.0;
    static double tsMinS(double clockMHz);
    /// Longest TS Timer 0 reaches at the clock: 65535 increments with the 1:256 prescaler (1.678 s at 40 MHz).
    static double tsMaxS(double clockMHz);
};

/// Formats the values as the firmware reads them; refuses (before anything is sent) what does not fit, what
/// the PIC's float cannot hold, what is outside Pic18Limits, and N / T0CON that do not give TS at the clock.
/// The error is one line that names the field and the accepted range.
Pic18ConfigResult makePic18Config(const Pic18Values &v, double clockMHz = Pic18DefaultClockMHz);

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
