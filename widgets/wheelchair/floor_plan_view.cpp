// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's trajectory on a floor plan: 1 m grid, the path, start and end marks, the chair's footprint at a time.
#include "widgets/wheelchair/floor_plan_view.h"

#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace rehab::widgets {

namespace {
// The footprint drawn around the drive axle's midpoint (the point the kinematics track).
constexpr double FootprintFrontM = 0.75;
constexpr double FootprintBackM = 0.30;
constexpr double FootprintSideMarginM = 0.06;
constexpr double WheelRadiusDrawnM = 0.17;
constexpr double MinimumViewM = 4.0;
} // namespace

FloorPlanView::FloorPlanView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("floorPlanView"));
    setAutoFillBackground(false);
    setToolTip(tr("The floor seen from above: x forward, y to the chair's left, heading counterclockwise. "
                  "A positive W turns the chair to the right."));
}

void FloorPlanView::setPath(const std::vector<double> &tS, const std::vector<wheelchair::Pose> &poses, double trackWidthM)
{
    m_t = tS;
    m_poses = poses;
    m_poses.resize(std::min(m_t.size(), m_poses.size()));
    m_t.resize(m_poses.size());
    m_trackWidthM = trackWidthM;
    setTimeS(m_timeS);
}

void FloorPlanView::setTimeS(double tS)
{
    m_timeS = tS;
    const auto it = std::upper_bound(m_t.begin(), m_t.end(), tS + 1e-9);
    m_index = it == m_t.begin() ? 0 : std::size_t(it - m_t.begin()) - 1;
    update();
}

wheelchair::Pose FloorPlanView::currentPose() const
{
    return m_poses.empty() ? wheelchair::Pose{} : m_poses[m_index];
}

void FloorPlanView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(250, 250, 247));

    // The area to show: the path plus the footprint, at least MinimumViewM across, square metres.
    const double reach = FootprintFrontM + 0.2;
    double x0 = -reach, x1 = reach, y0 = -reach, y1 = reach;
    for (const auto &q : m_poses) {
        x0 = std::min(x0, q.xM - reach);
        x1 = std::max(x1, q.xM + reach);
        y0 = std::min(y0, q.yM - reach);
        y1 = std::max(y1, q.yM + reach);
    }
    auto widen = [](double &a, double &b) {
        if (b - a < MinimumViewM) {
            const double c = 0.5 * (a + b);
            a = c - MinimumViewM / 2;
            b = c + MinimumViewM / 2;
        }
    };
    widen(x0, x1);
    widen(y0, y1);
    const QFontMetrics fm(font());
    const int marginLeft = fm.horizontalAdvance(QStringLiteral("-00 m")) + 8;
    const int marginBottom = fm.height() + 8;
    const int marginTop = fm.height() + 8;
    const QRectF area(marginLeft, marginTop, width() - marginLeft - 8, height() - marginTop - marginBottom);
    if (area.width() < 20 || area.height() < 20)
        return;
    const double scale = std::min(area.width() / (x1 - x0), area.height() / (y1 - y0)); // px per metre
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    auto toScreen = [&](double x, double y) {
        return QPointF(area.center().x() + (x - cx) * scale, area.center().y() - (y - cy) * scale);
    };
    const double visX0 = cx - area.width() / 2 / scale, visX1 = cx + area.width() / 2 / scale;
    const double visY0 = cy - area.height() / 2 / scale, visY1 = cy + area.height() / 2 / scale;

    // The 1 m grid, labelled in metres; the axes through the start drawn darker.
    const QLocale locale;
    p.setFont(font());
    for (int i = int(std::ceil(visX0)); i <= int(std::floor(visX1)); ++i) {
        const QPointF a = toScreen(i, visY0), b = toScreen(i, visY1);
        p.setPen(QPen(i == 0 ? QColor(150, 150, 150) : QColor(222, 222, 222), i == 0 ? 1.4 : 1.0));
        p.drawLine(a, b);
        p.setPen(QColor(90, 90, 90));
        const QString label = tr("%1 m").arg(locale.toString(i));
        p.drawText(QRectF(a.x() - 40, area.bottom() + 2, 80, fm.height() + 4), Qt::AlignHCenter | Qt::AlignTop, label);
    }
    for (int j = int(std::ceil(visY0)); j <= int(std::floor(visY1)); ++j) {
        const QPointF a = toScreen(visX0, j), b = toScreen(visX1, j);
        p.setPen(QPen(j == 0 ? QColor(150, 150, 150) : QColor(222, 222, 222), j == 0 ? 1.4 : 1.0));
        p.drawLine(a, b);
        p.setPen(QColor(90, 90, 90));
        p.drawText(QRectF(0, a.y() - fm.height(), marginLeft - 4, 2 * fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   tr("%1 m").arg(locale.toString(j)));
    }
    p.setPen(QColor(60, 60, 60));
    p.drawText(QRectF(marginLeft, 2, area.width(), fm.height() + 4), Qt::AlignLeft | Qt::AlignTop,
               tr("x forward, y left, heading counterclockwise; grid 1 m"));

    // The path, start and end.
    if (m_poses.size() > 1) {
        QPainterPath path(toScreen(m_poses.front().xM, m_poses.front().yM));
        for (const auto &q : m_poses)
            path.lineTo(toScreen(q.xM, q.yM));
        p.setPen(QPen(QColor(40, 100, 200), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        QPainterPath done(toScreen(m_poses.front().xM, m_poses.front().yM));
        for (std::size_t i = 0; i <= m_index; ++i)
            done.lineTo(toScreen(m_poses[i].xM, m_poses[i].yM));
        p.setPen(QPen(QColor(20, 60, 150), 3.2));
        p.drawPath(done);
    }
    const wheelchair::Pose start = m_poses.empty() ? wheelchair::Pose{} : m_poses.front();
    const wheelchair::Pose end = m_poses.empty() ? wheelchair::Pose{} : m_poses.back();
    p.setPen(QPen(QColor(30, 140, 60), 2.0));
    p.setBrush(QColor(30, 140, 60, 120));
    p.drawEllipse(toScreen(start.xM, start.yM), 6, 6);
    p.drawText(toScreen(start.xM, start.yM) + QPointF(8, -8), tr("start"));
    if (m_poses.size() > 1) {
        const QPointF e = toScreen(end.xM, end.yM);
        p.setPen(QPen(QColor(190, 40, 40), 2.4));
        p.drawLine(e + QPointF(-6, -6), e + QPointF(6, 6));
        p.drawLine(e + QPointF(-6, 6), e + QPointF(6, -6));
        p.drawText(e + QPointF(8, 14), tr("end"));
    }

    // The chair at the current time: footprint, drive wheels, an arrow forward.
    const wheelchair::Pose q = currentPose();
    p.save();
    p.translate(toScreen(q.xM, q.yM));
    p.rotate(-q.headingRad * 180.0 / 3.14159265358979323846); // screen y points down: CCW on the floor is CW here
    p.scale(scale, -scale); // now in metres, chair frame: x forward, y left
    const double halfW = m_trackWidthM / 2 + FootprintSideMarginM;
    QPen outline(QColor(50, 50, 50), 2.0 / scale);
    p.setPen(outline);
    p.setBrush(QColor(255, 200, 90, 170));
    p.drawRoundedRect(QRectF(-FootprintBackM, -halfW, FootprintFrontM + FootprintBackM, 2 * halfW), 0.08, 0.08);
    p.setBrush(QColor(60, 60, 60));
    for (double side : {-1.0, 1.0})
        p.drawRect(QRectF(-WheelRadiusDrawnM, side * m_trackWidthM / 2 - 0.03, 2 * WheelRadiusDrawnM, 0.06));
    p.setPen(QPen(QColor(120, 30, 30), 2.5 / scale));
    p.drawLine(QPointF(0, 0), QPointF(FootprintFrontM - 0.1, 0));
    p.drawLine(QPointF(FootprintFrontM - 0.1, 0), QPointF(FootprintFrontM - 0.25, 0.1));
    p.drawLine(QPointF(FootprintFrontM - 0.1, 0), QPointF(FootprintFrontM - 0.25, -0.1));
    p.restore();
}

} // namespace rehab::widgets
