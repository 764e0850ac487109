// SPDX-License-Identifier: GPL-3.0-or-later
// The stability region of a loop in the (Kp, Ki) plane (or on the Kp axis for P) with a draggable gains marker. Wraps QCustomPlot.
#pragma once

#include "core/control/routh.h"

#include <QColor>
#include <QPoint>
#include <QString>
#include <QWidget>

#include <vector>

class QCustomPlot;
class QCPGraph;
class QCPItemText;
class QCPLayer;

namespace rehab::widgets {

class RegionSpans;

/// One drawn region: the exact stable Kp set of each Ki row, each row covering kiValues[i] -/+ rowHalfHeight.
/// For a P controller there is one row and its Ki is ignored.
struct RegionRows {
    QString name;
    std::vector<double> kiValues;
    std::vector<control::GainSet> rows;
    double rowHalfHeight = 0.0;
};

class RegionPlot : public QWidget {
    Q_OBJECT
public:
    enum class Mode { KpKi, KpOnly };
    /// Green: the digital loop is stable; amber: only the continuous loop is; red: neither.
    enum class MarkerState { StableDigital, StableContinuousOnly, Unstable };

    explicit RegionPlot(QWidget *parent = nullptr);
    ~RegionPlot() override;

    /// Replaces the drawn regions (continuous underneath, digital on top) and fits the view to them and the marker.
    void setRegions(Mode mode, const RegionRows &continuous, const RegionRows &digital);
    /// Moves the marker and sets its colour; redraws only the marker's layer (cheap, for drags).
    void setMarker(double kp, double ki, MarkerState state);
    void setTitle(const QString &title);
    /// Kp from the lowest finite boundary (or 0) to 1.5x the largest finite one, Ki over the rows, the marker included.
    void resetView();
    /// Redraws everything now (rpImmediateRefresh), for measurements.
    void replotNow();

    Mode mode() const { return m_mode; }
    double markerKp() const { return m_markerKp; }
    double markerKi() const { return m_markerKi; }
    MarkerState markerState() const { return m_state; }
    QString markerLabel() const;
    const RegionRows &continuousRegion() const { return m_continuous; }
    const RegionRows &digitalRegion() const { return m_digital; }
    double kpMin() const;
    double kpMax() const;
    double kiMin() const;
    double kiMax() const;
    /// The widget that receives the mouse (the plot area), and where the gains (kp, ki) are in its coordinates.
    QWidget *plotArea() const;
    QPoint pixelOf(double kp, double ki) const;

    static QColor stateColor(MarkerState state);

signals:
    /// During a drag of the marker (or after a click on the plot): the gains under the mouse.
    void gainsDragged(double kp, double ki);
    void gainsDragFinished(double kp, double ki);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void placeMarker();
    void moveMarkerTo(const QPoint &pixel);

    QCustomPlot *m_plot = nullptr;
    RegionSpans *m_continuousSpans = nullptr;
    RegionSpans *m_digitalSpans = nullptr;
    QCPLayer *m_markerLayer = nullptr;
    QCPGraph *m_marker = nullptr;
    QCPItemText *m_markerText = nullptr;
    Mode m_mode = Mode::KpKi;
    RegionRows m_continuous;
    RegionRows m_digital;
    double m_markerKp = 0.0;
    double m_markerKi = 0.0;
    MarkerState m_state = MarkerState::StableDigital;
    bool m_dragging = false;
    QPoint m_pressPos;
    bool m_pressOnEmpty = false;
};

} // namespace rehab::widgets
