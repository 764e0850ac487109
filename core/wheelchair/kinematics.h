// SPDX-License-Identifier: GPL-3.0-or-later
// Differential-drive kinematics of the chair, both ways, in the paper's sign convention, and pose integration.
#pragma once

namespace rehab::wheelchair {

/// Sign convention (the paper's eqs. 3-6): wheel speeds wl, wr [rad/s] are positive when the wheel
/// rolls the chair forward;
///   V = R/2 (wl + wr)          linear speed [m/s], positive forward,
///   W = R/D (wl - wr)          angular speed [rad/s], positive when the LEFT wheel is faster, that is
///                              a turn to the RIGHT (clockwise seen from above),
///   wr = V/R + D W/(2R),  wl = V/R - D W/(2R)   as the paper's eq. 5 prints it.
/// Eq. 5 as printed is not the inverse of eqs. 3-4 (it swaps the sign of W: with it, W > 0 makes the
/// RIGHT wheel faster). This code keeps eqs. 3-4 as the definition and uses their exact inverse,
/// wl = V/R + D W/(2R), wr = V/R - D W/(2R), so that forward(inverse(V, W)) == (V, W).
/// The trajectory is drawn in a right-handed frame (x along the initial heading, y to the left,
/// heading counterclockwise), so d(heading)/dt = -W.
struct ChairGeometry {
    double wheelRadiusM = 0.17; ///< R: a 13.5" drive wheel (paper: not given)
    double trackWidthM = 0.56;  ///< D: distance between the drive wheels (paper: not given)
};

struct BodySpeed {
    double vMS = 0.0;
    double wRadS = 0.0; ///< the paper's W: positive turns right
};

struct WheelSpeeds {
    double leftRadS = 0.0;
    double rightRadS = 0.0;
};

BodySpeed forwardKinematics(const ChairGeometry &g, const WheelSpeeds &wheels);
WheelSpeeds inverseKinematics(const ChairGeometry &g, const BodySpeed &body);

struct Pose {
    double xM = 0.0;
    double yM = 0.0;
    double headingRad = 0.0; ///< counterclockwise from the x axis
};

/// Exact integration over dt at constant V and W (a straight segment or a circular arc).
Pose integratePose(const Pose &p, const BodySpeed &body, double dtS);

} // namespace rehab::wheelchair
