// SPDX-License-Identifier: GPL-3.0-or-later
// Sip-and-puff flow recordings as CSV: a time column in seconds and a flow column in sensor units.
#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace rehab::io {

struct FlowRecording {
    std::vector<double> tS;
    std::vector<double> flow;
};

struct FlowRecordingReadResult {
    std::optional<FlowRecording> recording;
    QString error;
};

/// Columns named t_s (or t, time, time_s) and flow when there is a header; otherwise the first two.
/// The time must increase on every row.
FlowRecordingReadResult parseFlowRecording(const QString &text);
FlowRecordingReadResult readFlowRecording(const QString &path);
/// "t_s,flow", atomically.
std::optional<QString> writeFlowRecording(const QString &path, const FlowRecording &recording);

} // namespace rehab::io
