// SPDX-License-Identifier: GPL-3.0-or-later
// Robustness and fatigue runs as the window and the report show them: example responses, plots, verdict text.
#pragma once

#include "core/eenm/robustness.h"
#include "widgets/eenm/study_plots.h"

#include <QString>

#include <vector>

namespace rehab::widgets {

class ResponsePlot;

/// One robustness run with a few individual responses of its family (simulated with the same gains).
struct RobustnessRun {
    eenm::RobustnessSpec spec;
    eenm::RobustnessResult result;
    std::vector<OverlayTrace> examples; ///< the nominal patient first, then the worst, then a few others
    double betaPct = 0.0, xiPct = 0.0, wnPct = 0.0; ///< the ranges as the user gave them (percent)
    double elapsedMs = 0.0;
};

struct FatigueRun {
    eenm::FatigueSpec spec;
    eenm::FatigueResult result;
    double elapsedMs = 0.0;
};

constexpr int RobustnessExampleCount = 4;

/// Runs the family (pure, thread-safe: no widgets) and simulates up to RobustnessExampleCount members.
/// With `cancel`, stops between chunks of the family once it is set (see eenm::runRobustness).
RobustnessRun computeRobustnessRun(const eenm::RobustnessSpec &spec, double betaPct, double xiPct, double wnPct,
                                   const std::atomic<bool> *cancel = nullptr);
FatigueRun computeFatigueRun(const eenm::FatigueSpec &spec);

/// True for the verdict lines the user must not miss (shown first, in red).
bool isDanger(const eenm::Diagnostic &d);
/// The verdict with the DANGER lines first; as HTML (red danger lines) or plain lines.
std::vector<eenm::Diagnostic> orderedVerdict(const std::vector<eenm::Diagnostic> &verdict);
QString verdictHtml(const std::vector<eenm::Diagnostic> &verdict);

/// "beta ±20 %, xi ±20 %, wn ±20 % · Monte Carlo, 200 patients, seed 1"
QString familyDescription(const RobustnessRun &run);
/// "min 1.2 · p5 1.3 · median 1.5 · p95 2 · max 2.4"
QString distributionText(const eenm::Distribution &d, int digits = 4);

void fillEnvelopePlot(ResponsePlot &plot, const RobustnessRun &run);
/// Overshoot against settling time, one point per patient (meeting the specification or not).
void fillMetricsScatter(ResponsePlot &plot, const RobustnessRun &run);
void fillFatigueForcePlot(ResponsePlot &plot, const FatigueRun &run);
void fillFatigueStimulusPlot(ResponsePlot &plot, const FatigueRun &run);
void fillFatigueBetaPlot(ResponsePlot &plot, const FatigueRun &run);

} // namespace rehab::widgets
