// SPDX-License-Identifier: GPL-3.0-or-later
// "Identify from CSV…" for a chair motor: fits K m and T to a recorded voltage step and shows data, fit and residuals.
#include "widgets/wheelchair/motor_identify_dialog.h"

#include "core/io/csv.h"
#include "core/io/motor_step_csv.h"
#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/response_plot.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>

namespace rehab::widgets {

using namespace rehab::wheelchair;

namespace {
const QColor RawColor(0xa0, 0xa0, 0xa0);
const QColor FilteredColor(0x20, 0x20, 0x20);
const QColor ModelColor(0x1f, 0x5f, 0xa8);
const QColor ResidualColor(0xc0, 0x20, 0x20);
} // namespace

QString motorPoleFormText(const MotorModel &m)
{
    if (!(m.timeConstantS > 0.0) || !std::isfinite(m.timeConstantS) || !std::isfinite(m.gainRadSPerV))
        return QStringLiteral("—");
    return QStringLiteral("%1 / (s + %2)").arg(numberText(m.poleFormNumerator(), {}, 4), numberText(m.poleRadS(), {}, 4));
}

MotorIdentifyDialog::MotorIdentifyDialog(MotorSide side, const MotorModel &current, QWidget *parent)
    : QDialog(parent)
    , m_side(side)
    , m_current(current)
{
    setObjectName(QStringLiteral("motorIdentifyDialog"));
    setWindowTitle(side == MotorSide::Left ? tr("Identify the left motor from a recording")
                                           : tr("Identify the right motor from a recording"));
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("motorIdentifySummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_speedPlot = new ResponsePlot(this);
    m_speedPlot->setObjectName(QStringLiteral("motorIdentifySpeedPlot"));
    m_speedPlot->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_voltagePlot = new ResponsePlot(this);
    m_voltagePlot->setObjectName(QStringLiteral("motorIdentifyVoltagePlot"));
    m_voltagePlot->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_residualPlot = new ResponsePlot(this);
    m_residualPlot->setObjectName(QStringLiteral("motorIdentifyResidualPlot"));
    auto *plots = new QSplitter(Qt::Vertical, this);
    plots->addWidget(m_speedPlot);
    plots->addWidget(m_voltagePlot);
    plots->addWidget(m_residualPlot);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 1);
    plots->setStretchFactor(2, 1);
    auto *buttons = new QDialogButtonBox(this);
    m_apply = buttons->addButton(side == MotorSide::Left ? tr("&Apply to the left motor") : tr("&Apply to the right motor"),
                                 QDialogButtonBox::AcceptRole);
    m_apply->setObjectName(QStringLiteral("motorIdentifyApplyButton"));
    m_apply->setToolTip(tr("Replace the motor's gain K m and time constant T with the fitted values; the speed-loop "
                           "gains stay as they are."));
    m_apply->setEnabled(false);
    QPushButton *cancel = buttons->addButton(tr("&Keep the motor as is"), QDialogButtonBox::RejectRole);
    cancel->setObjectName(QStringLiteral("motorIdentifyCancelButton"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addWidget(plots, 1);
    layout->addWidget(buttons);
    resize(900, 720);
}

std::optional<QString> MotorIdentifyDialog::load(const QString &path)
{
    const QString file = QFileInfo(path).fileName();
    const io::CsvReadResult csv = io::readCsvFile(path, 3);
    if (!csv.table)
        return tr("Cannot read the recording %1: %2").arg(file, csv.error);
    const io::CsvTable &t = *csv.table;
    m_timeS = t.columns[0];
    m_voltageV = t.columns[1];
    m_speedRadS = t.columns[2];
    m_result = io::identifyMotorStep(t);

    m_speedPlot->clear();
    m_speedPlot->setAxisLabels(tr("Time [s]"), tr("Speed [rad/s]"));
    m_speedPlot->addSeries(tr("Recorded speed: %1").arg(file), m_timeS, m_speedRadS, RawColor, ResponsePlot::Style::Points);
    m_voltagePlot->clear();
    m_voltagePlot->setAxisLabels(tr("Time [s]"), tr("Voltage [V]"));
    m_voltagePlot->addSeries(tr("Recorded voltage"), m_timeS, m_voltageV, FilteredColor, ResponsePlot::Style::Line, 1.4);
    m_residualPlot->clear();
    m_residualPlot->setAxisLabels(tr("Time [s]"), tr("Residual [rad/s]"));
    m_residualPlot->setHidden(!m_result.fit); // no fit, no residuals

    if (!m_result.fit) {
        m_speedPlot->finish();
        m_voltagePlot->finish();
        m_summary->setText(
            QStringLiteral("<b>%1</b>, %2<br><span style=\"color:#c02020\">%3</span>")
                .arg(file.toHtmlEscaped(), tr("%1 samples.").arg(m_timeS.size()),
                     tr("This recording cannot support a fit: %1").arg(m_result.error).toHtmlEscaped()));
        m_apply->setEnabled(false);
        return tr("The recording %1 cannot support a fit: %2").arg(file, m_result.error);
    }
    const FirstOrderFit &f = *m_result.fit;
    const QLocale loc;
    m_speedPlot->addSeries(tr("Filtered (%1 Hz low-pass)").arg(loc.toString(IdentificationParams{}.cutoffHz)), f.t,
                           f.measured, FilteredColor, ResponsePlot::Style::Line, 1.4);
    m_speedPlot->addSeries(tr("Fitted model (fit %1 %)").arg(loc.toString(f.fitPercent, 'f', 1)), f.t, f.model,
                           ModelColor, ResponsePlot::Style::Line, 2.2);
    m_speedPlot->finish();
    m_voltagePlot->finish();
    m_residualPlot->addSeries(tr("Residual: filtered speed − model"), f.t, f.residuals, ResidualColor,
                              ResponsePlot::Style::Line, 1.0);
    m_residualPlot->finish();

    const MotorModel fitted{f.gain, f.timeConstantS};
    const QString quality = f.nrmsePercent <= 10.0   ? tr("good fit")
                            : f.nrmsePercent <= 25.0 ? tr("usable fit, check the plot")
                                                     : tr("poor fit: the model does not explain this recording");
    QString text =
        tr("<b>%1</b>, %2 samples at %3 ms; a %4 V step at %5 s.<br>"
           "Fitted: K m = <b>%6</b> rad/s per V, T = <b>%7</b> s, H(s) = <b>%8</b> "
           "(now K m = %9 rad/s per V, T = %10 s, %11).<br>"
           "NRMSE = <b>%12 %</b>, fit = <b>%13 %</b> (%14). Plain least squares (ARX) before refinement: "
           "K m = %15 rad/s per V, T = %16 s.")
            .arg(file.toHtmlEscaped())
            .arg(m_timeS.size())
            .arg(loc.toString(f.samplingTimeS * 1e3, 'g', 4), loc.toString(f.stepAmplitudeV, 'g', 4),
                 loc.toString(f.stepTimeS, 'g', 4), numberText(f.gain, {}, 4), numberText(f.timeConstantS, {}, 4),
                 motorPoleFormText(fitted), numberText(m_current.gainRadSPerV, {}, 4))
            .arg(numberText(m_current.timeConstantS, {}, 4), motorPoleFormText(m_current),
                 loc.toString(f.nrmsePercent, 'f', 2), loc.toString(f.fitPercent, 'f', 1), quality,
                 numberText(f.arxGain, {}, 4), numberText(f.arxTimeConstantS, {}, 4));
    for (const QString &w : f.warnings)
        text += QStringLiteral("<br><span style=\"color:#a05a00\">%1</span>").arg(w.toHtmlEscaped());
    m_summary->setText(text);
    m_apply->setEnabled(true);
    return std::nullopt;
}

std::optional<MotorModel> MotorIdentifyDialog::motorToApply() const
{
    if (!m_result.fit)
        return std::nullopt;
    return MotorModel{m_result.fit->gain, m_result.fit->timeConstantS};
}

} // namespace rehab::widgets
