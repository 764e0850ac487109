// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab's "Motion" view: simulated V(t) and W(t) from rest (the paper's figures 12 and 13), a measured overlay.
#include "widgets/wheelchair/motion_view.h"

#include "core/io/motion_recording_csv.h"

#include "widgets/eenm/clinician_words.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rehab::widgets {

using namespace rehab::wheelchair;

namespace {
const QColor SimColor(0x1f, 0x5f, 0xa8);
const QColor ReferenceColor(0x90, 0x90, 0x90);
const QColor TargetColor(0x55, 0x55, 0x55);
const QColor MeasuredColor(0x20, 0x20, 0x20);
const QColor LeftColor(0x1f, 0x5f, 0xa8);
const QColor RightColor(0xe0, 0x7b, 0x00);

double valueAt(const std::vector<double> &t, const std::vector<double> &y, double when)
{
    for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
        if (t[i] >= when)
            return y[i];
    return y.empty() ? std::nan("") : y.back();
}

/// A speed error for the table: below 1e-6 (m/s or rad/s) it is the arithmetic's rounding, shown as 0.
QString speedErrorText(double v, const QString &unit)
{
    return numberText(std::abs(v) < 1e-6 ? 0.0 : v, unit, 3);
}

/// A row label broken into lines of about `limit` characters (or its longest word), so that the metric names do not
/// take the width the two columns of values need.
QString wrapped(const QString &text, qsizetype limit = 16)
{
    const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (const QString &w : words)
        limit = std::max(limit, w.size());
    QStringList lines;
    for (const QString &w : words) {
        if (!lines.isEmpty() && lines.back().size() + 1 + w.size() <= limit)
            lines.back() += QLatin1Char(' ') + w;
        else
            lines << w;
    }
    return lines.join(QLatin1Char('\n'));
}

QTableWidgetItem *cell(const QString &text)
{
    auto *item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

void fitTableHeight(QTableWidget *table)
{
    table->resizeRowsToContents(); // the two-line row names
    int h = table->horizontalHeader()->sizeHint().height() + 2 * table->frameWidth();
    for (int r = 0; r < table->rowCount(); ++r)
        h += table->rowHeight(r);
    table->setFixedHeight(h);
}
} // namespace

MotionView::MotionView(ChairDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("motionView"));

    m_linearCommand = new QComboBox(this);
    m_linearCommand->setObjectName(QStringLiteral("motionLinearCommand"));
    m_linearCommand->addItem(tr("Forward"), int(DriveCommand::Forward));
    m_linearCommand->addItem(tr("Backward"), int(DriveCommand::Backward));
    m_linearCommand->setToolTip(tr("The linear command of the left plot: forward at the cruise speed or backward at "
                                   "the reverse speed, from rest at t = 0."));
    m_turnCommand = new QComboBox(this);
    m_turnCommand->setObjectName(QStringLiteral("motionTurnCommand"));
    m_turnCommand->addItem(tr("Left"), int(DriveCommand::Left));
    m_turnCommand->addItem(tr("Right"), int(DriveCommand::Right));
    m_turnCommand->setCurrentIndex(1);
    m_turnCommand->setToolTip(tr("The turn of the right plot, on the spot at the turn rate, from rest at t = 0. "
                                 "W > 0 turns right (the paper's eq. 4), so a left turn has W < 0."));
    m_duration = makeSpinBox(this, "motionDuration", 0.5, MaxDurationS, 1, 0.5, tr(" s"));
    m_duration->setValue(4.0);
    m_duration->setAccessibleName(tr("Duration"));
    m_duration->setToolTip(tr("How long each response is simulated."));
    m_showWheels = new QCheckBox(tr("&Wheel speeds"), this);
    m_showWheels->setObjectName(QStringLiteral("motionShowWheels"));
    m_showWheels->setToolTip(tr("Also plot the left and right wheel speeds [rad/s at the wheel] under each response."));

    auto *import = new QPushButton(tr("&Import measured…"), this);
    import->setObjectName(QStringLiteral("motionImportButton"));
    import->setToolTip(tr("Overlay a recorded run (CSV with a header row: t [s] and v [m/s], w [rad/s] or the wheel "
                          "speeds wl, wr [rad/s]) on the plot of its motion and compare it with the simulation."));
    connect(import, &QPushButton::clicked, this, &MotionView::importInteractive);
    m_clearMeasured = new QPushButton(tr("&Clear measured"), this);
    m_clearMeasured->setObjectName(QStringLiteral("motionClearMeasuredButton"));
    m_clearMeasured->setToolTip(tr("Remove the imported recording from the plots."));
    m_clearMeasured->setEnabled(false);
    connect(m_clearMeasured, &QPushButton::clicked, this, &MotionView::clearMeasured);
    m_export = new QPushButton(tr("E&xport CSV…"), this);
    m_export->setObjectName(QStringLiteral("motionExportButton"));
    m_export->setToolTip(tr("Save both simulated responses (references, V, W, wheel speeds, voltages) as CSV."));
    connect(m_export, &QPushButton::clicked, this, &MotionView::exportInteractive);

    // Two rows: in one, the Portuguese labels and buttons needed a 1300 px window.
    auto *controls = new QHBoxLayout;
    auto *actions = new QHBoxLayout;
    auto *linearLabel = new QLabel(tr("&Linear:"), this);
    linearLabel->setBuddy(m_linearCommand);
    auto *turnLabel = new QLabel(tr("&Turn:"), this);
    turnLabel->setBuddy(m_turnCommand);
    auto *durationLabel = new QLabel(tr("&Duration:"), this);
    durationLabel->setBuddy(m_duration);
    controls->addWidget(linearLabel);
    controls->addWidget(m_linearCommand);
    controls->addSpacing(8);
    controls->addWidget(turnLabel);
    controls->addWidget(m_turnCommand);
    controls->addSpacing(8);
    controls->addWidget(durationLabel);
    controls->addWidget(m_duration);
    controls->addSpacing(8);
    controls->addWidget(m_showWheels);
    controls->addStretch(1);
    actions->addWidget(import);
    actions->addWidget(m_clearMeasured);
    actions->addWidget(m_export);
    actions->addStretch(1);

    auto *caption = new QLabel(tr("Each response starts from rest at t = 0 and runs through the chair's two speed "
                                  "loops. Sign convention: V > 0 drives forward; W > 0 turns right (the paper's eq. 4)."),
                               this);
    caption->setObjectName(QStringLiteral("motionCaption"));
    caption->setWordWrap(true);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("motionError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c02020"));
    m_error->hide();

    m_linearPlot = new ResponsePlot(this);
    m_linearPlot->setObjectName(QStringLiteral("motionLinearPlot"));
    m_linearPlot->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_angularPlot = new ResponsePlot(this);
    m_angularPlot->setObjectName(QStringLiteral("motionAngularPlot"));
    m_angularPlot->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_angularPlot->setToolTip(tr("W > 0 turns right (the paper's eq. 4)."));
    m_linearWheelPlot = new ResponsePlot(this);
    m_linearWheelPlot->setObjectName(QStringLiteral("motionLinearWheelPlot"));
    m_angularWheelPlot = new ResponsePlot(this);
    m_angularWheelPlot->setObjectName(QStringLiteral("motionAngularWheelPlot"));
    for (ResponsePlot *p : {m_linearPlot, m_angularPlot, m_linearWheelPlot, m_angularWheelPlot})
        p->setMinimumHeight(220);
    m_linearWheelPlot->hide();
    m_angularWheelPlot->hide();
    auto *linearTitle = new QLabel(tr("<b>Linear motion</b> V(t) (the paper's figure 12)"), this);
    auto *angularTitle = new QLabel(tr("<b>Angular motion</b> W(t) (the paper's figure 13)"), this);
    auto *plots = new QGridLayout;
    plots->addWidget(linearTitle, 0, 0);
    plots->addWidget(angularTitle, 0, 1);
    plots->addWidget(m_linearPlot, 1, 0);
    plots->addWidget(m_angularPlot, 1, 1);
    plots->addWidget(m_linearWheelPlot, 2, 0);
    plots->addWidget(m_angularWheelPlot, 2, 1);
    plots->setRowStretch(1, 3);
    connect(m_showWheels, &QCheckBox::toggled, this, [this, plots](bool on) {
        m_linearWheelPlot->setVisible(on);
        m_angularWheelPlot->setVisible(on);
        plots->setRowStretch(2, on ? 2 : 0);
    });

    m_metrics = new QTableWidget(7, 2, this);
    m_metrics->setObjectName(QStringLiteral("motionMetrics"));
    QStringList rowNames{tr("Command"), tr("Rise time (10–90 %)"), tr("Settling time (±2 %)"),
                         tr("Overshoot"), tr("Final error (target − final)"), tr("Cross-motion peak"),
                         tr("Time at the PWM limit (left, right)")};
    for (QString &name : rowNames)
        name = wrapped(name);
    m_metrics->setVerticalHeaderLabels(rowNames);
    m_metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_metrics->setWordWrap(false); // one line a value: a wrapped value outgrew its row
    m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_metrics->setToolTip(tr("Metrics of V against its target for the linear command and of W against its target "
                             "for the turn. The cross-motion peak is the largest |W| while driving straight and "
                             "the largest |V| while turning: both should stay near 0."));
    fitTableHeight(m_metrics);

    auto *measuredBox = new QGroupBox(tr("Measured against simulated"), this);
    measuredBox->setObjectName(QStringLiteral("motionMeasuredBox"));
    m_comparisonCaption = new QLabel(tr("No recording imported. Use “Import measured…” (e.g. "
                                        "resources/examples/chair_forward_measured.csv)."),
                                     measuredBox);
    m_comparisonCaption->setObjectName(QStringLiteral("motionComparisonCaption"));
    m_comparisonCaption->setWordWrap(true);
    m_comparisonCaption->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_comparisonTable = new QTableWidget(2, 3, measuredBox);
    m_comparisonTable->setObjectName(QStringLiteral("motionComparisonTable"));
    m_comparisonTable->setHorizontalHeaderLabels({tr("RMS error"), tr("NRMSE"), tr("Largest deviation")});
    m_comparisonTable->setVerticalHeaderLabels({tr("V [m/s]"), tr("W [rad/s]")});
    m_comparisonTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_comparisonTable->horizontalHeader()->setStretchLastSection(true);
    m_comparisonTable->setWordWrap(false);
    m_comparisonTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_comparisonTable->setToolTip(tr("Over the span both cover, with the simulation interpolated at the measured "
                                     "times. NRMSE = 100 ‖measured − simulated‖ / ‖measured − its mean‖; it is "
                                     "not given for the motion that should stay at 0."));
    fitTableHeight(m_comparisonTable);
    m_comparisonTable->hide();
    auto *mv = new QVBoxLayout(measuredBox);
    mv->addWidget(m_comparisonCaption);
    mv->addWidget(m_comparisonTable);
    mv->addStretch(1);

    m_stopping = new QLabel(this);
    m_stopping->setObjectName(QStringLiteral("motionStoppingDistance"));
    m_stopping->setWordWrap(true);
    m_stopping->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_stopping->setToolTip(tr("From the cruise speed forward and the reverse speed backward, “stop” at the chair's "
                              "ramp on the V reference, both speed loops and motors simulated: the path from the "
                              "command to standstill (both wheels below 1 mm/s)."));

    auto *bottom = new QHBoxLayout;
    // The comparison as wide as its columns ("0.0101 m/s at 3.08 s"), the metrics take the rest.
    m_comparisonTable->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    bottom->addWidget(m_metrics, 1);
    bottom->addWidget(measuredBox, 0);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(actions);
    layout->addWidget(caption);
    layout->addWidget(m_error);
    layout->addLayout(plots, 1);
    layout->addLayout(bottom);
    layout->addWidget(m_stopping);

    m_debounce.setSingleShot(true);
    m_debounce.setInterval(DebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &MotionView::recomputeNow);
    const auto schedule = [this] { m_debounce.start(); };
    connect(m_document, &ChairDocument::setupChanged, this, schedule);
    connect(m_document, &ChairDocument::loopChanged, this, schedule);
    connect(m_duration, &QDoubleSpinBox::valueChanged, this, schedule);
    connect(m_duration, &CheckedSpinBox::entryEdited, this, &MotionView::showErrors);
    connect(m_linearCommand, &QComboBox::currentIndexChanged, this, &MotionView::recomputeNow);
    connect(m_turnCommand, &QComboBox::currentIndexChanged, this, &MotionView::recomputeNow);

    recomputeNow();
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

void MotionView::recomputeNow()
{
    m_debounce.stop();
    const ChairSetup &setup = m_document->setup();
    ChairStudySpec spec;
    spec.setup = setup;
    spec.loops = false;
    spec.motionDurationS = m_duration->value();
    spec.motionRecordEveryS = spec.motionDurationS / 4000.0;
    spec.motionCommands = {DriveCommand(m_linearCommand->currentData().toInt()),
                           DriveCommand(m_turnCommand->currentData().toInt())};
    applyProfile(spec, activeProfileOf(setup)); // the active profile's ramps, tremor damping and braking limit
    const ChairStudyResult study = runChairStudy(spec);
    if (study.ok()) {
        m_linear = study.motions.at(0);
        m_angular = study.motions.at(1);
        m_braking = study.braking;
    } else {
        m_linear = m_angular = MotionStepResult{};
        m_linear.error = m_angular.error = study.error;
        m_braking.reset();
    }
    showStopping();
    rederiveRecording();
    m_simulationErrors.clear();
    if (!m_linear.error.isEmpty())
        m_simulationErrors << m_linear.error;
    if (!m_angular.error.isEmpty() && m_angular.error != m_linear.error)
        m_simulationErrors << m_angular.error;
    m_export->setEnabled(m_simulationErrors.isEmpty());
    showErrors();
    redraw();
    showMetrics();
    showComparison();
    emit recomputed();
}

void MotionView::showStopping()
{
    if (!m_braking) {
        m_stopping->clear();
        return;
    }
    const BrakingCheckResult &b = *m_braking;
    if (!b.ok()) {
        m_stopping->setText(b.error);
        return;
    }
    m_stopping->setText(tr("<b>Stopping distance</b> after “stop” at %1: %2 in %3 from %4 forward, %5 in %6 from %7 in "
                           "reverse.")
                            .arg(numberText(activeProfileOf(m_document->setup()).decelerationMS2, tr("m/s²"), 3),
                                 numberText(b.forward.stoppingDistanceM, tr("m"), 3), numberText(b.forward.stoppingTimeS, tr("s"), 3),
                                 numberText(std::abs(b.forward.speedAtCommandMS), tr("m/s"), 3),
                                 numberText(b.reverse.stoppingDistanceM, tr("m"), 3), numberText(b.reverse.stoppingTimeS, tr("s"), 3),
                                 numberText(std::abs(b.reverse.speedAtCommandMS), tr("m/s"), 3)));
}

void MotionView::showErrors()
{
    QStringList lines = m_simulationErrors;
    if (const auto e = m_duration->problem())
        lines << tr("%1 Not used: the responses are simulated for the last valid duration.").arg(*e);
    m_error->setText(lines.join(QLatin1Char('\n')));
    m_error->setVisible(!lines.isEmpty());
}

void MotionView::rederiveRecording()
{
    m_comparison.reset();
    m_recordingError.clear();
    if (!m_measuredTable)
        return;
    MotionRecordingResult r = io::motionRecordingFromTable(*m_measuredTable, m_document->setup().chair.geometry);
    if (!r.recording) {
        m_recording.reset();
        m_recordingError = r.error;
        return;
    }
    m_recording = std::move(r.recording);
    m_comparison = compareMotion(*m_recording, m_recording->angular() ? m_angular : m_linear);
}

void MotionView::redraw()
{
    const QString measuredLabel = tr("Measured: %1").arg(m_measuredName);
    const MotionRecording *rec = m_recording ? &*m_recording : nullptr;
    const auto fill = [&](ResponsePlot *plot, const MotionStepResult &r, bool angular) {
        plot->clear();
        plot->setAxisLabels(tr("Time [s]"), angular ? tr("Angular speed W [rad/s] (> 0: right)") : tr("Linear speed V [m/s]"));
        if (r.error.isEmpty() && !r.t.empty()) {
            const double target = angular ? r.targetWRadS : r.targetVMS;
            const std::vector<double> &ref = angular ? r.wReferenceRadS : r.vReferenceMS;
            const std::vector<double> &y = angular ? r.wRadS : r.vMS;
            plot->addLevel(angular ? tr("Target W = %1 rad/s").arg(numberText(target))
                                   : tr("Target V = %1 m/s").arg(numberText(target)),
                           target, r.t.front(), r.t.back(), TargetColor, ResponsePlot::Style::Dotted);
            plot->addSeries(angular ? tr("W reference (ramped)") : tr("V reference (ramped)"), r.t, ref, ReferenceColor,
                            ResponsePlot::Style::Dashed, 1.4);
            if (rec && rec->angular() == angular)
                plot->addSeries(measuredLabel, rec->t, angular ? rec->wRadS : rec->vMS, MeasuredColor,
                                ResponsePlot::Style::Points);
            plot->addSeries(angular ? tr("W(t) simulated") : tr("V(t) simulated"), r.t, y, SimColor,
                            ResponsePlot::Style::Line, 2.2);
            std::vector<PlotMarker> markers;
            if (r.metrics.settled)
                markers.push_back({tr("Settled %1 s").arg(numberText(r.metrics.settlingTimeS, QString(), 3)),
                                   r.metrics.settlingTimeS, valueAt(r.t, y, r.metrics.settlingTimeS)});
            if (std::isfinite(r.metrics.overshootPct) && r.metrics.overshootPct > 0.1)
                markers.push_back({tr("Peak (%1 % overshoot)").arg(numberText(r.metrics.overshootPct, QString(), 3)),
                                   r.metrics.peakTimeS, r.metrics.peak});
            plot->setMarkers(markers);
        } else if (rec && rec->angular() == angular) {
            plot->addSeries(measuredLabel, rec->t, angular ? rec->wRadS : rec->vMS, MeasuredColor,
                            ResponsePlot::Style::Points);
        }
        plot->finish();
    };
    fill(m_linearPlot, m_linear, false);
    fill(m_angularPlot, m_angular, true);

    const auto fillWheels = [&](ResponsePlot *plot, const MotionStepResult &r, bool angular) {
        plot->clear();
        plot->setAxisLabels(tr("Time [s]"), tr("Wheel speed [rad/s]"));
        if (rec && rec->hasWheels() && rec->angular() == angular) {
            plot->addSeries(tr("Left, measured"), rec->t, rec->leftWheelRadS, LeftColor.lighter(140),
                            ResponsePlot::Style::Points);
            plot->addSeries(tr("Right, measured"), rec->t, rec->rightWheelRadS, RightColor.lighter(130),
                            ResponsePlot::Style::Points);
        }
        if (r.error.isEmpty()) {
            plot->addSeries(tr("Left wheel"), r.t, r.leftWheelRadS, LeftColor, ResponsePlot::Style::Line, 1.8);
            plot->addSeries(tr("Right wheel"), r.t, r.rightWheelRadS, RightColor, ResponsePlot::Style::Dashed, 1.8);
        }
        plot->finish();
    };
    fillWheels(m_linearWheelPlot, m_linear, false);
    fillWheels(m_angularWheelPlot, m_angular, true);
}

void MotionView::showMetrics()
{
    // The command on a line of its own: "Movimento angular: direita" is wider than a column at 1280 px.
    m_metrics->setHorizontalHeaderLabels(
        {tr("Linear motion") + QLatin1Char('\n') + driveCommandName(DriveCommand(m_linearCommand->currentData().toInt())),
         tr("Angular motion") + QLatin1Char('\n') + driveCommandName(DriveCommand(m_turnCommand->currentData().toInt()))});
    fitTableHeight(m_metrics);
    for (int col = 0; col < 2; ++col) {
        const MotionStepResult &r = col == 0 ? m_linear : m_angular;
        const QString unit = col == 0 ? tr("m/s") : tr("rad/s");
        const QString crossUnit = col == 0 ? tr("rad/s") : tr("m/s");
        QStringList rows;
        if (!r.error.isEmpty()) {
            rows = QStringList(7, QStringLiteral("—"));
        } else {
            const control::StepMetrics &m = r.metrics;
            rows << tr("target %1").arg(numberText(col == 0 ? r.targetVMS : r.targetWRadS, unit))
                 << numberText(m.riseTimeS, tr("s"), 3)
                 << (m.settled ? numberText(m.settlingTimeS, tr("s"), 3) : tr("not settled within %1 s").arg(numberText(r.t.back())))
                 << numberText(m.overshootPct, tr("%"), 3)
                 << speedErrorText(m.steadyStateError, unit)
                 // the row says "peak": "máx. |W| 0,00107 rad/s" was cut at 1280 px in Portuguese
                 << (col == 0 ? tr("|W| %1").arg(numberText(r.crossMotionPeak, crossUnit, 3))
                              : tr("|V| %1").arg(numberText(r.crossMotionPeak, crossUnit, 3)))
                 << tr("%1, %2").arg(numberText(r.leftSaturatedS, tr("s"), 3), numberText(r.rightSaturatedS, tr("s"), 3));
        }
        for (int row = 0; row < rows.size(); ++row)
            m_metrics->setItem(row, col, cell(rows[row]));
    }
    // The stretched columns never narrower than their longest value ("|W| 0.00107 rad/s"): the comparison
    // beside the table, once a recording is imported, takes the rest of the row.
    const int margin = m_metrics->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, m_metrics) + 1;
    int columns = 0;
    for (int col = 0; col < m_metrics->columnCount(); ++col) {
        int widest = 0;
        const QHeaderView *header = m_metrics->horizontalHeader();
        const QString title = m_metrics->model()->headerData(col, Qt::Horizontal).toString();
        for (const QString &line : title.split(QLatin1Char('\n')))
            widest = std::max(widest, header->fontMetrics().horizontalAdvance(line)
                                          + 2 * header->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, header));
        for (int row = 0; row < m_metrics->rowCount(); ++row)
            if (const QTableWidgetItem *item = m_metrics->item(row, col))
                widest = std::max(widest, m_metrics->fontMetrics().horizontalAdvance(item->text()) + 2 * margin + 2);
        columns += widest;
    }
    m_metrics->setMinimumWidth(columns + m_metrics->verticalHeader()->sizeHint().width() + 2 * m_metrics->frameWidth());
}

void MotionView::showComparison()
{
    m_clearMeasured->setEnabled(m_measuredTable.has_value());
    if (!m_measuredTable) {
        m_comparisonCaption->setText(tr("No recording imported. Use “Import measured…” (e.g. "
                                        "resources/examples/chair_forward_measured.csv)."));
        m_comparisonTable->hide();
        return;
    }
    if (!m_recording) {
        m_comparisonCaption->setText(tr("%1 cannot be used with this chair: %2").arg(m_measuredName, m_recordingError));
        m_comparisonTable->hide();
        return;
    }
    const MotionRecording &rec = *m_recording;
    const bool angular = rec.angular();
    const QComboBox *combo = angular ? m_turnCommand : m_linearCommand;
    const DriveCommand shown = DriveCommand(combo->currentData().toInt());
    const QString motion = angular ? tr("angular") : tr("linear");
    QString text = tr("<b>%1</b>: %2 samples, %3 .. %4 s, the answer to “%5”; drawn on the %6 motion plot.")
                       .arg(m_measuredName.toHtmlEscaped())
                       .arg(rec.t.size())
                       .arg(numberText(rec.t.front()), numberText(rec.t.back()))
                       .arg(combo->itemText(combo->findData(int(rec.command))), motion);
    if (rec.vFromWheels || rec.wFromWheels)
        text += QLatin1Char(' ') + tr("V and W from the wheel speeds (forward kinematics with this chair's R and D).");
    if (shown != rec.command)
        text += QStringLiteral("<br><span style=\"color:#c02020\">%1</span>")
                    .arg(tr("The plot shows another command than the recording: choose “%1” to compare like with like.")
                             .arg(combo->itemText(combo->findData(int(rec.command)))));
    if (m_comparison && !m_comparison->error.isEmpty()) {
        text += QStringLiteral("<br><span style=\"color:#c02020\">%1</span>").arg(m_comparison->error.toHtmlEscaped());
        m_comparisonCaption->setText(text);
        m_comparisonTable->hide();
        return;
    }
    if (m_comparison)
        text += QStringLiteral("<br>") + tr("Compared over %1 .. %2 s.").arg(numberText(m_comparison->fromS), numberText(m_comparison->toS));
    m_comparisonCaption->setText(text);
    if (!m_comparison) {
        m_comparisonTable->hide();
        return;
    }
    const auto fillRow = [&](int row, const SignalComparison &c, const QString &unit, bool driven) {
        if (!c.available) {
            m_comparisonTable->setItem(row, 0, cell(tr("not in the recording")));
            m_comparisonTable->setItem(row, 1, cell(QStringLiteral("—")));
            m_comparisonTable->setItem(row, 2, cell(QStringLiteral("—")));
            return;
        }
        m_comparisonTable->setItem(row, 0, cell(numberText(c.rmsError, unit, 3)));
        m_comparisonTable->setItem(row, 1, cell(driven ? numberText(c.nrmsePercent, tr("%"), 3) : tr("— (should stay at 0)")));
        m_comparisonTable->setItem(row, 2, cell(tr("%1 at %2 s").arg(numberText(c.maxDeviation, unit, 3),
                                                                     numberText(c.maxDeviationTimeS, QString(), 3))));
    };
    fillRow(0, m_comparison->v, tr("m/s"), !angular);
    fillRow(1, m_comparison->w, tr("rad/s"), angular);
    m_comparisonTable->show();
}

std::optional<QString> MotionView::importMeasured(const QString &path)
{
    const QString name = QFileInfo(path).fileName();
    const io::CsvReadResult csv = io::readCsvFile(path, 2);
    if (!csv.table)
        return tr("%1 cannot be read: %2").arg(name, csv.error);
    const MotionRecordingResult r = io::motionRecordingFromTable(*csv.table, m_document->setup().chair.geometry);
    if (!r.recording)
        return tr("%1 is not a usable motion recording: %2").arg(name, r.error);
    m_measuredTable = *csv.table;
    m_measuredName = name;
    const MotionRecording &rec = *r.recording;
    QComboBox *combo = rec.angular() ? m_turnCommand : m_linearCommand;
    const QSignalBlocker blockCombo(combo);
    const QSignalBlocker blockDuration(m_duration);
    combo->setCurrentIndex(combo->findData(int(rec.command)));
    if (rec.t.back() > m_duration->value() && rec.t.back() <= MaxDurationS)
        m_duration->setValue(std::ceil(rec.t.back() * 2.0) / 2.0);
    recomputeNow();
    if (m_comparison && m_comparison->error.isEmpty()) {
        const SignalComparison &main = rec.angular() ? m_comparison->w : m_comparison->v;
        emit statusMessage(tr("Imported %1 samples from %2: NRMSE %3 % against the simulated “%4”.")
                               .arg(rec.t.size())
                               .arg(name, numberText(main.nrmsePercent, QString(), 3), combo->currentText()));
    } else {
        emit statusMessage(tr("Imported %1 samples from %2.").arg(rec.t.size()).arg(name));
    }
    return std::nullopt;
}

void MotionView::clearMeasured()
{
    m_measuredTable.reset();
    m_recording.reset();
    m_comparison.reset();
    m_measuredName.clear();
    redraw();
    showComparison();
}

std::optional<QString> MotionView::exportCsv(const QString &path)
{
    if (const auto e = m_duration->problem())
        return tr("Nothing was exported: %1").arg(*e);
    if (m_debounce.isActive())
        recomputeNow();
    return io::writeMotionResponsesCsv(path, m_linear, m_angular);
}

void MotionView::importInteractive()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import a measured motion"), QString(),
        tr("Motion recordings: t and v, w or wl, wr (*.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto e = importMeasured(path))
        QMessageBox::warning(this, tr("Cannot import the recording"), *e);
}

void MotionView::exportInteractive()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the simulated motion"),
                                                      QStringLiteral("motion_responses.csv"), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (auto e = exportCsv(path))
        QMessageBox::warning(this, tr("Cannot export"), *e);
    else
        emit statusMessage(tr("Simulated motion responses saved to %1.").arg(QFileInfo(path).fileName()));
}

} // namespace rehab::widgets
