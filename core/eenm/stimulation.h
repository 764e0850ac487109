// SPDX-License-Identifier: GPL-3.0-or-later
// From controller volts to pulses: the stimulator's modulation law, the recruitment curve and the safety envelope.
#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace rehab::eenm {

/// Which pulse parameter the controller output (the D/A voltage) sets; the other two stay at their fixed values.
enum class Modulation { PulseWidth, Amplitude, Frequency };

QString modulationKey(Modulation m); ///< "pw", "amplitude", "frequency"
std::optional<Modulation> modulationFromKey(const QString &key);

/// One stimulation pulse as the stimulator delivers it.
struct Pulse {
    double pulseWidthUs = 0.0; ///< per phase
    double currentMa = 0.0;
    double frequencyHz = 0.0;  ///< the pulse rate at this pulse (1 / interval to the next)
    bool biphasic = true;
    double interphaseGapUs = 0.0;

    /// Q = I PW [uC] (mA x us = nC).
    double chargePerPhaseUc() const { return currentMa * pulseWidthUs * 1e-3; }
    /// E = I^2 R PW per phase, both phases of a biphasic pulse [mJ].
    double energyMj(double loadOhm) const;
    /// The whole pulse: both phases and the gap of a biphasic one [us].
    double durationUs() const { return biphasic ? 2.0 * pulseWidthUs + interphaseGapUs : pulseWidthUs; }
};

/// The stimulator: its ranges (defaults: Hasomed RehaStim 2, 20-500 us, 0-130 mA) and its modulation law. The D/A
/// voltage u maps linearly onto the modulated parameter: u <= inputMinV gives no pulse, inputMinV < u <= inputMaxV
/// gives min + (u - inputMinV) / (inputMaxV - inputMinV) (max - min), u above inputMaxV the maximum (the
/// stimulator's full scale, counted as saturation by the simulation).
struct StimulatorSpec {
    Modulation modulation = Modulation::PulseWidth;
    double inputMinV = 0.0;  ///< the firmware's D/A: 0 .. +0.1 V of its -0.1 .. +0.1 V (no negative pulses)
    double inputMaxV = 0.1;
    double pulseWidthMinUs = 20.0;
    double pulseWidthMaxUs = 500.0;
    double currentMinMa = 1.0;
    double currentMaxMa = 130.0;
    double frequencyMinHz = 10.0;
    double frequencyMaxHz = 100.0;
    double pulseWidthUs = 300.0; ///< fixed when not modulated
    double currentMa = 40.0;     ///< fixed when not modulated
    double frequencyHz = 40.0;   ///< fixed when not modulated; the nominal rate the muscle model is scaled to
    bool biphasic = true;
    double interphaseGapUs = 100.0;
};

/// Null when the stimulator can run; otherwise one line naming the field and what it must be.
std::optional<QString> validateStimulator(const StimulatorSpec &s);

/// The range of the modulated parameter [us, mA or Hz].
double modulatedMin(const StimulatorSpec &s);
double modulatedMax(const StimulatorSpec &s);

/// The modulated parameter for a D/A voltage; nullopt: no pulse (u <= inputMinV).
std::optional<double> modulatedValueFor(const StimulatorSpec &s, double u);
/// The pulse the stimulator makes with modulated value `value` (the other parameters fixed).
Pulse pulseWith(const StimulatorSpec &s, double value);
/// The D/A voltage that asks for `value` (inverse of modulatedValueFor within the range).
double inputFor(const StimulatorSpec &s, double value);
/// The largest pulse the law can make: the modulated parameter at its maximum, at the lowest interval.
Pulse largestPulse(const StimulatorSpec &s);

/// The patient's recruitment curve: normalized activation (0 .. 1) as a function of the charge per phase. Piecewise
/// linear: 0 up to the threshold, linear to 1 at saturation, 1 above (the form clinicians read). Sigmoid: the
/// logistic curve with the same midpoint and the same slope there, shifted and scaled so that a(0) = 0, a -> 1.
/// Published curves put the threshold near 100 us of pulse width at surface-stimulation currents: only a typical
/// figure; the curve is the patient's own and is identified (identifyRecruitment).
struct RecruitmentCurve {
    enum class Shape { PiecewiseLinear, Sigmoid };
    Shape shape = Shape::PiecewiseLinear;
    double thresholdUc = 4.0;  ///< 100 us at 40 mA
    double saturationUc = 16.0; ///< 400 us at 40 mA
    double maxForceN = 3.05;   ///< plateau force: the average patient's beta x the D/A's 0.1 V

    double activation(double chargeUc) const;
    /// The smallest charge that gives activation a (0 < a < 1); 0 for a <= 0, saturation (or the sigmoid's 99.9 %)
    /// for a >= 1.
    double inverse(double activation) const;
};

QString recruitmentShapeKey(RecruitmentCurve::Shape s); ///< "linear", "sigmoid"
std::optional<RecruitmentCurve::Shape> recruitmentShapeFromKey(const QString &key);
std::optional<QString> validateRecruitment(const RecruitmentCurve &c);

/// The hard limits per channel that stand between any controller and the patient. A pulse outside any is refused,
/// never clamped. The energy limit is IEC 60601-2-10's 300 mJ per pulse into 500 ohm; the other defaults are the
/// RehaStim 2's ranges (500 us, 130 mA) and workbench defaults the clinician replaces with the patient's own.
/// The energy limit can be lowered, never raised above 300 mJ (at any load).
struct SafetyEnvelope {
    double maxPulseWidthUs = 500.0;
    double maxCurrentMa = 130.0;
    double maxFrequencyHz = 100.0;
    double maxChargePerPhaseUc = 65.0;      ///< 130 mA x 500 us
    double electrodeAreaCm2 = 25.0;        ///< 5 x 5 cm surface electrode
    double maxChargeDensityUcPerCm2 = 2.6; ///< 65 uC over 25 cm2
    double maxEnergyPerPulseMj = 300.0;    ///< IEC 60601-2-10
    double loadOhm = 500.0;                ///< IEC 60601-2-10's test load
    /// Slew limits per pulse: the largest change of the modulated parameter from one pulse to the next (a step of
    /// the command becomes a ramp). The stop is never rate-limited.
    double maxPulseWidthStepUs = 50.0;
    double maxCurrentStepMa = 10.0;
    double maxFrequencyStepHz = 10.0;
    QString setBy; ///< who set these limits (clinician's name), for the patient file and the report
};

/// The IEC 60601-2-10 ceiling of the energy per pulse [mJ]: a limit above it is refused.
inline constexpr double IecMaxEnergyPerPulseMj = 300.0;

std::optional<QString> validateEnvelope(const SafetyEnvelope &e);

/// One limit of the envelope and how close a pulse comes to it.
struct LimitMargin {
    QString key;   ///< "pulseWidth", "current", "frequency", "chargePerPhase", "chargeDensity", "energyPerPulse"
    QString unit;  ///< "us", "mA", "Hz", "uC", "uC/cm2", "mJ"
    double value = 0.0;
    double limit = 0.0;
    double margin = 0.0;    ///< limit - value (negative: exceeded by that much)
    double marginPct = 0.0; ///< 100 margin / limit
    bool exceeded() const { return !(margin >= 0.0); } ///< NaN counts as exceeded
};

struct EnvelopeCheck {
    std::vector<LimitMargin> margins; ///< every limit, in the order above
    std::vector<LimitMargin> exceeded; ///< the limits the pulse exceeds
    /// The pulse was checked against a valid envelope; a default-constructed check is not, and is never within.
    bool checked = false;
    QString error; ///< why it was not checked (an invalid envelope or stimulator)
    bool within() const { return checked && exceeded.empty(); }
    /// Translated: "charge per phase 70 uC exceeds its limit of 65 uC by 5 uC (7.7 %)", one per exceeded limit.
    QStringList violations() const;
};

QString limitName(const QString &key); ///< translated name of a limit key ("charge per phase")

/// Checks one pulse against every limit; an invalid envelope leaves it unchecked (error set, never within).
EnvelopeCheck checkPulse(const Pulse &pulse, const SafetyEnvelope &envelope);
/// Checks the stimulator's law: its largest pulse (every pulse the law makes is at most this one). An invalid
/// stimulator or envelope leaves it unchecked (error set, never within).
EnvelopeCheck checkStimulator(const StimulatorSpec &s, const SafetyEnvelope &envelope);

/// The slew limit per pulse on the modulated parameter. From no pulse the ramp starts at the parameter's minimum.
class SlewLimiter {
public:
    SlewLimiter(double maxStepPerPulse, double rangeMin) : m_step(maxStepPerPulse), m_min(rangeMin), m_value(rangeMin) {}
    /// The value the next pulse gets for a command (nullopt: the command is no pulse; it ramps down to the minimum
    /// first). nullopt returned: no pulse.
    std::optional<double> next(std::optional<double> command);
    /// The immediate stop: no pulse from now on, whatever the ramp; never rate-limited.
    void stop();
    bool stopped() const { return m_stopped; }

private:
    double m_step;
    double m_min;
    double m_value;
    bool m_on = false;
    bool m_stopped = false;
};

/// What a patient file keeps of the stimulation: the stimulator's law, the patient's recruitment curve and limits.
struct StimulationSettings {
    StimulatorSpec stimulator;
    RecruitmentCurve recruitment;
    SafetyEnvelope envelope;
};

/// The envelope's slew limit for the stimulator's modulated parameter.
double slewStepFor(const StimulatorSpec &s, const SafetyEnvelope &e);

} // namespace rehab::eenm
