// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff thresholds in hPa, as a clinician sets them, and the sensor scale that maps them onto the decoder.
#pragma once

namespace rehab::wheelchair {

/// What a clinician sets on the pressure sensor, in hPa (puff > 0, sip < 0, the same levels both ways).
/// The decoder (SipPuffParams) works in fractions of the sensor's full scale; these convert exactly.
/// The defaults are today's decoder defaults on a +/-20 hPa sensor (threshold 0.2, hysteresis 0.05).
struct SipPuffPressure {
    double sensorFullScaleHpa = 20.0; ///< the pressure that reads as the sensor's full scale (|raw| = sp_full_scale)
    double softThresholdHpa = 4.0;    ///< a pulse starts when |p| passes it (the decoder's threshold)
    double deadbandHpa = 1.0;         ///< the pulse ends when |p| falls below soft - deadband (the decoder's hysteresis)
    double hardThresholdHpa = 0.0;    ///< a pulse whose |p| passes it is a hard puff/sip: stop at once; 0: no hard level

    friend bool operator==(const SipPuffPressure &, const SipPuffPressure &) = default;
};

/// hPa -> fraction of the sensor's full scale (the unit of the decoder's and the DSP's sp_* parameters).
inline double fractionOfFullScale(double hpa, const SipPuffPressure &p)
{
    return hpa / p.sensorFullScaleHpa;
}

/// Fraction of the full scale -> hPa.
inline double hpaOfFraction(double fraction, const SipPuffPressure &p)
{
    return fraction * p.sensorFullScaleHpa;
}

} // namespace rehab::wheelchair
