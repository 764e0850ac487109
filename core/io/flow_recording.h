// SPDX-License-Identifier: GPL-3.0-or-later
// Sip-and-puff recordings as CSV: a time column in seconds and a flow column in sensor units or a pressure in hPa.
#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace rehab::io {

/// What the second column holds: the normalized flow of the decoder (sensor units, header "flow" or none) or the
/// pressure in hPa (header "pressure_hpa", as the Device view's calibration trace saves it).
enum class FlowUnit { Flow, Hpa };
QString flowUnitKey(FlowUnit u); ///< "flow" / "hPa"

struct FlowRecording {
    std::vector<double> tS;
    std::vector<double> flow; ///< in `unit`
    FlowUnit unit = FlowUnit::Flow;
};

struct FlowRecordingReadResult {
    std::optional<FlowRecording> recording;
    QString error;
};

/// Columns named t_s (or t, time, time_s) and flow or pressure_hpa (then unit = Hpa) when there is a header;
/// otherwise the first two (flow). The time must increase on every row.
FlowRecordingReadResult parseFlowRecording(const QString &text);
FlowRecordingReadResult readFlowRecording(const QString &path);
/// "t_s,flow" or "t_s,pressure_hpa" (by the recording's unit), atomically.
std::optional<QString> writeFlowRecording(const QString &path, const FlowRecording &recording);

} // namespace rehab::io
