// SPDX-License-Identifier: GPL-3.0-or-later
// The loop at Ts and the pulses at the stimulation frequency: PID -> (linearization) -> D/A -> pulses -> muscle.
#include "core/eenm/pulse_simulation.h"

#include "core/control/discretize.h"
#include "core/control/state_space.h"

#include <QCoreApplication>
#include <QLocale>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace rehab::eenm {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

constexpr double Nan = std::numeric_limits<double>::quiet_NaN();

/// e^{A dt} of the muscle, cached by the interval (to the nanosecond): a fixed rate has a few intervals only.
class Propagator {
public:
    explicit Propagator(const control::StateSpace &continuous) : m_ss(continuous) {}
    const Eigen::Matrix2d &operator()(double dt)
    {
        const long long key = std::llround(dt * 1e9);
        auto it = m_cache.find(key);
        if (it == m_cache.end()) {
            const Eigen::Matrix2d ad = control::c2dZoh(m_ss, double(key) * 1e-9).a;
            it = m_cache.emplace(key, ad).first;
        }
        return it->second;
    }

private:
    control::StateSpace m_ss;
    std::unordered_map<long long, Eigen::Matrix2d> m_cache;
};

/// The largest PID output: with linearization the force maxForce corresponds to u = maxForce / beta.
double pidMax(const PulseSimulationSpec &s)
{
    return s.linearize ? s.recruitment.maxForceN / s.patient.beta : s.stimulator.inputMaxV;
}
double pidMin(const PulseSimulationSpec &s)
{
    return s.linearize ? 0.0 : s.stimulator.inputMinV;
}
} // namespace

std::optional<QString> validatePulseSimulation(const PulseSimulationSpec &s)
{
    if (auto e = validatePatient(s.patient))
        return e;
    if (auto e = validateStimulator(s.stimulator))
        return e;
    if (auto e = validateRecruitment(s.recruitment))
        return e;
    if (auto e = validateEnvelope(s.envelope))
        return e;
    if (!(s.samplingTimeS > 0.0) || !std::isfinite(s.samplingTimeS) || !(s.durationS > 0.0) || !std::isfinite(s.durationS))
        return tr("the sampling time and the duration must be above 0 s");
    if (s.durationS / s.samplingTimeS > 1e7)
        return tr("the duration is more than 10 million sampling periods");
    if (!std::isfinite(s.setpointN))
        return tr("the setpoint must be a number");
    if (!std::isfinite(s.gains.kp) || !std::isfinite(s.gains.ki) || !std::isfinite(s.gains.kd))
        return tr("the gains must be finite");
    if (s.linearize && s.stimulator.modulation == Modulation::Frequency &&
        s.recruitment.activation(s.stimulator.currentMa * s.stimulator.pulseWidthUs * 1e-3) <= 0.0)
        return tr("in frequency modulation the fixed pulse (%1 us at %2 mA) must be above the recruitment threshold")
            .arg(QLocale().toString(s.stimulator.pulseWidthUs, 'g', 4), QLocale().toString(s.stimulator.currentMa, 'g', 4));
    return std::nullopt;
}

control::LoopConfig linearLoopConfigFor(const PulseSimulationSpec &s)
{
    control::LoopConfig c;
    c.samplingTimeS = s.samplingTimeS;
    c.durationS = s.durationS;
    c.setpoint = s.setpointN;
    c.gains = s.gains;
    c.derivative = s.derivative;
    c.outputLimitMinV = pidMin(s);
    c.outputLimitMaxV = pidMax(s);
    c.antiWindup = control::AntiWindup::ConditionalIntegration;
    return c;
}

PulseSimulationResult simulatePulses(const PulseSimulationSpec &s)
{
    PulseSimulationResult out;
    if (auto e = validatePulseSimulation(s)) {
        out.error = *e;
        return out;
    }
    Patient unit = s.patient;
    unit.beta = 1.0;
    const auto muscle = control::realize(plantTransferFunction(unit));
    if (!muscle || muscle->order() != 2) {
        out.error = tr("the muscle model cannot be realized");
        return out;
    }
    Propagator expAt(*muscle);
    const Eigen::Vector2d b = muscle->b;
    const Eigen::RowVector2d c = muscle->c;
    const StimulatorSpec &st = s.stimulator;
    const RecruitmentCurve &rc = s.recruitment;
    const double ts = s.samplingTimeS;
    const double eps = 1e-9 * ts;
    const double fNominal = st.frequencyHz;
    const double fixedChargeUc = st.currentMa * st.pulseWidthUs * 1e-3;
    const double fixedActivation = rc.activation(fixedChargeUc);
    const double uLo = pidMin(s), uHi = pidMax(s);
    const double kdOverTs = s.gains.kd / ts;

    control::LoopConfig cfg = linearLoopConfigFor(s);
    const std::size_t count = cfg.sampleCount();
    out.loop.t.reserve(count);
    out.loop.r.reserve(count);
    out.loop.y.reserve(count);
    out.loop.u.reserve(count);
    out.loop.uDac.reserve(count);

    SlewLimiter limiter(slewStepFor(st, s.envelope), modulatedMin(st));
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    double integral = 0.0, error = 0.0, sensorPrev = 0.0;
    double nextPulseS = 0.0;
    std::size_t pulseIndex = 0;
    double worstMarginPct = std::numeric_limits<double>::infinity();
    out.firstForceS = Nan;

    for (std::size_t k = 0; k < count; ++k) {
        const double tk = double(k) * ts;
        const double y = rc.maxForceN * c.dot(x);
        if (s.stopAtS && !limiter.stopped() && tk + eps >= *s.stopAtS) {
            limiter.stop();
            out.stoppedAtS = *s.stopAtS;
        }

        // the firmware's PID law, its output held in uLo .. uHi with conditional integration
        const double errorPrev = error;
        error = s.setpointN - y;
        const double derivative =
            s.derivative == control::DerivativeOn::Measurement ? kdOverTs * (sensorPrev - y) : kdOverTs * (error - errorPrev);
        sensorPrev = y;
        const double integralBefore = integral;
        integral += s.gains.ki * error * ts;
        double u = s.gains.kp * error + integral + derivative;
        const double held = std::clamp(u, uLo, uHi);
        if (held != u && (u > held) == (error > 0.0))
            integral = integralBefore;
        u = held;

        // the D/A voltage: with linearization, through the inverse of the recruitment curve and of the law
        double uDac = u;
        if (s.linearize) {
            const double activation = s.patient.beta * u / rc.maxForceN;
            if (activation >= 1.0 - 1e-12)
                ++out.saturatedSamples;
            if (activation <= 0.0) {
                uDac = st.inputMinV;
            } else {
                double value = 0.0;
                const double q = rc.inverse(std::min(activation, 1.0));
                switch (st.modulation) {
                case Modulation::PulseWidth: value = q * 1e3 / st.currentMa; break;
                case Modulation::Amplitude: value = q * 1e3 / st.pulseWidthUs; break;
                case Modulation::Frequency: value = fNominal * activation / fixedActivation; break;
                }
                if (value > modulatedMax(st) || value < modulatedMin(st))
                    ++out.saturatedSamples;
                uDac = inputFor(st, std::clamp(value, modulatedMin(st), modulatedMax(st)));
            }
        } else if (uDac >= st.inputMaxV) {
            ++out.saturatedSamples;
        }
        const std::optional<double> command = modulatedValueFor(st, uDac);
        out.loop.t.push_back(tk);
        out.loop.r.push_back(s.setpointN);
        out.loop.y.push_back(y);
        out.loop.u.push_back(u);
        out.loop.uDac.push_back(uDac);

        // the pulses of [t_k, t_k + Ts), each from the latest command
        double tNow = tk;
        const double tEnd = tk + ts;
        while (nextPulseS < tEnd - eps) {
            const double tp = std::max(nextPulseS, tNow);
            if (tp - tNow > eps)
                x = expAt(tp - tNow) * x;
            tNow = tp;
            if (s.stopAtS && !limiter.stopped() && tp + eps >= *s.stopAtS) { // no pulse at or after the stop
                limiter.stop();
                out.stoppedAtS = *s.stopAtS;
            }
            const std::optional<double> value = limiter.next(command);
            if (value && command && std::abs(*value - *command) > 1e-9 * std::max(1.0, std::abs(*command)))
                ++out.slewLimitedPulses;
            if (value) {
                const Pulse pulse = pulseWith(st, *value);
                const EnvelopeCheck check = checkPulse(pulse, s.envelope);
                if (!check.within()) { // refused: the stimulation stops, nothing is clamped
                    out.refusedAtS = tp;
                    out.refusedPulse = check;
                    limiter.stop();
                } else {
                    const double q = pulse.chargePerPhaseUc();
                    const double a = rc.activation(q);
                    x += b * (a / fNominal); // y = maxForce C x: an impulse of area maxForce a / f_nominal
                    if (a > 0.0 && std::isnan(out.firstForceS))
                        out.firstForceS = tp;
                    out.pulses.t.push_back(tp);
                    out.pulses.pulseWidthUs.push_back(pulse.pulseWidthUs);
                    out.pulses.currentMa.push_back(pulse.currentMa);
                    out.pulses.frequencyHz.push_back(pulse.frequencyHz);
                    out.pulses.chargeUc.push_back(q);
                    out.pulses.activation.push_back(a);
                    for (const LimitMargin &m : check.margins)
                        if (m.marginPct < worstMarginPct) {
                            worstMarginPct = m.marginPct;
                            out.worstPulse = check;
                        }
                }
            }
            if (st.modulation == Modulation::Frequency)
                nextPulseS = value ? tp + 1.0 / *value : tEnd;
            else
                nextPulseS = double(++pulseIndex) / fNominal;
        }
        if (tEnd - tNow > eps)
            x = expAt(tEnd - tNow) * x;
    }

    out.metrics = control::computeStepMetrics(out.loop.t, out.loop.y, s.setpointN, s.metrics);
    const double lastSecondFrom = out.loop.t.back() - 1.0;
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t n = 0;
    for (std::size_t k = 0; k < count; ++k)
        if (out.loop.t[k] >= lastSecondFrom) {
            sum += out.loop.y[k];
            lo = std::min(lo, out.loop.y[k]);
            hi = std::max(hi, out.loop.y[k]);
            ++n;
        }
    out.meanForceLastSecondN = n ? sum / double(n) : Nan;
    out.forceRippleN = n ? hi - lo : Nan;
    return out;
}

} // namespace rehab::eenm
