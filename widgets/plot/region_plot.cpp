// SPDX-License-Identifier: GPL-3.0-or-later
// The stability region of a loop in the (Kp, Ki) plane (or on the Kp axis for P) with a draggable gains marker. Wraps QCustomPlot.
#include "widgets/plot/region_plot.h"

#include <QMouseEvent>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::widgets {

namespace {
constexpr int GrabRadiusPx = 14;  ///< a press this close to the marker starts a drag
constexpr int ClickSlackPx = 4;   ///< a press and release this close together on empty space is a click

QColor continuousColor() { return QColor(158, 202, 225, 170); }
QColor digitalColor() { return QColor(49, 130, 189, 170); }
} // namespace

/// Each Ki row's stable Kp intervals as filled spans, exact in Kp, with the interval ends joined across
/// rows as the boundary line. Unbounded ends run to the edge of the view.
class RegionSpans : public QCPAbstractPlottable {
public:
    RegionSpans(QCPAxis *keyAxis, QCPAxis *valueAxis, const QColor &fill)
        : QCPAbstractPlottable(keyAxis, valueAxis), m_fill(fill)
    {
        setBrush(fill);
        QColor edge = fill.darker(140);
        edge.setAlpha(230);
        setPen(QPen(edge, 1.2));
        setSelectable(QCP::stNone);
    }

    void setRows(const RegionRows &rows) { m_rows = rows; }

    double selectTest(const QPointF &, bool, QVariant *) const override { return -1.0; }

    QCPRange getKeyRange(bool &foundRange, QCP::SignDomain) const override
    {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const control::GainSet &s : m_rows.rows)
            for (const control::GainInterval &iv : s.intervals) {
                if (std::isfinite(iv.lo)) {
                    lo = std::min(lo, iv.lo);
                    hi = std::max(hi, iv.lo);
                }
                if (std::isfinite(iv.hi)) {
                    lo = std::min(lo, iv.hi);
                    hi = std::max(hi, iv.hi);
                }
            }
        foundRange = hi >= lo;
        return foundRange ? QCPRange(lo, hi) : QCPRange();
    }

    QCPRange getValueRange(bool &foundRange, QCP::SignDomain, const QCPRange &) const override
    {
        foundRange = !m_rows.kiValues.empty();
        if (!foundRange)
            return QCPRange();
        return QCPRange(m_rows.kiValues.front() - m_rows.rowHalfHeight, m_rows.kiValues.back() + m_rows.rowHalfHeight);
    }

protected:
    void draw(QCPPainter *painter) override
    {
        QCPAxis *kx = keyAxis();
        QCPAxis *vy = valueAxis();
        if (!kx || !vy)
            return;
        // Unbounded ends (and ends far outside the view) are drawn just past the edge of the view.
        const double viewLo = kx->range().lower - kx->range().size();
        const double viewHi = kx->range().upper + kx->range().size();
        auto px = [&](double kp) { return std::round(kx->coordToPixel(std::clamp(kp, viewLo, viewHi))); };
        auto py = [&](double ki) { return std::round(vy->coordToPixel(ki)); };
        QVector<QRectF> rects;
        const std::size_t n = std::min(m_rows.kiValues.size(), m_rows.rows.size());
        for (std::size_t i = 0; i < n; ++i) {
            const double ki = m_rows.kiValues[i];
            const double y0 = py(ki - m_rows.rowHalfHeight);
            const double y1 = py(ki + m_rows.rowHalfHeight);
            for (const control::GainInterval &iv : m_rows.rows[i].intervals) {
                const double x0 = px(iv.lo), x1 = px(iv.hi);
                rects.push_back(QRectF(QPointF(std::min(x0, x1), std::min(y0, y1)), QPointF(std::max(x0, x1), std::max(y0, y1))));
            }
        }
        painter->setAntialiasing(false);
        painter->setPen(Qt::NoPen);
        painter->setBrush(m_fill);
        painter->drawRects(rects);

        // The boundary: the j-th interval's ends joined from row to row while the rows have as many intervals.
        applyDefaultAntialiasingHint(painter);
        painter->setPen(pen());
        painter->setBrush(Qt::NoBrush);
        for (int side = 0; side < 2; ++side) {
            QPolygonF line;
            std::size_t count = std::numeric_limits<std::size_t>::max();
            auto flush = [&] {
                if (line.size() > 1)
                    painter->drawPolyline(line);
                line.clear();
            };
            for (std::size_t j = 0;; ++j) {
                bool any = false;
                for (std::size_t i = 0; i < n; ++i) {
                    const auto &ivs = m_rows.rows[i].intervals;
                    if (ivs.size() != count) {
                        flush();
                        count = ivs.size();
                    }
                    if (j >= ivs.size()) {
                        flush();
                        continue;
                    }
                    any = true;
                    const double kp = side == 0 ? ivs[j].lo : ivs[j].hi;
                    if (!std::isfinite(kp) || kp < viewLo || kp > viewHi) {
                        flush();
                        continue;
                    }
                    line << QPointF(kx->coordToPixel(kp), vy->coordToPixel(m_rows.kiValues[i]));
                }
                flush();
                count = std::numeric_limits<std::size_t>::max();
                if (!any)
                    break;
            }
        }
    }

    void drawLegendIcon(QCPPainter *painter, const QRectF &rect) const override
    {
        painter->setPen(pen());
        painter->setBrush(m_fill);
        painter->drawRect(rect.adjusted(1, 2, -1, -2));
    }

private:
    QColor m_fill;
    RegionRows m_rows;
};

RegionPlot::RegionPlot(QWidget *parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("regionCustomPlot"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setMinimumHeight(160);
    m_plot->legend->setVisible(true);
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    m_plot->legend->setFont(legendFont);
    m_plot->legend->setBrush(QColor(255, 255, 255, 220));
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignRight | Qt::AlignTop);

    m_continuousSpans = new RegionSpans(m_plot->xAxis, m_plot->yAxis, continuousColor());
    m_digitalSpans = new RegionSpans(m_plot->xAxis, m_plot->yAxis, digitalColor());

    m_plot->addLayer(QStringLiteral("marker"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_markerLayer = m_plot->layer(QStringLiteral("marker"));
    m_markerLayer->setMode(QCPLayer::lmBuffered);
    m_marker = m_plot->addGraph();
    m_marker->setLayer(m_markerLayer);
    m_marker->removeFromLegend();
    m_marker->setLineStyle(QCPGraph::lsNone);
    m_markerText = new QCPItemText(m_plot);
    m_markerText->setLayer(m_markerLayer);
    QFont labelFont = font();
    labelFont.setBold(true);
    m_markerText->setFont(labelFont);

    m_plot->installEventFilter(this);
    setToolTip(tr("Drag the marker (or click the plot) to choose Kp and Ki; drag empty space to pan, "
                  "wheel to zoom."));
    setMarker(0.0, 0.0, MarkerState::StableDigital);
}

RegionPlot::~RegionPlot() = default;

void RegionPlot::setRegions(Mode mode, const RegionRows &continuous, const RegionRows &digital)
{
    m_mode = mode;
    m_continuous = continuous;
    m_digital = digital;
    auto drawn = [mode](RegionRows rows) {
        if (mode == Mode::KpOnly) {
            rows.kiValues.assign(rows.rows.size(), 0.5);
            rows.rowHalfHeight = 0.5;
        }
        return rows;
    };
    m_continuousSpans->setRows(drawn(continuous));
    m_continuousSpans->setName(continuous.name);
    m_digitalSpans->setRows(drawn(digital));
    m_digitalSpans->setName(digital.name);
    m_plot->xAxis->setLabel(tr("Kp"));
    m_plot->yAxis->setLabel(mode == Mode::KpKi ? tr("Ki") : QString());
    m_plot->yAxis->setTicks(mode == Mode::KpKi);
    m_plot->yAxis->setTickLabels(mode == Mode::KpKi);
    placeMarker();
    resetView();
}

void RegionPlot::setMarker(double kp, double ki, MarkerState state)
{
    m_markerKp = kp;
    m_markerKi = ki;
    m_state = state;
    placeMarker();
    const double y = m_mode == Mode::KpOnly ? 0.5 : ki;
    if (!m_dragging && std::isfinite(kp) && std::isfinite(y)
        && !(m_plot->xAxis->range().contains(kp) && m_plot->yAxis->range().contains(y)))
        resetView(); // typed or designed out of sight: bring it into view
    else
        m_markerLayer->replot();
}

void RegionPlot::setTitle(const QString &title)
{
    if (m_plot->plotLayout()->rowCount() < 2) {
        m_plot->plotLayout()->insertRow(0);
        auto *text = new QCPTextElement(m_plot, title);
        m_plot->plotLayout()->addElement(0, 0, text);
    }
    if (auto *text = qobject_cast<QCPTextElement *>(m_plot->plotLayout()->element(0, 0)))
        text->setText(title);
}

QString RegionPlot::markerLabel() const
{
    switch (m_state) {
    case MarkerState::StableDigital: return QString();
    case MarkerState::StableContinuousOnly: return tr("unstable when sampled");
    case MarkerState::Unstable: return tr("unstable");
    }
    return QString();
}

QColor RegionPlot::stateColor(MarkerState state)
{
    switch (state) {
    case MarkerState::StableDigital: return QColor(20, 150, 60);
    case MarkerState::StableContinuousOnly: return QColor(235, 150, 0);
    case MarkerState::Unstable: return QColor(205, 30, 30);
    }
    return QColor(205, 30, 30);
}

void RegionPlot::placeMarker()
{
    const double y = m_mode == Mode::KpOnly ? 0.5 : m_markerKi;
    const QColor c = stateColor(m_state);
    m_marker->setData(QVector<double>{m_markerKp}, QVector<double>{y}, true);
    m_marker->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(25, 25, 25), 1.6), QBrush(c), 15));
    m_markerText->position->setCoords(m_markerKp, y);
    // the label on the side of the marker with more room
    const bool rightHalf = m_markerKp > m_plot->xAxis->range().center();
    m_markerText->setPositionAlignment((rightHalf ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignBottom);
    m_markerText->setPadding(rightHalf ? QMargins(0, 0, 12, 8) : QMargins(12, 0, 0, 8));
    m_markerText->setText(markerLabel());
    m_markerText->setColor(c.darker(120));
}

void RegionPlot::resetView()
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const RegionRows *r : {&m_continuous, &m_digital})
        for (const control::GainSet &s : r->rows)
            for (const control::GainInterval &iv : s.intervals)
                for (double end : {iv.lo, iv.hi})
                    if (std::isfinite(end)) {
                        lo = std::min(lo, end);
                        hi = std::max(hi, end);
                    }
    const double marker = std::isfinite(m_markerKp) ? m_markerKp : 0.0;
    double kpHigh = std::isfinite(hi) && hi > 0.0 ? 1.5 * hi : std::max(2.0 * std::abs(marker), 1.0);
    double kpLow = std::min({0.0, std::isfinite(lo) ? lo : 0.0, marker});
    kpHigh = std::max(kpHigh, marker + 0.3 * std::abs(marker)); // room for the marker's label
    const double span = kpHigh > kpLow ? kpHigh - kpLow : 1.0;
    m_plot->xAxis->setRange(kpLow - 0.05 * span, kpHigh + 0.05 * span);

    if (m_mode == Mode::KpOnly) {
        m_plot->yAxis->setRange(-0.15, 1.15);
    } else {
        double kiLow = std::min(0.0, m_markerKi), kiHigh = std::max(m_markerKi, 0.0);
        for (const RegionRows *r : {&m_continuous, &m_digital})
            if (!r->kiValues.empty()) {
                kiLow = std::min(kiLow, r->kiValues.front() - r->rowHalfHeight);
                kiHigh = std::max(kiHigh, r->kiValues.back() + r->rowHalfHeight);
            }
        if (!(kiHigh > kiLow))
            kiHigh = kiLow + 1.0;
        const double kiSpan = kiHigh - kiLow;
        m_plot->yAxis->setRange(kiLow - 0.05 * kiSpan, kiHigh + 0.05 * kiSpan);
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void RegionPlot::replotNow()
{
    m_plot->replot(QCustomPlot::rpImmediateRefresh);
}

double RegionPlot::kpMin() const { return m_plot->xAxis->range().lower; }
double RegionPlot::kpMax() const { return m_plot->xAxis->range().upper; }
double RegionPlot::kiMin() const { return m_plot->yAxis->range().lower; }
double RegionPlot::kiMax() const { return m_plot->yAxis->range().upper; }

QWidget *RegionPlot::plotArea() const
{
    return m_plot;
}

QPoint RegionPlot::pixelOf(double kp, double ki) const
{
    const double y = m_mode == Mode::KpOnly ? 0.5 : ki;
    return QPoint(static_cast<int>(std::lround(m_plot->xAxis->coordToPixel(kp))),
                  static_cast<int>(std::lround(m_plot->yAxis->coordToPixel(y))));
}

void RegionPlot::moveMarkerTo(const QPoint &pixel)
{
    m_markerKp = m_plot->xAxis->pixelToCoord(pixel.x());
    if (m_mode == Mode::KpKi)
        m_markerKi = m_plot->yAxis->pixelToCoord(pixel.y());
    placeMarker();
    m_markerLayer->replot();
    emit gainsDragged(m_markerKp, m_markerKi);
}

bool RegionPlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_plot)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *me = static_cast<QMouseEvent *>(event);
        if (me->button() != Qt::LeftButton)
            break;
        const QPoint p = me->position().toPoint();
        if ((p - pixelOf(m_markerKp, m_markerKi)).manhattanLength() <= GrabRadiusPx) {
            m_dragging = true;
            me->accept();
            return true;
        }
        m_pressOnEmpty = m_plot->axisRect()->rect().contains(p);
        m_pressPos = p;
        break;
    }
    case QEvent::MouseMove: {
        auto *me = static_cast<QMouseEvent *>(event);
        if (!m_dragging)
            break;
        moveMarkerTo(me->position().toPoint());
        me->accept();
        return true;
    }
    case QEvent::MouseButtonRelease: {
        auto *me = static_cast<QMouseEvent *>(event);
        if (me->button() != Qt::LeftButton)
            break;
        if (m_dragging) {
            m_dragging = false;
            me->accept();
            emit gainsDragFinished(m_markerKp, m_markerKi);
            return true;
        }
        const QPoint p = me->position().toPoint();
        if (m_pressOnEmpty && (p - m_pressPos).manhattanLength() <= ClickSlackPx) {
            moveMarkerTo(p);
            emit gainsDragFinished(m_markerKp, m_markerKi);
        }
        m_pressOnEmpty = false;
        break;
    }
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace rehab::widgets
