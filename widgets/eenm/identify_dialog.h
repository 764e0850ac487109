// SPDX-License-Identifier: GPL-3.0-or-later
// "Identify from recording…": fits beta, xi, wn to a recorded stimulation step and shows data, fit and NRMSE.
#pragma once

#include "core/eenm/patient_identification.h"

#include <QDialog>

#include <optional>

class QLabel;
class QPushButton;

namespace rehab::widgets {

class ResponsePlot;

class IdentifyDialog : public QDialog {
    Q_OBJECT
public:
    IdentifyDialog(const eenm::Patient &current, QWidget *parent = nullptr);

    /// Reads the CSV (columns time [s], stimulus, force) and fits; the error says what is wrong with the file.
    std::optional<QString> load(const QString &path);

    const eenm::ForceRecording &recording() const { return m_recording; }
    const eenm::IdentificationResult &identification() const { return m_result; }
    /// The current patient with beta, xi and wn replaced by the fitted ones (name, ID and notes kept).
    std::optional<eenm::Patient> patientToApply() const;
    ResponsePlot *plot() const { return m_plot; }
    ResponsePlot *residualPlot() const { return m_residualPlot; }
    QPushButton *applyButton() const { return m_apply; }

private:
    eenm::Patient m_current;
    eenm::ForceRecording m_recording;
    eenm::IdentificationResult m_result;
    QLabel *m_summary = nullptr;
    ResponsePlot *m_plot = nullptr;
    ResponsePlot *m_residualPlot = nullptr;
    QPushButton *m_apply = nullptr;
};

} // namespace rehab::widgets
