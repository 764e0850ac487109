// SPDX-License-Identifier: GPL-3.0-or-later
// From controller volts to pulses: the stimulator's modulation law, the recruitment curve and the safety envelope.
#include "core/eenm/stimulation.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace rehab::eenm {

namespace {
QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::eenm", s);
}

bool positive(double v)
{
    return std::isfinite(v) && v > 0.0;
}

/// In the user's language (the default locale: decimal comma in pt_BR), without group separators.
QLocale numberLocale()
{
    QLocale loc;
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    return loc;
}

QString number(double v)
{
    return numberLocale().toString(v, 'g', 4);
}

double modulatedMaxPulseWidth(const StimulatorSpec &s)
{
    return s.modulation == Modulation::PulseWidth ? s.pulseWidthMaxUs : s.pulseWidthUs;
}

double logistic(double x)
{
    return 1.0 / (1.0 + std::exp(-x));
}
} // namespace

double Pulse::energyMj(double loadOhm) const
{
    const double currentA = currentMa * 1e-3;
    const double perPhaseJ = currentA * currentA * loadOhm * pulseWidthUs * 1e-6;
    return (biphasic ? 2.0 : 1.0) * perPhaseJ * 1e3;
}

QString modulationKey(Modulation m)
{
    switch (m) {
    case Modulation::PulseWidth: return QStringLiteral("pw");
    case Modulation::Amplitude: return QStringLiteral("amplitude");
    case Modulation::Frequency: return QStringLiteral("frequency");
    }
    return {};
}

std::optional<Modulation> modulationFromKey(const QString &key)
{
    for (Modulation m : {Modulation::PulseWidth, Modulation::Amplitude, Modulation::Frequency})
        if (modulationKey(m) == key)
            return m;
    return std::nullopt;
}

std::optional<QString> validateStimulator(const StimulatorSpec &s)
{
    if (!std::isfinite(s.inputMinV) || !std::isfinite(s.inputMaxV) || s.inputMaxV <= s.inputMinV)
        return tr("the stimulator's input range must have its maximum above its minimum (%1 .. %2 V)")
            .arg(number(s.inputMinV), number(s.inputMaxV));
    const struct {
        double lo, hi;
        const char *what;
    } ranges[] = {{s.pulseWidthMinUs, s.pulseWidthMaxUs, QT_TRANSLATE_NOOP("rehab::eenm", "pulse width range [us]")},
                  {s.currentMinMa, s.currentMaxMa, QT_TRANSLATE_NOOP("rehab::eenm", "current range [mA]")},
                  {s.frequencyMinHz, s.frequencyMaxHz, QT_TRANSLATE_NOOP("rehab::eenm", "frequency range [Hz]")}};
    for (const auto &r : ranges)
        if (!positive(r.lo) || !positive(r.hi) || r.hi < r.lo)
            return tr("the %1 must be above 0 with its maximum at or above its minimum (%2 .. %3)")
                .arg(tr(r.what), number(r.lo), number(r.hi));
    if (!positive(s.pulseWidthUs) || !positive(s.currentMa) || !positive(s.frequencyHz))
        return tr("the fixed pulse width, current and frequency must be above 0");
    if (s.modulation != Modulation::PulseWidth && (s.pulseWidthUs < s.pulseWidthMinUs || s.pulseWidthUs > s.pulseWidthMaxUs))
        return tr("the fixed pulse width %1 us is outside the stimulator's %2 .. %3 us")
            .arg(number(s.pulseWidthUs), number(s.pulseWidthMinUs), number(s.pulseWidthMaxUs));
    if (s.modulation != Modulation::Amplitude && (s.currentMa < s.currentMinMa || s.currentMa > s.currentMaxMa))
        return tr("the fixed current %1 mA is outside the stimulator's %2 .. %3 mA")
            .arg(number(s.currentMa), number(s.currentMinMa), number(s.currentMaxMa));
    if (s.modulation != Modulation::Frequency && (s.frequencyHz < s.frequencyMinHz || s.frequencyHz > s.frequencyMaxHz))
        return tr("the fixed frequency %1 Hz is outside the stimulator's %2 .. %3 Hz")
            .arg(number(s.frequencyHz), number(s.frequencyMinHz), number(s.frequencyMaxHz));
    if (!std::isfinite(s.interphaseGapUs) || s.interphaseGapUs < 0.0)
        return tr("the interphase gap must be 0 us or more");
    const double longestUs = (s.biphasic ? 2.0 : 1.0) * modulatedMaxPulseWidth(s) + (s.biphasic ? s.interphaseGapUs : 0.0);
    const double periodUs = 1e6 / (s.modulation == Modulation::Frequency ? s.frequencyMaxHz : s.frequencyHz);
    if (longestUs >= periodUs)
        return tr("a pulse of %1 us does not fit in the %2 us between pulses").arg(number(longestUs), number(periodUs));
    return std::nullopt;
}

double modulatedMin(const StimulatorSpec &s)
{
    switch (s.modulation) {
    case Modulation::PulseWidth: return s.pulseWidthMinUs;
    case Modulation::Amplitude: return s.currentMinMa;
    case Modulation::Frequency: return s.frequencyMinHz;
    }
    return 0.0;
}

double modulatedMax(const StimulatorSpec &s)
{
    switch (s.modulation) {
    case Modulation::PulseWidth: return s.pulseWidthMaxUs;
    case Modulation::Amplitude: return s.currentMaxMa;
    case Modulation::Frequency: return s.frequencyMaxHz;
    }
    return 0.0;
}

std::optional<double> modulatedValueFor(const StimulatorSpec &s, double u)
{
    if (!(u > s.inputMinV))
        return std::nullopt;
    const double x = std::min(1.0, (u - s.inputMinV) / (s.inputMaxV - s.inputMinV));
    return modulatedMin(s) + x * (modulatedMax(s) - modulatedMin(s));
}

double inputFor(const StimulatorSpec &s, double value)
{
    const double span = modulatedMax(s) - modulatedMin(s);
    const double x = span > 0.0 ? (value - modulatedMin(s)) / span : 1.0;
    return s.inputMinV + x * (s.inputMaxV - s.inputMinV);
}

Pulse pulseWith(const StimulatorSpec &s, double value)
{
    Pulse p;
    p.pulseWidthUs = s.modulation == Modulation::PulseWidth ? value : s.pulseWidthUs;
    p.currentMa = s.modulation == Modulation::Amplitude ? value : s.currentMa;
    p.frequencyHz = s.modulation == Modulation::Frequency ? value : s.frequencyHz;
    p.biphasic = s.biphasic;
    p.interphaseGapUs = s.biphasic ? s.interphaseGapUs : 0.0;
    return p;
}

Pulse largestPulse(const StimulatorSpec &s)
{
    return pulseWith(s, modulatedMax(s));
}

double RecruitmentCurve::activation(double q) const
{
    if (!(q > 0.0))
        return 0.0;
    if (shape == Shape::PiecewiseLinear) {
        if (q <= thresholdUc)
            return 0.0;
        if (q >= saturationUc)
            return 1.0;
        return (q - thresholdUc) / (saturationUc - thresholdUc);
    }
    const double mid = 0.5 * (thresholdUc + saturationUc);
    const double k = 4.0 / (saturationUc - thresholdUc); // slope k/4 at the midpoint, as the linear curve's
    const double a0 = logistic(-k * mid);
    return std::clamp((logistic(k * (q - mid)) - a0) / (1.0 - a0), 0.0, 1.0);
}

double RecruitmentCurve::inverse(double a) const
{
    if (!(a > 0.0))
        return 0.0;
    if (shape == Shape::PiecewiseLinear)
        return a >= 1.0 ? saturationUc : thresholdUc + a * (saturationUc - thresholdUc);
    const double mid = 0.5 * (thresholdUc + saturationUc);
    const double k = 4.0 / (saturationUc - thresholdUc);
    const double a0 = logistic(-k * mid);
    const double l = std::min(a, 0.999) * (1.0 - a0) + a0; // the logistic's value
    return mid + std::log(l / (1.0 - l)) / k;
}

QString recruitmentShapeKey(RecruitmentCurve::Shape s)
{
    return s == RecruitmentCurve::Shape::Sigmoid ? QStringLiteral("sigmoid") : QStringLiteral("linear");
}

std::optional<RecruitmentCurve::Shape> recruitmentShapeFromKey(const QString &key)
{
    if (key == QLatin1String("linear"))
        return RecruitmentCurve::Shape::PiecewiseLinear;
    if (key == QLatin1String("sigmoid"))
        return RecruitmentCurve::Shape::Sigmoid;
    return std::nullopt;
}

std::optional<QString> validateRecruitment(const RecruitmentCurve &c)
{
    if (!std::isfinite(c.thresholdUc) || c.thresholdUc < 0.0 || !std::isfinite(c.saturationUc) || c.saturationUc <= c.thresholdUc)
        return tr("the recruitment curve needs 0 <= threshold < saturation (%1 .. %2 uC)")
            .arg(number(c.thresholdUc), number(c.saturationUc));
    if (!positive(c.maxForceN))
        return tr("the plateau force must be above 0 N");
    return std::nullopt;
}

std::optional<QString> validateEnvelope(const SafetyEnvelope &e)
{
    const double values[] = {e.maxPulseWidthUs,   e.maxCurrentMa,        e.maxFrequencyHz,    e.maxChargePerPhaseUc,
                             e.electrodeAreaCm2,  e.maxChargeDensityUcPerCm2, e.maxEnergyPerPulseMj, e.loadOhm,
                             e.maxPulseWidthStepUs, e.maxCurrentStepMa,  e.maxFrequencyStepHz};
    for (double v : values)
        if (!positive(v))
            return tr("every limit of the safety envelope, the electrode area and the load must be above 0");
    if (e.maxEnergyPerPulseMj > IecMaxEnergyPerPulseMj)
        return tr("the largest energy per pulse %1 mJ is above the %2 mJ that IEC 60601-2-10 allows; it can be lowered, never raised")
            .arg(number(e.maxEnergyPerPulseMj), number(IecMaxEnergyPerPulseMj));
    return std::nullopt;
}

QString limitName(const QString &key)
{
    if (key == QLatin1String("pulseWidth"))
        return tr("pulse width");
    if (key == QLatin1String("current"))
        return tr("current");
    if (key == QLatin1String("frequency"))
        return tr("frequency");
    if (key == QLatin1String("chargePerPhase"))
        return tr("charge per phase");
    if (key == QLatin1String("chargeDensity"))
        return tr("charge density");
    if (key == QLatin1String("energyPerPulse"))
        return tr("energy per pulse");
    return key;
}

QStringList EnvelopeCheck::violations() const
{
    QStringList out;
    for (const LimitMargin &m : exceeded)
        out << QCoreApplication::translate("rehab::eenm", "%1 %2 %3 exceeds its limit of %4 %3 by %5 %3 (%6 %)")
                   .arg(limitName(m.key), number(m.value), m.unit, number(m.limit), number(-m.margin),
                        numberLocale().toString(-m.marginPct, 'f', 1));
    return out;
}

EnvelopeCheck checkPulse(const Pulse &p, const SafetyEnvelope &e)
{
    if (auto err = validateEnvelope(e)) {
        EnvelopeCheck unchecked;
        unchecked.error = *err;
        return unchecked;
    }
    const double q = p.chargePerPhaseUc();
    const struct {
        const char *key, *unit;
        double value, limit;
    } rows[] = {{"pulseWidth", "us", p.pulseWidthUs, e.maxPulseWidthUs},
                {"current", "mA", p.currentMa, e.maxCurrentMa},
                {"frequency", "Hz", p.frequencyHz, e.maxFrequencyHz},
                {"chargePerPhase", "uC", q, e.maxChargePerPhaseUc},
                {"chargeDensity", "uC/cm2", q / e.electrodeAreaCm2, e.maxChargeDensityUcPerCm2},
                {"energyPerPulse", "mJ", p.energyMj(e.loadOhm), e.maxEnergyPerPulseMj}};
    EnvelopeCheck c;
    for (const auto &r : rows) {
        LimitMargin m;
        m.key = QString::fromLatin1(r.key);
        m.unit = QString::fromLatin1(r.unit);
        m.value = r.value;
        m.limit = r.limit;
        m.margin = r.limit - r.value;
        m.marginPct = r.limit > 0.0 ? 100.0 * m.margin / r.limit : 0.0;
        c.margins.push_back(m);
        if (m.exceeded())
            c.exceeded.push_back(m);
    }
    c.checked = true;
    return c;
}

EnvelopeCheck checkStimulator(const StimulatorSpec &s, const SafetyEnvelope &e)
{
    if (auto err = validateStimulator(s)) {
        EnvelopeCheck unchecked;
        unchecked.error = *err;
        return unchecked;
    }
    return checkPulse(largestPulse(s), e);
}

std::optional<double> SlewLimiter::next(std::optional<double> command)
{
    if (m_stopped)
        return std::nullopt;
    const double target = command ? *command : m_min;
    if (!m_on)
        m_value = m_min;
    m_value = std::clamp(target, m_value - m_step, m_value + m_step);
    // the ramp down of a command of no pulse ends with no pulse once it reaches the minimum
    m_on = command.has_value() || m_value > m_min;
    return m_on ? std::optional<double>(m_value) : std::nullopt;
}

void SlewLimiter::stop()
{
    m_stopped = true;
    m_on = false;
    m_value = m_min;
}

double slewStepFor(const StimulatorSpec &s, const SafetyEnvelope &e)
{
    switch (s.modulation) {
    case Modulation::PulseWidth: return e.maxPulseWidthStepUs;
    case Modulation::Amplitude: return e.maxCurrentStepMa;
    case Modulation::Frequency: return e.maxFrequencyStepHz;
    }
    return 0.0;
}

} // namespace rehab::eenm
