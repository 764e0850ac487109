// SPDX-License-Identifier: GPL-3.0-or-later
// The Device view's sip-and-puff calibration: the chair's pressure in hPa, the thresholds dragged on it, a recording decoded.
#include "widgets/device/pressure_calibration.h"

#include "widgets/spin_box.h"

#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <cmath>

namespace rehab::widgets {

using namespace rehab::wheelchair;

namespace {
CheckedSpinBox *hpaField(QWidget *parent, const char *name, double lo, double hi, double value)
{
    auto *s = new CheckedSpinBox(parent);
    s->setObjectName(QLatin1String(name));
    s->setDecimals(2);
    s->setRange(lo, hi);
    s->setSingleStep(0.25);
    s->setSuffix(QStringLiteral(" hPa"));
    s->setValue(value);
    return s;
}

PressureCalibration::Level levelOfLine(int i)
{
    return i < 2 ? PressureCalibration::Level::Soft : i < 4 ? PressureCalibration::Level::Release : PressureCalibration::Level::Hard;
}

QString localNumber(double v, int decimals = 3)
{
    return QLocale().toString(v, 'f', decimals);
}
} // namespace

PressureCalibration::PressureCalibration(QWidget *parent)
    : QWidget(parent)
{
    const SipPuffPressure defaults;
    m_fullScale = hpaField(this, "sensorFullScaleHpaSpin", 0.1, 1000.0, defaults.sensorFullScaleHpa);
    m_fullScale->setToolTip(tr("The pressure that reads as the sensor's full scale (the DSP's flow sensor full scale)."));
    m_soft = hpaField(this, "softThresholdHpaSpin", 0.01, 1000.0, defaults.softThresholdHpa);
    m_soft->setToolTip(tr("A puff or sip starts when the pressure passes it."));
    m_deadband = hpaField(this, "deadbandHpaSpin", 0.0, 1000.0, defaults.deadbandHpa);
    m_deadband->setToolTip(tr("The puff or sip ends when the pressure falls below the soft threshold minus the deadband."));
    m_hard = hpaField(this, "hardThresholdHpaSpin", 0.0, 1000.0, defaults.hardThresholdHpa);
    m_hard->setToolTip(tr("A puff or sip that passes it stops the chair at once, whatever its length (0: none)."));
    m_fractions = new QLabel(this);
    m_fractions->setObjectName(QStringLiteral("thresholdFractionsLabel"));
    m_fractions->setWordWrap(true);
    m_fractions->setTextFormat(Qt::RichText);

    auto *form = new QFormLayout;
    form->addRow(tr("Sensor full scale:"), m_fullScale);
    form->addRow(tr("Soft threshold:"), m_soft);
    form->addRow(tr("Deadband:"), m_deadband);
    form->addRow(tr("Hard threshold:"), m_hard);
    for (CheckedSpinBox *s : {m_fullScale, m_soft, m_deadband, m_hard})
        connect(s, &QDoubleSpinBox::valueChanged, this, &PressureCalibration::fieldsChanged);

    m_plot = new QCustomPlot(this);
    m_plot->setObjectName(QStringLiteral("calibrationPlot"));
    m_plot->setMinimumHeight(180);
    m_plot->addGraph();
    m_plot->graph(0)->setPen(QPen(QColor(0x2a, 0x8a, 0x2a), 1.5));
    m_plot->graph(0)->setName(tr("pressure"));
    m_plot->xAxis->setLabel(tr("chair time (s)"));
    m_plot->yAxis->setLabel(tr("pressure (hPa)"));
    const QColor colors[3] = {QColor(0x15, 0x5d, 0xc0), QColor(120, 120, 120), QColor(0xb0, 0x00, 0x20)};
    for (int i = 0; i < 6; ++i) {
        auto *line = new QCPItemStraightLine(m_plot);
        line->setPen(QPen(colors[i / 2], 1.5, i / 2 == 1 ? Qt::DashLine : Qt::SolidLine));
        line->setSelectable(false);
        m_lines[std::size_t(i)] = line;
    }
    connect(m_plot, &QCustomPlot::mousePress, this, &PressureCalibration::onPress);
    connect(m_plot, &QCustomPlot::mouseMove, this, &PressureCalibration::onMove);
    connect(m_plot, &QCustomPlot::mouseRelease, this, &PressureCalibration::onRelease);
    m_plot->setToolTip(tr("Drag a line to set its level: blue soft threshold, grey dashed release (soft minus deadband), "
                          "red hard threshold; puff above 0, sip below."));

    m_record = new QPushButton(tr("&Record"), this);
    m_record->setObjectName(QStringLiteral("recordPressureButton"));
    m_record->setCheckable(true);
    m_record->setToolTip(tr("Keeps the pressure from the chair's telemetry until pressed again."));
    connect(m_record, &QPushButton::toggled, this, &PressureCalibration::setRecording);
    m_save = new QPushButton(tr("Save recording..."), this);
    m_save->setObjectName(QStringLiteral("savePressureButton"));
    connect(m_save, &QPushButton::clicked, this, &PressureCalibration::saveClicked);
    m_decode = new QPushButton(tr("&Decode"), this);
    m_decode->setObjectName(QStringLiteral("decodePressureButton"));
    m_decode->setToolTip(tr("Decodes the recording with these thresholds and the chair's pulse windows."));
    connect(m_decode, &QPushButton::clicked, this, &PressureCalibration::decodeClicked);
    m_apply = new QPushButton(tr("Use in the chair setup"), this);
    m_apply->setObjectName(QStringLiteral("usePressureThresholdsButton"));
    m_apply->setToolTip(tr("Puts these thresholds into the chair's sip-and-puff setup as fractions of the full scale; "
                           "Push sends them to the chair."));
    connect(m_apply, &QPushButton::clicked, this, [this] {
        if (!validateSipPuffPressure(pressure()))
            emit thresholdsChosen(pressure());
    });
    m_recordLabel = new QLabel(this);
    m_recordLabel->setObjectName(QStringLiteral("pressureRecordLabel"));
    m_recordLabel->setWordWrap(true);
    m_decoded = new QPlainTextEdit(this);
    m_decoded->setObjectName(QStringLiteral("pressureDecodeText"));
    m_decoded->setReadOnly(true);
    m_decoded->setMinimumHeight(90);
    m_decoded->setMaximumHeight(130);
    m_decoded->setPlaceholderText(tr("Record puffs and sips, then Decode."));

    // The plot over the full width; below it the fields (left) and the recording (right).
    auto *fields = new QVBoxLayout;
    fields->addLayout(form);
    fields->addWidget(m_fractions);
    fields->addStretch(1);
    auto *buttons = new QGridLayout;
    buttons->addWidget(m_record, 0, 0);
    buttons->addWidget(m_decode, 0, 1);
    buttons->addWidget(m_save, 1, 0, 1, 2);
    buttons->addWidget(m_apply, 2, 0, 1, 2);
    auto *rec = new QVBoxLayout;
    rec->addLayout(buttons);
    rec->addWidget(m_recordLabel);
    rec->addWidget(m_decoded, 1);
    auto *below = new QHBoxLayout;
    below->addLayout(fields, 1);
    below->addLayout(rec, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot, 1);
    layout->addLayout(below);

    m_plot->xAxis->setRange(0.0, 20.0);
    fieldsChanged();
    setRecording(false);
}

SipPuffPressure PressureCalibration::pressure() const
{
    return {m_fullScale->value(), m_soft->value(), m_deadband->value(), m_hard->value()};
}

void PressureCalibration::setPressure(const SipPuffPressure &p)
{
    m_fullScale->setValue(p.sensorFullScaleHpa);
    m_soft->setValue(p.softThresholdHpa);
    m_deadband->setValue(p.deadbandHpa);
    m_hard->setValue(p.hardThresholdHpa);
    fieldsChanged();
}

void PressureCalibration::setRawFullScale(double rawFullScale)
{
    if (rawFullScale > 0.0 && std::isfinite(rawFullScale))
        m_rawFullScale = rawFullScale;
}

double PressureCalibration::levelHpa(Level level) const
{
    const SipPuffPressure p = pressure();
    switch (level) {
    case Level::Soft: return p.softThresholdHpa;
    case Level::Release: return p.softThresholdHpa - p.deadbandHpa;
    case Level::Hard: return p.hardThresholdHpa;
    }
    return 0.0;
}

void PressureCalibration::fieldsChanged()
{
    const SipPuffPressure p = pressure();
    if (auto e = validateSipPuffPressure(p)) {
        m_fractions->setText(QStringLiteral("<span style='color:#b00020'>%1</span>").arg(e->toHtmlEscaped()));
    } else {
        const QString hard = p.hardThresholdHpa > 0.0
                                 ? tr("hard %1 (sp_hard_threshold)").arg(localNumber(fractionOfFullScale(p.hardThresholdHpa, p), 4))
                                 : tr("no hard level");
        m_fractions->setText(tr("As fractions of the full scale: threshold %1, hysteresis %2; %3.")
                                 .arg(localNumber(fractionOfFullScale(p.softThresholdHpa, p), 4),
                                      localNumber(fractionOfFullScale(p.deadbandHpa, p), 4), hard));
    }
    updateLines();
}

void PressureCalibration::updateLines()
{
    const SipPuffPressure p = pressure();
    for (int i = 0; i < 6; ++i) {
        const double v = (i % 2 == 0 ? 1.0 : -1.0) * levelHpa(levelOfLine(i));
        m_lines[std::size_t(i)]->point1->setCoords(0.0, v);
        m_lines[std::size_t(i)]->point2->setCoords(1.0, v);
        m_lines[std::size_t(i)]->setVisible(levelOfLine(i) != Level::Hard || p.hardThresholdHpa > 0.0);
    }
    const double span = 1.1 * std::max(p.sensorFullScaleHpa, p.hardThresholdHpa);
    m_plot->yAxis->setRange(-span, span);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PressureCalibration::showTrace(const std::vector<double> &tS, const std::vector<double> &raw, double windowS)
{
    const double fs = pressure().sensorFullScaleHpa;
    QVector<double> x(qsizetype(tS.size())), y(qsizetype(raw.size()));
    for (std::size_t i = 0; i < tS.size() && i < raw.size(); ++i) {
        x[qsizetype(i)] = tS[i];
        y[qsizetype(i)] = pressureHpaOfRaw(raw[i], m_rawFullScale, fs);
    }
    m_plot->graph(0)->setData(x, y, true);
    const double end = tS.empty() ? windowS : std::max(tS.back(), windowS);
    m_plot->xAxis->setRange(end - windowS, end);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PressureCalibration::addSample(double tS, double raw)
{
    if (!isRecording() || (!m_recording.tS.empty() && !(tS > m_recording.tS.back())))
        return;
    m_recording.tS.push_back(tS);
    m_recording.flow.push_back(pressureHpaOfRaw(raw, m_rawFullScale, pressure().sensorFullScaleHpa));
}

bool PressureCalibration::isRecording() const
{
    return m_record->isChecked();
}

void PressureCalibration::setRecording(bool on)
{
    if (on) {
        m_recording.tS.clear();
        m_recording.flow.clear();
        m_decoded->clear();
        m_recordLabel->setText(tr("Recording the chair's pressure (start the telemetry)..."));
    } else if (!m_recording.tS.empty()) {
        m_recordLabel->setText(tr("Recorded %1 samples over %2 s.")
                                   .arg(m_recording.tS.size())
                                   .arg(localNumber(m_recording.tS.back() - m_recording.tS.front(), 2)));
    }
    m_record->setText(on ? tr("Stop &recording") : tr("&Record"));
    m_save->setEnabled(!on && m_recording.tS.size() >= 2);
    m_decode->setEnabled(!on && m_recording.tS.size() >= 2);
}

std::optional<QString> PressureCalibration::saveRecording(const QString &path) const
{
    return io::writeFlowRecording(path, m_recording);
}

void PressureCalibration::saveClicked()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save the pressure recording"), QString(), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive))
        path += QStringLiteral(".csv");
    if (auto e = saveRecording(path))
        m_recordLabel->setText(tr("Not saved: %1").arg(*e));
    else
        m_recordLabel->setText(tr("Saved %1 (t_s, pressure_hpa).").arg(QDir::toNativeSeparators(path)));
}

DecodeResult PressureCalibration::decodeRecording() const
{
    return decodeSipPuffPressure(m_recording.tS, m_recording.flow, {pressure(), m_windows});
}

void PressureCalibration::decodeClicked()
{
    showDecode(decodeRecording());
}

void PressureCalibration::showDecode(const DecodeResult &r)
{
    QStringList lines;
    if (!r.error.isEmpty())
        lines << tr("Not decoded: %1").arg(r.error);
    for (const DecodedCommand &c : r.commands) {
        const QString kind = c.kind == PulseKind::Puff ? tr("puff") : tr("sip");
        lines << (c.hard ? tr("%1 s: %2 (hard %3: stop at once)").arg(localNumber(c.tS, 2), driveCommandName(c.command), kind)
                         : tr("%1 s: %2 (%3 of %4 s)").arg(localNumber(c.tS, 2), driveCommandName(c.command), kind,
                                                           localNumber(c.durationS, 2)));
    }
    for (const RejectedPulse &x : r.rejected)
        lines << tr("%1 s: rejected: %2").arg(localNumber(x.startS, 2), x.reason);
    if (r.error.isEmpty() && r.commands.empty() && r.rejected.empty())
        lines << tr("No puff or sip passed the soft threshold.");
    m_decoded->setPlainText(lines.join(QLatin1Char('\n')));
}

void PressureCalibration::onPress(QMouseEvent *e)
{
    m_dragging = -1;
    double best = DragPixels + 1.0;
    for (int i = 0; i < 6; ++i) {
        if (!m_lines[std::size_t(i)]->visible())
            continue;
        const double py = m_plot->yAxis->coordToPixel(m_lines[std::size_t(i)]->point1->coords().y());
        const double d = std::abs(e->position().y() - py);
        if (d <= DragPixels && d < best) {
            best = d;
            m_dragging = i;
        }
    }
}

void PressureCalibration::onMove(QMouseEvent *e)
{
    if (m_dragging < 0 || !(e->buttons() & Qt::LeftButton))
        return;
    const double v = std::abs(m_plot->yAxis->pixelToCoord(e->position().y()));
    switch (levelOfLine(m_dragging)) {
    case Level::Soft: m_soft->setValue(v); break;
    case Level::Release: m_deadband->setValue(std::max(0.0, m_soft->value() - v)); break;
    case Level::Hard: m_hard->setValue(v); break;
    }
}

void PressureCalibration::onRelease(QMouseEvent *)
{
    m_dragging = -1;
}

} // namespace rehab::widgets
