// SPDX-License-Identifier: GPL-3.0-or-later
// A measured motion recording (CSV) of the chair, and how far the simulated motion response is from it.
#pragma once

#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/kinematics.h"
#include "core/wheelchair/motion_response.h"

#include <QString>
#include <QStringList>

#include <limits>
#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// The accepted file: comma-, semicolon- or tab-separated, '#' comment lines, and a header row that names
/// the columns (case does not matter, a unit in brackets or parentheses after the name is ignored,
/// e.g. "v [m/s]"):
///   t  (or time)   seconds since the command (required, strictly increasing; rows before 0 are shown
///                  but only the span both the recording and the simulation cover is compared),
///   v              linear speed [m/s], positive forward,
///   w              angular speed [rad/s], the paper's W: positive turns RIGHT (eq. 4),
///   wl, wr         left and right wheel speeds [rad/s] at the wheel (not the motor shaft), positive
///                  when the wheel rolls the chair forward.
/// At least one of v, w or the pair wl, wr is needed. A V or W the file does not give comes from the
/// wheel speeds by the forward kinematics with the chair's geometry: V = R/2 (wl + wr), W = R/D (wl - wr).
/// Other columns are ignored (and listed in ignoredColumns).
struct MotionRecording {
    std::vector<double> t;
    std::vector<double> vMS;            ///< empty when neither v nor the wheel speeds are given
    std::vector<double> wRadS;          ///< empty when neither w nor the wheel speeds are given
    std::vector<double> leftWheelRadS;  ///< empty when the file has no wheel speeds
    std::vector<double> rightWheelRadS;
    bool vFromWheels = false;
    bool wFromWheels = false;
    QStringList ignoredColumns;
    /// The command this recording answers, from its dominant motion and that motion's sign over the
    /// second half of the record: the rim speed of a turn, |W| D/2, against |V| (RMS values).
    DriveCommand command = DriveCommand::Forward;

    bool hasV() const { return !vMS.empty(); }
    bool hasW() const { return !wRadS.empty(); }
    bool hasWheels() const { return !leftWheelRadS.empty(); }
    bool angular() const { return command == DriveCommand::Left || command == DriveCommand::Right; }
};

struct MotionRecordingResult {
    std::optional<MotionRecording> recording;
    QString error; ///< what is wrong with the file and what to do
};

constexpr int MinMotionRecordingSamples = 10;

/// The recording from its columns (t, and v, w or the wheel speeds; the v/wFromWheels flags say which are derived):
/// the derived speeds by forward kinematics, a check that the chair moves, and the command it answers.
/// io::motionRecordingFromTable reads the columns from a CSV table.
MotionRecordingResult completeMotionRecording(MotionRecording recording, const ChairGeometry &geometry);

/// One signal, measured against the simulation linearly interpolated at the measured times.
struct SignalComparison {
    bool available = false;      ///< false when the recording does not give this signal
    std::size_t samples = 0;
    double rmsError = std::numeric_limits<double>::quiet_NaN();     ///< sqrt(mean (measured - simulated)^2)
    /// 100 ||measured - simulated|| / ||measured - mean(measured)|| [%], as the motor identification's NRMSE;
    /// NaN for the motion the command does not drive (W of a straight run, V of a turn): it should stay at 0,
    /// so its spread is noise and the ratio means nothing; the RMS error and the largest deviation say it.
    double nrmsePercent = std::numeric_limits<double>::quiet_NaN();
    double maxDeviation = std::numeric_limits<double>::quiet_NaN(); ///< largest |measured - simulated|
    double maxDeviationTimeS = std::numeric_limits<double>::quiet_NaN();
};

struct MotionComparison {
    double fromS = 0.0; ///< the span both cover
    double toS = 0.0;
    SignalComparison v;
    SignalComparison w;
    QString error;
};

/// Compares the recording with a simulated response of the same command (the caller chooses it, usually
/// recording.command); the simulation's t must be increasing.
MotionComparison compareMotion(const MotionRecording &recording, const MotionStepResult &simulated);

} // namespace rehab::wheelchair
