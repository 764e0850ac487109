// SPDX-License-Identifier: GPL-3.0-or-later
// Differential-drive kinematics of the chair, both ways, in the paper's sign convention, and pose integration.
#include "core/wheelchair/kinematics.h"

#include <cmath>

namespace rehab::wheelchair {

BodySpeed forwardKinematics(const ChairGeometry &g, const WheelSpeeds &w)
{
    return {g.wheelRadiusM / 2.0 * (w.leftRadS + w.rightRadS), g.wheelRadiusM / g.trackWidthM * (w.leftRadS - w.rightRadS)};
}

WheelSpeeds inverseKinematics(const ChairGeometry &g, const BodySpeed &b)
{
    const double common = b.vMS / g.wheelRadiusM;
    const double differential = g.trackWidthM * b.wRadS / (2.0 * g.wheelRadiusM);
    return {common + differential, common - differential};
}

Pose integratePose(const Pose &p, const BodySpeed &b, double dt)
{
    const double omega = -b.wRadS; // counterclockwise rate
    Pose n = p;
    n.headingRad = p.headingRad + omega * dt;
    if (std::abs(omega * dt) < 1e-9) {
        const double mid = p.headingRad + 0.5 * omega * dt;
        n.xM += b.vMS * dt * std::cos(mid);
        n.yM += b.vMS * dt * std::sin(mid);
    } else {
        const double r = b.vMS / omega;
        n.xM += r * (std::sin(n.headingRad) - std::sin(p.headingRad));
        n.yM -= r * (std::cos(n.headingRad) - std::cos(p.headingRad));
    }
    return n;
}

} // namespace rehab::wheelchair
