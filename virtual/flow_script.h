// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's flow script: "time flow" and "time command" lines, and the flow sensor's value it gives over time.
#pragma once

#include "core/wheelchair/sip_puff_decoder.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::device {

/// One point of the flow script: a flow value, or a drive command that the script turns into a pulse.
struct FlowScriptPoint {
    double tS = 0.0;
    std::optional<double> flow;   ///< raw sensor units
    std::optional<int> command;   ///< 0 stop .. 4 right: a pulse of the command's window, 0.6 of the full scale
};
struct FlowScript {
    std::vector<FlowScriptPoint> points;
    QString error;
};

/// The height of a scripted command's pulse, a fraction of the decoder's full scale.
constexpr double FlowScriptPulseAmplitude = 0.6;

/// Lines "t flow" or "t command" (forward, stop, ...), separated by spaces, commas or semicolons; '#' starts a
/// comment; times at least 0 and non-decreasing. The first bad line gives the error and no points.
FlowScript parseFlowScript(const QString &text);
FlowScript readFlowScriptFile(const QString &path);

/// The sensor at time t: flow points linearly interpolated (held after the last, 0 before the first), except
/// inside a command's pulse (the pulse of the command's window centre for `decoder`, as the sip-and-puff view
/// synthesizes it), which replaces the flow while it lasts.
double flowScriptValueAt(const FlowScript &script, double tS, const wheelchair::SipPuffParams &decoder);

} // namespace rehab::device
