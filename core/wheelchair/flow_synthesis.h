// SPDX-License-Identifier: GPL-3.0-or-later
// Sip-and-puff flow from drive commands: the pulse each command is entered as, sampled recordings and a live source.
#pragma once

#include "core/wheelchair/drive_command.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// A trapezoid: the flow rises over edgeS from startS, holds amplitude, and falls over edgeS from
/// startS + durationS, so the time between its half-amplitude points is durationS.
struct FlowPulse {
    double startS = 0.0;
    double durationS = 0.0;
    double amplitude = 0.0; ///< signed, sensor units: puff > 0, sip < 0
};

double flowPulseAt(const FlowPulse &pulse, double edgeS, double tS);

/// The pulse a user makes for `command`: a puff for stop, forward and backward, a sip for left and
/// right, lasting the command's window centre, at amplitudeFraction of the full scale.
FlowPulse commandPulse(DriveCommand command, double startS, const SipPuffParams &decoder, double amplitudeFraction);

struct FlowSynthesisParams {
    SipPuffParams decoder;          ///< the windows and the full scale the pulses are made for
    double sampleRateHz = 100.0;    ///< the flow sensor's ADC rate
    double amplitudeFraction = 0.6; ///< pulse height, fraction of the full scale
    double edgeS = 0.04;            ///< rise and fall time of a pulse
    double noiseFraction = 0.0;     ///< standard deviation of Gaussian sensor noise, fraction of the full scale
    unsigned seed = 1;              ///< of the noise
    double tailS = 1.0;             ///< recorded after the last pulse
};

std::optional<QString> validateFlowSynthesisParams(const FlowSynthesisParams &p);

struct FlowSynthesisResult {
    std::vector<double> tS;
    std::vector<double> flow;
    std::vector<FlowPulse> pulses; ///< one per command
    QString error;
};

/// Each command starts its pulse at its time; a pulse must have ended, with the decoder's minimum gap,
/// before the next command starts. Samples run from 0 to the end of the last pulse plus tailS.
FlowSynthesisResult synthesizeFlow(const std::vector<TimedCommand> &commands, const FlowSynthesisParams &p);

/// The flow of a user holding a puff or a sip, sampled at a fixed rate as time goes by: while held the
/// flow ramps to +/- the pulse height at the slope of a synthesized pulse's edge, and back to 0 when released.
class LiveFlowSource {
public:
    enum class Breath { None, Puff, Sip };

    explicit LiveFlowSource(const FlowSynthesisParams &params = {});

    /// Samples up to nowS with the breath held so far, then holds `breath` from nowS on.
    void setBreath(Breath breath, double nowS);
    Breath breath() const { return m_breath; }
    /// Appends the samples due up to nowS.
    void advanceTo(double nowS);

    const std::vector<double> &tS() const { return m_t; }
    const std::vector<double> &flow() const { return m_flow; }

private:
    FlowSynthesisParams m_params;
    Breath m_breath = Breath::None;
    double m_value = 0.0;
    std::vector<double> m_t;
    std::vector<double> m_flow;
};

} // namespace rehab::wheelchair
