// SPDX-License-Identifier: GPL-3.0-or-later
// Motion recordings and simulated motion responses as CSV: the column names, the time order, the file.
#pragma once

#include "core/io/csv.h"
#include "core/wheelchair/motion_recording.h"

#include <QString>

#include <optional>

namespace rehab::io {

/// Columns named in the header: t (or time) and v [m/s], w [rad/s] or the wheel speeds wl, wr [rad/s]; units in
/// brackets or parentheses after a name are ignored, and so are other columns (listed in ignoredColumns).
wheelchair::MotionRecordingResult motionRecordingFromTable(const CsvTable &table, const wheelchair::ChairGeometry &geometry);
wheelchair::MotionRecordingResult readMotionRecording(const QString &path, const wheelchair::ChairGeometry &geometry);

/// The simulated linear and angular responses side by side, columns "t" then "linear_v_ref", "linear_v",
/// "linear_w", "linear_wl", "linear_wr", "linear_ul", "linear_ur" and the same with "angular_" (w_ref in
/// place of v_ref); both responses must have the same t. Atomic.
std::optional<QString> writeMotionResponsesCsv(const QString &path, const wheelchair::MotionStepResult &linear,
                                               const wheelchair::MotionStepResult &angular);

} // namespace rehab::io
