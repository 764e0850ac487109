// SPDX-License-Identifier: GPL-3.0-or-later
// The sip-and-puff view: decoder settings, the flow (sequence, recording or live keyboard), its timeline and the chair's path.
#include "widgets/wheelchair/sip_puff_view.h"

#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/chair_study.h"
#include "core/wheelchair/sip_puff_hpa.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/floor_plan_view.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rehab::widgets {

using namespace rehab::wheelchair;

namespace {
constexpr int RefreshDelayMs = 150;
constexpr int LiveTickMs = 50;
constexpr double LiveSimulateEveryS = 0.5;
constexpr int PlayTickMs = 30;
constexpr int SettingsWidthPx = 300; ///< at least
constexpr double SequenceTailS = 3.0; ///< recorded after a sequence's last pulse: the chair still moves

CheckedSpinBox *spin(QWidget *parent, const char *name, double lo, double hi, int decimals, double step, const QString &suffix)
{
    CheckedSpinBox *s = makeSpinBox(parent, name, lo, hi, decimals, step, suffix);
    s->setAccelerated(false);
    s->setKeyboardTracking(false); // decoded and simulated once the entry is done
    return s;
}

/// True when the box already shows `value` at its precision (then a wrong entry in it is left alone).
bool decoderShows(const CheckedSpinBox *box, double value)
{
    return std::abs(box->value() - value) <= 0.5 * std::pow(10.0, -box->decimals());
}

QLabel *errorLabel(QWidget *parent, const char *name)
{
    auto *l = new QLabel(parent);
    l->setObjectName(QString::fromLatin1(name));
    l->setWordWrap(true);
    l->setStyleSheet(QStringLiteral("color: #b00020;"));
    l->setVisible(false);
    return l;
}

void showError(QLabel *label, const QString &text)
{
    label->setText(text);
    label->setVisible(!text.isEmpty());
}
} // namespace

SipPuffView::SipPuffView(ChairDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("sipPuffView"));
    m_liveClock = [this] { return double(m_liveElapsed.nsecsElapsed()) * 1e-9; };
    m_liveElapsed.start();

    m_refreshTimer = new QTimer(this);
    m_refreshTimer->setSingleShot(true);
    m_refreshTimer->setInterval(RefreshDelayMs);
    connect(m_refreshTimer, &QTimer::timeout, this, &SipPuffView::refresh);
    m_liveTimer = new QTimer(this);
    m_liveTimer->setInterval(LiveTickMs);
    connect(m_liveTimer, &QTimer::timeout, this, &SipPuffView::liveTick);
    m_playTimer = new QTimer(this);
    m_playTimer->setInterval(PlayTickMs);
    connect(m_playTimer, &QTimer::timeout, this, &SipPuffView::playTick);

    auto *settings = new QWidget(this);
    auto *sv = new QVBoxLayout(settings);
    sv->setContentsMargins(0, 0, 6, 0);
    sv->addWidget(buildDecoderGroup());
    sv->addWidget(buildSourceGroup());
    sv->addStretch(1);
    auto *settingsScroll = new QScrollArea(this);
    settingsScroll->setWidget(settings);
    settingsScroll->setWidgetResizable(true);
    settingsScroll->setFrameShape(QFrame::NoFrame);
    settingsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // As wide as the longest label and its field need (the labels are longer in Portuguese), plus the scroll bar.
    const int settingsWidthPx = std::max(SettingsWidthPx, settings->minimumSizeHint().width() + 24);
    settingsScroll->setMinimumWidth(settingsWidthPx);

    // The timeline: flow, thresholds, windows, decoded and rejected pulses, and the list of pulses.
    m_timeline = new ResponsePlot(this);
    m_timeline->setObjectName(QStringLiteral("sipPuffTimeline"));
    m_timeline->setAxisLabels(tr("Time (s)"), tr("Flow (sensor units)"));
    // Above the axes: inside, any corner covers a pulse (the "stop" at the start, the newest one while live).
    m_timeline->setLegendAbove(4);
    auto *windowsNote = new QLabel(tr("Shaded: where each pulse must end to count as stop, forward/left or backward/right "
                                      "(green: the window it matched). Red and violet bands: from the release level "
                                      "(threshold − hysteresis) up to the threshold; dotted: the sensor's full scale."),
                                   this);
    windowsNote->setWordWrap(true);
    windowsNote->setStyleSheet(QStringLiteral("color: #555;"));
    m_pulseTable = new QTableWidget(0, 5, this);
    m_pulseTable->setObjectName(QStringLiteral("pulseTable"));
    m_pulseTable->setHorizontalHeaderLabels({tr("Start (s)"), tr("Length (s)"), tr("Breath"), tr("Result"), tr("Reason")});
    m_pulseTable->horizontalHeader()->setStretchLastSection(true);
    m_pulseTable->verticalHeader()->setVisible(false);
    m_pulseTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_pulseTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_pulseTable->setMinimumHeight(90);
    m_pulseTable->setWordWrap(true);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("sipPuffSummary"));
    m_summary->setWordWrap(true);
    auto *timelineBox = new QWidget(this);
    auto *tv = new QVBoxLayout(timelineBox);
    tv->setContentsMargins(0, 0, 0, 0);
    tv->addWidget(m_timeline, 3);
    tv->addWidget(windowsNote);
    tv->addWidget(m_summary);

    // The trajectory on the floor plan with its playback.
    m_floorPlan = new FloorPlanView(this);
    m_driveError = errorLabel(this, "driveError");
    auto *trajectoryBox = new QWidget(this);
    auto *fv = new QVBoxLayout(trajectoryBox);
    fv->setContentsMargins(0, 0, 0, 0);
    fv->addWidget(m_floorPlan, 1);
    fv->addWidget(m_driveError);
    fv->addWidget(buildPlayback());

    auto *right = new QSplitter(Qt::Vertical, this);
    right->addWidget(timelineBox);
    right->addWidget(m_pulseTable);
    right->addWidget(trajectoryBox);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 1);
    right->setStretchFactor(2, 3);
    right->setSizes({380, 130, 400});

    auto *split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(settingsScroll);
    split->addWidget(right);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({settingsWidthPx, 3 * settingsWidthPx});
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(split);

    loadSetupIntoControls();
    connect(m_document, &ChairDocument::setupChanged, this, [this] {
        loadSetupIntoControls();
        scheduleRefresh();
    });
    connect(m_document, &ChairDocument::loopChanged, this, &SipPuffView::scheduleRefresh);
    refresh();
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

QWidget *SipPuffView::buildDecoderGroup()
{
    auto *box = new QGroupBox(tr("Decoder"), this);
    auto *form = new QFormLayout(box);
    const QString s = tr(" s");
    m_fullScale = spin(box, "fullScaleSpin", 0.001, 100000.0, 3, 0.1, QString());
    m_fullScale->setToolTip(tr("The flow sensor's reading at full puff, in its own units (1 for a normalised signal)."));
    m_threshold = spin(box, "thresholdSpin", 1.0, 95.0, 1, 1.0, tr(" %"));
    m_threshold->setToolTip(tr("A pulse starts when the flow passes this level (puff above +, sip below −)."));
    m_hysteresis = spin(box, "hysteresisSpin", 0.0, 50.0, 1, 1.0, tr(" %"));
    m_hysteresis->setToolTip(tr("A pulse ends when the flow falls this far below the threshold: a wavering breath "
                                "near the threshold is not cut into pieces."));
    m_short = spin(box, "shortWindowSpin", 0.1, 5.0, 2, 0.05, s);
    m_short->setToolTip(tr("A puff or a sip this long is stop."));
    m_medium = spin(box, "mediumWindowSpin", 0.1, 5.0, 2, 0.05, s);
    m_medium->setToolTip(tr("A puff this long is forward, a sip this long is left."));
    m_long = spin(box, "longWindowSpin", 0.1, 5.0, 2, 0.05, s);
    m_long->setToolTip(tr("A puff this long is backward, a sip this long is right."));
    m_tolerance = spin(box, "toleranceSpin", 0.01, 1.0, 2, 0.01, s);
    m_tolerance->setToolTip(tr("How far a pulse may be shorter or longer than a window and still count."));
    m_minGap = spin(box, "minGapSpin", 0.0, 1.0, 2, 0.01, s);
    m_minGap->setToolTip(tr("Dips shorter than this belong to the pulse; the command is known this long after it ends."));
    m_baseline = spin(box, "baselineSpin", 0.0, 600.0, 1, 1.0, s);
    m_baseline->setToolTip(tr("How slowly the rest level follows sensor drift between pulses (0: no drift tracking)."));
    form->addRow(tr("Full scale:"), m_fullScale);
    form->addRow(tr("Threshold (% of full scale):"), m_threshold);
    form->addRow(tr("Hysteresis (% of full scale):"), m_hysteresis);
    form->addRow(tr("Short window (stop):"), m_short);
    form->addRow(tr("Medium window (forward, left):"), m_medium);
    form->addRow(tr("Long window (backward, right):"), m_long);
    form->addRow(tr("Tolerance (±):"), m_tolerance);
    form->addRow(tr("Minimum gap:"), m_minGap);
    form->addRow(tr("Baseline time constant:"), m_baseline);
    m_decoderError = errorLabel(box, "decoderError");
    form->addRow(m_decoderError);
    for (CheckedSpinBox *b : {m_fullScale, m_threshold, m_hysteresis, m_short, m_medium, m_long, m_tolerance, m_minGap, m_baseline}) {
        connect(b, &QDoubleSpinBox::valueChanged, this, &SipPuffView::applyDecoderControls);
        connect(b, &CheckedSpinBox::entryEdited, this, &SipPuffView::updateWrongEntries);
    }
    return box;
}

QWidget *SipPuffView::buildSourceGroup()
{
    auto *box = new QGroupBox(tr("Flow"), this);
    auto *v = new QVBoxLayout(box);
    m_sourceLabel = new QLabel(box);
    m_sourceLabel->setObjectName(QStringLiteral("sourceLabel"));
    m_sourceLabel->setWordWrap(true);
    QFont bold = m_sourceLabel->font();
    bold.setBold(true);
    m_sourceLabel->setFont(bold);
    v->addWidget(m_sourceLabel);

    v->addWidget(new QLabel(tr("Command sequence:"), box));
    m_sequence = new QLineEdit(QStringLiteral("forward@0, left@3, stop@6"), box);
    m_sequence->setObjectName(QStringLiteral("sequenceEdit"));
    v->addWidget(m_sequence);
    auto *help = new QLabel(tr("COMMAND@SECONDS, separated by commas: stop, forward, backward, left, right. Each command "
                               "becomes the pulse a user makes for it (a puff for stop, forward and backward, a sip "
                               "for left and right, as long as its window), starting at its time."),
                            box);
    help->setWordWrap(true);
    help->setStyleSheet(QStringLiteral("color: #555;"));
    v->addWidget(help);
    auto *form = new QFormLayout;
    m_pulseHeight = spin(box, "pulseHeightSpin", 5.0, 100.0, 0, 5.0, tr(" %"));
    m_pulseHeight->setValue(60.0);
    m_pulseHeight->setToolTip(tr("How hard the synthesized user puffs and sips, also in the live drive."));
    m_noise = spin(box, "noiseSpin", 0.0, 50.0, 1, 0.5, tr(" %"));
    m_noise->setToolTip(tr("Standard deviation of the sensor noise added to the sequence (the same noise every time)."));
    form->addRow(tr("Pulse height (% of full scale):"), m_pulseHeight);
    form->addRow(tr("Noise (% of full scale):"), m_noise);
    // the form is not the box's own layout: the messages take these names
    m_pulseHeight->setAccessibleName(tr("Pulse height (% of full scale)"));
    m_noise->setAccessibleName(tr("Noise (% of full scale)"));
    v->addLayout(form);
    connect(m_sequence, &QLineEdit::textChanged, this, [this] {
        if (m_live)
            setLive(false);
        m_source = Source::Sequence;
        scheduleRefresh();
    });
    for (CheckedSpinBox *b : {m_pulseHeight, m_noise}) {
        connect(b, &QDoubleSpinBox::valueChanged, this, [this] {
            if (m_source == Source::Sequence)
                scheduleRefresh();
        });
        connect(b, &CheckedSpinBox::entryEdited, this, &SipPuffView::updateWrongEntries);
    }

    auto *files = new QHBoxLayout;
    auto *load = new QPushButton(tr("&Load recording…"), box);
    load->setObjectName(QStringLiteral("loadRecordingButton"));
    load->setToolTip(tr("A CSV file with a time column (t_s, in seconds) and a flow column (flow, in sensor units)."));
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load a flow recording"), QString(),
                                                          tr("CSV files (*.csv *.txt);;All files (*)"));
        if (path.isEmpty())
            return;
        if (auto e = loadRecording(path))
            QMessageBox::warning(this, tr("Load recording"), *e);
    });
    m_saveButton = new QPushButton(tr("&Save recording…"), box);
    m_saveButton->setObjectName(QStringLiteral("saveRecordingButton"));
    m_saveButton->setToolTip(tr("Save the flow shown on the timeline (t_s, flow) as CSV."));
    connect(m_saveButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the flow recording"), tr("flow.csv"),
                                                          tr("CSV files (*.csv)"));
        if (path.isEmpty())
            return;
        if (auto e = saveRecording(path))
            QMessageBox::warning(this, tr("Save recording"), *e);
    });
    files->addWidget(load);
    files->addWidget(m_saveButton);
    v->addLayout(files);

    m_liveButton = new QPushButton(tr("L&ive keyboard drive"), box);
    m_liveButton->setObjectName(QStringLiteral("liveButton"));
    m_liveButton->setCheckable(true);
    m_liveButton->setToolTip(tr("Record the flow from the keyboard in real time, decoded as it goes."));
    connect(m_liveButton, &QPushButton::toggled, this, &SipPuffView::setLive);
    v->addWidget(m_liveButton);
    m_livePad = new QLabel(box);
    m_livePad->setObjectName(QStringLiteral("livePad"));
    m_livePad->setFocusPolicy(Qt::StrongFocus);
    m_livePad->setWordWrap(true);
    m_livePad->setAlignment(Qt::AlignCenter);
    m_livePad->setMinimumHeight(56);
    m_livePad->setFrameShape(QFrame::StyledPanel);
    m_livePad->setText(tr("Hold ↑ or P to puff, ↓ or S to sip"));
    m_livePad->setEnabled(false);
    m_livePad->installEventFilter(this);
    v->addWidget(m_livePad);
    m_sourceError = errorLabel(box, "sourceError");
    v->addWidget(m_sourceError);
    return box;
}

QWidget *SipPuffView::buildPlayback()
{
    auto *w = new QWidget(this);
    auto *v = new QVBoxLayout(w);
    v->setContentsMargins(0, 0, 0, 0);
    auto *row = new QHBoxLayout;
    m_playButton = new QPushButton(tr("&Play"), w);
    m_playButton->setObjectName(QStringLiteral("playButton"));
    m_playButton->setCheckable(true);
    connect(m_playButton, &QPushButton::toggled, this, &SipPuffView::setPlaying);
    m_slider = new QSlider(Qt::Horizontal, w);
    m_slider->setObjectName(QStringLiteral("playbackSlider"));
    m_slider->setToolTip(tr("The time on the floor plan."));
    connect(m_slider, &QSlider::valueChanged, this, &SipPuffView::showPlaybackIndex);
    m_speed = new QComboBox(w);
    m_speed->setObjectName(QStringLiteral("playbackSpeed"));
    m_speed->addItem(tr("1×"), 1.0);
    m_speed->addItem(tr("2×"), 2.0);
    m_speed->addItem(tr("4×"), 4.0);
    m_speed->setToolTip(tr("Playback speed"));
    row->addWidget(m_playButton);
    row->addWidget(m_slider, 1);
    row->addWidget(m_speed);
    v->addLayout(row);
    m_playbackStatus = new QLabel(w);
    m_playbackStatus->setObjectName(QStringLiteral("playbackStatus"));
    v->addWidget(m_playbackStatus);
    return w;
}

void SipPuffView::loadSetupIntoControls()
{
    const SipPuffParams &p = m_document->setup().sipPuff;
    const std::pair<CheckedSpinBox *, double> values[] = {
        {m_fullScale, p.fullScale}, {m_threshold, p.threshold * 100.0}, {m_hysteresis, p.hysteresis * 100.0},
        {m_short, p.shortS}, {m_medium, p.mediumS}, {m_long, p.longS},
        {m_tolerance, p.toleranceS}, {m_minGap, p.minGapS}, {m_baseline, p.baselineTimeConstantS}};
    for (const auto &[box, value] : values) {
        if (decoderShows(box, value))
            continue; // a wrong entry being corrected stays
        const QSignalBlocker block(box);
        box->setValue(value);
    }
    updateWrongEntries();
}

QStringList SipPuffView::problemsOf(std::initializer_list<const CheckedSpinBox *> boxes) const
{
    QStringList out;
    for (const CheckedSpinBox *b : boxes)
        if (const auto e = b->problem())
            out << *e;
    return out;
}

QStringList SipPuffView::decoderProblems() const
{
    return problemsOf({m_fullScale, m_threshold, m_hysteresis, m_short, m_medium, m_long, m_tolerance, m_minGap,
                       m_baseline});
}

QStringList SipPuffView::sourceProblems() const
{
    QStringList lines;
    for (const QString &e : problemsOf({m_pulseHeight, m_noise}))
        lines << tr("%1 Not used: the sequence keeps the last valid value.").arg(e);
    return lines;
}

void SipPuffView::updateWrongEntries()
{
    const QStringList wrong = decoderProblems();
    QStringList lines;
    for (const QString &e : wrong)
        lines << tr("%1 Not used: the decoder keeps the last valid value.").arg(e);
    showError(m_decoderError, lines.join(QLatin1Char('\n')));
    m_document->setWrongEntries(this, wrong);
    if (m_sourceError && !m_live)
        showError(m_sourceError, sourceProblems().join(QLatin1Char('\n')));
}

void SipPuffView::applyDecoderControls()
{
    SipPuffParams p;
    p.fullScale = m_fullScale->value();
    p.threshold = m_threshold->value() / 100.0;
    p.hysteresis = m_hysteresis->value() / 100.0;
    p.shortS = m_short->value();
    p.mediumS = m_medium->value();
    p.longS = m_long->value();
    p.toleranceS = m_tolerance->value();
    p.minGapS = m_minGap->value();
    p.baselineTimeConstantS = m_baseline->value();
    if (auto e = validateSipPuffParams(p)) {
        QStringList lines;
        for (const QString &w : decoderProblems())
            lines << tr("%1 Not used: the decoder keeps the last valid value.").arg(w);
        lines << tr("Not applied: %1").arg(*e);
        showError(m_decoderError, lines.join(QLatin1Char('\n')));
        return;
    }
    updateWrongEntries();
    ChairSetup s = m_document->setup();
    s.sipPuff = p;
    m_document->setSetup(s);
}

void SipPuffView::scheduleRefresh()
{
    m_refreshTimer->start();
}

FlowSynthesisParams SipPuffView::synthesisParams() const
{
    FlowSynthesisParams p;
    p.decoder = m_document->setup().sipPuff;
    p.amplitudeFraction = m_pulseHeight->value() / 100.0;
    p.noiseFraction = m_noise->value() / 100.0;
    p.tailS = SequenceTailS;
    return p;
}

void SipPuffView::refresh()
{
    m_refreshTimer->stop();
    if (m_live)
        return; // the live ticks decode as they go
    const QStringList fieldProblems = sourceProblems();
    showError(m_sourceError, fieldProblems.join(QLatin1Char('\n')));
    if (m_source == Source::Sequence) {
        m_sourceLabel->setText(tr("Source: the command sequence"));
        const CommandListResult list = parseCommandList(m_sequence->text());
        FlowSynthesisResult flow;
        if (list.error.isEmpty())
            flow = synthesizeFlow(list.commands, synthesisParams());
        const QString error = list.error.isEmpty() ? flow.error : list.error;
        if (!error.isEmpty()) {
            showError(m_sourceError, (QStringList(fieldProblems) << error).join(QLatin1Char('\n')));
            m_recording = {};
        } else {
            m_recording = {flow.tS, flow.flow};
        }
    } else {
        m_sourceLabel->setText(tr("Source: the recording %1").arg(m_recordingName));
    }
    decodeAndSimulate();
}

void SipPuffView::decodeAndSimulate()
{
    const ChairSetup &setup = m_document->setup();
    m_decoded = {};
    m_drive = {};
    showError(m_driveError, QString());
    if (m_recording.tS.size() >= 2) {
        ChairStudySpec spec; // the decoder and the trajectory of the chair study
        spec.setup = setup;
        applyProfile(spec, activeProfileOf(setup)); // its deceleration, tremor damping and turning rule
        spec.braking.reset();
        spec.loops = false;
        spec.motionCommands.clear();
        spec.flowTimeS = m_recording.tS;
        spec.flow = m_recording.flow;
        spec.driveDurationS = std::max(m_recording.tS.back(), 0.1);
        const ChairStudyResult study = runChairStudy(spec);
        if (study.decoded)
            m_decoded = *study.decoded;
        if (!m_decoded.error.isEmpty())
            showError(m_sourceError, m_decoded.error);
        if (!study.ok()) {
            showError(m_driveError, tr("No trajectory: %1").arg(study.error));
        } else {
            m_drive = *study.drive;
            if (!m_drive.error.isEmpty())
                showError(m_driveError, tr("No trajectory: %1").arg(m_drive.error));
        }
    }
    m_saveButton->setEnabled(m_recording.tS.size() >= 2);
    drawTimeline();
    fillPulseTable();
    showTrajectory();
}

void SipPuffView::drawTimeline()
{
    m_timeline->clear();
    const auto &t = m_recording.tS;
    if (t.size() < 2) {
        m_timeline->finish();
        return;
    }
    const SipPuffParams &sp = m_document->setup().sipPuff;
    const double on = sp.threshold * sp.fullScale;
    const double off = (sp.threshold - sp.hysteresis) * sp.fullScale;
    double peak = on;
    for (double f : m_recording.flow)
        peak = std::max(peak, std::abs(f));
    const QColor puffColor(200, 60, 40), sipColor(120, 60, 190);
    // The sensor's full scale keeps the pulses' height in proportion (and room for the legend).
    const QString fullScale = tr("Full scale (±)"), sipFullScale = tr("Full scale (sip)");
    m_timeline->addLevel(fullScale, sp.fullScale, t.front(), t.back(), QColor(140, 140, 140), ResponsePlot::Style::Dotted);
    m_timeline->addLevel(sipFullScale, -sp.fullScale, t.front(), t.back(), QColor(140, 140, 140), ResponsePlot::Style::Dotted);
    m_timeline->hideFromLegend(sipFullScale);
    const QString sipBand = tr("Sip: release level to threshold");
    m_timeline->addBand(tr("Release level to threshold"), off, on, t.front(), t.back(), puffColor);
    m_timeline->addBand(sipBand, -on, -off, t.front(), t.back(), sipColor);
    m_timeline->hideFromLegend(sipBand);

    // The three windows after each pulse's start: where its end has to fall.
    auto shadeWindows = [&](double startS, PulseKind kind, std::optional<double> matchedCentre) {
        const double sign = kind == PulseKind::Puff ? 1.0 : -1.0;
        for (double centre : {sp.shortS, sp.mediumS, sp.longS}) {
            const bool matched = matchedCentre && *matchedCentre == centre;
            m_timeline->addShade(startS + centre - sp.toleranceS, startS + centre + sp.toleranceS, 0.0, sign * peak,
                                 matched ? QColor(40, 170, 70, 80) : QColor(120, 120, 120, 28));
        }
    };
    std::vector<double> cx, cy, rx, ry;
    for (const DecodedCommand &c : m_decoded.commands) {
        const double sign = c.kind == PulseKind::Puff ? 1.0 : -1.0;
        const double centre = c.command == DriveCommand::Stop                                    ? sp.shortS
                              : c.command == DriveCommand::Forward || c.command == DriveCommand::Left ? sp.mediumS
                                                                                                  : sp.longS;
        shadeWindows(c.startS, c.kind, centre);
        m_timeline->addText(driveCommandName(c.command), c.startS + c.durationS / 2, sign * on / 2, QColor(20, 110, 40));
        cx.push_back(c.tS);
        cy.push_back(sign * off);
    }
    for (const RejectedPulse &r : m_decoded.rejected) {
        const double sign = r.kind == PulseKind::Puff ? 1.0 : -1.0;
        shadeWindows(r.startS, r.kind, std::nullopt);
        m_timeline->addText(tr("✗ rejected"), r.startS + r.durationS / 2, sign * on / 2, QColor(180, 30, 30));
        rx.push_back(r.startS + r.durationS);
        ry.push_back(sign * off);
    }
    m_timeline->addSeries(tr("Flow"), t, m_recording.flow, QColor(30, 90, 200));
    if (!cx.empty())
        m_timeline->addSeries(tr("Decoded (when known)"), cx, cy, QColor(20, 140, 50), ResponsePlot::Style::Points);
    if (!rx.empty()) {
        const QString rejected = tr("Rejected pulses (end)");
        m_timeline->addSeries(rejected, rx, ry, QColor(200, 30, 30), ResponsePlot::Style::Points);
        m_timeline->hideFromLegend(rejected);
    }
    m_timeline->finish();
}

void SipPuffView::fillPulseTable()
{
    struct Row {
        double startS, durationS;
        PulseKind kind;
        QString result, reason;
        bool rejected;
    };
    std::vector<Row> rows;
    const QLocale locale;
    for (const DecodedCommand &c : m_decoded.commands)
        rows.push_back({c.startS, c.durationS, c.kind, driveCommandName(c.command),
                        tr("known at %1 s").arg(locale.toString(c.tS, 'f', 2)), false});
    for (const RejectedPulse &r : m_decoded.rejected)
        rows.push_back({r.startS, r.durationS, r.kind, tr("rejected"), r.reason, true});
    std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) { return a.startS < b.startS; });
    m_pulseTable->setRowCount(int(rows.size()));
    for (int i = 0; i < int(rows.size()); ++i) {
        const Row &r = rows[std::size_t(i)];
        const QStringList cells{locale.toString(r.startS, 'f', 2), locale.toString(r.durationS, 'f', 2),
                                r.kind == PulseKind::Puff ? tr("puff") : tr("sip"), r.result, r.reason};
        for (int c = 0; c < cells.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (r.rejected)
                item->setForeground(QColor(180, 30, 30));
            item->setToolTip(cells[c]);
            m_pulseTable->setItem(i, c, item);
        }
    }
    for (int c = 0; c < 4; ++c)
        m_pulseTable->resizeColumnToContents(c);
    m_pulseTable->resizeRowsToContents();

    QString summary = tr("Commands decoded: %1; pulses rejected: %2")
                          .arg(m_decoded.commands.size())
                          .arg(m_decoded.rejected.size());
    if (!m_drive.trace.empty()) {
        const Pose &end = m_drive.finalPose;
        summary += QStringLiteral(". ")
                   + tr("The chair ends at x = %1 m, y = %2 m, heading %3°, after %4 m of path.")
                         .arg(locale.toString(end.xM, 'f', 2), locale.toString(end.yM, 'f', 2),
                              locale.toString(std::round(end.headingRad * 180.0 / std::numbers::pi) + 0.0, 'f', 0),
                              locale.toString(m_drive.distanceM, 'f', 2));
    }
    m_summary->setText(summary);
}

void SipPuffView::showTrajectory()
{
    std::vector<double> t;
    std::vector<Pose> poses;
    t.reserve(m_drive.trace.size());
    poses.reserve(m_drive.trace.size());
    for (const DriveSample &s : m_drive.trace) {
        t.push_back(s.tS);
        poses.push_back(s.pose);
    }
    m_floorPlan->setPath(t, poses, m_document->setup().chair.geometry.trackWidthM);
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, std::max(0, int(poses.size()) - 1));
    if (m_live)
        m_playTimeS = t.empty() ? 0.0 : t.back();
    setPlaybackTimeS(t.empty() ? 0.0 : std::min(m_playTimeS, t.back()));
}

void SipPuffView::setPlaybackTimeS(double tS)
{
    m_playTimeS = tS;
    m_floorPlan->setTimeS(tS);
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(int(m_floorPlan->currentIndex()));
    }
    const QLocale locale;
    if (m_drive.trace.empty()) {
        m_playbackStatus->setText(tr("No trajectory."));
        return;
    }
    const DriveSample &s = m_drive.trace[m_floorPlan->currentIndex()];
    QString command = tr("none yet");
    for (const DecodedCommand &c : m_decoded.commands)
        if (c.tS <= s.tS)
            command = driveCommandName(c.command);
    auto shown = [&](double v) { return locale.toString(std::abs(v) < 0.005 ? 0.0 : v, 'f', 2); }; // no "-0.00"
    m_playbackStatus->setText(tr("t = %1 s   V = %2 m/s   W = %3 rad/s   command: %4")
                                  .arg(locale.toString(s.tS, 'f', 2), shown(s.measured.vMS), shown(s.measured.wRadS), command));
}

void SipPuffView::showPlaybackIndex(int index)
{
    if (index >= 0 && std::size_t(index) < m_drive.trace.size())
        setPlaybackTimeS(m_drive.trace[std::size_t(index)].tS);
}

void SipPuffView::setPlaying(bool on)
{
    if (on && (m_drive.trace.empty() || m_live)) {
        const QSignalBlocker block(m_playButton);
        m_playButton->setChecked(false);
        return;
    }
    if (on) {
        if (m_playTimeS >= m_drive.trace.back().tS)
            setPlaybackTimeS(0.0);
        m_playClock.start();
        m_playTimer->start();
    } else {
        m_playTimer->stop();
    }
    const QSignalBlocker block(m_playButton);
    m_playButton->setChecked(on);
    m_playButton->setText(on ? tr("&Pause") : tr("&Play"));
}

void SipPuffView::playTick()
{
    const double dt = double(m_playClock.restart()) / 1000.0 * m_speed->currentData().toDouble();
    if (m_drive.trace.empty()) {
        setPlaying(false);
        return;
    }
    const double endS = m_drive.trace.back().tS;
    setPlaybackTimeS(std::min(endS, m_playTimeS + dt));
    if (m_playTimeS >= endS)
        setPlaying(false);
}

std::optional<QString> SipPuffView::loadRecording(const QString &path)
{
    const io::FlowRecordingReadResult r = io::readFlowRecording(path);
    if (!r.recording)
        return r.error;
    if (m_live)
        setLive(false);
    m_recording = *r.recording;
    if (m_recording.unit == io::FlowUnit::Hpa) { // the calibration's recording: into the sensor units the decoder reads
        const double rawFullScale = m_document->setup().sipPuff.fullScale;
        const double hpaFullScale = wheelchair::activeProfileOf(m_document->setup()).pressure.sensorFullScaleHpa;
        for (double &x : m_recording.flow)
            x = wheelchair::rawOfPressureHpa(x, rawFullScale, hpaFullScale);
        m_recording.unit = io::FlowUnit::Flow;
    }
    m_recordingName = QFileInfo(path).fileName();
    m_source = Source::Recording;
    m_playTimeS = 0.0;
    refresh();
    return std::nullopt;
}

std::optional<QString> SipPuffView::saveRecording(const QString &path) const
{
    if (m_recording.tS.size() < 2)
        return tr("There is no flow to save yet: enter a sequence, load a recording or drive live.");
    return io::writeFlowRecording(path, m_recording);
}

void SipPuffView::setLiveClock(std::function<double()> nowS)
{
    m_liveClock = std::move(nowS);
}

void SipPuffView::setLive(bool on)
{
    if (on == m_live.has_value())
        return;
    if (on) {
        setPlaying(false);
        m_refreshTimer->stop();
        m_live.emplace(synthesisParams());
        m_liveStartS = m_liveClock();
        m_liveKey = 0;
        m_liveSimulatedAtS = -1.0;
        m_source = Source::Live;
        m_livePad->setEnabled(true);
        m_livePad->setFocus();
        liveTick();
        m_liveTimer->start();
    } else {
        m_live->setBreath(LiveFlowSource::Breath::None, m_liveClock() - m_liveStartS);
        m_recording = {m_live->tS(), m_live->flow()};
        m_live.reset();
        m_liveTimer->stop();
        m_livePad->setEnabled(false);
        m_livePad->setStyleSheet(QString());
        m_source = Source::Recording;
        m_recordingName = tr("of the live drive");
        refresh();
    }
    const QSignalBlocker block(m_liveButton);
    m_liveButton->setChecked(on);
}

void SipPuffView::liveTick()
{
    if (!m_live)
        return;
    const double nowS = m_liveClock() - m_liveStartS;
    m_live->advanceTo(nowS);
    m_recording = {m_live->tS(), m_live->flow()};
    const std::size_t before = m_decoded.commands.size();
    m_decoded = decodeSipPuff(m_recording.tS, m_recording.flow, m_document->setup().sipPuff);
    if (m_decoded.commands.size() != before || nowS - m_liveSimulatedAtS >= LiveSimulateEveryS) {
        m_liveSimulatedAtS = nowS;
        decodeAndSimulate();
    } else {
        drawTimeline();
    }
    m_sourceLabel->setText(tr("Source: live keyboard drive, %1 s recorded").arg(QLocale().toString(nowS, 'f', 1)));
}

void SipPuffView::setBreath(LiveFlowSource::Breath breath)
{
    m_live->setBreath(breath, m_liveClock() - m_liveStartS);
    m_livePad->setStyleSheet(breath == LiveFlowSource::Breath::Puff ? QStringLiteral("background: #f6c3b8;")
                             : breath == LiveFlowSource::Breath::Sip ? QStringLiteral("background: #d6c6f0;")
                                                                     : QString());
    m_livePad->setText(breath == LiveFlowSource::Breath::Puff ? tr("Puffing…")
                       : breath == LiveFlowSource::Breath::Sip ? tr("Sipping…")
                                                               : tr("Hold ↑ or P to puff, ↓ or S to sip"));
    liveTick();
}

bool SipPuffView::handleLiveKey(QKeyEvent *event)
{
    if (!m_live)
        return false;
    const int key = event->key();
    const bool puffKey = key == Qt::Key_Up || key == Qt::Key_P;
    const bool sipKey = key == Qt::Key_Down || key == Qt::Key_S;
    if (!puffKey && !sipKey)
        return false;
    if (!event->isAutoRepeat()) {
        if (event->type() == QEvent::KeyPress) {
            m_liveKey = key;
            setBreath(puffKey ? LiveFlowSource::Breath::Puff : LiveFlowSource::Breath::Sip);
        } else if (key == m_liveKey) {
            m_liveKey = 0;
            setBreath(LiveFlowSource::Breath::None);
        }
    }
    event->accept();
    return true;
}

void SipPuffView::keyPressEvent(QKeyEvent *event)
{
    if (!handleLiveKey(event))
        QWidget::keyPressEvent(event);
}

void SipPuffView::keyReleaseEvent(QKeyEvent *event)
{
    if (!handleLiveKey(event))
        QWidget::keyReleaseEvent(event);
}

bool SipPuffView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_livePad) {
        // The pad's own keys: the scroll area around it would take the arrows for scrolling.
        if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease)
            return handleLiveKey(static_cast<QKeyEvent *>(event));
        // Losing the keyboard while a key is held would never deliver its release: end the breath.
        if (event->type() == QEvent::FocusOut && m_live && m_liveKey != 0) {
            m_liveKey = 0;
            setBreath(LiveFlowSource::Breath::None);
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace rehab::widgets
