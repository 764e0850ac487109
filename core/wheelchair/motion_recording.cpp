// SPDX-License-Identifier: GPL-3.0-or-later
// A measured motion recording (CSV) of the chair, and how far the simulated motion response is from it.
#include "core/wheelchair/motion_recording.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

double rmsOf(const std::vector<double> &t, const std::vector<double> &y, double fromS)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= fromS) {
            sum += y[i] * y[i];
            ++n;
        }
    return n ? std::sqrt(sum / double(n)) : 0.0;
}

double meanOf(const std::vector<double> &t, const std::vector<double> &y, double fromS)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= fromS) {
            sum += y[i];
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

double peakOf(const std::vector<double> &y)
{
    double m = 0.0;
    for (double v : y)
        m = std::max(m, std::abs(v));
    return m;
}

/// Linear interpolation of (x, y) at increasing query points, walking once.
class Interpolator {
public:
    Interpolator(const std::vector<double> &x, const std::vector<double> &y)
        : m_x(x)
        , m_y(y)
    {
    }
    double at(double q)
    {
        while (m_i + 2 < m_x.size() && m_x[m_i + 1] < q)
            ++m_i;
        const double x0 = m_x[m_i], x1 = m_x[m_i + 1];
        const double f = x1 > x0 ? std::clamp((q - x0) / (x1 - x0), 0.0, 1.0) : 0.0;
        return m_y[m_i] + f * (m_y[m_i + 1] - m_y[m_i]);
    }

private:
    const std::vector<double> &m_x;
    const std::vector<double> &m_y;
    std::size_t m_i = 0;
};

SignalComparison compareSignal(const std::vector<double> &measuredT, const std::vector<double> &measured,
                               const std::vector<double> &simT, const std::vector<double> &sim, double fromS,
                               double toS, bool withNrmse)
{
    SignalComparison c;
    if (measured.empty())
        return c;
    c.available = true;
    Interpolator simAt(simT, sim);
    double sumSq = 0.0, sum = 0.0, sumMeasSq = 0.0;
    double worst = -1.0;
    for (std::size_t i = 0; i < measuredT.size(); ++i) {
        const double t = measuredT[i];
        if (t < fromS || t > toS)
            continue;
        const double e = measured[i] - simAt.at(t);
        sumSq += e * e;
        sum += measured[i];
        sumMeasSq += measured[i] * measured[i];
        if (std::abs(e) > worst) {
            worst = std::abs(e);
            c.maxDeviationTimeS = t;
        }
        ++c.samples;
    }
    if (c.samples == 0)
        return c;
    const double n = double(c.samples);
    c.rmsError = std::sqrt(sumSq / n);
    c.maxDeviation = worst;
    const double spread = sumMeasSq - sum * sum / n; // ||measured - mean||^2
    if (withNrmse && spread > 0.0)
        c.nrmsePercent = 100.0 * std::sqrt(sumSq / spread);
    return c;
}
} // namespace

MotionRecordingResult completeMotionRecording(MotionRecording rec, const ChairGeometry &g)
{
    MotionRecordingResult r;
    const std::size_t n = rec.t.size();
    if (n < std::size_t(MinMotionRecordingSamples)) {
        r.error = tr("The recording has %1 samples; at least %2 are needed.").arg(n).arg(MinMotionRecordingSamples);
        return r;
    }
    for (const std::vector<double> *c : {&rec.vMS, &rec.wRadS, &rec.leftWheelRadS, &rec.rightWheelRadS})
        if (!c->empty() && c->size() != n) {
            r.error = tr("Every column of the recording must have one value per time.");
            return r;
        }
    if ((rec.vFromWheels || rec.wFromWheels) && (rec.leftWheelRadS.size() != n || rec.rightWheelRadS.size() != n)) {
        r.error = tr("The recording gives only one wheel speed; give both wl and wr, or v and w.");
        return r;
    }
    if ((rec.vFromWheels || rec.wFromWheels) && !(g.wheelRadiusM > 0.0 && g.trackWidthM > 0.0)) {
        r.error = tr("The wheel speeds need the chair's wheel radius and track width; set them first.");
        return r;
    }
    if (rec.vFromWheels || rec.wFromWheels)
        for (std::size_t i = 0; i < n; ++i) {
            const BodySpeed b = forwardKinematics(g, {rec.leftWheelRadS[i], rec.rightWheelRadS[i]});
            if (rec.vFromWheels)
                rec.vMS[i] = b.vMS;
            if (rec.wFromWheels)
                rec.wRadS[i] = b.wRadS;
        }
    constexpr double Still = 1e-3;
    if (peakOf(rec.vMS) < Still && peakOf(rec.wRadS) < Still) {
        r.error = tr("The chair does not move in this recording (|V| and |W| stay below %1). Record a forward, "
                     "backward, left or right command from rest.")
                      .arg(Still);
        return r;
    }
    const double half = 0.5 * (rec.t.front() + rec.t.back());
    const double linearRms = rec.hasV() ? rmsOf(rec.t, rec.vMS, half) : -1.0;
    const double turnRimRms = rec.hasW() ? rmsOf(rec.t, rec.wRadS, half) * g.trackWidthM / 2.0 : -1.0;
    if (linearRms >= turnRimRms)
        rec.command = meanOf(rec.t, rec.vMS, half) >= 0.0 ? DriveCommand::Forward : DriveCommand::Backward;
    else
        rec.command = meanOf(rec.t, rec.wRadS, half) >= 0.0 ? DriveCommand::Right : DriveCommand::Left;
    r.recording = std::move(rec);
    return r;
}

MotionComparison compareMotion(const MotionRecording &rec, const MotionStepResult &sim)
{
    MotionComparison c;
    if (!sim.error.isEmpty() || sim.t.size() < 2 || sim.vMS.size() != sim.t.size() || sim.wRadS.size() != sim.t.size()) {
        c.error = tr("There is no simulated response to compare with; fix the chair's parameters first.");
        return c;
    }
    if (rec.t.empty()) {
        c.error = tr("The recording is empty.");
        return c;
    }
    c.fromS = std::max(rec.t.front(), sim.t.front());
    c.toS = std::min(rec.t.back(), sim.t.back());
    const auto overlap = std::count_if(rec.t.begin(), rec.t.end(), [&](double t) { return t >= c.fromS && t <= c.toS; });
    if (overlap < MinMotionRecordingSamples) {
        c.error = tr("The recording (%1 .. %2 s) and the simulation (%3 .. %4 s) share %5 samples; at least %6 are "
                     "needed: lengthen the simulated duration, or check that t is in seconds from the command.")
                      .arg(rec.t.front())
                      .arg(rec.t.back())
                      .arg(sim.t.front())
                      .arg(sim.t.back())
                      .arg(overlap)
                      .arg(MinMotionRecordingSamples);
        return c;
    }
    c.v = compareSignal(rec.t, rec.vMS, sim.t, sim.vMS, c.fromS, c.toS, !sim.angular);
    c.w = compareSignal(rec.t, rec.wRadS, sim.t, sim.wRadS, c.fromS, c.toS, sim.angular);
    return c;
}

} // namespace rehab::wheelchair
