// SPDX-License-Identifier: GPL-3.0-or-later
// Fills the force and controller-output plots from a study, for the EENM-PID tab and the report alike.
#pragma once

#include "core/eenm/eenm_study.h"

#include <QColor>
#include <QString>

#include <vector>

namespace rehab::widgets {

class ResponsePlot;

/// A trace kept for comparison (another patient or design) or imported from a measurement.
struct OverlayTrace {
    QString label;
    std::vector<double> t;
    std::vector<double> y;
    std::vector<double> u; ///< empty for a measured force recording
};

constexpr int MaxComparisons = 4;

QColor overlayColor(int index);
/// "Patient 4 · z-plane, te = 4 s"
QString studyLabel(const eenm::StudySpec &spec);

void fillForcePlot(ResponsePlot &plot, const eenm::StudySpec &spec, const eenm::StudyResult &r,
                   const std::vector<OverlayTrace> &comparisons = {}, const OverlayTrace *measured = nullptr);
void fillControlPlot(ResponsePlot &plot, const eenm::StudySpec &spec, const eenm::StudyResult &r,
                     const std::vector<OverlayTrace> &comparisons = {});

} // namespace rehab::widgets
