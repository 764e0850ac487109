// SPDX-License-Identifier: GPL-3.0-or-later
// A rolling time plot for live data: fixed series, a moving time window, cheap redraws. Wraps QCustomPlot.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>

#include <utility>
#include <vector>

class QCustomPlot;
class QCPGraph;

namespace rehab::widgets {

/// The series are created once; each redraw replaces their points and draws the plot into its buffer at once
/// (the screen shows it with the next paint), so the cost of a redraw does not depend on how often data arrives.
class StripChart : public QWidget {
    Q_OBJECT
public:
    enum class Style { Line, Dashed, Steps };

    explicit StripChart(QWidget *parent = nullptr);
    ~StripChart() override;

    void setAxisLabels(const QString &x, const QString &y);
    /// A second y axis on the right with named ticks (e.g. the decoded command), over lo .. hi.
    void setRightAxis(const QString &label, const std::vector<std::pair<double, QString>> &ticks, double lo, double hi);
    /// The series' index.
    int addSeries(const QString &name, const QColor &color, Style style = Style::Line, bool rightAxis = false);
    /// The left axis always shows at least lo .. hi (it grows to fit the data).
    void setMinimumYRange(double lo, double hi);
    void setSeriesData(int series, const std::vector<double> &x, const std::vector<double> &y);
    /// Shows x in [end - widthS, end], fits the left axis to the data, and draws.
    void redraw(double end, double widthS);

    int seriesCount() const { return int(m_graphs.size()); }
    int pointCount(int series) const;
    QString seriesName(int series) const;
    double xMin() const;
    double xMax() const;

private:
    QCustomPlot *m_plot = nullptr;
    std::vector<QCPGraph *> m_graphs;
    std::vector<bool> m_onRight;
    double m_minLo = -1.0;
    double m_minHi = 1.0;
};

} // namespace rehab::widgets
