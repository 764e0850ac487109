// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff decoder: hysteresis thresholds and duration windows turn a flow recording into drive commands.
#include "core/wheelchair/sip_puff_decoder.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

/// "puff" / "sip" in the user's language, inside a sentence.
QString kindWord(PulseKind k)
{
    return k == PulseKind::Puff ? tr("puff") : tr("sip");
}

/// Seconds with 3 decimals in the user's language (a decimal comma in pt_BR).
QString seconds(double s)
{
    QLocale loc;
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    return loc.toString(s, 'f', 3);
}

bool finitePositive(double v)
{
    return v > 0.0 && std::isfinite(v);
}

/// Time at which the segment (t0, x0) -> (t1, x1) crosses level (linear interpolation).
double crossing(double t0, double x0, double t1, double x1, double level)
{
    if (x1 == x0)
        return t1;
    const double f = std::clamp((level - x0) / (x1 - x0), 0.0, 1.0);
    return t0 + f * (t1 - t0);
}
} // namespace

QString pulseKindKey(PulseKind k)
{
    return k == PulseKind::Puff ? QStringLiteral("puff") : QStringLiteral("sip");
}

std::optional<QString> validateSipPuffParams(const SipPuffParams &p)
{
    if (!finitePositive(p.fullScale))
        return tr("The full scale of the flow sensor must be positive.");
    if (!(p.threshold > 0.0 && p.threshold < 1.0))
        return tr("The threshold must be a fraction of the full scale between 0 and 1 (default 0.2).");
    if (!(p.hysteresis >= 0.0 && p.hysteresis < p.threshold))
        return tr("The hysteresis must be at least 0 and below the threshold (default 0.05).");
    if (!finitePositive(p.toleranceS))
        return tr("The window tolerance must be positive (default 0.2 s).");
    if (!finitePositive(p.shortS) || !(p.mediumS > p.shortS) || !(p.longS > p.mediumS) || !std::isfinite(p.longS))
        return tr("The pulse windows must increase: short < medium < long (default 0.5, 1.0, 1.5 s).");
    if (p.shortS - p.toleranceS <= 0.0 || p.shortS + p.toleranceS >= p.mediumS - p.toleranceS
        || p.mediumS + p.toleranceS >= p.longS - p.toleranceS)
        return tr("With a tolerance of %1 s the windows %2, %3 and %4 s overlap or start at 0: use a smaller tolerance "
                  "or spread the windows.")
            .arg(p.toleranceS)
            .arg(p.shortS)
            .arg(p.mediumS)
            .arg(p.longS);
    if (!(p.minGapS >= 0.0) || !(p.minGapS < p.shortS - p.toleranceS))
        return tr("The minimum gap must be at least 0 and shorter than the shortest pulse.");
    if (!(p.baselineTimeConstantS >= 0.0) || !std::isfinite(p.baselineTimeConstantS))
        return tr("The baseline time constant must be at least 0 s (0 turns drift tracking off).");
    // Below the full scale: a saturated sensor reads exactly the full scale, and a hard level there is never passed.
    if (!(p.hardThreshold == 0.0 || (p.hardThreshold > p.threshold && p.hardThreshold < 1.0)))
        return tr("The hard threshold must be above the threshold and below the full scale (1), which a saturated sensor "
                  "reads and never passes, or 0 for none.");
    return std::nullopt;
}

std::vector<TimedCommand> DecodeResult::timedCommands() const
{
    std::vector<TimedCommand> out;
    for (const DecodedCommand &c : commands)
        out.push_back({c.tS, c.command});
    return out;
}

DecodeResult decodeSipPuff(const std::vector<double> &t, const std::vector<double> &flow, const SipPuffParams &p)
{
    DecodeResult r;
    if (auto e = validateSipPuffParams(p)) {
        r.error = *e;
        return r;
    }
    if (t.size() != flow.size()) {
        r.error = tr("The time and flow columns have different lengths.");
        return r;
    }
    if (t.size() < 2) {
        r.error = tr("The flow recording has fewer than two samples.");
        return r;
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]) || !std::isfinite(flow[i])) {
            r.error = tr("Row %1 of the flow recording is not a finite number.").arg(i + 1);
            return r;
        }
        if (i > 0 && !(t[i] > t[i - 1])) {
            r.error = tr("The time column must increase on every row (row %1 does not).").arg(i + 1);
            return r;
        }
    }
    const double on = p.threshold * p.fullScale;
    const double off = (p.threshold - p.hysteresis) * p.fullScale;
    const double hard = p.hardThreshold * p.fullScale;
    // The baseline follows the signal only while it is quiet: within half the release level of the baseline. Across
    // the whole band below the release level, a long sub-threshold puff pulled the baseline up, and a sub-threshold sip
    // right after it passed the threshold and was decoded as 'left' (12 hPa puff then 12 hPa sip, soft 13 hPa).
    const double quiet = 0.5 * off;
    enum class State { Idle, Active, Releasing } state = State::Idle;
    PulseKind kind = PulseKind::Puff;
    double start = 0.0, end = 0.0;
    bool hardFired = false; // this pulse already stopped the chair: it gives nothing else
    double baseline = std::abs(flow.front()) < off ? flow.front() : 0.0;

    auto classify = [&](double decidedAt) {
        if (hardFired)
            return;
        const double d = end - start;
        const std::pair<double, DriveCommand> windows[3] = {
            {p.shortS, DriveCommand::Stop},
            {p.mediumS, kind == PulseKind::Puff ? DriveCommand::Forward : DriveCommand::Left},
            {p.longS, kind == PulseKind::Puff ? DriveCommand::Backward : DriveCommand::Right}};
        for (const auto &[centre, cmd] : windows)
            if (std::abs(d - centre) <= p.toleranceS) {
                r.commands.push_back({decidedAt, cmd, kind, start, d});
                return;
            }
        RejectedPulse rej{start, d, kind, {}, {}};
        if (d < p.shortS - p.toleranceS) {
            rej.code = QStringLiteral("too-short");
            rej.reason = tr("A %1 of %2 s is shorter than the shortest window (%3 s): noise or a glitch.")
                             .arg(kindWord(kind), seconds(d), seconds(p.shortS - p.toleranceS));
        } else if (d > p.longS + p.toleranceS) {
            rej.code = QStringLiteral("too-long");
            rej.reason = tr("A %1 of %2 s is longer than the longest window (%3 s).")
                             .arg(kindWord(kind), seconds(d), seconds(p.longS + p.toleranceS));
        } else {
            rej.code = QStringLiteral("between-windows");
            rej.reason = tr("A %1 of %2 s falls between two windows.").arg(kindWord(kind), seconds(d));
        }
        r.rejected.push_back(rej);
    };

    // An active pulse (of the current kind) whose |flow| passed the hard level: Stop now, once a pulse.
    auto checkHard = [&](std::size_t i, double prevSignedX, double signedX) {
        if (hard <= 0.0 || hardFired || !(signedX > hard))
            return;
        double at = i == 0 ? t[i] : std::max(start, crossing(t[i - 1], prevSignedX, t[i], signedX, hard));
        if (!r.commands.empty()) // the previous pulse was decided on this very sample: keep the commands in order
            at = std::max(at, r.commands.back().tS);
        r.commands.push_back({at, DriveCommand::Stop, kind, start, at - start, true});
        hardFired = true;
    };

    double prevT = t.front();
    double prevX = flow.front() - baseline;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double x = flow[i] - baseline;
        const double signedX = kind == PulseKind::Puff ? x : -x;
        const double prevSigned = kind == PulseKind::Puff ? prevX : -prevX;
        switch (state) {
        case State::Idle:
            if (x > on || x < -on) {
                kind = x > on ? PulseKind::Puff : PulseKind::Sip;
                start = i == 0 ? t[i] : crossing(prevT, std::abs(prevX), t[i], std::abs(x), on);
                state = State::Active;
                hardFired = false;
                checkHard(i, kind == PulseKind::Puff ? prevX : -prevX, kind == PulseKind::Puff ? x : -x);
            } else if (p.baselineTimeConstantS > 0.0 && std::abs(x) < quiet && i > 0) {
                const double alpha = std::min(1.0, (t[i] - prevT) / p.baselineTimeConstantS);
                baseline += alpha * (flow[i] - baseline);
            }
            break;
        case State::Active:
            checkHard(i, prevSigned, signedX);
            if (signedX < off) {
                end = crossing(prevT, prevSigned, t[i], signedX, off);
                state = State::Releasing;
                if (p.minGapS == 0.0) {
                    classify(t[i]);
                    state = State::Idle;
                }
            }
            break;
        case State::Releasing:
            if (signedX > on) {
                state = State::Active; // a short dip inside the same pulse
                checkHard(i, prevSigned, signedX);
            } else if (-signedX > on || t[i] - end >= p.minGapS) {
                classify(t[i]);
                state = State::Idle;
                if (-signedX > on) { // the opposite pulse starts right away
                    kind = kind == PulseKind::Puff ? PulseKind::Sip : PulseKind::Puff;
                    start = crossing(prevT, -prevSigned, t[i], -signedX, on);
                    state = State::Active;
                    hardFired = false;
                    checkHard(i, -prevSigned, -signedX);
                }
            }
            break;
        }
        prevT = t[i];
        prevX = x;
    }
    if (state == State::Releasing) {
        classify(t.back());
    } else if (state == State::Active && !hardFired) {
        r.rejected.push_back({start, t.back() - start, kind, QStringLiteral("unfinished"),
                              tr("A %1 still going when the recording ended at %2 s.").arg(kindWord(kind), seconds(t.back()))});
    }
    return r;
}

} // namespace rehab::wheelchair
