// SPDX-License-Identifier: GPL-3.0-or-later
// "Identify from recording…": fits beta, xi, wn to a recorded stimulation step and shows data, fit and NRMSE.
#include "widgets/eenm/identify_dialog.h"

#include "core/io/csv.h"
#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/response_plot.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace rehab::widgets {

using namespace rehab::eenm;

IdentifyDialog::IdentifyDialog(const Patient &current, QWidget *parent)
    : QDialog(parent)
    , m_current(current)
{
    setObjectName(QStringLiteral("identifyDialog"));
    setWindowTitle(tr("Identify the patient from a recording"));
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("identifySummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_plot = new ResponsePlot(this);
    m_plot->setObjectName(QStringLiteral("identifyPlot"));
    m_residualPlot = new ResponsePlot(this);
    m_residualPlot->setObjectName(QStringLiteral("identifyResidualPlot"));
    auto *plots = new QSplitter(Qt::Vertical, this);
    plots->addWidget(m_plot);
    plots->addWidget(m_residualPlot);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 1);
    auto *buttons = new QDialogButtonBox(this);
    m_apply = buttons->addButton(tr("&Apply to the patient"), QDialogButtonBox::AcceptRole);
    m_apply->setObjectName(QStringLiteral("identifyApplyButton"));
    m_apply->setToolTip(tr("Replace β, ξ and ωn of the patient with the fitted values; the name, ID and notes stay."));
    m_apply->setEnabled(false);
    QPushButton *cancel = buttons->addButton(tr("&Keep the patient as is"), QDialogButtonBox::RejectRole);
    cancel->setObjectName(QStringLiteral("identifyCancelButton"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addWidget(plots, 1);
    layout->addWidget(buttons);
    resize(820, 620);
}

std::optional<QString> IdentifyDialog::load(const QString &path)
{
    const io::CsvReadResult csv = io::readCsvFile(path, 3);
    if (!csv.table)
        return csv.error;
    const io::CsvTable &t = *csv.table;
    m_recording = ForceRecording{t.columns[0], t.columns[1], t.columns[2]};
    m_result = identifyPatient(m_recording);
    const QString file = QFileInfo(path).fileName();
    m_plot->clear();
    m_plot->setAxisLabels(tr("Time [s]"), tr("Force / stimulus"));
    m_plot->addSeries(tr("Stimulus"), m_recording.timeS, m_recording.stimulus, QColor(0x90, 0x90, 0x90),
                      ResponsePlot::Style::Dashed, 1.2);
    m_plot->addSeries(tr("Recorded force: %1").arg(file), m_recording.timeS, m_recording.force, QColor(0x20, 0x20, 0x20),
                      ResponsePlot::Style::Points);
    m_residualPlot->clear();
    m_residualPlot->setAxisLabels(tr("Time [s]"), tr("Residual"));
    if (!m_result.patient) {
        m_plot->finish();
        m_residualPlot->finish();
        m_summary->setText(QStringLiteral("<span style=\"color:#c02020\">%1</span>")
                               .arg(tr("This recording cannot support a fit: %1").arg(m_result.error).toHtmlEscaped()));
        m_apply->setEnabled(false);
        return tr("The recording %1 cannot support a fit: %2").arg(file, m_result.error);
    }
    const Patient &f = *m_result.patient;
    m_plot->addSeries(tr("Fitted model (NRMSE %1 %)").arg(QLocale().toString(m_result.nrmsePct, 'f', 2)), m_recording.timeS, m_result.model,
                      QColor(0x1f, 0x5f, 0xa8), ResponsePlot::Style::Line, 2.0);
    m_plot->finish();
    m_residualPlot->addSeries(tr("Residual force − model"), m_recording.timeS, m_result.residuals,
                              QColor(0xc0, 0x20, 0x20), ResponsePlot::Style::Line, 1.0);
    m_residualPlot->finish();
    const QString quality = m_result.nrmsePct <= 10.0   ? tr("good fit")
                            : m_result.nrmsePct <= 25.0 ? tr("usable fit, check the plot")
                                                        : tr("poor fit: the model does not explain this recording");
    m_summary->setText(tr("<b>%1</b>, %2 samples.<br>Fitted: β = <b>%3</b> N·s, ξ = <b>%4</b>, ωn = <b>%5</b> rad/s "
                          "(now β = %6, ξ = %7, ωn = %8).<br>NRMSE = <b>%9 %</b> (%10), %11 iterations.")
                           .arg(file.toHtmlEscaped())
                           .arg(m_recording.timeS.size())
                           .arg(numberText(f.beta), numberText(f.xi), numberText(f.wnRadS), numberText(m_current.beta),
                                numberText(m_current.xi), numberText(m_current.wnRadS))
                           .arg(QLocale().toString(m_result.nrmsePct, 'f', 2))
                           .arg(quality)
                           .arg(m_result.iterations));
    m_apply->setEnabled(true);
    return std::nullopt;
}

std::optional<Patient> IdentifyDialog::patientToApply() const
{
    if (!m_result.patient)
        return std::nullopt;
    Patient p = m_current;
    p.beta = m_result.patient->beta;
    p.xi = m_result.patient->xi;
    p.wnRadS = m_result.patient->wnRadS;
    return p;
}

} // namespace rehab::widgets
