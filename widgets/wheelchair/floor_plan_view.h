// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's trajectory on a floor plan: 1 m grid, the path, start and end marks, the chair's footprint at a time.
#pragma once

#include "core/wheelchair/kinematics.h"

#include <QWidget>

#include <vector>

namespace rehab::widgets {

/// Floor frame as in kinematics.h: x forward (to the right on screen), y to the chair's left (up on
/// screen), heading counterclockwise from x. The chair is drawn at the pose of the last sample at or
/// before the current time.
class FloorPlanView : public QWidget {
    Q_OBJECT
public:
    explicit FloorPlanView(QWidget *parent = nullptr);

    /// tS increasing, one pose per time; trackWidthM sizes the footprint.
    void setPath(const std::vector<double> &tS, const std::vector<wheelchair::Pose> &poses, double trackWidthM);
    void setTimeS(double tS);
    double timeS() const { return m_timeS; }
    /// The index of the sample drawn as the chair (0 when there is no path).
    std::size_t currentIndex() const { return m_index; }
    wheelchair::Pose currentPose() const;
    const std::vector<wheelchair::Pose> &poses() const { return m_poses; }

    QSize sizeHint() const override { return {520, 420}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::vector<double> m_t;
    std::vector<wheelchair::Pose> m_poses;
    double m_trackWidthM = 0.56;
    double m_timeS = 0.0;
    std::size_t m_index = 0;
};

} // namespace rehab::widgets
