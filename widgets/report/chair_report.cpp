// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair report: chair, motors, speed loops with their stability regions and steps, motion, decoder, DSP set.
#include "widgets/report/chair_report.h"

#include "core/device/dsp_protocol.h"
#include "core/io/chair_file.h"
#include "core/wheelchair/chair_study.h"
#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/report/report_layout.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace rehab::widgets {

using namespace rehab::wheelchair;
using control::ControllerKind;
using control::GainInterval;
using control::GainSet;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::widgets", text);
}

const QColor Grey(0x55, 0x55, 0x55);
const QColor Danger(0xb0, 0x00, 0x20);
const QColor SpeedColor(0x1f, 0x5f, 0xa8);
const QColor ReferenceColor(0x55, 0x55, 0x55);
const QColor LimitColor(0xc0, 0x20, 0x20);
const QColor ContinuousFill(0xd4, 0xe3, 0xf5);
const QColor ContinuousEdge(0x6f, 0x95, 0xc8);
const QColor DigitalFill(0x9f, 0xd4, 0x9f);
const QColor DigitalEdge(0x2c, 0x80, 0x2c);
const QColor MarkerColor(0xc0, 0x20, 0x20);

QString num(double v, int significant = 5)
{
    return numberText(v, QString(), significant);
}

QString withUnit(double v, const QString &unit, int significant = 5)
{
    return numberText(v, unit, significant);
}

QString loopTitle(MotorSide side)
{
    return side == MotorSide::Left ? tr("Left speed loop") : tr("Right speed loop");
}

QString motorTitle(MotorSide side)
{
    return side == MotorSide::Left ? tr("Left motor") : tr("Right motor");
}

QString controllerName(ControllerKind k)
{
    switch (k) {
    case ControllerKind::P: return tr("P (proportional)");
    case ControllerKind::PI: return tr("PI (proportional-integral)");
    case ControllerKind::PID: return tr("PID (proportional-integral-derivative)");
    }
    return {};
}

QString commandText(DriveCommand c)
{
    switch (c) {
    case DriveCommand::Stop: return tr("stop");
    case DriveCommand::Forward: return tr("forward");
    case DriveCommand::Backward: return tr("backward");
    case DriveCommand::Left: return tr("left");
    case DriveCommand::Right: return tr("right");
    }
    return {};
}

/// "−0.0317 < Kp < 12.6 or Kp > 20": the exact set, bounds to six significant digits.
QString kpSetText(const GainSet &s)
{
    if (s.empty())
        return tr("none: no Kp makes this loop stable");
    QStringList parts;
    for (const GainInterval &i : s.intervals) {
        const bool lo = std::isfinite(i.lo), hi = std::isfinite(i.hi);
        if (lo && hi)
            parts << QStringLiteral("%1 < Kp < %2").arg(num(i.lo, 6), num(i.hi, 6));
        else if (lo)
            parts << QStringLiteral("Kp > %1").arg(num(i.lo, 6));
        else if (hi)
            parts << QStringLiteral("Kp < %1").arg(num(i.hi, 6));
        else
            parts << tr("every Kp");
    }
    return parts.join(tr(" or "));
}

QString paramUnitText(const char *unit)
{
    const QLatin1String u(unit);
    if (u == QLatin1String("sensor units"))
        return tr("sensor unit"); // a table's unit column names the unit, singular: "1 sensor units" reads wrong
    if (u == QLatin1String("fraction"))
        return tr("fraction of full scale");
    if (u == QLatin1String("-"))
        return QStringLiteral("—");
    return QString(u).replace(QLatin1String("V.s"), QStringLiteral("V·s")).replace(QLatin1String("^2"), QStringLiteral("²"));
}

QString paramValueText(const device::dsp::ParamSpec &p, double v)
{
    if (p.type == device::dsp::ParamType::U32)
        return QLocale().toString(qlonglong(std::llround(v)));
    return QLocale().toString(v, 'g', 7); // float32 holds about 7 significant digits
}

// --- the stability-region figure --------------------------------------------------------------------------------

using RegionView = RegionWindow;

/// Tick values at a 1-2-2.5-5 step covering lo .. hi with about `count` intervals, and the decimals they need.
std::pair<std::vector<double>, int> ticks(double lo, double hi, int count)
{
    const double raw = (hi - lo) / count;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    std::vector<double> t;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
        t.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
    const int decimals = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)) + (std::fmod(step / mag, 1.0) > 0.01 ? 1 : 0));
    return {t, decimals};
}

/// The region of one map as a path: between consecutive Ki rows with as many intervals, trapezoids joining the
/// exact bounds; elsewhere each row's intervals over half the gap to its neighbours.
QPainterPath regionPath(const control::RegionMap &m, const std::function<QPointF(double, double)> &at, double kpFar,
                        double kpNear)
{
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    auto clip = [&](double v) { return std::clamp(v, kpNear, kpFar); };
    const std::vector<double> &ki = m.kiValues;
    for (std::size_t r = 0; r + 1 < ki.size(); ++r) {
        const auto &a = m.rowSets[r].intervals, &b = m.rowSets[r + 1].intervals;
        if (a.size() == b.size()) {
            for (std::size_t j = 0; j < a.size(); ++j) {
                QPolygonF q;
                q << at(clip(a[j].lo), ki[r]) << at(clip(a[j].hi), ki[r]) << at(clip(b[j].hi), ki[r + 1])
                  << at(clip(b[j].lo), ki[r + 1]);
                path.addPolygon(q);
                path.closeSubpath();
            }
        } else {
            const double mid = 0.5 * (ki[r] + ki[r + 1]);
            for (const GainInterval &i : a)
                path.addRect(QRectF(at(clip(i.lo), ki[r]), at(clip(i.hi), mid)).normalized());
            for (const GainInterval &i : b)
                path.addRect(QRectF(at(clip(i.lo), mid), at(clip(i.hi), ki[r + 1])).normalized());
        }
    }
    return path;
}

/// The exact boundaries: each finite bound joined to the same bound of the next row (same interval count).
void drawBoundaries(QPainter &p, const control::RegionMap &m, const std::function<QPointF(double, double)> &at,
                    const QColor &color)
{
    p.setPen(QPen(color, 1.3));
    p.setBrush(Qt::NoBrush);
    const std::vector<double> &ki = m.kiValues;
    for (std::size_t r = 0; r + 1 < ki.size(); ++r) {
        const auto &a = m.rowSets[r].intervals, &b = m.rowSets[r + 1].intervals;
        if (a.size() != b.size())
            continue;
        for (std::size_t j = 0; j < a.size(); ++j) {
            if (std::isfinite(a[j].lo) && std::isfinite(b[j].lo))
                p.drawLine(at(a[j].lo, ki[r]), at(b[j].lo, ki[r + 1]));
            if (std::isfinite(a[j].hi) && std::isfinite(b[j].hi))
                p.drawLine(at(a[j].hi, ki[r]), at(b[j].hi, ki[r + 1]));
        }
    }
}

void drawRegionPanel(QPainter &p, const QRectF &area, const QFont &body, const RegionView &v, double kp, double ki,
                     const QString &title, bool labelGains)
{
    QFont small = body;
    small.setPointSizeF(8);
    QFont bold = body;
    bold.setPointSizeF(8.5);
    bold.setBold(true);
    const QFontMetricsF fm(small, p.device());
    const double titleH = fm.height() + 6;
    const QRectF plot(area.left() + 58, area.top() + titleH, area.width() - 58 - 8, area.height() - titleH - 2 * fm.height() - 14);
    auto at = [&](double x, double y) {
        return QPointF(plot.left() + (x - v.kpLo) / (v.kpHi - v.kpLo) * plot.width(),
                       plot.bottom() - (y - v.kiLo) / (v.kiHi - v.kiLo) * plot.height());
    };
    const double far = v.kpHi + (v.kpHi - v.kpLo), near = v.kpLo - (v.kpHi - v.kpLo);
    const auto [xt, xDecimals] = ticks(v.kpLo, v.kpHi, 5);
    const auto [yt, yDecimals] = ticks(v.kiLo, v.kiHi, 5);

    p.setFont(bold);
    p.setPen(QColor(0x1f, 0x3f, 0x6f));
    p.drawText(QRectF(plot.left(), area.top(), plot.width(), titleH - 2), Qt::AlignLeft | Qt::AlignVCenter, title);

    p.save();
    p.setClipRect(plot);
    p.fillRect(plot, Qt::white);
    p.setPen(Qt::NoPen);
    p.setBrush(ContinuousFill);
    p.drawPath(regionPath(v.continuous, at, far, near));
    p.setBrush(DigitalFill);
    p.drawPath(regionPath(v.digital, at, far, near));
    p.setPen(QPen(QColor(0x80, 0x80, 0x80), 0.5, Qt::DotLine));
    for (double x : xt)
        p.drawLine(at(x, v.kiLo), at(x, v.kiHi));
    for (double y : yt)
        p.drawLine(at(v.kpLo, y), at(v.kpHi, y));
    drawBoundaries(p, v.continuous, at, ContinuousEdge);
    drawBoundaries(p, v.digital, at, DigitalEdge);
    // the Ki row the tables' Kp sets belong to, and the current gains
    p.setPen(QPen(MarkerColor, 1.0, Qt::DashLine));
    p.drawLine(at(v.kpLo, ki), at(v.kpHi, ki));
    const QPointF g = at(kp, ki);
    p.setPen(QPen(MarkerColor, 2.0));
    p.setBrush(Qt::white);
    p.drawEllipse(g, 5, 5);
    p.drawLine(g + QPointF(-8, 0), g + QPointF(8, 0));
    p.drawLine(g + QPointF(0, -8), g + QPointF(0, 8));
    if (labelGains) {
        p.setFont(small);
        const QString gl = QStringLiteral("Kp = %1, Ki = %2").arg(num(kp, 4), num(ki, 4));
        // above the marker (below it near the top), kept inside the plot
        const double w = fm.horizontalAdvance(gl) + 8, h = fm.height() + 2;
        double top = g.y() - h - 10;
        if (top < plot.top() + 2)
            top = g.y() + 10;
        const double left = std::clamp(g.x() - w / 2, plot.left() + 2, std::max(plot.left() + 2, plot.right() - w - 2));
        const QRectF labelRect(left, top, w, h);
        p.fillRect(labelRect, Qt::white);
        p.setPen(MarkerColor);
        p.drawText(labelRect, Qt::AlignCenter, gl);
    }
    p.restore();

    p.setPen(QPen(QColor(0x30, 0x30, 0x30), 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    p.setFont(small);
    for (double x : xt) {
        const QPointF a = at(x, v.kiLo);
        p.drawLine(a, a + QPointF(0, 4));
        p.drawText(QRectF(a.x() - 40, a.y() + 5, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                   QLocale().toString(x, 'f', xDecimals));
    }
    for (double y : yt) {
        const QPointF a = at(v.kpLo, y);
        p.drawLine(a, a - QPointF(4, 0));
        p.drawText(QRectF(area.left() + 12, a.y() - fm.height() / 2, plot.left() - area.left() - 18, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QLocale().toString(y, 'f', yDecimals));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + 6 + fm.height(), plot.width(), fm.height() + 4), Qt::AlignCenter,
               tr("Kp [V/(rad/s)]"));
    p.save();
    p.translate(area.left() + 6, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -7, plot.height(), 14), Qt::AlignCenter, tr("Ki [V/rad]"));
    p.restore();
}

/// Two panels side by side (the whole digital region, and around the current gains) over one legend row.
void drawRegionFigure(QPainter &p, const QRectF &area, const QFont &body, const SpeedLoopRegion &f, double samplingTimeS)
{
    QFont small = body;
    small.setPointSizeF(8);
    const QFontMetricsF fm(small, p.device());
    const double legendH = fm.height() + 8;
    const double half = area.width() / 2;
    drawRegionPanel(p, QRectF(area.left(), area.top(), half - 6, area.height() - legendH), body, f.whole, f.kp, f.ki,
                    tr("The whole digital region"), false);
    drawRegionPanel(p, QRectF(area.left() + half + 6, area.top(), half - 6, area.height() - legendH), body, f.near, f.kp,
                    f.ki, tr("Around the current gains"), true);

    p.setFont(small);
    double x = area.left() + 58;
    const double y = area.bottom() - legendH + 4;
    auto swatch = [&](const QColor &fill, const QColor &edge, const QString &text) {
        p.setPen(QPen(edge, 1.0));
        p.setBrush(fill);
        p.drawRect(QRectF(x, y + 2, 18, fm.height() - 4));
        p.setPen(QColor(0x20, 0x20, 0x20));
        const double w = fm.horizontalAdvance(text);
        p.drawText(QRectF(x + 23, y, w + 4, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, text);
        x += 23 + w + 18;
    };
    swatch(ContinuousFill, ContinuousEdge, tr("continuous loop stable"));
    swatch(DigitalFill, DigitalEdge, tr("digital loop stable at Ts = %1 ms").arg(num(samplingTimeS * 1000.0, 4)));
    p.setPen(QPen(MarkerColor, 2.0));
    p.setBrush(Qt::white);
    p.drawEllipse(QPointF(x + 6, y + fm.height() / 2), 4, 4);
    p.setPen(QColor(0x20, 0x20, 0x20));
    const QString cur = tr("current gains (dashed: their Ki)");
    p.drawText(QRectF(x + 16, y, fm.horizontalAdvance(cur) + 4, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, cur);
    p.setBrush(Qt::NoBrush);
}

// --- time responses --------------------------------------------------------------------------------------------

std::vector<PlotMarker> stepMarkers(const std::vector<double> &t, const std::vector<double> &y,
                                    const control::StepMetrics &m, const control::StepMetricsSpec &spec,
                                    const QString &unit)
{
    std::vector<PlotMarker> markers;
    if (t.empty() || y.empty())
        return markers;
    const double y0 = y.front();
    auto firstAt = [&](double level) {
        const bool rising = m.finalValue >= y0;
        for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
            if (rising ? y[i] >= level : y[i] <= level)
                return std::pair{t[i], y[i]};
        return std::pair{std::nan(""), std::nan("")};
    };
    if (std::isfinite(m.riseTimeS) && std::isfinite(m.finalValue)) {
        const auto [tx, yx] = firstAt(y0 + spec.riseHigh * (m.finalValue - y0));
        if (std::isfinite(tx))
            markers.push_back({tr("Rise time %1 s").arg(num(m.riseTimeS, 4)), tx, yx});
    }
    if (m.settled) {
        std::size_t i = 0;
        while (i + 1 < t.size() && t[i] < m.settlingTimeS)
            ++i;
        markers.push_back({tr("Settling time %1 s").arg(num(m.settlingTimeS, 4)), m.settlingTimeS, y[i]});
    }
    if (std::isfinite(m.peak) && m.overshootPct > 0.0)
        markers.push_back({tr("Peak %1 %2 (%3 % overshoot)").arg(num(m.peak, 4), unit, num(m.overshootPct, 3)),
                           m.peakTimeS, m.peak});
    return markers;
}

void addSettlingBand(ResponsePlot &plot, const control::StepMetrics &m, const control::StepMetricsSpec &spec,
                     double y0, double tEnd)
{
    if (!std::isfinite(m.finalValue))
        return;
    const double half = spec.settlingBand * std::abs(m.finalValue - y0);
    plot.addBand(tr("Settling band ±%1 %").arg(num(spec.settlingBand * 100.0)), m.finalValue - half,
                 m.finalValue + half, 0.0, tEnd, QColor(0x2c, 0xa0, 0x2c));
}

QList<QPair<QString, QString>> metricRows(const control::StepMetrics &m, const control::StepMetricsSpec &spec,
                                          const QString &unit, double durationS)
{
    return {
        {tr("Rise time (%1-%2 %)").arg(num(spec.riseLow * 100), num(spec.riseHigh * 100)), withUnit(m.riseTimeS, tr("s"), 4)},
        {tr("Settling time (±%1 %)").arg(num(spec.settlingBand * 100.0)),
         m.settled ? withUnit(m.settlingTimeS, tr("s"), 4) : tr("not settled within %1 s").arg(num(durationS))},
        {tr("Overshoot"), withUnit(m.overshootPct, tr("%"), 3)},
        {tr("Peak"), tr("%1 at %2").arg(withUnit(m.peak, unit, 4), withUnit(m.peakTimeS, tr("s"), 4))},
        {tr("Final value"), withUnit(m.finalValue, unit, 5)},
        {tr("Steady-state error"), withUnit(m.steadyStateError, unit, 3)},
    };
}

/// The motion responses the report shows, in the study's order.
constexpr DriveCommand ReportMotions[] = {DriveCommand::Forward, DriveCommand::Right};

/// What every section writes into and the running figure number.
struct ReportContext {
    PageFlow &flow;
    const ChairSetup &s;
    const ChairReportOptions &o;
    const ChairStudyResult &study;
    int figure;
};

QString figureCaption(ReportContext &c, const QString &text)
{
    return tr("Figure %1. %2").arg(++c.figure).arg(text);
}

void chairSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    const ChairSetup &s = c.s;
    const ChairParams &chair = s.chair;
    flow.heading(tr("The chair"));
    const QStringList header{tr("Quantity"), tr("Value"), tr("Unit")};
    const QList<double> cols{0.56, 0.26, 0.18};
    flow.grid(header,
              {{tr("Name"), s.name.isEmpty() ? tr("(no name)") : s.name, QString()},
               {tr("Drive wheel radius R"), num(chair.geometry.wheelRadiusM), tr("m")},
               {tr("Distance between the drive wheels D"), num(chair.geometry.trackWidthM), tr("m")},
               {tr("Gear ratio m (motor turns per wheel turn)"), num(chair.gearRatio), QStringLiteral("—")},
               {tr("PWM limit (largest armature voltage, ±)"), num(chair.pwmLimitV), tr("V")},
               {tr("Maximum linear speed V"), num(chair.maxSpeedMS), tr("m/s")},
               {tr("Maximum angular speed W"), num(chair.maxTurnRateRadS), tr("rad/s")},
               {tr("Acceleration ramp on the V reference"), num(chair.maxAccelerationMS2), tr("m/s²")},
               {tr("Acceleration ramp on the W reference"), num(chair.maxAngularAccelerationRadS2), tr("rad/s²")}},
              cols);
    flow.paragraph(tr("Command speeds: what each decoded command asks for."), Grey, true);
    flow.grid(header,
              {{tr("Cruise speed (after “forward”)"), num(s.speeds.cruiseSpeedMS), tr("m/s")},
               {tr("Reverse speed (after “backward”)"), num(s.speeds.reverseSpeedMS), tr("m/s")},
               {tr("Turn rate (after “left” or “right”)"), num(s.speeds.turnRateRadS), tr("rad/s")},
               {tr("Turning keeps the linear speed"), s.speeds.turnWhileMoving ? tr("yes") : tr("no (turns on the spot)"),
                QString()},
               {tr("Cruise speed at the motor shaft (the speed-loop step below)"), num(cruiseShaftSpeedRadS(s)),
                tr("rad/s")}},
              cols);
}

void motorsSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    const ChairSetup &s = c.s;
    flow.heading(tr("Motor models"));
    flow.paragraph(tr("H(s) = ω(s) / V(s) = K m / (T s + 1) = b / (s + p), with b = K m / T and p = 1 / T: armature "
                      "voltage [V] to the motor-shaft speed the encoder measures [rad/s]."));
    auto pole = [](const MotorModel &m) {
        return QStringLiteral("%1 / (s + %2)").arg(num(m.gainRadSPerV / m.timeConstantS, 5), num(1.0 / m.timeConstantS, 5));
    };
    const MotorModel pl = paperLeftMotor(), pr = paperRightMotor();
    flow.grid({QString(), motorTitle(MotorSide::Left), motorTitle(MotorSide::Right)},
              {{tr("Gain K m [rad/s per V]"), num(s.chair.left.gainRadSPerV), num(s.chair.right.gainRadSPerV)},
               {tr("Time constant T [s]"), num(s.chair.left.timeConstantS), num(s.chair.right.timeConstantS)},
               {tr("Pole form b / (s + p)"), pole(s.chair.left), pole(s.chair.right)},
               {tr("The paper's identified model (reference)"), pole(pl), pole(pr)},
               {tr("The paper's K m [rad/s per V], T [s]"), QStringLiteral("%1, %2").arg(num(pl.gainRadSPerV), num(pl.timeConstantS)),
                QStringLiteral("%1, %2").arg(num(pr.gainRadSPerV), num(pr.timeConstantS))}},
              {0.4, 0.3, 0.3});
    flow.paragraph(tr("The paper identified its motors from a 7 V step sampled at 1 ms, filtered at 50 Hz, with an "
                      "ARMAX fit."),
                   Grey, true);
}

void loopSection(ReportContext &c, MotorSide side)
{
    PageFlow &flow = c.flow;
    const ChairSetup &s = c.s;
    const MotorLoopSetup &l = s.loop(side);
    const LoopStudy &ls = c.study.loop(side);
    const control::PidGains g = ls.gains;
    flow.heading(loopTitle(side));
    const control::KpSetResult &cont = ls.continuousKp;
    const control::KpSetResult &dig = ls.digitalKp;
    QList<QPair<QString, QString>> rows = {
        {tr("Controller"), controllerName(l.controller)},
        {tr("Kp"), withUnit(g.kp, tr("V/(rad/s)"), 6)},
    };
    if (l.controller != ControllerKind::P)
        rows.append({tr("Ki"), withUnit(g.ki, tr("V/rad"), 6)});
    if (l.controller == ControllerKind::PID)
        rows.append({tr("Kd (on the measurement)"), withUnit(g.kd, tr("V·s/rad"), 6)});
    rows.append({tr("Sampling period Ts"), tr("%1 ms").arg(num(l.samplingTimeS * 1000.0))});
    rows.append({tr("Computation delay"), tr("%1 µs").arg(num(l.computationDelayS * 1e6))});
    // The DSP's own time for this law on both motors (docs/dsp-protocol.md, section 11); the delay above stays as entered.
    const wheelchair::DspBudget &budget = ls.budget;
    const wheelchair::DspBudgetFit &budgetFit = ls.budgetFit;
    if (budget.ok())
        rows.append({tr("DSP speed-loop interrupt (both motors, this law)"),
                     tr("%1 µs, %2 % of Ts").arg(num(budget.totalUs, 3), num(100.0 * (1.0 - budgetFit.idleFraction), 2))});
    rows.append({tr("Stable Kp [V/(rad/s)], continuous loop"), cont.error.isEmpty() ? kpSetText(cont.kp) : cont.error});
    rows.append({tr("Stable Kp [V/(rad/s)], digital loop at Ts"), dig.error.isEmpty() ? kpSetText(dig.kp) : dig.error});
    flow.table(rows);
    if (budgetFit.finding)
        flow.paragraph(budgetFit.finding->message, budgetFit.finding->severity == control::Severity::Danger ? Danger : Grey);
    if (l.controller != ControllerKind::P)
        flow.paragraph(tr("The stable Kp sets are exact (Routh on the characteristic polynomial; the digital loop "
                          "through w = (z − 1)/(z + 1) with the motor discretized by ZOH) at this loop's Ki and Kd."),
                       Grey, true);
    if (!dig.warning.isEmpty())
        flow.paragraph(dig.warning, QColor(0x80, 0x50, 0x00), true);
    if (dig.error.isEmpty()) {
        if (dig.kp.contains(g.kp)) {
            const double boundary = ls.nearestDigitalBoundaryKp;
            flow.paragraph(std::isfinite(boundary)
                               ? tr("The digital loop is stable with Kp = %1; the nearest stability boundary is at "
                                    "Kp = %2.")
                                     .arg(withUnit(g.kp, tr("V/(rad/s)"), 4), withUnit(boundary, tr("V/(rad/s)"), 4))
                               : tr("The digital loop is stable."));
        } else {
            flow.paragraph(tr("The digital loop is UNSTABLE with Kp = %1: choose Kp within the digital set above.")
                               .arg(num(g.kp, 6)),
                           Danger);
        }
    }

    // How far from unstable, with the computation delay (the stable Kp sets above are without it)
    const SpeedLoopMarginsResult &margins = ls.margins;
    flow.ensure(200);
    flow.paragraph(tr("Margins of L(z) = C(z) G(z), the loop broken at the motor input, with a computation delay of %1 µs:")
                       .arg(num(l.computationDelayS * 1e6)));
    if (!margins.ok()) {
        flow.paragraph(margins.error, Danger);
    } else {
        QList<QPair<QString, QString>> marginTable;
        for (const MarginRow &row : marginRows(margins.margins))
            marginTable.append({row.name, row.value});
        flow.table(marginTable);
        flow.paragraph(stabilityText(margins.margins), margins.margins.stable ? QColor(0x20, 0x60, 0x20) : Danger);
        if (margins.findings.empty())
            flow.paragraph(tr("Every margin meets the usual rules (gain margin ≥ %1 dB, phase margin ≥ %2°, Ms ≤ %3).")
                               .arg(num(control::MinGainMarginDb), num(control::MinPhaseMarginDeg),
                                    num(control::MaxSensitivityPeak)),
                           QColor(0x20, 0x60, 0x20));
        for (const control::Diagnostic &d : margins.findings)
            flow.paragraph(QStringLiteral("• ") + d.message,
                           d.severity == control::Severity::Danger ? Danger : QColor(0x80, 0x50, 0x00));
    }

    if (l.controller == ControllerKind::P) {
        flow.paragraph(tr("The (Kp, Ki) stability region is drawn for PI and PID loops; this loop is P, its stable "
                          "Kp set is given above."),
                       Grey, true);
    } else if (ls.region) {
        const SpeedLoopRegion &f = *ls.region;
        if (!f.error.isEmpty()) {
            flow.paragraph(tr("No stability region: %1").arg(f.error), Danger);
        } else {
            const double h = 300;
            flow.ensure(h + 40);
            drawRegionFigure(flow.painter(), flow.reserve(h), flow.body(), f, l.samplingTimeS);
            flow.paragraph(figureCaption(c, 
                               tr("%1: stability regions in the (Kp, Ki) plane at Kd = %2 of the continuous loop and of "
                                  "the digital loop at Ts = %3 ms, on the left the whole digital region, on the right "
                                  "around the current gains; each drawn from the exact Kp sets of its Ki rows.")
                                   .arg(loopTitle(side), num(g.kd, 4), num(l.samplingTimeS * 1000.0))),
                           Grey, true);
        }
    }

    const MotorStepSpec &step = ls.stepSpec;
    const MotorStepResult &r = ls.step;
    flow.ensure(330); // the heading, the step's description and the speed plot stay together
    flow.heading(side == MotorSide::Left ? tr("Left motor step response") : tr("Right motor step response"));
    if (!r.error.isEmpty()) {
        flow.paragraph(r.error, Danger);
        return;
    }
    flow.paragraph(tr("Speed reference step of %1 rad/s at the motor shaft (the cruise speed) from rest, PWM limit "
                      "±%2 V, simulated sample by sample at Ts.")
                       .arg(num(step.stepRadS), num(step.pwmLimitV)));
    ResponsePlot speed, voltage;
    speed.resize(int(flow.width()), 230);
    voltage.resize(int(flow.width()), 150);
    speed.setAxisLabels(tr("Time [s]"), tr("Shaft speed ω [rad/s]"));
    speed.setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    addSettlingBand(speed, r.metrics, step.metrics, 0.0, step.durationS);
    speed.addLevel(tr("Reference %1 rad/s").arg(num(step.stepRadS)), step.stepRadS, 0.0, step.durationS, ReferenceColor);
    speed.addSeries(tr("ω(t): %1").arg(motorTitle(side)), r.t, r.speedRadS, SpeedColor,
                    ResponsePlot::Style::Line, 2.0);
    speed.setMarkers(stepMarkers(r.t, r.speedRadS, r.metrics, step.metrics, tr("rad/s")));
    speed.finish();
    voltage.setAxisLabels(tr("Time [s]"), tr("Voltage [V]"));
    voltage.setLegendCorner(Qt::AlignRight | Qt::AlignTop);
    voltage.addLevel(tr("PWM limit ±%1 V").arg(num(step.pwmLimitV)), step.pwmLimitV, 0.0, step.durationS, LimitColor);
    voltage.addLevel(tr("PWM lower limit"), -step.pwmLimitV, 0.0, step.durationS, LimitColor);
    voltage.addSeries(tr("v(t): speed-loop output"), r.t, r.voltageV, SpeedColor, ResponsePlot::Style::Line, 1.8);
    voltage.finish();
    flow.plot(speed, figureCaption(c, tr("%1: shaft speed after the step, with the reference, the settling band and "
                                      "the rise-time, settling-time and peak markers.")
                                       .arg(motorTitle(side))),
              230);
    flow.plot(voltage, figureCaption(c, tr("%1: armature voltage the speed loop applies, with the PWM limits.")
                                         .arg(motorTitle(side))),
              150);
    QList<QPair<QString, QString>> mrows = metricRows(r.metrics, step.metrics, tr("rad/s"), step.durationS);
    const control::Range v = control::rangeOf(r.voltageV);
    mrows.append({tr("Armature voltage range"), tr("%1 to %2 V").arg(num(v.min, 4), num(v.max, 4))});
    mrows.append({tr("Time at the PWM limit"), withUnit(r.saturatedS, tr("s"), 4)});
    flow.table(mrows);
    if (r.diverged)
        flow.paragraph(tr("The response grows without bound: these gains make the loop unstable."), Danger);
}

void motionSection(ReportContext &c, std::size_t index)
{
    PageFlow &flow = c.flow;
    const DriveCommand command = ReportMotions[index];
    MotionStepSpec spec;
    spec.durationS = c.o.motionDurationS;
    const MotionStepResult &r = c.study.motions.at(index);
    const bool angular = command == DriveCommand::Left || command == DriveCommand::Right;
    flow.heading(angular ? tr("Angular response to “%1”").arg(commandText(command))
                         : tr("Linear response to “%1”").arg(commandText(command)));
    if (!r.error.isEmpty()) {
        flow.paragraph(r.error, Danger);
        return;
    }
    const QString unit = angular ? tr("rad/s") : tr("m/s");
    QList<QPair<QString, QString>> rows = {
        {angular ? tr("Target W") : tr("Target V"), withUnit(angular ? r.targetWRadS : r.targetVMS, unit)}};
    rows.append(metricRows(r.metrics, spec.metrics, unit, spec.durationS));
    rows.append({angular ? tr("Largest |V| during the turn") : tr("Largest |W| while driving straight"),
                 withUnit(r.crossMotionPeak, angular ? tr("m/s") : tr("rad/s"), 3)});
    rows.append({tr("Time at the PWM limit, left / right"),
                 QStringLiteral("%1 / %2 s").arg(num(r.leftSaturatedS, 4), num(r.rightSaturatedS, 4))});
    flow.table(rows);

    ResponsePlot plot;
    plot.resize(int(flow.width()), 230);
    plot.setAxisLabels(tr("Time [s]"), angular ? tr("Angular speed W [rad/s]") : tr("Linear speed V [m/s]"));
    plot.setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    const std::vector<double> &y = angular ? r.wRadS : r.vMS;
    const std::vector<double> &ref = angular ? r.wReferenceRadS : r.vReferenceMS;
    addSettlingBand(plot, r.metrics, spec.metrics, y.empty() ? 0.0 : y.front(), spec.durationS);
    plot.addSeries(angular ? tr("W reference (after the ramp)") : tr("V reference (after the ramp)"), r.t, ref,
                   ReferenceColor, ResponsePlot::Style::Dashed, 1.4);
    plot.addSeries(angular ? tr("W(t) of the simulated chair") : tr("V(t) of the simulated chair"), r.t, y,
                   SpeedColor, ResponsePlot::Style::Line, 2.0);
    plot.setMarkers(stepMarkers(r.t, y, r.metrics, spec.metrics, unit));
    plot.finish();
    flow.plot(plot,
              figureCaption(c, angular ? tr("Angular speed W(t) after “%1” from rest (W > 0 turns right), both speed "
                                         "loops and motors simulated.")
                                          .arg(commandText(command))
                                    : tr("Linear speed V(t) after “%1” from rest, both speed loops and motors "
                                         "simulated.")
                                          .arg(commandText(command))),
              230);
}

void brakingSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    if (!c.study.braking)
        return;
    const BrakingCheckResult &b = *c.study.braking;
    flow.ensure(160);
    flow.heading(tr("Stopping distance"));
    if (!b.ok()) {
        flow.paragraph(b.error, Danger);
        return;
    }
    flow.paragraph(tr("After “stop” from the command speed, at the chair's deceleration ramp of %1 m/s² on the V "
                      "reference, both speed loops and motors simulated: the path from the command to standstill (both "
                      "wheels below 1 mm/s).")
                       .arg(num(activeProfileOf(c.s).decelerationMS2)));
    const auto row = [&](const QString &name, const StopDistance &d) {
        return QStringList{name, withUnit(std::abs(d.speedAtCommandMS), tr("m/s"), 3), withUnit(d.stoppingDistanceM, tr("m"), 3),
                           withUnit(d.stoppingTimeS, tr("s"), 3)};
    };
    flow.grid({tr("Direction"), tr("Speed at “stop”"), tr("Stopping distance"), tr("Time to standstill")},
              {row(tr("forward"), b.forward), row(tr("reverse"), b.reverse)}, {0.25, 0.25, 0.25, 0.25});
    if (c.o.brakingLimitM) {
        if (b.overLimit())
            flow.paragraph(tr("Over the allowed braking distance of %1 m: %2 m.").arg(num(*c.o.brakingLimitM), num(b.worstDistanceM, 3)),
                           Danger);
        else
            flow.paragraph(tr("Within the allowed braking distance of %1 m.").arg(num(*c.o.brakingLimitM)),
                           QColor(0x20, 0x60, 0x20));
    }
    flow.paragraph(tr("The power-chair manuals ask for a braking-distance test on the chair after every change of the "
                      "deceleration; this is the simulated value to compare with."),
                   Grey, true);
}

/// The chair's driving profiles, each with its braking check against its own limit (red when over it).
void profilesSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    const ChairSetup &s = c.s;
    flow.ensure(160);
    flow.heading(tr("Driving profiles"));
    flow.paragraph(tr("What the clinician set for each user or situation; the active profile is the one pushed to the "
                      "chair. The braking check stops from each profile's top speeds at its deceleration and tremor "
                      "damping."),
                   Grey, true);
    QList<QStringList> rows;
    QStringList over;
    for (std::size_t i = 0; i < s.profiles.profiles.size(); ++i) {
        const bool active = int(i) == s.profiles.active;
        const DrivingProfile p = active ? activeProfileOf(s) : s.profiles.profiles[i];
        QStringList marks;
        if (active)
            marks << tr("active");
        if (int(i) == s.profiles.attendant)
            marks << tr("attendant");
        const QString name = marks.isEmpty() ? p.name : tr("%1 (%2)").arg(p.name, marks.join(QStringLiteral(", ")));
        const BrakingCheckResult b = profileBrakingCheck(s, p);
        const QString braking = !b.ok() ? b.error
                                        : tr("%1 / %2 m, limit %3 m%4")
                                              .arg(num(b.forward.stoppingDistanceM, 3), num(b.reverse.stoppingDistanceM, 3),
                                                   num(p.brakingLimitM, 3), b.overLimit() ? tr(": OVER") : QString());
        if (b.ok() && b.overLimit())
            over << tr("Profile “%1” needs %2 m to stop, more than its limit of %3 m.")
                        .arg(p.name, num(b.worstDistanceM, 3), num(p.brakingLimitM, 3));
        rows.append({name, tr("%1 / %2 m/s, %3 rad/s").arg(num(p.maxForwardSpeedMS), num(p.maxReverseSpeedMS), num(p.maxTurnRateRadS)),
                     tr("%1 / %2 m/s²").arg(num(p.accelerationMS2), num(p.decelerationMS2)),
                     tr("%1 %").arg(num(p.tremorDampingPercent)),
                     p.pressure.hardThresholdHpa > 0.0
                         ? tr("%1 / %2 hPa").arg(num(p.pressure.softThresholdHpa), num(p.pressure.hardThresholdHpa))
                         : tr("%1 hPa, no hard level").arg(num(p.pressure.softThresholdHpa)),
                     p.turnWhileMoving ? tr("yes") : tr("no"), braking});
    }
    flow.grid({tr("Profile"), tr("Forward / reverse, turn"), tr("Accel. / decel."), tr("Tremor damping"),
               tr("Soft / hard threshold"), tr("Turn while moving"), tr("Stopping forward / reverse")},
              rows, {0.19, 0.15, 0.13, 0.11, 0.14, 0.11, 0.17});
    for (const QString &line : over)
        flow.paragraph(line, Danger);
}

void sipPuffSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    const ChairSetup &s = c.s;
    const SipPuffParams &p = s.sipPuff;
    flow.heading(tr("Sip-and-puff decoder"));
    flow.table({
        {tr("Flow sensor full scale"), tr("a reading of %1 (in the sensor's own unit)").arg(num(p.fullScale))},
        {tr("Pulse threshold"), tr("%1 % of full scale").arg(num(p.threshold * 100.0))},
        {tr("Hysteresis"), tr("%1 % of full scale: a pulse ends below %2 % of full scale")
                               .arg(num(p.hysteresis * 100.0), num((p.threshold - p.hysteresis) * 100.0))},
        {tr("Shortest gap that ends a pulse"), tr("%1 s (shorter dips belong to the pulse)").arg(num(p.minGapS))},
        {tr("Window tolerance"), tr("± %1 s around each window centre").arg(num(p.toleranceS))},
        {tr("Baseline drift tracking"), p.baselineTimeConstantS > 0.0
                                            ? tr("time constant %1 s while the flow is idle").arg(num(p.baselineTimeConstantS))
                                            : tr("off (the baseline stays 0)")},
    });
    auto window = [&](double centre) {
        return tr("%1 to %2 s").arg(num(centre - p.toleranceS, 4), num(centre + p.toleranceS, 4));
    };
    flow.grid({tr("Pulse"), tr("Duration window"), tr("Puff (positive flow)"), tr("Sip (negative flow)")},
              {{tr("short, %1 s").arg(num(p.shortS)), window(p.shortS), commandText(DriveCommand::Stop),
                commandText(DriveCommand::Stop)},
               {tr("medium, %1 s").arg(num(p.mediumS)), window(p.mediumS), commandText(DriveCommand::Forward),
                commandText(DriveCommand::Left)},
               {tr("long, %1 s").arg(num(p.longS)), window(p.longS), commandText(DriveCommand::Backward),
                commandText(DriveCommand::Right)}},
              {0.22, 0.26, 0.26, 0.26});
    flow.paragraph(tr("A pulse's duration is measured between the threshold crossing and the fall below the "
                      "hysteresis level; a pulse that falls in no window (too short, between windows, too long) is "
                      "ignored."),
                   Grey, true);
}

void dspSetSection(ReportContext &c, const io::ChairConfig &config, const QString &hash)
{
    PageFlow &flow = c.flow;
    flow.heading(tr("DSP parameter set"));
    flow.paragraph(tr("The values as the workbench pushes them and the chair's controller holds them. After a push "
                      "the controller reports a check code of its set: it must be %1.")
                       .arg(hash));
    QList<QStringList> rows;
    const auto &table = device::dsp::paramTable();
    for (std::size_t i = 0; i < table.size() && i < config.values.size(); ++i)
        rows.append({QString::number(table[i].id), QLatin1String(table[i].key), paramValueText(table[i], config.values[i]),
                     paramUnitText(table[i].unit)});
    flow.grid({tr("Id"), tr("Key"), tr("Value"), tr("Unit")}, rows, {0.07, 0.38, 0.23, 0.32});
    flow.table({{tr("Parameter-set hash (CRC-32)"), hash}});
}

void conventionsSection(ReportContext &c)
{
    PageFlow &flow = c.flow;
    flow.heading(tr("Sign convention and definitions"));
    for (const QString &line :
         {tr("Wheel speeds ωl, ωr [rad/s] are positive when the wheel rolls the chair forward."),
          tr("V = R/2 (ωl + ωr): linear speed [m/s], positive forward."),
          tr("W = R/D (ωl − ωr): angular speed [rad/s], positive when the left wheel is faster, that is a turn to "
             "the right (clockwise seen from above); “left” sets W = −turn rate, “right” W = +turn rate."),
          tr("ωl = V/R + D W/(2R), ωr = V/R − D W/(2R): the wheel speeds that give V and W."),
          tr("The motor models and the speed loops work on the motor-shaft speed, m times the wheel speed.")})
        flow.paragraph(QStringLiteral("• ") + line, QColor(0x30, 0x30, 0x30), true);
    flow.ensure(110);
    flow.paragraph(tr("Metrics"), QColor(0x40, 0x40, 0x40));
    for (const QString &def : metricDefinitions({}))
        flow.paragraph(QStringLiteral("• ") + def, QColor(0x40, 0x40, 0x40), true);
}
} // namespace

std::optional<QString> writeChairReport(const QString &pdfPath, const ChairSetup &setup, const ChairReportOptions &options)
{
    if (auto e = validateChairSetup(setup))
        return tr("Cannot write the chair report: %1").arg(*e);
    const QString version = options.softwareVersion.isEmpty() ? QStringLiteral(REHAB_VERSION) : options.softwareVersion;
    ChairStudySpec studySpec;
    studySpec.setup = setup;
    studySpec.motorStepDurationS = options.motorStepDurationS;
    studySpec.motionDurationS = options.motionDurationS;
    studySpec.motionCommands.assign(std::begin(ReportMotions), std::end(ReportMotions));
    applyProfile(studySpec, activeProfileOf(setup)); // the active profile's deceleration and tremor damping
    studySpec.braking = brakingSpecFor(studySpec, options.brakingLimitM);
    const ChairStudyResult study = runChairStudy(studySpec);
    if (!study.ok())
        return tr("Cannot write the chair report: %1").arg(study.error);
    const io::ChairConfig config = io::chairConfigOf(setup);
    const QString hash = QStringLiteral("0x")
        + QString::number(device::dsp::paramSetHash(config.values), 16).toUpper().rightJustified(8, QLatin1Char('0'));
    const QString sha = QString::fromLatin1(QCryptographicHash::hash(io::chairToJson(config), QCryptographicHash::Sha256).toHex());
    const QString when = reportDateTimeText(options.generatedAt);
    const QString name = setup.name.isEmpty() ? tr("(no name)") : setup.name;
    const QDate sessionDate = options.clinician.sessionDate.isValid() ? options.clinician.sessionDate
                                                                      : options.generatedAt.date();
    const QString footer = tr("Rehab Control Workbench %1 · %2 · session of %3 · parameter set %4")
                               .arg(version, name, reportDateText(sessionDate), hash);

    return writeReportPdf(pdfPath, tr("Wheelchair report: %1").arg(name), version, footer, [&](PageFlow &flow) {
        flow.title(tr("Wheelchair report"), tr("%1 · speed loops, sip-and-puff decoder and DSP parameter set · %2 · "
                                               "Rehab Control Workbench %3")
                                                .arg(name, when, version));
        flow.clinicianTable(options.clinician, options.generatedAt.date());
        ReportContext c{flow, setup, options, study, 0};
        chairSection(c);
        motorsSection(c);
        loopSection(c, MotorSide::Left);
        loopSection(c, MotorSide::Right);
        motionSection(c, 0);
        motionSection(c, 1);
        brakingSection(c);
        profilesSection(c);
        sipPuffSection(c);
        dspSetSection(c, config, hash);
        conventionsSection(c);
        flow.heading(tr("Configuration"));
        QList<QPair<QString, QString>> rows = {{tr("Software version"), version}, {tr("Report date"), when}};
        if (!options.chairFilePath.isEmpty())
            rows.append({tr("Chair file"), QDir::toNativeSeparators(options.chairFilePath)});
        rows.append({tr("DSP parameter-set hash (CRC-32)"), hash});
        rows.append({tr("SHA-256 of the configuration"), sha.left(32) + QLatin1Char(' ') + sha.mid(32)});
        flow.table(rows);
        flow.paragraph(tr("The CRC-32 is the protocol's hash of the DSP parameter set (what the device reports after a "
                          "push); the SHA-256 covers the chair file as the workbench writes it, the motor models and "
                          "controller kinds included."),
                       Grey, true);
        flow.signatureBlock(options.clinician);
    });
}

} // namespace rehab::widgets
