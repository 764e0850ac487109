// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff decoder: hysteresis thresholds and duration windows turn a flow recording into drive commands.
#pragma once

#include "core/wheelchair/drive_command.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// Puff (positive flow) 0.5 / 1.0 / 1.5 s -> stop / forward / backward; sip (negative flow)
/// 0.5 / 1.0 / 1.5 s -> stop / left / right (the paper's section 5.1). A pulse starts when the flow
/// (minus the baseline) passes threshold * fullScale and ends when it falls back below
/// (threshold - hysteresis) * fullScale for at least minGapS (shorter dips are part of the pulse).
/// Its duration is measured between those two crossings and must fall within +/- toleranceS of a
/// window centre. The baseline follows slow sensor drift while the flow is idle and quiet: within half the release
/// level ((threshold - hysteresis) / 2 of the full scale) of the baseline, so that a sub-threshold pulse does not move it.
/// The hard level (hardThreshold > 0): a pulse whose |flow| (minus the baseline) passes hardThreshold * fullScale
/// stops the chair at once: a Stop command (hard = true) at the moment it passes, whatever the pulse's length; the
/// rest of that pulse (until it ends as any pulse ends) gives no other command and no rejection. 0 turns it off,
/// and then the decoder gives exactly what it gave before the hard level existed.
struct SipPuffParams {
    double fullScale = 1.0;
    double threshold = 0.2;        ///< fraction of the full scale
    double hysteresis = 0.05;      ///< fraction of the full scale
    double shortS = 0.5;
    double mediumS = 1.0;
    double longS = 1.5;
    double toleranceS = 0.2;
    double minGapS = 0.05;
    double baselineTimeConstantS = 5.0; ///< 0: no drift tracking (the baseline stays 0)
    double hardThreshold = 0.0;    ///< fraction of the full scale, above the threshold and below 1; 0: no hard level

    friend bool operator==(const SipPuffParams &, const SipPuffParams &) = default;
};

std::optional<QString> validateSipPuffParams(const SipPuffParams &p);

enum class PulseKind { Puff, Sip };
QString pulseKindKey(PulseKind k); ///< "puff" / "sip"

struct DecodedCommand {
    double tS = 0.0;        ///< when the decoder knows it: the end of the pulse plus the confirming gap
    DriveCommand command = DriveCommand::Stop;
    PulseKind kind = PulseKind::Puff;
    double startS = 0.0;
    double durationS = 0.0; ///< for a hard stop: from the start of the pulse to the hard crossing
    bool hard = false;      ///< a hard puff/sip: Stop at the moment |flow| passed the hard level
};

struct RejectedPulse {
    double startS = 0.0;
    double durationS = 0.0;
    PulseKind kind = PulseKind::Puff;
    QString code;   ///< "too-short", "between-windows", "too-long", "unfinished"
    QString reason; ///< a sentence for the user
};

struct DecodeResult {
    std::vector<DecodedCommand> commands;
    std::vector<RejectedPulse> rejected;
    QString error;
    std::vector<TimedCommand> timedCommands() const;
};

DecodeResult decodeSipPuff(const std::vector<double> &timeS, const std::vector<double> &flow, const SipPuffParams &params = {});

} // namespace rehab::wheelchair
