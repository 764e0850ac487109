// SPDX-License-Identifier: GPL-3.0-or-later
// Sip-and-puff flow from drive commands: the pulse each command is entered as, sampled recordings and a live source.
#include "core/wheelchair/flow_synthesis.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <random>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

constexpr double MaxRecordingS = 3600.0;

double windowOf(DriveCommand c, const SipPuffParams &d)
{
    switch (c) {
    case DriveCommand::Stop:
        return d.shortS;
    case DriveCommand::Forward:
    case DriveCommand::Left:
        return d.mediumS;
    case DriveCommand::Backward:
    case DriveCommand::Right:
        break;
    }
    return d.longS;
}
} // namespace

double flowPulseAt(const FlowPulse &p, double edgeS, double t)
{
    const double u = t - p.startS;
    if (u < 0.0 || u >= p.durationS + edgeS)
        return 0.0;
    if (edgeS > 0.0 && u < edgeS)
        return p.amplitude * std::min(u / edgeS, 1.0);
    if (u < p.durationS)
        return p.amplitude;
    return edgeS > 0.0 ? p.amplitude * (1.0 - (u - p.durationS) / edgeS) : 0.0;
}

FlowPulse commandPulse(DriveCommand c, double startS, const SipPuffParams &d, double amplitudeFraction)
{
    const bool sip = c == DriveCommand::Left || c == DriveCommand::Right;
    return {startS, windowOf(c, d), (sip ? -1.0 : 1.0) * amplitudeFraction * d.fullScale};
}

std::optional<QString> validateFlowSynthesisParams(const FlowSynthesisParams &p)
{
    if (auto e = validateSipPuffParams(p.decoder))
        return e;
    if (!(p.sampleRateHz >= 1.0 && p.sampleRateHz <= 10000.0))
        return tr("The flow sampling rate must be between 1 and 10000 Hz (the sensor's ADC: 100 Hz).");
    if (!(p.amplitudeFraction > p.decoder.threshold && p.amplitudeFraction <= 1.0))
        return tr("The pulse height (%1 of the full scale) must be above the threshold (%2) and at most 1, or the "
                  "decoder never sees the pulses.")
            .arg(p.amplitudeFraction)
            .arg(p.decoder.threshold);
    if (!(p.edgeS >= 0.0 && p.edgeS < p.decoder.shortS / 2.0))
        return tr("The rise and fall time of a pulse must be at least 0 and under half the short window.");
    if (!(p.noiseFraction >= 0.0 && p.noiseFraction < 1.0))
        return tr("The noise must be at least 0 and below the full scale.");
    if (!(p.tailS >= 0.0 && p.tailS <= MaxRecordingS))
        return tr("The time recorded after the last pulse must be between 0 and %1 s.").arg(MaxRecordingS);
    return std::nullopt;
}

FlowSynthesisResult synthesizeFlow(const std::vector<TimedCommand> &commands, const FlowSynthesisParams &p)
{
    FlowSynthesisResult r;
    if (auto e = validateFlowSynthesisParams(p)) {
        r.error = *e;
        return r;
    }
    const double sampleS = 1.0 / p.sampleRateHz;
    double freeFromS = 0.0;
    for (const TimedCommand &c : commands) {
        if (!std::isfinite(c.tS) || c.tS < freeFromS - 1e-9) {
            r.error = tr("%1 at %2 s comes too soon: the pulse before it and the decoder's gap end at %3 s.")
                          .arg(driveCommandKey(c.command))
                          .arg(c.tS)
                          .arg(freeFromS, 0, 'f', 2);
            r.pulses.clear();
            return r;
        }
        r.pulses.push_back(commandPulse(c.command, c.tS, p.decoder, p.amplitudeFraction));
        freeFromS = c.tS + r.pulses.back().durationS + p.edgeS + std::max(p.decoder.minGapS, 2.0 * sampleS);
    }
    const double endS = (r.pulses.empty() ? 0.0 : r.pulses.back().startS + r.pulses.back().durationS + p.edgeS) + p.tailS;
    if (endS > MaxRecordingS) {
        r.error = tr("The recording would last %1 s; keep it under %2 s.").arg(endS, 0, 'f', 0).arg(MaxRecordingS);
        r.pulses.clear();
        return r;
    }
    const auto n = static_cast<std::size_t>(std::floor(endS * p.sampleRateHz + 1e-9)) + 1;
    r.tS.reserve(n);
    r.flow.reserve(n);
    std::mt19937 rng(p.seed);
    std::normal_distribution<double> noise(0.0, p.noiseFraction * p.decoder.fullScale);
    std::size_t next = 0; // the first pulse that may still be under way
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * sampleS;
        while (next < r.pulses.size() && t >= r.pulses[next].startS + r.pulses[next].durationS + p.edgeS)
            ++next;
        double x = next < r.pulses.size() ? flowPulseAt(r.pulses[next], p.edgeS, t) : 0.0;
        if (p.noiseFraction > 0.0)
            x += noise(rng);
        r.tS.push_back(t);
        r.flow.push_back(x);
    }
    return r;
}

LiveFlowSource::LiveFlowSource(const FlowSynthesisParams &params)
    : m_params(params)
{
}

void LiveFlowSource::setBreath(Breath breath, double nowS)
{
    advanceTo(nowS);
    m_breath = breath;
}

void LiveFlowSource::advanceTo(double nowS)
{
    const double sampleS = 1.0 / m_params.sampleRateHz;
    const double height = m_params.amplitudeFraction * m_params.decoder.fullScale;
    const double maxStep = m_params.edgeS > 0.0 ? height * sampleS / m_params.edgeS : height;
    const double target = m_breath == Breath::Puff ? height : m_breath == Breath::Sip ? -height : 0.0;
    for (;;) {
        const double t = static_cast<double>(m_t.size()) * sampleS;
        if (t > nowS + 1e-9)
            break;
        if (!m_t.empty())
            m_value += std::clamp(target - m_value, -maxStep, maxStep);
        m_t.push_back(t);
        m_flow.push_back(m_value);
    }
}

} // namespace rehab::wheelchair
