// SPDX-License-Identifier: GPL-3.0-or-later
// The "Speed loops" view: per motor the controller and gains, the stability region with a draggable marker, the step.
#include "widgets/wheelchair/speed_loop_view.h"

#include "widgets/live_run.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/plot/region_plot.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#endif

namespace rehab::widgets {

using control::ControllerKind;
using wheelchair::MotorSide;

namespace {
constexpr int RegionRowCount = 200;  ///< Ki rows of the (Kp, Ki) region
constexpr double StepDurationS = 1.0;
constexpr double KiRowsFactor = 4.0; ///< the rows span 0 .. this many times the current Ki
constexpr int FrequencyMinHeightPx = 460; ///< the margins, the Bode pair and the Nyquist plot, readable
constexpr int EnvelopeWorkerNice = 10;
const QColor EnvelopeColor(0x1f, 0x5f, 0xa8);  ///< as the Robustness view's
const QColor StaleColor(0x9a, 0x9a, 0x9a);     ///< an envelope of older inputs, until the new one replaces it

/// The step the view shows for a motor of this setup: the cruise speed at the shaft from rest, 1 s.
wheelchair::MotorStepSpec stepSpecOf(const wheelchair::ChairSetup &setup)
{
    wheelchair::MotorStepSpec spec;
    spec.stepRadS = wheelchair::cruiseShaftSpeedRadS(setup);
    spec.durationS = StepDurationS;
    spec.pwmLimitV = setup.chair.pwmLimitV;
    return spec;
}

QString sideKey(MotorSide side)
{
    return side == MotorSide::Left ? QStringLiteral("left") : QStringLiteral("right");
}

QString gain(double v)
{
    return QLocale().toString(v, 'g', 4);
}

QString milliseconds(double seconds)
{
    return QLocale().toString(seconds * 1000.0, 'g', 4);
}

/// The header text wrapped into lines of about sixteen characters (or its longest word): the five columns span the
/// whole pane, so two lines fit them side by side in either language.
QString wrapHeader(const QString &text)
{
    const QStringList words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    qsizetype limit = 16;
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

CheckedSpinBox *spin(QWidget *parent, double lo, double hi, int decimals, double step, const QString &suffix = QString())
{
    return makeSpinBox(parent, "", lo, hi, decimals, step, suffix); // named with its side below
}

/// True when the box already shows `value` at its precision (then it is left alone: setting it again would rewrite
/// the text under the user's cursor, or drop a wrong entry the user is correcting).
bool loopShows(const CheckedSpinBox *box, double value)
{
    return std::abs(box->value() - value) <= 0.5 * std::pow(10.0, -box->decimals());
}
} // namespace

SpeedLoopView::SpeedLoopView(ChairDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("speedLoopView"));
    // Both motors fit at 1600 x 1000; a smaller window scrolls.
    auto *content = new QWidget(this);
    auto *panes = new QVBoxLayout(content);
    panes->setContentsMargins(4, 4, 4, 4);
    panes->addWidget(buildPane(MotorSide::Left, content), 1);
    panes->addWidget(buildPane(MotorSide::Right, content), 1);
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll);

    connect(m_document, &ChairDocument::loopChanged, this, [this](MotorSide side) { refresh(side, true); });
    connect(m_document, &ChairDocument::setupChanged, this, &SpeedLoopView::refreshAll);
    refreshAll();
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

SpeedLoopView::~SpeedLoopView() = default;

int SpeedLoopView::regionComputations(MotorSide side) const
{
    return pane(side).regionComputations;
}

const wheelchair::MotorStepResult &SpeedLoopView::lastStep(MotorSide side) const
{
    return pane(side).step;
}

const wheelchair::SpeedLoopMarginsResult &SpeedLoopView::lastMargins(MotorSide side) const
{
    return pane(side).margins;
}

const std::optional<wheelchair::MotorFamilyResult> &SpeedLoopView::lastEnvelope(MotorSide side) const
{
    return pane(side).envelope;
}

const wheelchair::MotorFamilySpec &SpeedLoopView::lastEnvelopeSpec(MotorSide side) const
{
    return pane(side).envelopeSpec;
}

bool SpeedLoopView::envelopeStale(MotorSide side) const
{
    return pane(side).envelopeStale;
}

bool SpeedLoopView::envelopeIsPreview(MotorSide side) const
{
    return pane(side).envelopePreview;
}

int SpeedLoopView::envelopeRuns(MotorSide side) const
{
    return pane(side).envelopeRuns;
}

QWidget *SpeedLoopView::buildPane(MotorSide side, QWidget *parent)
{
    Pane &p = pane(side);
    const QString key = sideKey(side);
    p.box = new QGroupBox(parent);
    p.box->setObjectName(key + QStringLiteral("LoopBox"));

    auto *controls = new QWidget(p.box);
    auto *form = new QFormLayout(controls);
    form->setContentsMargins(0, 0, 0, 0);
    p.kind = new QComboBox(controls);
    p.kind->addItem(tr("P"), static_cast<int>(ControllerKind::P));
    p.kind->addItem(tr("PI"), static_cast<int>(ControllerKind::PI));
    p.kind->addItem(tr("PID"), static_cast<int>(ControllerKind::PID));
    p.kind->setToolTip(tr("The controller the DSP runs for this motor's speed loop."));
    p.kp = spin(controls, -1000.0, 1000.0, 4, 0.005);
    p.kp->setToolTip(tr("Proportional gain: volts per rad/s of speed error."));
    p.ki = spin(controls, -10000.0, 10000.0, 4, 0.05);
    p.ki->setToolTip(tr("Integral gain: volts per rad of accumulated speed error."));
    p.kd = spin(controls, -10.0, 10.0, 5, 0.0005);
    p.kd->setToolTip(tr("Derivative gain (on the measured speed): volts per rad/s²."));
    p.tsMs = spin(controls, 0.1, 100.0, 2, 1.0, tr(" ms"));
    p.tsMs->setToolTip(tr("The speed loop's sampling period on the DSP (the paper uses 1 ms)."));
    form->addRow(tr("Controller"), p.kind);
    form->addRow(tr("Kp"), p.kp);
    form->addRow(tr("Ki"), p.ki);
    form->addRow(tr("Kd"), p.kd);
    form->addRow(tr("Sampling period Ts"), p.tsMs);
    // up to 10 periods of the longest Ts (100 ms); the loop checks it against its own Ts (computationDelayProblem)
    p.delayUs = spin(controls, 0.0, 1.0e6, 1, 10.0, tr(" µs"));
    p.delayUs->setToolTip(tr("The DSP's computation time: the voltage computed from a sample reaches the motor this "
                             "long after it (0 to 10 sampling periods). The step and the margins use it."));
    form->addRow(tr("Computation delay"), p.delayUs);

    // the envelope of a family of motors around this one, under the same loop
    p.gainSpread = spin(controls, 0.0, 99.0, 1, 1.0, tr(" %"));
    p.gainSpread->setValue(10.0);
    p.gainSpread->setToolTip(tr("How far the motor gain K (rad/s per volt) of the motors in the family may lie from "
                                "this motor's: another motor of the same type, a worn one, a different load."));
    p.timeSpread = spin(controls, 0.0, 99.0, 1, 1.0, tr(" %"));
    p.timeSpread->setValue(10.0);
    p.timeSpread->setToolTip(tr("How far the time constant T of the motors in the family may lie from this motor's "
                                "(more inertia: a heavier user, a longer T)."));
    p.familySize = spin(controls, 1.0, 20000.0, 0, 100.0);
    p.familySize->setValue(1000.0);
    p.familySize->setToolTip(tr("How many motors the envelope is drawn from: this one and motors drawn at random "
                                "(seed 1) within the spreads above, each under the same digital loop."));
    form->addRow(tr("Motor gain K ±"), p.gainSpread);
    form->addRow(tr("Time constant T ±"), p.timeSpread);
    form->addRow(tr("Motors in the family"), p.familySize);

    p.settlingS = spin(controls, 0.02, 5.0, 3, 0.05, tr(" s"));
    p.settlingS->setValue(0.25);
    p.settlingS->setToolTip(tr("The settling time (2 %) the design aims for."));
    p.damping = spin(controls, 0.3, 2.0, 2, 0.05);
    p.damping->setValue(1.0);
    p.damping->setToolTip(tr("The damping ratio of the designed closed loop (1: no overshoot; 0.7: a little)."));
    p.design = new QPushButton(tr("Design gains"), controls);
    p.design->setToolTip(tr("Place the closed-loop poles of the PI/PID loop on this motor's model for the settling "
                            "time and damping above (Kd is kept)."));
    p.designNote = new QLabel(controls);
    p.designNote->setWordWrap(true);
    form->addRow(tr("Settling time"), p.settlingS);
    form->addRow(tr("Damping"), p.damping);
    form->addRow(p.design);
    form->addRow(p.designNote);
    p.problem = new QLabel(controls);
    p.problem->setWordWrap(true);
    p.problem->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    p.problem->setVisible(false);
    form->addRow(p.problem);
    p.intervals = new QLabel(controls);
    p.intervals->setWordWrap(true);
    p.intervals->setTextFormat(Qt::RichText);
    p.intervals->setToolTip(tr("The exact stable Kp intervals at the other gains (Routh for the continuous loop, the "
                               "bilinear map and Routh for the digital loop)."));
    form->addRow(p.intervals);
    controls->setFixedWidth(std::max(270, controls->minimumSizeHint().width())); // the Portuguese labels are longer

    p.region = new RegionPlot(p.box);

    p.stepStack = new QStackedWidget(p.box);
    auto *stepPage = new QWidget(p.stepStack);
    auto *stepLayout = new QVBoxLayout(stepPage);
    stepLayout->setContentsMargins(0, 0, 0, 0);
    stepLayout->setSpacing(2);
    p.speedPlot = new ResponsePlot(stepPage);
    p.speedPlot->setAxisLabels(QString(), tr("Shaft speed (rad/s)")); // the time axis is labelled below
    p.speedPlot->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    p.voltagePlot = new ResponsePlot(stepPage);
    p.voltagePlot->setAxisLabels(tr("Time (s)"), tr("Voltage (V)"));
    p.voltagePlot->setLegendCorner(Qt::AlignRight | Qt::AlignTop);
    p.metrics = new QTableWidget(1, 5, p.box);
    p.metrics->setHorizontalHeaderLabels({wrapHeader(tr("Rise (10-90 %)")), wrapHeader(tr("Settling (2 %)")),
                                          wrapHeader(tr("Overshoot")), wrapHeader(tr("Steady-state error")),
                                          wrapHeader(tr("At PWM limit"))});
    p.metrics->horizontalHeaderItem(0)->setToolTip(
        tr("From the first crossing of 10 % to the first crossing of 90 % of the final speed."));
    p.metrics->horizontalHeaderItem(1)->setToolTip(
        tr("From the step until the speed stays within 2 % of its final value."));
    p.metrics->horizontalHeaderItem(2)->setToolTip(tr("How far the peak goes past the final speed, in % of the step."));
    p.metrics->horizontalHeaderItem(3)->setToolTip(tr("The reference minus the speed at the end of the record."));
    p.metrics->horizontalHeaderItem(4)->setToolTip(tr("How long the controller asked for more than the PWM limit."));
    p.metrics->verticalHeader()->setVisible(false);
    p.metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    p.metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    p.metrics->setSelectionMode(QAbstractItemView::NoSelection);
    p.metrics->setFocusPolicy(Qt::NoFocus);
    p.metrics->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    p.metrics->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    for (int c = 0; c < 5; ++c) {
        auto *item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignCenter);
        p.metrics->setItem(0, c, item);
    }
    p.metrics->resizeRowsToContents();
    p.metrics->setFixedHeight(p.metrics->horizontalHeader()->sizeHint().height() + p.metrics->rowHeight(0) + 4);
    p.envelopeLabel = new QLabel(stepPage);
    p.envelopeLabel->setWordWrap(true);
    p.envelopeLabel->setTextFormat(Qt::RichText);
    // three lines kept for it: the stacked page does not pass a wrapped label's height for its width on
    p.envelopeLabel->setMinimumHeight(3 * p.envelopeLabel->fontMetrics().lineSpacing() + 4);
    p.envelopeLabel->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    stepLayout->addWidget(p.speedPlot, 1);
    stepLayout->addWidget(p.voltagePlot, 1);
    stepLayout->addWidget(p.envelopeLabel);
    p.warning = new QLabel(p.stepStack);
    p.warning->setWordWrap(true);
    p.warning->setAlignment(Qt::AlignCenter);
    p.warning->setTextFormat(Qt::RichText);
    p.warning->setMargin(24);
    p.warning->setStyleSheet(QStringLiteral("QLabel { background: #fdecea; border: 1px solid #cd1e1e; }"));
    p.stepStack->addWidget(stepPage);
    p.stepStack->addWidget(p.warning);

    // Under the region and the step, the whole width of the pane: Bode and Nyquist with the margins, redrawn with
    // the marker during a drag.
    p.frequency = new FrequencyView(p.box);
    p.frequency->setMinimumHeight(FrequencyMinHeightPx);

    // The metrics under the whole pane, not under the step only: five headers need more than a third of the width.
    auto *column = new QVBoxLayout(p.box);
    auto *row = new QHBoxLayout;
    row->addWidget(controls);
    row->addWidget(p.region, 1);
    row->addWidget(p.stepStack, 1);
    column->addLayout(row, 1);
    column->addWidget(p.metrics);
    column->addWidget(p.frequency, 1);
    connect(p.stepStack, &QStackedWidget::currentChanged, p.metrics, [stack = p.stepStack, table = p.metrics] {
        table->setVisible(stack->currentIndex() == 0); // no metrics of a step that is not shown
    });

    p.kind->setObjectName(key + QStringLiteral("KindCombo"));
    p.kp->setObjectName(key + QStringLiteral("KpSpin"));
    p.ki->setObjectName(key + QStringLiteral("KiSpin"));
    p.kd->setObjectName(key + QStringLiteral("KdSpin"));
    p.tsMs->setObjectName(key + QStringLiteral("TsSpin"));
    p.delayUs->setObjectName(key + QStringLiteral("DelaySpin"));
    p.frequency->setObjectName(key + QStringLiteral("FrequencyView"));
    p.settlingS->setObjectName(key + QStringLiteral("SettlingSpin"));
    p.damping->setObjectName(key + QStringLiteral("DampingSpin"));
    p.design->setObjectName(key + QStringLiteral("DesignButton"));
    p.designNote->setObjectName(key + QStringLiteral("DesignNote"));
    p.intervals->setObjectName(key + QStringLiteral("IntervalsLabel"));
    p.region->setObjectName(key + QStringLiteral("RegionPlot"));
    p.stepStack->setObjectName(key + QStringLiteral("StepStack"));
    p.speedPlot->setObjectName(key + QStringLiteral("SpeedPlot"));
    p.voltagePlot->setObjectName(key + QStringLiteral("VoltagePlot"));
    p.metrics->setObjectName(key + QStringLiteral("MetricsTable"));
    p.warning->setObjectName(key + QStringLiteral("UnstableWarning"));
    p.problem->setObjectName(key + QStringLiteral("ProblemLabel"));
    p.gainSpread->setObjectName(key + QStringLiteral("GainSpreadSpin"));
    p.timeSpread->setObjectName(key + QStringLiteral("TimeSpreadSpin"));
    p.familySize->setObjectName(key + QStringLiteral("FamilySizeSpin"));
    p.envelopeLabel->setObjectName(key + QStringLiteral("EnvelopeLabel"));
    // the messages name the motor: both panes have a "Kp"
    const std::pair<CheckedSpinBox *, QString> names[] = {
        {p.kp, tr("Kp")}, {p.ki, tr("Ki")}, {p.kd, tr("Kd")}, {p.tsMs, tr("Sampling period Ts")},
        {p.delayUs, tr("Computation delay")}, {p.settlingS, tr("Settling time")}, {p.damping, tr("Damping")},
        {p.gainSpread, tr("Motor gain K ±")}, {p.timeSpread, tr("Time constant T ±")},
        {p.familySize, tr("Motors in the family")}};
    for (const auto &[box, name] : names) {
        box->setAccessibleName(side == MotorSide::Left ? tr("%1 of the left motor").arg(name)
                                                       : tr("%1 of the right motor").arg(name));
        connect(box, &CheckedSpinBox::entryEdited, this, &SpeedLoopView::updateWrongEntries);
    }

    connect(p.kind, &QComboBox::currentIndexChanged, this, [this, side] { editedInPane(side); });
    for (CheckedSpinBox *s : {p.kp, p.ki, p.kd, p.tsMs, p.delayUs})
        connect(s, &QDoubleSpinBox::valueChanged, this, [this, side] { editedInPane(side); });
    connect(p.region, &RegionPlot::gainsDragged, this, [this, side](double kp, double ki) { dragged(side, kp, ki, false); });
    connect(p.region, &RegionPlot::gainsDragFinished, this,
            [this, side](double kp, double ki) { dragged(side, kp, ki, true); });
    connect(p.design, &QPushButton::clicked, this, [this, side] { designLoop(side); });
    p.live = new LiveRun(EnvelopeDebounceMs, this);
    connect(p.live, &LiveRun::due, this, [this, side] { runEnvelope(side); });
    for (CheckedSpinBox *s : {p.gainSpread, p.timeSpread, p.familySize})
        connect(s, &QDoubleSpinBox::valueChanged, this, [this, side] {
            if (pane(side).stepStack->currentIndex() == 0) { // no envelope of a step that is not shown
                pane(side).envelopeStale = pane(side).envelope.has_value();
                drawStep(side);
                scheduleEnvelope(side);
            }
        });
    return p.box;
}

void SpeedLoopView::editedInPane(MotorSide side)
{
    const Pane &p = pane(side);
    wheelchair::MotorLoopSetup loop = m_document->setup().loop(side);
    loop.controller = static_cast<ControllerKind>(p.kind->currentData().toInt());
    // A field that shows the document's value (rounded to its decimals) or holds a wrong entry keeps the document's
    // exact value: editing one gain must not round the others, and a wrong entry is not used.
    const auto edited = [](const CheckedSpinBox *box, double documentValue) {
        return !box->isAcceptable() || loopShows(box, documentValue) ? documentValue : box->value();
    };
    loop.gains = {edited(p.kp, loop.gains.kp), edited(p.ki, loop.gains.ki), edited(p.kd, loop.gains.kd)};
    loop.samplingTimeS = edited(p.tsMs, loop.samplingTimeS * 1000.0) / 1000.0;
    loop.computationDelayS = edited(p.delayUs, loop.computationDelayS * 1e6) / 1e6;
    const wheelchair::MotorLoopSetup &now = m_document->setup().loop(side);
    if (loop.controller == now.controller && loop.gains.kp == now.gains.kp && loop.gains.ki == now.gains.ki &&
        loop.gains.kd == now.gains.kd && loop.samplingTimeS == now.samplingTimeS &&
        loop.computationDelayS == now.computationDelayS)
        return; // Enter or a wrong entry: nothing changed, the chair is not modified
    m_document->setLoop(side, loop);
}

void SpeedLoopView::dragged(MotorSide side, double kp, double ki, bool finished)
{
    Pane &p = pane(side);
    {
        const QSignalBlocker blockKp(p.kp);
        const QSignalBlocker blockKi(p.ki);
        p.kp->setValue(kp);
        if (p.region->mode() == RegionPlot::Mode::KpKi)
            p.ki->setValue(ki);
    }
    m_dragging = !finished;
    editedInPane(side);
}

QStringList SpeedLoopView::problemsOf(MotorSide side, bool withDesign) const
{
    const Pane &p = pane(side);
    QStringList out;
    std::vector<const CheckedSpinBox *> boxes{p.kp, p.ki, p.kd, p.tsMs};
    if (withDesign) // the fields the DSP is not sent: flagged in the pane, not blocking a push
        boxes.insert(boxes.end(), {p.delayUs, p.settlingS, p.damping, p.gainSpread, p.timeSpread, p.familySize});
    for (const CheckedSpinBox *box : boxes)
        if (box->isEnabled())
            if (const auto e = box->problem())
                out << *e;
    return out;
}

void SpeedLoopView::updateWrongEntries()
{
    QStringList loops;
    for (MotorSide side : {MotorSide::Left, MotorSide::Right}) {
        Pane &p = pane(side);
        QStringList lines;
        for (const QString &e : problemsOf(side, true))
            lines << tr("%1 Not used: the loop keeps the last valid value.").arg(e);
        p.problem->setText(lines.join(QLatin1Char('\n')));
        p.problem->setVisible(!lines.isEmpty());
        loops << problemsOf(side, false); // what the chair would run; the design fields are not pushed
    }
    m_document->setWrongEntries(this, loops);
}

void SpeedLoopView::designLoop(MotorSide side)
{
    Pane &p = pane(side);
    if (const QStringList wrong = problemsOf(side, true); !wrong.isEmpty()) {
        p.designNote->setText(QStringLiteral("<span style=\"color:#b00020\">%1</span>")
                                  .arg(tr("Not designed: %1").arg(wrong.join(QLatin1Char(' '))).toHtmlEscaped()));
        return;
    }
    const wheelchair::MotorModel &motor = m_document->setup().motor(side);
    wheelchair::MotorLoopSetup loop = m_document->setup().loop(side);
    control::FirstOrderDesignSpec spec;
    spec.controller = loop.controller;
    spec.settlingTimeS = p.settlingS->value();
    spec.damping = p.damping->value();
    spec.kd = loop.controller == ControllerKind::PID ? loop.gains.kd : 0.0;
    spec.samplingTimeS = loop.samplingTimeS;
    const control::FirstOrderDesignResult r = control::designFirstOrderPid(motor.gainRadSPerV, motor.timeConstantS, spec);
    if (!r.design) {
        p.designNote->setText(QStringLiteral("<span style=\"color:#b00020\">%1</span>").arg(r.error.toHtmlEscaped()));
        return;
    }
    QStringList note{tr("Designed for ωn = %1 rad/s, ζ = %2.")
                         .arg(QLocale().toString(r.design->naturalFrequencyRadS, 'f', 1),
                              QLocale().toString(r.design->damping, 'f', 2))};
    for (const QString &w : r.design->warnings)
        note << w;
    p.designNote->setText(note.join(QLatin1Char(' ')).toHtmlEscaped());
    loop.gains.kp = r.design->gains.kp;
    loop.gains.ki = r.design->gains.ki;
    m_document->setLoop(side, loop);
}

void SpeedLoopView::refreshAll()
{
    refresh(MotorSide::Left, true);
    refresh(MotorSide::Right, true);
}

SpeedLoopView::RegionKey SpeedLoopView::regionKeyOf(MotorSide side) const
{
    const wheelchair::MotorLoopSetup &loop = m_document->setup().loop(side);
    const wheelchair::MotorModel &motor = m_document->setup().motor(side);
    return {loop.controller, loop.effectiveGains().kd, loop.samplingTimeS, motor.gainRadSPerV, motor.timeConstantS};
}

void SpeedLoopView::refresh(MotorSide side, bool allowRegion)
{
    Pane &p = pane(side);
    showLoopInPane(side);
    const RegionKey key = regionKeyOf(side);
    const double ki = m_document->setup().loop(side).effectiveGains().ki;
    // Ki leaving the drawn rows redraws the region, but only once a drag has ended.
    const bool kiOutside = key.controller != ControllerKind::P && (ki < p.rowsKiLow || ki > p.rowsKiHigh);
    const bool needRegion = !p.hasRegion || !(key == p.key) || (allowRegion && !m_dragging && kiOutside);
    if (needRegion) {
        const control::TransferFunction plant = m_document->setup().motor(side).transferFunction();
        p.continuous = control::preparePlant(plant, 0.0);
        p.digital = control::preparePlant(plant, key.samplingTimeS);
    }
    updateLoopResults(side);
    if (needRegion)
        recomputeRegion(side);
}

void SpeedLoopView::showLoopInPane(MotorSide side)
{
    Pane &p = pane(side);
    const wheelchair::MotorLoopSetup &loop = m_document->setup().loop(side);
    const wheelchair::MotorModel &motor = m_document->setup().motor(side);
    const QString model = tr("%1 / (s + %2)")
                              .arg(QLocale().toString(motor.gainRadSPerV / motor.timeConstantS, 'f', 1),
                                   QLocale().toString(1.0 / motor.timeConstantS, 'f', 3));
    p.box->setTitle(side == MotorSide::Left ? tr("Left motor: %1").arg(model) : tr("Right motor: %1").arg(model));
    const QSignalBlocker b0(p.kind), b1(p.kp), b2(p.ki), b3(p.kd), b4(p.tsMs), b5(p.delayUs);
    p.kind->setCurrentIndex(p.kind->findData(static_cast<int>(loop.controller)));
    // Only when they differ: a spin box being typed into keeps its text and cursor.
    for (auto [box, value] : {std::pair{p.kp, loop.gains.kp}, std::pair{p.ki, loop.gains.ki},
                              std::pair{p.kd, loop.gains.kd}, std::pair{p.tsMs, loop.samplingTimeS * 1000.0},
                              std::pair{p.delayUs, loop.computationDelayS * 1e6}})
        if (!loopShows(box, value))
            box->setValue(value);
    p.ki->setEnabled(loop.controller != ControllerKind::P);
    p.kd->setEnabled(loop.controller == ControllerKind::PID);
    updateWrongEntries(); // a field disabled by the controller kind is not used
}

void SpeedLoopView::recomputeRegion(MotorSide side)
{
    Pane &p = pane(side);
    const wheelchair::ChairSetup &setup = m_document->setup();
    const wheelchair::MotorLoopSetup &loop = setup.loop(side);
    const control::TransferFunction plant = setup.motor(side).transferFunction();
    p.key = regionKeyOf(side);
    p.hasRegion = true;
    ++p.regionComputations;

    RegionRows continuous, digital;
    continuous.name = tr("Stable, continuous");
    digital.name = tr("Stable, digital at Ts = %1 ms").arg(milliseconds(loop.samplingTimeS));
    if (loop.controller == ControllerKind::P) {
        continuous.kiValues = {0.0};
        digital.kiValues = {0.0};
        continuous.rows = {control::stableKpSet(p.continuous, loop.family(false)).kp};
        digital.rows = {control::stableKpSet(p.digital, loop.family(true)).kp};
        p.rowsKiLow = p.rowsKiHigh = 0.0;
        p.region->setTitle(tr("Stable Kp of the P controller"));
        p.region->setRegions(RegionPlot::Mode::KpOnly, continuous, digital);
        return;
    }
    const double ki = loop.effectiveGains().ki;
    p.rowsKiLow = ki < 0.0 ? 2.0 * ki : 0.0;
    p.rowsKiHigh = std::max(KiRowsFactor * std::abs(ki), 1.0);
    const double rowHeight = (p.rowsKiHigh - p.rowsKiLow) / RegionRowCount;
    control::RegionMapSpec spec;
    spec.controller = loop.controller;
    spec.kd = loop.effectiveGains().kd;
    for (int i = 0; i < RegionRowCount; ++i)
        spec.kiValues.push_back(p.rowsKiLow + (i + 0.5) * rowHeight);
    for (auto [rows, ts] : {std::pair{&continuous, 0.0}, std::pair{&digital, loop.samplingTimeS}}) {
        spec.samplingTimeS = ts;
        const control::RegionMap map = control::stabilityRegionMap(plant, spec);
        rows->kiValues = spec.kiValues;
        rows->rows = map.error.isEmpty() ? map.rowSets : std::vector<control::GainSet>();
        rows->rowHalfHeight = rowHeight / 2.0;
    }
    p.region->setTitle(loop.controller == ControllerKind::PID ? tr("Stability region at Kd = %1").arg(gain(spec.kd))
                                                               : tr("Stability region of the PI controller"));
    p.region->setRegions(RegionPlot::Mode::KpKi, continuous, digital);
}

namespace {
/// "a < Kp < b or Kp > c", the stable Kp set in words.
QString describeSet(const control::GainSet &s)
{
    if (s.empty())
        return SpeedLoopView::tr("none");
    QStringList parts;
    for (const control::GainInterval &iv : s.intervals) {
        const bool lo = std::isfinite(iv.lo), hi = std::isfinite(iv.hi);
        if (lo && hi)
            parts << SpeedLoopView::tr("%1 < Kp < %2").arg(gain(iv.lo), gain(iv.hi));
        else if (lo)
            parts << SpeedLoopView::tr("Kp > %1").arg(gain(iv.lo));
        else if (hi)
            parts << SpeedLoopView::tr("Kp < %1").arg(gain(iv.hi));
        else
            parts << SpeedLoopView::tr("any Kp");
    }
    QString joined = parts.front();
    for (qsizetype i = 1; i < parts.size(); ++i)
        joined = SpeedLoopView::tr("%1 or %2").arg(joined, parts[i]);
    return joined;
}

/// "Kp must be between a and b", what a stable choice needs.
QString requirementOf(const control::GainSet &s)
{
    if (s.empty())
        return SpeedLoopView::tr("no Kp makes this loop stable");
    QStringList parts;
    for (const control::GainInterval &iv : s.intervals) {
        const bool lo = std::isfinite(iv.lo), hi = std::isfinite(iv.hi);
        if (lo && hi)
            parts << SpeedLoopView::tr("between %1 and %2").arg(gain(iv.lo), gain(iv.hi));
        else if (lo)
            parts << SpeedLoopView::tr("above %1").arg(gain(iv.lo));
        else if (hi)
            parts << SpeedLoopView::tr("below %1").arg(gain(iv.hi));
    }
    QString joined = parts.front();
    for (qsizetype i = 1; i < parts.size(); ++i)
        joined = SpeedLoopView::tr("%1, or %2").arg(joined, parts[i]);
    return SpeedLoopView::tr("Kp must be %1").arg(joined);
}

/// "a < Kp < b" and "Ki = x" of HTML-escaped text kept on one line when the label wraps.
QString unbreakable(QString html)
{
    return html.replace(QStringLiteral(" = "), QStringLiteral("&nbsp;=&nbsp;"))
        .replace(QStringLiteral(" &lt; "), QStringLiteral("&nbsp;&lt;&nbsp;"))
        .replace(QStringLiteral(" &gt; "), QStringLiteral("&nbsp;&gt;&nbsp;"));
}

QString seconds(double s)
{
    return std::isfinite(s) ? SpeedLoopView::tr("%1 s").arg(QLocale().toString(s, 'f', 3)) : SpeedLoopView::tr("n/a");
}
} // namespace

void SpeedLoopView::updateLoopResults(MotorSide side)
{
    Pane &p = pane(side);
    const wheelchair::ChairSetup &setup = m_document->setup();
    const wheelchair::MotorLoopSetup &loop = setup.loop(side);
    const control::PidGains g = loop.effectiveGains();
    const control::KpSetResult continuous = control::stableKpSet(p.continuous, loop.family(false));
    const control::KpSetResult digital = control::stableKpSet(p.digital, loop.family(true));
    const RegionPlot::MarkerState state = digital.kp.contains(g.kp)      ? RegionPlot::MarkerState::StableDigital
                                          : continuous.kp.contains(g.kp) ? RegionPlot::MarkerState::StableContinuousOnly
                                                                         : RegionPlot::MarkerState::Unstable;
    p.region->setMarker(g.kp, g.ki, state);
    updateMargins(side);

    // "for Ki = ..." (PI) or "for Ki = ... and Kd = ..." (PID): the gains the Kp intervals hold for
    QString at;
    if (loop.controller == ControllerKind::PI)
        at = tr("for Ki = %1").arg(gain(g.ki));
    else if (loop.controller == ControllerKind::PID)
        at = tr("for Ki = %1 and Kd = %2").arg(gain(g.ki), gain(g.kd));
    QString text = QStringLiteral("<b>%1</b><br>%2")
                       .arg(at.isEmpty() ? tr("Stable Kp") : tr("Stable Kp %1").arg(at).toHtmlEscaped(),
                            tr("continuous: %1").arg(describeSet(continuous.kp)).toHtmlEscaped())
                   + QStringLiteral("<br>")
                   + tr("digital at Ts = %1 ms: %2")
                         .arg(milliseconds(loop.samplingTimeS), describeSet(digital.kp))
                         .toHtmlEscaped();
    for (const QString &e : {continuous.error, digital.error, digital.warning})
        if (!e.isEmpty())
            text += QStringLiteral("<br><i>%1</i>").arg(e.toHtmlEscaped());
    p.intervals->setText(unbreakable(text));

    if (state != RegionPlot::MarkerState::StableDigital) {
        p.step = {};
        const QString headline = state == RegionPlot::MarkerState::Unstable
                                     ? (at.isEmpty() ? tr("Unstable: %1.").arg(requirementOf(digital.kp))
                                                     : tr("Unstable: %1 %2.").arg(requirementOf(digital.kp), at))
                                     : tr("Unstable as sampled at Ts = %1 ms (only the continuous loop would be "
                                          "stable): %2.")
                                           .arg(milliseconds(loop.samplingTimeS),
                                                at.isEmpty() ? requirementOf(digital.kp)
                                                             : tr("%1 %2").arg(requirementOf(digital.kp), at));
        p.warning->setText(QStringLiteral("<p style=\"color:#b00020; font-size:large\"><b>%1</b></p><p>%2</p>")
                               .arg(headline.toHtmlEscaped(),
                                    tr("The step response is not shown: this loop would run away. Drag the marker "
                                       "into the dark blue region or type a Kp in that range. The chair keeps the gains "
                                       "you chose until you change them.")
                                        .toHtmlEscaped()));
        p.stepStack->setCurrentWidget(p.warning);
        dropEnvelope(side);
        return;
    }
    if (p.margins.ok() && !p.margins.margins.stable) {
        // stable without the delay (the region), unstable with it
        p.step = {};
        const QString headline = tr("Unstable with the computation delay of %1 µs: closed-loop poles on or outside the "
                                    "unit circle: %2.")
                                     .arg(QLocale().toString(loop.computationDelayS * 1e6, 'g', 4),
                                          QLocale().toString(p.margins.margins.unstablePoles));
        p.warning->setText(QStringLiteral("<p style=\"color:#b00020; font-size:large\"><b>%1</b></p><p>%2</p>")
                               .arg(headline.toHtmlEscaped(),
                                    tr("The step response is not shown: this loop would run away. Lower Kp, or "
                                       "shorten the computation delay. The chair keeps the gains you chose until you "
                                       "change them.")
                                        .toHtmlEscaped()));
        p.stepStack->setCurrentWidget(p.warning);
        dropEnvelope(side);
        return;
    }

    const wheelchair::MotorStepSpec spec = stepSpecOf(setup);
    p.step = wheelchair::simulateMotorStep(setup.motor(side), loop, spec);
    if (!p.step.error.isEmpty()) {
        p.warning->setText(QStringLiteral("<p style=\"color:#b00020\"><b>%1</b></p>").arg(p.step.error.toHtmlEscaped()));
        p.stepStack->setCurrentWidget(p.warning);
        dropEnvelope(side);
        return;
    }
    // the envelope on screen is of older inputs now: greyed under the new step until the new one replaces it
    p.envelopeStale = p.envelope.has_value();
    drawStep(side);
    scheduleEnvelope(side);

    const control::StepMetrics &m = p.step.metrics;
    const QLocale locale;
    p.metrics->item(0, 0)->setText(seconds(m.riseTimeS));
    p.metrics->item(0, 1)->setText(m.settled ? seconds(m.settlingTimeS)
                                             : tr("not within %1 s").arg(locale.toString(StepDurationS, 'g', 3)));
    p.metrics->item(0, 2)->setText(std::isfinite(m.overshootPct) ? tr("%1 %").arg(locale.toString(m.overshootPct, 'f', 1))
                                                                 : tr("n/a"));
    p.metrics->item(0, 3)->setText(std::isfinite(m.steadyStateError)
                                       ? tr("%1 rad/s").arg(locale.toString(std::abs(m.steadyStateError) < 0.005 ? 0.0 : m.steadyStateError, 'f', 2))
                                       : tr("n/a"));
    p.metrics->item(0, 4)->setText(seconds(p.step.saturatedS));
    p.stepStack->setCurrentIndex(0);
}

void SpeedLoopView::updateMargins(MotorSide side)
{
    Pane &p = pane(side);
    const wheelchair::ChairSetup &setup = m_document->setup();
    p.margins = wheelchair::speedLoopMargins(setup.motor(side), setup.loop(side),
                                             side == MotorSide::Left ? control::LoopSubject::LeftMotorSpeedLoop
                                                                     : control::LoopSubject::RightMotorSpeedLoop);
    p.frequency->setDraft(m_dragging);
    if (!p.margins.ok())
        p.frequency->showNothing(p.margins.error);
    else
        p.frequency->showLoop(p.margins.openLoop, p.margins.margins, p.margins.findings);
}

wheelchair::MotorFamilySpec SpeedLoopView::envelopeSpecOf(MotorSide side) const
{
    const Pane &p = pane(side);
    const wheelchair::ChairSetup &setup = m_document->setup();
    wheelchair::MotorFamilySpec spec;
    spec.nominal = setup.motor(side);
    spec.loop = setup.loop(side);
    spec.step = stepSpecOf(setup);
    spec.gainSpreadPct = p.gainSpread->value();
    spec.timeConstantSpreadPct = p.timeSpread->value();
    spec.sampling = control::FamilySampling::MonteCarlo;
    spec.samples = int(p.familySize->value());
    spec.seed = 1;
    return spec;
}

void SpeedLoopView::drawStep(MotorSide side)
{
    Pane &p = pane(side);
    const wheelchair::MotorStepSpec spec = stepSpecOf(m_document->setup());
    const double end = p.step.t.empty() ? StepDurationS : p.step.t.back();
    const bool band = p.envelope && p.envelope->ok() && !p.envelope->envelope.t.empty();
    const QColor bandColor = p.envelopeStale ? StaleColor : EnvelopeColor;
    const QString bandName = !band ? QString()
                             : p.envelopeStale
                                 ? tr("Envelope of the last gains (recomputing)")
                                 : tr("Envelope of %1 motors (min .. max)").arg(p.envelope->members.size() - p.envelope->unstable);
    // during a drag drawn without antialiasing, as the Frequency view: the band's fill doubles the cost of a repaint
    p.speedPlot->setDraft(m_dragging);
    p.voltagePlot->setDraft(m_dragging);
    p.speedPlot->clear();
    if (band)
        p.speedPlot->addEnvelope(bandName, p.envelope->envelope.t, p.envelope->envelope.yMin, p.envelope->envelope.yMax,
                                 bandColor);
    p.speedPlot->addLevel(tr("Reference"), spec.stepRadS, 0.0, end, QColor(90, 90, 90));
    p.speedPlot->addSeries(tr("Speed"), p.step.t, p.step.speedRadS, QColor(31, 119, 180));
    if (band) // named under the plots (envelopeLabel): a third legend entry would cover the rise of a small plot
        p.speedPlot->hideFromLegend(bandName);
    p.speedPlot->finish();
    p.voltagePlot->clear();
    if (band)
        p.voltagePlot->addEnvelope(bandName, p.envelope->envelope.t, p.envelope->envelope.uMin,
                                   p.envelope->envelope.uMax, bandColor);
    p.voltagePlot->addSeries(tr("Voltage"), p.step.t, p.step.voltageV, QColor(214, 39, 40));
    control::Range u = control::rangeOf(p.step.voltageV);
    if (band) {
        u.min = std::min(u.min, control::rangeOf(p.envelope->envelope.uMin).min);
        u.max = std::max(u.max, control::rangeOf(p.envelope->envelope.uMax).max);
    }
    if (u.max > 0.0)
        p.voltagePlot->addLevel(tr("PWM limit"), spec.pwmLimitV, 0.0, end, QColor(120, 120, 120), ResponsePlot::Style::Dotted);
    if (u.min < 0.0)
        p.voltagePlot->addLevel(tr("PWM limit"), -spec.pwmLimitV, 0.0, end, QColor(120, 120, 120), ResponsePlot::Style::Dotted);
    if (band)
        p.voltagePlot->hideFromLegend(bandName);
    p.voltagePlot->finish();
}

void SpeedLoopView::dropEnvelope(MotorSide side)
{
    Pane &p = pane(side);
    p.live->drop();
    p.envelope.reset();
    p.envelopeStale = false;
    p.envelopePreview = false;
    p.envelopeLabel->clear();
}

void SpeedLoopView::scheduleEnvelope(MotorSide side)
{
    Pane &p = pane(side);
    if (const QStringList wrong = problemsOf(side, true); !wrong.isEmpty()) {
        p.live->drop();
        p.envelopeLabel->setText(QStringLiteral("<span style=\"color:#b00020\">%1</span>")
                                     .arg(tr("Envelope not computed: %1").arg(wrong.join(QLatin1Char(' '))).toHtmlEscaped()));
        return;
    }
    p.live->schedule();
    if (p.envelope)
        p.envelopeLabel->setText(tr("Envelope: recomputing for the new values (the grey band is of the last ones)…"));
}

void SpeedLoopView::runEnvelope(MotorSide side)
{
    Pane &p = pane(side);
    if (p.stepStack->currentIndex() != 0 || !problemsOf(side, true).isEmpty())
        return;
    const wheelchair::MotorFamilySpec spec = envelopeSpecOf(side);
    std::optional<wheelchair::MotorFamilySpec> preview;
    if (spec.samples > PreviewMotors) {
        preview = spec;
        preview->samples = PreviewMotors; // the first motors of the same seeded draw
    }
    ++p.envelopeRuns;
    if (!p.envelope)
        p.envelopeLabel->setText(preview ? tr("Envelope: simulating the first %1 motors, then all %2…")
                                               .arg(PreviewMotors)
                                               .arg(spec.samples)
                                         : tr("Envelope: simulating %1 motors…").arg(spec.samples));
    p.live->start([this, side, spec, preview](const std::atomic<bool> &cancelled, const LiveRun::Deliver &deliver) {
#ifdef Q_OS_LINUX
        // below the GUI thread: the marker follows the mouse first, the family fills the idle time (Linux nices a
        // thread by itself; LiveRun starts a new thread for every run, so this does not outlive the run)
        setpriority(PRIO_PROCESS, 0, EnvelopeWorkerNice);
#endif
        const auto runOne = [&](const wheelchair::MotorFamilySpec &s, bool isPreview) {
            QElapsedTimer timer;
            timer.start();
            auto r = std::make_shared<wheelchair::MotorFamilyResult>(wheelchair::runMotorFamily(s, &cancelled));
            const double ms = double(timer.nsecsElapsed()) / 1e6;
            if (cancelled)
                return false;
            deliver([this, side, s, r, isPreview, ms] { showEnvelope(side, s, std::move(*r), isPreview, ms); });
            return r->ok();
        };
        if (preview && !runOne(*preview, true))
            return; // cancelled, or the whole family would fail the same way
        runOne(spec, false);
    });
}

void SpeedLoopView::showEnvelope(MotorSide side, wheelchair::MotorFamilySpec spec, wheelchair::MotorFamilyResult r,
                                 bool preview, double elapsedMs)
{
    Pane &p = pane(side);
    p.envelopeSpec = std::move(spec);
    p.envelope = std::move(r);
    p.envelopeStale = false;
    p.envelopePreview = preview;
    p.envelopeMs = elapsedMs;
    drawStep(side);
    describeEnvelope(side);
    emit envelopeDrawn(side, !preview);
}

void SpeedLoopView::describeEnvelope(MotorSide side)
{
    Pane &p = pane(side);
    if (!p.envelope)
        return;
    const wheelchair::MotorFamilyResult &r = *p.envelope;
    if (!r.ok()) {
        p.envelopeLabel->setText(QStringLiteral("<span style=\"color:#b00020\">%1</span>").arg(r.error.toHtmlEscaped()));
        return;
    }
    const QLocale locale;
    const QString ms = locale.toString(p.envelopeMs, 'f', 0);
    QString text;
    if (p.envelopePreview)
        text = tr("Shaded band: the envelope of the first %1 motors (simulated in %2 ms); simulating all %3…")
                   .arg(r.members.size())
                   .arg(ms)
                   .arg(int(p.familySize->value()))
                   .toHtmlEscaped();
    else
        text = tr("Shaded band: the envelope of %1 motors, K ± %2 % and T ± %3 % (simulated in %4 ms).")
                   .arg(r.members.size())
                   .arg(locale.toString(p.envelopeSpec.gainSpreadPct, 'f', 1),
                        locale.toString(p.envelopeSpec.timeConstantSpreadPct, 'f', 1), ms)
                   .toHtmlEscaped();
    const QString settling = std::isfinite(r.worstSettlingS) ? seconds(r.worstSettlingS) : tr("n/a");
    const QString overshoot = std::isfinite(r.worstOvershootPct) ? tr("%1 %").arg(locale.toString(r.worstOvershootPct, 'f', 1))
                                                                 : tr("n/a");
    text += QStringLiteral(" ") + tr("Worst settling (2 %): %1; worst overshoot: %2.").arg(settling, overshoot).toHtmlEscaped();
    if (r.unsettled > 0)
        text += QStringLiteral(" ") + tr("%1 not settled within %2 s.").arg(r.unsettled).arg(locale.toString(StepDurationS, 'g', 3)).toHtmlEscaped();
    if (r.unstable > 0)
        text += QStringLiteral(" <span style=\"color:#b00020\"><b>%1</b></span>")
                    .arg(tr("%1 of %2 motors make this loop unstable; the band shows the stable ones only.")
                             .arg(r.unstable)
                             .arg(r.members.size())
                             .toHtmlEscaped());
    p.envelopeLabel->setText(text);
}

} // namespace rehab::widgets
