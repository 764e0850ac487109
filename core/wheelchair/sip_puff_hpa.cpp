// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff decoder in hPa: the clinician's pressure thresholds onto the decoder's fractions, checked in hPa.
#include "core/wheelchair/sip_puff_hpa.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

QString hpa(double v) ///< in the user's locale (a decimal comma in pt_BR)
{
    return QLocale().toString(v, 'g', 6);
}
} // namespace

std::optional<QString> validateSipPuffPressure(const SipPuffPressure &p)
{
    if (!(p.sensorFullScaleHpa > 0.0) || !std::isfinite(p.sensorFullScaleHpa))
        return tr("The sensor's full scale must be a pressure above 0 hPa (default 20 hPa).");
    if (!(p.softThresholdHpa > 0.0 && p.softThresholdHpa < p.sensorFullScaleHpa))
        return tr("The soft threshold (%1 hPa) must be above 0 hPa and below the sensor's full scale (%2 hPa).")
            .arg(hpa(p.softThresholdHpa), hpa(p.sensorFullScaleHpa));
    if (!(p.deadbandHpa >= 0.0 && p.deadbandHpa < p.softThresholdHpa))
        return tr("The deadband (%1 hPa) must be at least 0 hPa and below the soft threshold (%2 hPa).")
            .arg(hpa(p.deadbandHpa), hpa(p.softThresholdHpa));
    if (!(p.hardThresholdHpa == 0.0 || (p.hardThresholdHpa > p.softThresholdHpa && p.hardThresholdHpa < p.sensorFullScaleHpa)))
        return tr("The hard threshold (%1 hPa) must be above the soft threshold (%2 hPa) and below the sensor's full "
                  "scale (%3 hPa), which a saturated sensor reads and never passes, or 0 for none.")
            .arg(hpa(p.hardThresholdHpa), hpa(p.softThresholdHpa), hpa(p.sensorFullScaleHpa));
    return std::nullopt;
}

SipPuffParams withPressureThresholds(SipPuffParams chair, const SipPuffPressure &p)
{
    chair.threshold = fractionOfFullScale(p.softThresholdHpa, p);
    chair.hysteresis = fractionOfFullScale(p.deadbandHpa, p);
    chair.hardThreshold = fractionOfFullScale(p.hardThresholdHpa, p);
    return chair;
}

SipPuffPressure pressureThresholdsOf(const SipPuffParams &chair, double sensorFullScaleHpa)
{
    SipPuffPressure p;
    p.sensorFullScaleHpa = sensorFullScaleHpa;
    p.softThresholdHpa = hpaOfFraction(chair.threshold, p);
    p.deadbandHpa = hpaOfFraction(chair.hysteresis, p);
    p.hardThresholdHpa = hpaOfFraction(chair.hardThreshold, p);
    return p;
}

SipPuffParams sipPuffParamsForHpa(const PressureDecoderSpec &spec)
{
    SipPuffParams d = withPressureThresholds(spec.windows, spec.pressure);
    d.fullScale = spec.pressure.sensorFullScaleHpa;
    return d;
}

DecodeResult decodeSipPuffPressure(const std::vector<double> &timeS, const std::vector<double> &pressureHpa,
                                   const PressureDecoderSpec &spec)
{
    if (auto e = validateSipPuffPressure(spec.pressure)) {
        DecodeResult r;
        r.error = *e;
        return r;
    }
    return decodeSipPuff(timeS, pressureHpa, sipPuffParamsForHpa(spec));
}

} // namespace rehab::wheelchair
