// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair report: chair, motors, speed loops with their stability regions and steps, motion, decoder, DSP set.
#pragma once

#include "core/wheelchair/chair_setup.h"
#include "widgets/report/report_layout.h"

#include <QDateTime>
#include <QString>

#include <optional>

namespace rehab::widgets {

struct ChairReportOptions {
    QDateTime generatedAt = QDateTime::currentDateTime();
    QString softwareVersion; ///< empty: this build's REHAB_VERSION
    QString chairFilePath;   ///< shown in the configuration section when given
    double motorStepDurationS = 1.0;
    double motionDurationS = 4.0;
    std::optional<double> brakingLimitM; ///< the clinician's largest allowed stopping distance; nullopt: not judged
    ClinicianFields clinician; ///< prepared by, clinic, session date, for the signature block
};

/// Writes the report of a chair setup as an A4 PDF (vector plots), atomically. Needs a QApplication (the
/// plots are widgets) but never shows a window. Returns the error, if any (also when the setup is invalid).
std::optional<QString> writeChairReport(const QString &pdfPath, const wheelchair::ChairSetup &setup,
                                        const ChairReportOptions &options = {});

} // namespace rehab::widgets
