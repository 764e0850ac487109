// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff decoder in hPa: the clinician's pressure thresholds onto the decoder's fractions, checked in hPa.
#pragma once

#include "core/wheelchair/sip_puff_decoder.h"
#include "core/wheelchair/sip_puff_pressure.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// The thresholds in hPa (SipPuffPressure) and the duration windows of the decoder (shortS ... baselineTimeConstantS
/// of `windows`; its fullScale, threshold, hysteresis and hardThreshold are not used).
struct PressureDecoderSpec {
    SipPuffPressure pressure;
    SipPuffParams windows;
};

/// The thresholds checked in hPa, in words: the full scale positive, the soft threshold above 0 and below the full
/// scale, the deadband at least 0 and below the soft threshold, the hard threshold 0 (off) or above the soft one and at
/// most the full scale.
std::optional<QString> validateSipPuffPressure(const SipPuffPressure &p);

/// The chair's decoder thresholds (threshold, hysteresis, hardThreshold) set from the hPa ones, as fractions of the
/// sensor's full scale (fractionOfFullScale); the chair's fullScale (sensor units) and its windows are kept.
/// The one place where the thresholds a clinician sets in hPa reach the chair's SipPuffParams.
SipPuffParams withPressureThresholds(SipPuffParams chair, const SipPuffPressure &p);

/// The chair's fractions in hPa on a sensor of that full scale (the inverse of withPressureThresholds).
SipPuffPressure pressureThresholdsOf(const SipPuffParams &chair, double sensorFullScaleHpa);

/// The decoder's params for a recording in hPa: fullScale = the sensor's full scale in hPa and the thresholds as its
/// fractions, so that a threshold of T hPa on p [hPa] gives the same commands as T / fullScale on p / fullScale.
SipPuffParams sipPuffParamsForHpa(const PressureDecoderSpec &spec);

/// The chair's flow sensor (raw units, |raw| = rawFullScale at the sensor's full scale: the DSP's sp_full_scale)
/// in hPa: raw / rawFullScale * sensorFullScaleHpa.
inline double pressureHpaOfRaw(double raw, double rawFullScale, double sensorFullScaleHpa)
{
    return raw / rawFullScale * sensorFullScaleHpa;
}
/// The inverse: hPa -> the sensor's raw units (a pressure_hpa recording decoded by the chair's own decoder).
inline double rawOfPressureHpa(double hpa, double rawFullScale, double sensorFullScaleHpa)
{
    return hpa / sensorFullScaleHpa * rawFullScale;
}

/// Decodes a recording of the pressure in hPa (puff > 0, sip < 0): validateSipPuffPressure, then decodeSipPuff with
/// sipPuffParamsForHpa.
DecodeResult decodeSipPuffPressure(const std::vector<double> &timeS, const std::vector<double> &pressureHpa,
                                   const PressureDecoderSpec &spec);

} // namespace rehab::wheelchair
