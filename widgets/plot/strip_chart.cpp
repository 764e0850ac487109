// SPDX-License-Identifier: GPL-3.0-or-later
// A rolling time plot for live data: fixed series, a moving time window, cheap redraws. Wraps QCustomPlot.
#include "widgets/plot/strip_chart.h"

#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::widgets {

namespace {
void showAxes(QCustomPlot *plot, bool on)
{
    plot->xAxis->setVisible(on);
    plot->yAxis->setVisible(on);
    plot->yAxis2->setVisible(on && plot->property("rightAxis").toBool());
    plot->legend->setVisible(on);
    for (int i = 0; i < plot->itemCount(); ++i)
        if (plot->item(i)->objectName() == QLatin1String("placeholder"))
            plot->item(i)->setVisible(!on);
}
} // namespace

StripChart::StripChart(QWidget *parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("customPlot"));
    m_plot->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->legend->setVisible(true);
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    m_plot->legend->setFont(legendFont);
    m_plot->legend->setBrush(QColor(255, 255, 255, 220));
    m_plot->legend->setRowSpacing(0);
    // The legend sits in a row of its own above the axes, on one line: it never covers the data, however short the
    // plot gets (the frames console open below it).
    m_plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    m_plot->legend->setBorderPen(Qt::NoPen);
    m_plot->axisRect()->insetLayout()->take(m_plot->legend);
    m_plot->plotLayout()->insertRow(0);
    m_plot->plotLayout()->addElement(0, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(0, 0.001);
    m_plot->plotLayout()->setRowSpacing(0);
    m_plot->setMinimumHeight(130);
    // no data yet (not connected): no axes that mean nothing and no legend of empty lines, a hint instead
    auto *waiting = new QCPItemText(m_plot);
    waiting->setObjectName(QStringLiteral("placeholder"));
    waiting->position->setType(QCPItemPosition::ptAxisRectRatio);
    waiting->position->setCoords(0.5, 0.5);
    waiting->setPositionAlignment(Qt::AlignCenter);
    waiting->setText(tr("No telemetry yet"));
    waiting->setColor(QColor(0x60, 0x60, 0x60));
    waiting->setClipToAxisRect(false);
    showAxes(m_plot, false);
}

StripChart::~StripChart() = default;

void StripChart::setAxisLabels(const QString &x, const QString &y)
{
    m_plot->xAxis->setLabel(x);
    m_plot->yAxis->setLabel(y);
}

void StripChart::setRightAxis(const QString &label, const std::vector<std::pair<double, QString>> &ticks, double lo, double hi)
{
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (const auto &[value, text] : ticks)
        ticker->addTick(value, text);
    m_plot->setProperty("rightAxis", true); // shown with the other axes once there are data
    m_plot->yAxis2->setVisible(m_plot->xAxis->visible());
    m_plot->yAxis2->setTicker(ticker);
    m_plot->yAxis2->setLabel(label);
    m_plot->yAxis2->setRange(lo, hi);
}

int StripChart::addSeries(const QString &name, const QColor &color, Style style, bool rightAxis)
{
    QCPGraph *g = m_plot->addGraph(m_plot->xAxis, rightAxis ? m_plot->yAxis2 : m_plot->yAxis);
    g->setName(name);
    g->setPen(QPen(color, style == Style::Dashed ? 1.2 : 1.6, style == Style::Dashed ? Qt::DashLine : Qt::SolidLine));
    if (style == Style::Steps)
        g->setLineStyle(QCPGraph::lsStepLeft);
    g->setAntialiased(false); // a 1000-point line 25 times a second: several times cheaper without, and as readable
    g->setAdaptiveSampling(true);
    m_graphs.push_back(g);
    m_onRight.push_back(rightAxis);
    return int(m_graphs.size()) - 1;
}

void StripChart::setMinimumYRange(double lo, double hi)
{
    m_minLo = lo;
    m_minHi = hi;
}

void StripChart::setSeriesData(int series, const std::vector<double> &x, const std::vector<double> &y)
{
    QVector<QCPGraphData> points(qsizetype(std::min(x.size(), y.size())));
    for (qsizetype i = 0; i < points.size(); ++i)
        points[i] = QCPGraphData(x[std::size_t(i)], y[std::size_t(i)]);
    m_graphs.at(std::size_t(series))->data()->set(points, true);
}

void StripChart::redraw(double end, double widthS)
{
    double lo = m_minLo, hi = m_minHi;
    for (std::size_t i = 0; i < m_graphs.size(); ++i) {
        if (m_onRight[i])
            continue;
        for (const QCPGraphData &p : *m_graphs[i]->data()) {
            if (std::isfinite(p.value)) {
                lo = std::min(lo, p.value);
                hi = std::max(hi, p.value);
            }
        }
    }
    bool any = false;
    for (const QCPGraph *g : m_graphs)
        any = any || g->dataCount() > 0;
    if (any != m_plot->xAxis->visible())
        showAxes(m_plot, any);
    const double span = hi - lo;
    m_plot->xAxis->setRange(end - widthS, end);
    m_plot->yAxis->setRange(lo - 0.06 * span, hi + 0.06 * span);
    m_plot->replot(QCustomPlot::rpQueuedRefresh);
}

int StripChart::pointCount(int series) const
{
    return m_graphs.at(std::size_t(series))->dataCount();
}

QString StripChart::seriesName(int series) const
{
    return m_graphs.at(std::size_t(series))->name();
}

double StripChart::xMin() const { return m_plot->xAxis->range().lower; }
double StripChart::xMax() const { return m_plot->xAxis->range().upper; }

} // namespace rehab::widgets
