// SPDX-License-Identifier: GPL-3.0-or-later
// The EENM-PID report: an A4 PDF rendered without a window (works under QT_QPA_PLATFORM=offscreen).
#pragma once

#include "core/eenm/eenm_study.h"
#include "widgets/report/report_layout.h"

#include <QDateTime>
#include <QString>

#include <optional>

namespace rehab::widgets {

struct RobustnessRun;
struct FatigueRun;
struct TimingRun;
struct StimulationRun;

struct ReportOptions {
    QDateTime generatedAt = QDateTime::currentDateTime();
    QString softwareVersion; ///< empty: this build's REHAB_VERSION
    const RobustnessRun *robustness = nullptr; ///< a "Robustness" section when given
    const FatigueRun *fatigue = nullptr;       ///< a "Fatigue" section when given
    const TimingRun *timing = nullptr;         ///< a "Timing" section when given
    /// A "Stimulation" section (the spec's stimulation settings, the envelope check, the recruitment curve) when
    /// given with spec.stimulation set.
    const StimulationRun *stimulation = nullptr;
    ClinicianFields clinician;                 ///< prepared by, clinic, session date, for the signature block
};

/// Writes the report for a study already run (spec and its result). Needs a QApplication (the plots are
/// widgets) but never shows a window. Returns the error, if any; the file is written atomically.
std::optional<QString> writeEenmReport(const QString &pdfPath, const eenm::StudySpec &spec,
                                       const eenm::StudyResult &result, const ReportOptions &options = {});

} // namespace rehab::widgets
