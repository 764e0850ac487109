// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair's Device view: connect to the DSP (or the virtual chair), push with read-back, read, live telemetry.
#include "widgets/device/dsp_panel.h"

#include "core/device/audit_log.h"
#include "core/io/chair_file.h"
#include "core/wheelchair/chair_study.h"
#include "widgets/device/frame_console.h"
#include "widgets/device/port_combo.h"
#include "widgets/device/pressure_calibration.h"
#include "widgets/plot/strip_chart.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <vector>

namespace rehab::widgets {

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {
constexpr int ConsoleMaxBlocks = 3000;
constexpr int ProgressRedrawMs = 40;
const char *const GoodColor = "#1b7a1b";
const char *const BadColor = "#b00020";
const QColor DiffBackground(255, 224, 224);

QString colored(const char *color, const QString &text, bool bold = false)
{
    return QStringLiteral("<span style='color:%1'>%2%3%4</span>")
        .arg(QLatin1String(color), bold ? QStringLiteral("<b>") : QString(), text.toHtmlEscaped(),
             bold ? QStringLiteral("</b>") : QString());
}

QString hex8(std::uint32_t v)
{
    return QStringLiteral("%1").arg(v, 8, 16, QLatin1Char('0'));
}

/// The parameter in words a clinician or an engineer reads.
QString paramWords(const ParamSpec &p)
{
    const QByteArray k(p.key);
    if (k == "wheel_radius_m") return DspPanel::tr("drive wheel radius");
    if (k == "track_width_m") return DspPanel::tr("distance between the drive wheels");
    if (k == "gear_ratio") return DspPanel::tr("gear ratio (motor turns per wheel turn)");
    if (k == "left_kp") return DspPanel::tr("left speed loop Kp");
    if (k == "left_ki") return DspPanel::tr("left speed loop Ki");
    if (k == "left_kd") return DspPanel::tr("left speed loop Kd");
    if (k == "left_ts_s") return DspPanel::tr("left speed loop sampling time");
    if (k == "right_kp") return DspPanel::tr("right speed loop Kp");
    if (k == "right_ki") return DspPanel::tr("right speed loop Ki");
    if (k == "right_kd") return DspPanel::tr("right speed loop Kd");
    if (k == "right_ts_s") return DspPanel::tr("right speed loop sampling time");
    if (k == "max_speed_m_s") return DspPanel::tr("top speed");
    if (k == "max_turn_rate_rad_s") return DspPanel::tr("top turn rate");
    if (k == "max_accel_m_s2") return DspPanel::tr("acceleration limit");
    if (k == "max_ang_accel_rad_s2") return DspPanel::tr("angular acceleration limit");
    if (k == "pwm_limit_v") return DspPanel::tr("largest motor voltage");
    if (k == "cruise_speed_m_s") return DspPanel::tr("speed after \"forward\"");
    if (k == "reverse_speed_m_s") return DspPanel::tr("speed after \"backward\"");
    if (k == "turn_rate_rad_s") return DspPanel::tr("turn rate after \"left\" or \"right\"");
    if (k == "sp_full_scale") return DspPanel::tr("flow sensor full scale");
    if (k == "sp_threshold") return DspPanel::tr("sip-and-puff threshold");
    if (k == "sp_hysteresis") return DspPanel::tr("sip-and-puff hysteresis");
    if (k == "sp_short_ms") return DspPanel::tr("short pulse (stop)");
    if (k == "sp_medium_ms") return DspPanel::tr("medium pulse (forward, left)");
    if (k == "sp_long_ms") return DspPanel::tr("long pulse (backward, right)");
    if (k == "sp_tolerance_ms") return DspPanel::tr("pulse duration tolerance");
    if (k == "sp_min_gap_ms") return DspPanel::tr("dips shorter than this belong to the pulse");
    return QString::fromLatin1(p.key);
}

QString unitWords(const ParamSpec &p)
{
    const QByteArray u(p.unit);
    if (u == "sensor units") return DspPanel::tr("sensor units");
    if (u == "fraction") return DspPanel::tr("of full scale");
    if (u == "-") return QString();
    return QString::fromLatin1(p.unit);
}

QString commandWords(std::uint8_t command)
{
    switch (command) {
    case 0: return DspPanel::tr("Stop");
    case 1: return DspPanel::tr("Forward");
    case 2: return DspPanel::tr("Backward");
    case 3: return DspPanel::tr("Left");
    case 4: return DspPanel::tr("Right");
    }
    return QStringLiteral("?");
}

QString number(double v)
{
    return QLocale().toString(v, 'g', 7);
}

QTableWidget *paramTableWidget(const QStringList &headers, QWidget *parent)
{
    auto *t = new QTableWidget(0, int(headers.size()), parent);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(false);
    t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < headers.size(); ++c)
        t->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    // Long names ("distance between the drive wheels (m)") wrap onto a second line instead of being cut off.
    t->setWordWrap(true);
    t->setTextElideMode(Qt::ElideNone);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return t;
}

/// One cell of a parameter table as it should read.
struct Cell {
    QString text;
    Qt::Alignment align = Qt::AlignLeft | Qt::AlignVCenter;
    bool highlight = false; ///< DiffBackground
    bool bold = false;
    QString toolTip;
};

/// Brings a parameter table to the cells given, touching only the cells that change, with the rows and columns
/// measured once at the end and only when something changed. While a header section follows its contents, every cell
/// set re-measures every row (text layout of each wrapped name): 27 rows x 4 cells held the GUI thread ~100 ms at the
/// end of each push; and a table refilled with the same values repainted all of itself (~9 ms) at every push.
class TableRefill {
public:
    explicit TableRefill(QTableWidget *table) : m_table(table) {}
    ~TableRefill()
    {
        if (!m_fixed)
            return;
        QHeaderView *h = m_table->horizontalHeader();
        for (int c = 0; c < h->count(); ++c)
            h->setSectionResizeMode(c, m_columnModes[std::size_t(c)]);
        m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    }
    TableRefill(const TableRefill &) = delete;
    TableRefill &operator=(const TableRefill &) = delete;

    void setRowCount(int rows)
    {
        if (m_table->rowCount() == rows)
            return;
        fixSections();
        m_table->setRowCount(rows);
    }
    void set(int row, int column, const Cell &cell)
    {
        QTableWidgetItem *i = m_table->item(row, column);
        const QBrush background = cell.highlight ? QBrush(DiffBackground) : QBrush();
        QFont font = m_table->font();
        font.setBold(cell.bold);
        if (i && i->text() == cell.text && i->textAlignment() == int(cell.align) && i->background() == background
            && i->font() == font && i->toolTip() == cell.toolTip)
            return;
        fixSections();
        if (!i) {
            i = new QTableWidgetItem;
            i->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            m_table->setItem(row, column, i);
        }
        i->setText(cell.text);
        i->setTextAlignment(cell.align);
        i->setBackground(background);
        i->setFont(font);
        i->setToolTip(cell.toolTip);
    }

private:
    void fixSections()
    {
        if (m_fixed)
            return;
        m_fixed = true;
        QHeaderView *h = m_table->horizontalHeader();
        for (int c = 0; c < h->count(); ++c)
            m_columnModes.push_back(h->sectionResizeMode(c));
        for (int c = 0; c < h->count(); ++c)
            if (m_columnModes[std::size_t(c)] == QHeaderView::ResizeToContents)
                h->setSectionResizeMode(c, QHeaderView::Fixed);
        m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    }

    QTableWidget *m_table;
    bool m_fixed = false;
    std::vector<QHeaderView::ResizeMode> m_columnModes;
};

/// "left speed loop Kp (left_kp, V/(rad/s))": the words, the protocol's key and the unit.
QString paramLabel(const ParamSpec &p)
{
    const QString unit = unitWords(p);
    return unit.isEmpty() ? DspPanel::tr("%1 (%2)").arg(paramWords(p), QString::fromLatin1(p.key))
                          : DspPanel::tr("%1 (%2, %3)").arg(paramWords(p), QString::fromLatin1(p.key), unit);
}

/// The first cell of a table row: the words and the unit, the key in the tooltip.
Cell paramCell(const ParamSpec &p)
{
    const QString unit = unitWords(p);
    Cell c;
    c.text = unit.isEmpty() ? paramWords(p) : DspPanel::tr("%1 (%2)").arg(paramWords(p), unit);
    c.toolTip = paramLabel(p);
    return c;
}

Cell textCell(const QString &text, Qt::Alignment align = Qt::AlignLeft | Qt::AlignVCenter)
{
    Cell c;
    c.text = text;
    c.align = align;
    return c;
}

Cell numberCell(double v)
{
    Cell c;
    c.text = number(v);
    c.align = Qt::AlignRight | Qt::AlignVCenter;
    return c;
}
} // namespace

DspPanel::DspPanel(ChairDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("dspPanel"));

    // --- the chair: port, connect, identity ---------------------------------------------------------
    m_ports = new PortCombo(QStringLiteral("device/wheelchairRecentPorts"), QStringLiteral("wheelchair"), this);
    m_ports->setObjectName(QStringLiteral("portCombo"));
    m_ports->setToolTip(tr("The serial port of the chair's DSP, or the virtual wheelchair to try everything without "
                           "hardware. Any path can be typed in: the link of a running \"rehabctl devsim wheelchair\", "
                           "or /dev/ttyUSB0."));
    m_refresh = new QPushButton(tr("Re&fresh"), this);
    m_refresh->setObjectName(QStringLiteral("refreshPortsButton"));
    m_refresh->setToolTip(tr("Look again for serial ports (after plugging the cable in)."));
    connect(m_refresh, &QPushButton::clicked, this, &DspPanel::refreshPorts);
    m_connect = new QPushButton(tr("&Connect"), this);
    m_connect->setObjectName(QStringLiteral("connectButton"));
    connect(m_connect, &QPushButton::clicked, this, &DspPanel::connectChair);
    m_disconnect = new QPushButton(tr("&Disconnect"), this);
    m_disconnect->setObjectName(QStringLiteral("disconnectButton"));
    connect(m_disconnect, &QPushButton::clicked, this, &DspPanel::disconnectChair);
    m_identity = new QLabel(this);
    m_identity->setObjectName(QStringLiteral("identityLabel"));
    m_identity->setWordWrap(true);
    m_identity->setTextFormat(Qt::RichText);
    m_identity->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *chairBox = new QGroupBox(tr("Chair"), this);
    auto *cg = new QGridLayout(chairBox);
    cg->addWidget(m_ports, 0, 0, 1, 2);
    cg->addWidget(m_refresh, 0, 2);
    cg->addWidget(m_connect, 1, 0);
    cg->addWidget(m_disconnect, 1, 1);
    cg->addWidget(m_identity, 2, 0, 1, 3);
    cg->setColumnStretch(0, 1);
    cg->setColumnStretch(1, 1);

    // --- parameters: push, read, results ----------------------------------------------------------------
    m_push = new QPushButton(tr("&Push to chair..."), this);
    m_push->setObjectName(QStringLiteral("pushButton"));
    m_push->setToolTip(tr("Write the workbench's %1 parameters to the chair, check each value it answers, commit them "
                          "to its flash and compare the hashes.")
                           .arg(paramTable().size()));
    connect(m_push, &QPushButton::clicked, this, &DspPanel::push);
    m_read = new QPushButton(tr("&Read from chair"), this);
    m_read->setObjectName(QStringLiteral("readButton"));
    m_read->setToolTip(tr("Read every parameter the chair holds and show it next to the workbench's values."));
    connect(m_read, &QPushButton::clicked, this, &DspPanel::readFromChair);
    m_useChair = new QPushButton(tr("&Use the chair's values"), this);
    m_useChair->setObjectName(QStringLiteral("useChairValuesButton"));
    m_useChair->setToolTip(tr("Replace the workbench's parameters by the values read from the chair."));
    connect(m_useChair, &QPushButton::clicked, this, &DspPanel::useChairValues);

    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("pushProgress"));
    m_progress->setFormat(tr("%v of %m answers"));
    QSizePolicy keepRow = m_progress->sizePolicy();
    keepRow.setRetainSizeWhenHidden(true); // shown and hidden with each push: the row keeps its layout
    m_progress->setSizePolicy(keepRow);
    m_progress->setVisible(false);
    m_result = new QLabel(this);
    m_result->setObjectName(QStringLiteral("resultLabel"));
    m_result->setWordWrap(true);
    m_result->setTextFormat(Qt::RichText);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_hashes = new QLabel(this);
    m_hashes->setObjectName(QStringLiteral("hashLabel"));
    m_hashes->setWordWrap(true);
    m_hashes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // The result and the hashes keep their room from one push to the next ("Pushing..." is one line, the verdict
    // two or three): a label that changes height moves the table below it, which then repaints all of itself.
    for (auto [label, lines] : {std::pair{m_result, 3}, std::pair{m_hashes, 2}}) {
        label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        label->setMinimumHeight(lines * label->fontMetrics().lineSpacing() + 2 * label->margin());
    }

    m_pushTable = paramTableWidget({tr("Parameter"), tr("Sent"), tr("Held"), tr("OK")}, this);
    m_pushTable->setObjectName(QStringLiteral("pushResultsTable"));
    m_compareTable = paramTableWidget({tr("Parameter"), tr("Workbench"), tr("Chair")}, this);
    m_compareTable->setObjectName(QStringLiteral("compareTable"));
    m_tables = new QStackedWidget(this);
    m_tables->addWidget(m_pushTable);
    m_tables->addWidget(m_compareTable);

    auto *paramBox = new QGroupBox(tr("Parameters"), this);
    auto *pv = new QVBoxLayout(paramBox);
    auto *pb = new QHBoxLayout;
    pb->addWidget(m_push);
    pb->addWidget(m_read);
    pb->addWidget(m_progress, 1);
    pv->addLayout(pb);
    pv->addWidget(m_result);
    pv->addWidget(m_hashes);
    pv->addWidget(m_tables, 1);
    pv->addWidget(m_useChair);

    // --- live telemetry -----------------------------------------------------------------------------------
    m_telemetry = new QPushButton(tr("Start &telemetry"), this);
    m_telemetry->setObjectName(QStringLiteral("telemetryButton"));
    m_telemetry->setCheckable(true);
    m_telemetry->setToolTip(tr("The chair sends its wheel speeds, references, PWM duty and flow sensor %1 times a "
                               "second.")
                                .arg(1000 / TelemetryPeriodMs));
    connect(m_telemetry, &QPushButton::toggled, this, &DspPanel::setTelemetry);
    m_rate = new QLabel(this);
    m_rate->setObjectName(QStringLiteral("telemetryRateLabel"));
    m_counters = new QLabel(this);
    m_counters->setObjectName(QStringLiteral("telemetryCountersLabel"));
    m_lastCommand = new QLabel(this);
    m_lastCommand->setObjectName(QStringLiteral("lastCommandLabel"));
    m_telemetryStatus = new QLabel(this);
    m_telemetryStatus->setObjectName(QStringLiteral("telemetryStatusLabel"));
    m_telemetryStatus->setWordWrap(true);
    m_telemetryStatus->setTextFormat(Qt::RichText);

    const QString timeLabel = tr("chair time (s)");
    m_leftPlot = new StripChart(this);
    m_leftPlot->setObjectName(QStringLiteral("leftWheelPlot"));
    m_leftPlot->setAxisLabels(timeLabel, tr("left wheel (rad/s)"));
    m_leftPlot->addSeries(tr("reference"), QColor(120, 120, 120), StripChart::Style::Dashed);
    m_leftPlot->addSeries(tr("measured"), QColor(0x15, 0x5d, 0xc0));
    m_rightPlot = new StripChart(this);
    m_rightPlot->setObjectName(QStringLiteral("rightWheelPlot"));
    m_rightPlot->setAxisLabels(timeLabel, tr("right wheel (rad/s)"));
    m_rightPlot->addSeries(tr("reference"), QColor(120, 120, 120), StripChart::Style::Dashed);
    m_rightPlot->addSeries(tr("measured"), QColor(0xc0, 0x5a, 0x15));
    m_dutyPlot = new StripChart(this);
    m_dutyPlot->setObjectName(QStringLiteral("dutyPlot"));
    m_dutyPlot->setAxisLabels(timeLabel, tr("PWM duty"));
    m_dutyPlot->addSeries(tr("left"), QColor(0x15, 0x5d, 0xc0));
    m_dutyPlot->addSeries(tr("right"), QColor(0xc0, 0x5a, 0x15));
    m_dutyPlot->setMinimumYRange(-0.2, 0.2);
    m_flowPlot = new StripChart(this);
    m_flowPlot->setObjectName(QStringLiteral("flowPlot"));
    m_flowPlot->setAxisLabels(timeLabel, tr("flow (sensor units)"));
    m_flowPlot->addSeries(tr("flow"), QColor(0x2a, 0x8a, 0x2a));
    m_flowPlot->addSeries(tr("decoded command"), QColor(0x80, 0x30, 0xa0), StripChart::Style::Steps, true);
    m_flowPlot->setRightAxis(tr("command"), {{0, commandWords(0)}, {1, commandWords(1)}, {2, commandWords(2)}, {3, commandWords(3)},
                                             {4, commandWords(4)}},
                             -0.3, 5.9); // room above "right" for the legend
    for (StripChart *p : {m_leftPlot, m_rightPlot})
        p->setMinimumYRange(-0.5, 0.5);

    // The virtual chair's flow sensor from the GUI.
    m_puff = new QPushButton(tr("&Hold to puff"), this);
    m_puff->setObjectName(QStringLiteral("puffButton"));
    m_puff->setToolTip(tr("Blows into the virtual chair's flow sensor while held: 0.5 s stop, 1 s forward, 1.5 s "
                          "backward."));
    connect(m_puff, &QPushButton::pressed, this, [this] { holdFlow(+1); });
    connect(m_puff, &QPushButton::released, this, &DspPanel::releaseFlow);
    m_sip = new QPushButton(tr("Hold to &sip"), this);
    m_sip->setObjectName(QStringLiteral("sipButton"));
    m_sip->setToolTip(tr("Sucks on the virtual chair's flow sensor while held: 0.5 s stop, 1 s left, 1.5 s right."));
    connect(m_sip, &QPushButton::pressed, this, [this] { holdFlow(-1); });
    connect(m_sip, &QPushButton::released, this, &DspPanel::releaseFlow);
    m_flowHeld = new QLabel(this);
    m_flowHeld->setObjectName(QStringLiteral("flowHeldLabel"));
    m_flowBox = new QGroupBox(tr("Virtual chair's flow sensor"), this);
    auto *fl = new QHBoxLayout(m_flowBox);
    fl->addWidget(m_puff);
    fl->addWidget(m_sip);
    fl->addWidget(m_flowHeld, 1);
    fl->addWidget(new QLabel(tr("Exact pulse:"), this));
    const std::pair<wheelchair::DriveCommand, const char *> pulses[] = {
        {wheelchair::DriveCommand::Forward, "pulseForwardButton"}, {wheelchair::DriveCommand::Backward, "pulseBackwardButton"},
        {wheelchair::DriveCommand::Left, "pulseLeftButton"},       {wheelchair::DriveCommand::Right, "pulseRightButton"},
        {wheelchair::DriveCommand::Stop, "pulseStopButton"}};
    for (const auto &[command, name] : pulses) {
        auto *b = new QPushButton(commandWords(std::uint8_t(command)), this);
        b->setObjectName(QLatin1String(name));
        b->setToolTip(tr("Sends the pulse of this command, of exactly its window's duration."));
        connect(b, &QPushButton::clicked, this, [this, c = command] {
            if (m_chair)
                m_chair->sendPulse(c);
        });
        fl->addWidget(b);
    }

    auto *telemetryBox = new QGroupBox(tr("Live telemetry (last %1 s)").arg(int(PlotWindowS)), this);
    auto *tv = new QVBoxLayout(telemetryBox);
    auto *th = new QHBoxLayout;
    th->addWidget(m_telemetry);
    th->addSpacing(12);
    th->addWidget(m_rate);
    th->addSpacing(12);
    th->addWidget(m_counters);
    th->addSpacing(12);
    th->addWidget(m_lastCommand);
    th->addStretch(1);
    tv->addLayout(th);
    tv->addWidget(m_telemetryStatus);
    auto *plotPage = new QWidget(this);
    auto *plots = new QGridLayout(plotPage);
    plots->setContentsMargins(0, 0, 0, 0);
    plots->addWidget(m_leftPlot, 0, 0);
    plots->addWidget(m_rightPlot, 0, 1);
    plots->addWidget(m_dutyPlot, 1, 0);
    plots->addWidget(m_flowPlot, 1, 1);
    // The sip-and-puff calibration: the same telemetry's flow sensor in hPa, the thresholds on it.
    m_calibration = new PressureCalibration(this);
    m_calibration->setObjectName(QStringLiteral("pressureCalibration"));
    if (m_document) {
        const wheelchair::SipPuffParams &sp = m_document->setup().sipPuff;
        m_calibration->setRawFullScale(sp.fullScale);
        m_calibration->setWindows(sp);
        followProfilePressure();
    }
    connect(m_calibration, &PressureCalibration::thresholdsChosen, this, &DspPanel::usePressureThresholds);
    auto *telemetryTabs = new QTabWidget(this);
    telemetryTabs->setObjectName(QStringLiteral("telemetryTabs"));
    telemetryTabs->addTab(plotPage, tr("Wheels and flow"));
    telemetryTabs->addTab(m_calibration, tr("Sip-and-puff calibration (hPa)"));
    tv->addWidget(telemetryTabs, 1);
    tv->addWidget(m_flowBox);

    // --- console ---------------------------------------------------------------------------------------------
    m_consoleToggle = new QToolButton(this);
    m_consoleToggle->setObjectName(QStringLiteral("consoleToggle"));
    m_consoleToggle->setText(tr("Frames exchanged (hex)"));
    m_consoleToggle->setCheckable(true);
    m_consoleToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_consoleToggle->setArrowType(Qt::RightArrow);
    m_consoleToggle->setAutoRaise(true);
    m_console = new FrameConsole(ConsoleMaxBlocks, this);
    m_console->setObjectName(QStringLiteral("deviceConsole"));
    m_console->setMinimumHeight(140);
    m_console->setMaximumHeight(220); // the plots keep most of the height
    m_console->setVisible(false);
    connect(m_consoleToggle, &QToolButton::toggled, this, [this](bool on) {
        m_console->setVisible(on);
        m_consoleToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });

    auto *left = new QVBoxLayout;
    left->addWidget(chairBox);
    left->addWidget(paramBox, 1);
    auto *leftWidget = new QWidget(this);
    leftWidget->setLayout(left);
    left->setContentsMargins(0, 0, 0, 0);
    leftWidget->setMinimumWidth(380);
    leftWidget->setMaximumWidth(460);
    auto *top = new QHBoxLayout;
    top->addWidget(leftWidget);
    top->addWidget(telemetryBox, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addWidget(m_consoleToggle);
    layout->addWidget(m_console);

    attachLink(std::make_unique<DspLink>());
    m_redrawTimer.setInterval(RedrawIntervalMs);
    connect(&m_redrawTimer, &QTimer::timeout, this, &DspPanel::redrawTelemetry);
    if (m_document)
        connect(m_document, &ChairDocument::setupChanged, this, [this] {
            m_calibration->setRawFullScale(m_document->setup().sipPuff.fullScale);
            m_calibration->setWindows(m_document->setup().sipPuff);
            followProfilePressure();
            if (m_deviceValues && m_tables->currentWidget() == m_compareTable)
                showComparison();
        });

    m_result->setText(tr("Not connected."));
    refreshPorts();
    updateState();
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

DspPanel::~DspPanel()
{
    m_redrawTimer.stop();
    m_link->disconnect(this);
    // Stops what runs on the link's thread and waits for it; a push cut short is written to the audit log.
    const LinkShutdown s = m_link->shutdown();
    if (s.wasBusy && m_pushing)
        auditPush(QStringLiteral("interrupted"),
                  tr("The window was closed during the push (%1). %2").arg(s.stage, s.deviceState),
                  QJsonObject{{QStringLiteral("closedDuringPush"), true}, {QStringLiteral("stage"), s.stage}});
    stopVirtualChair();
}

void DspPanel::attachLink(std::unique_ptr<DspLink> link)
{
    m_link = std::move(link);
    connect(m_link.get(), &DspLink::telemetryReceived, this, &DspPanel::addTelemetrySample);
    connect(m_link.get(), &DspLink::exchanged, this, &DspPanel::onExchanged);
    connect(m_link.get(), &DspLink::opFinished, this, &DspPanel::onOpFinished);
    connect(m_link.get(), &DspLink::progress, this, [this](int done, int total) {
        // A bar, not the result's words (a new text re-lays the panel out), and redrawn at most every
        // ProgressRedrawMs: QProgressBar repaints at once on each value, and a push has ~56 answers in ~25 ms.
        if (m_busy && m_pushing && (done == total || !m_progressShown.isValid() || m_progressShown.elapsed() >= ProgressRedrawMs)) {
            m_progress->setMaximum(total);
            m_progress->setValue(done);
            m_progressShown.start();
        }
        emit pushProgress(done, total);
    });
    connect(m_link.get(), &DspLink::linkFailed, this, [this] {
        // Handled once the link's error handler has returned; an operation under way reports it itself first.
        m_linkFailed = true;
        QTimer::singleShot(0, this, &DspPanel::onLinkLost);
    });
}

struct DspPanel::Connection {
    std::unique_ptr<DspLink> link;
    std::unique_ptr<WheelchairVirtualDevice> chair;
    std::unique_ptr<QTemporaryDir> linkDir;
    QString portLabel;
    QString portPath;
    bool connectedVirtual = false;
    bool telemetryOn = false;
    TelemetryRecorder recorder;
    QElapsedTimer hostClock;
    std::optional<ParamValues> deviceValues;
    std::optional<DspPushResult> lastPush;
};

void DspPanel::ConnectionDeleter::operator()(Connection *c) const
{
    delete c;
}

DspPanel::ConnectionHandle DspPanel::takeConnection()
{
    if (m_busy || !m_link->isOpen() || !m_connected)
        return {};
    m_redrawTimer.stop();
    ConnectionHandle c(new Connection);
    m_link->disconnect(this);
    c->link = std::move(m_link);
    c->chair = std::move(m_chair);
    c->linkDir = std::move(m_linkDir);
    c->portLabel = m_portLabel;
    c->portPath = m_portPath;
    c->connectedVirtual = m_connectedVirtual;
    c->telemetryOn = m_telemetryOn;
    c->recorder = m_recorder;
    c->hostClock = m_hostClock;
    c->deviceValues = m_deviceValues;
    c->lastPush = m_lastPush;
    m_connected = false;
    m_telemetryOn = false;
    attachLink(std::make_unique<DspLink>());
    updateState();
    return c;
}

void DspPanel::adoptConnection(ConnectionHandle c)
{
    if (!c || m_busy || m_link->isOpen())
        return;
    stopVirtualChair();
    m_link->disconnect(this);
    m_link->shutdown();
    attachLink(std::move(c->link));
    m_chair = std::move(c->chair);
    m_linkDir = std::move(c->linkDir);
    m_portLabel = c->portLabel;
    m_portPath = c->portPath;
    m_connectedVirtual = c->connectedVirtual;
    m_connected = true;
    m_linkFailed = false;
    m_recorder = c->recorder;
    m_hostClock = c->hostClock;
    m_deviceValues = c->deviceValues;
    m_lastPush = c->lastPush;
    m_telemetryOn = c->telemetryOn;
    {
        const QSignalBlocker block(m_telemetry);
        m_telemetry->setChecked(m_telemetryOn);
    }
    if (m_telemetryOn)
        m_redrawTimer.start();
    showIdentity();
    showResult(true, connectedText(),
               tr("Push the workbench's parameters, read what the chair holds, or start the telemetry."));
    updateState();
}

void DspPanel::auditPush(const QString &result, const QString &message, const QJsonObject &details)
{
    AuditEntry e;
    e.time = QDateTime::currentDateTimeUtc();
    e.action = QStringLiteral("push");
    e.port = m_portPath;
    e.patient = m_pushing ? m_pushing->name : QString();
    e.result = result;
    e.message = message;
    e.details = details;
    e.details.insert(QStringLiteral("device"), QStringLiteral("wheelchair-dsp"));
    e.details.insert(QStringLiteral("virtual"), m_connectedVirtual);
    if (m_pushing) {
        QJsonObject values;
        const auto &table = paramTable();
        for (std::size_t i = 0; i < table.size() && i < m_pushing->values.size(); ++i)
            values.insert(QLatin1String(table[i].key), m_pushing->values[i]);
        e.details.insert(QStringLiteral("parameters"), values);
    }
    if (auto err = appendAuditEntry(e))
        emit statusMessage(tr("The audit log could not be written: %1").arg(*err));
}

QString DspPanel::virtualFlashPath() const
{
    if (!m_virtual.flashPath.isEmpty())
        return m_virtual.flashPath;
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("virtual-wheelchair.flash"));
}

void DspPanel::refreshPorts()
{
    m_ports->refresh(tr("Virtual wheelchair (no hardware needed)"), virtualPortId());
}

bool DspPanel::selectPort(const QString &id)
{
    return m_ports->selectPort(id);
}

bool DspPanel::virtualSelected() const
{
    return m_ports->selectedPort() == virtualPortId();
}

QString DspPanel::connectedText() const
{
    // Not "Connected to %1" with "the virtual wheelchair": Portuguese contracts "a a" to "à".
    return m_connectedVirtual ? tr("Connected to the virtual wheelchair.") : tr("Connected to %1.").arg(m_portLabel);
}

void DspPanel::rememberPort()
{
    if (!m_connectedVirtual)
        m_ports->remember(m_portPath);
}

QString DspPanel::startVirtualChair()
{
    stopVirtualChair();
    if (!m_linkDir || !m_linkDir->isValid())
        m_linkDir = std::make_unique<QTemporaryDir>();
    if (!m_linkDir->isValid()) {
        showResult(false, tr("The virtual wheelchair cannot start."), tr("No temporary folder for its port: %1").arg(m_linkDir->errorString()));
        return {};
    }
    const QString flash = virtualFlashPath();
    QDir().mkpath(QFileInfo(flash).absolutePath());
    WheelchairDeviceParams p;
    p.linkPath = m_linkDir->filePath(QStringLiteral("wheelchair"));
    p.flashPath = flash;
    p.fault = m_virtual.fault;
    p.flowScript = m_virtual.flowScript;
    p.serial = m_virtual.serial;
    m_chair = std::make_unique<WheelchairVirtualDevice>();
    if (auto e = m_chair->start(p)) {
        m_chair.reset();
        showResult(false, tr("The virtual wheelchair cannot start."), *e);
        return {};
    }
    return p.linkPath;
}

void DspPanel::stopVirtualChair()
{
    if (m_chair) {
        m_chair->stop();
        m_chair.reset();
    }
    m_heldFlow = 0;
}

void DspPanel::setBusy(bool busy)
{
    m_busy = busy;
    updateState();
}

void DspPanel::updateState()
{
    const bool open = m_link->isOpen();
    m_ports->setEnabled(!open && !m_busy);
    m_refresh->setEnabled(!open && !m_busy);
    m_connect->setEnabled(!open && !m_busy);
    m_disconnect->setEnabled(open && !m_busy);
    m_push->setEnabled(open && !m_busy);
    m_read->setEnabled(open && !m_busy);
    m_telemetry->setEnabled(open && !m_busy);
    m_useChair->setVisible(m_tables->currentWidget() == m_compareTable && m_deviceValues);
    m_flowBox->setVisible(m_chair != nullptr);
    if (!open) {
        const QSignalBlocker block(m_telemetry);
        m_telemetry->setChecked(false);
    }
    m_telemetry->setText(m_telemetry->isChecked() ? tr("Stop &telemetry") : tr("Start &telemetry"));
}

void DspPanel::connectChair()
{
    if (m_busy || m_link->isOpen())
        return;
    m_console->clearLines();
    m_consoleDecoder = FrameDecoder{};
    m_unshownTelemetryFrames = 0;
    m_deviceValues.reset();
    m_lastPush.reset();
    m_pushTable->setRowCount(0);
    m_compareTable->setRowCount(0);
    m_hashes->clear();
    m_telemetryStatus->clear();
    m_identity->clear();
    QString port = m_ports->selectedPort();
    if (port.isEmpty()) {
        showResult(false, tr("Which port?"), tr("Choose a port from the list or type its path."));
        return;
    }
    m_connectedVirtual = virtualSelected();
    m_portLabel = m_connectedVirtual ? tr("the virtual wheelchair") : port;
    if (m_connectedVirtual) {
        port = startVirtualChair();
        if (port.isEmpty())
            return;
    }
    m_portPath = m_connectedVirtual ? QStringLiteral("%1 (%2)").arg(virtualPortId(), port) : port;
    setBusy(true);
    m_linkFailed = false;
    m_result->setText((m_connectedVirtual ? tr("Connecting to the virtual wheelchair...") : tr("Connecting to %1...").arg(m_portLabel))
                          .toHtmlEscaped());
    SerialSettings settings;
    settings.portName = port;
    settings.baudRate = BaudRate;
    m_link->connectTo(settings);
}

void DspPanel::onOpFinished(const DspOpResult &r)
{
    if (m_console->isVisible())
        m_console->flush(); // the operation's frames, before its outcome
    m_progress->setVisible(false);
    setBusy(false);
    switch (r.op) {
    case DspRequest::Op::Hello:
        onConnected(r);
        break;
    case DspRequest::Op::Push:
        onPushFinished(r.push);
        break;
    case DspRequest::Op::ReadAll:
        onReadFinished(r);
        break;
    case DspRequest::Op::Telemetry:
        onTelemetrySwitched(r);
        break;
    default:
        break;
    }
}

void DspPanel::onConnected(const DspOpResult &r)
{
    m_connected = r.ok;
    if (!r.ok) {
        stopVirtualChair();
        showResult(false, m_connectedVirtual ? tr("Not connected to the virtual wheelchair.") : tr("Not connected to %1.").arg(m_portLabel),
                   r.error);
        updateState();
        return;
    }
    rememberPort();
    showIdentity();
    showResult(true, connectedText(),
               tr("Push the workbench's parameters, read what the chair holds, or start the telemetry."));
    updateState();
    emit statusMessage(tr("Connected to the chair %1.").arg(QString::fromLatin1(m_link->identity().serial)));
}

void DspPanel::disconnectChair()
{
    if (m_busy)
        return;
    if (m_telemetryOn && m_link->isOpen()) {
        // The chair is asked to stop sending first; the link closes when it has answered (or given up).
        DspRequest q;
        q.op = DspRequest::Op::Telemetry;
        q.enable = false;
        if (m_link->start(q)) {
            m_disconnectAfterTelemetry = true;
            setBusy(true);
            return;
        }
    }
    finishDisconnect();
}

void DspPanel::finishDisconnect()
{
    m_disconnectAfterTelemetry = false;
    m_telemetryOn = false;
    m_redrawTimer.stop();
    flushTelemetryCount();
    m_connected = false;
    m_link->disconnectFrom();
    stopVirtualChair();
    m_identity->clear();
    showResult(true, tr("Disconnected."), QString());
    updateState();
}

void DspPanel::onLinkLost()
{
    if (m_busy || !m_linkFailed || !m_connected)
        return;
    const bool busyWithTelemetry = m_telemetryOn;
    m_connected = false;
    m_telemetryOn = false;
    m_redrawTimer.stop();
    redrawTelemetry();
    flushTelemetryCount();
    m_link->disconnectFrom();
    stopVirtualChair();
    m_identity->clear();
    const QString what = tr("Check the cable and that the chair is powered, then press Connect again.");
    if (busyWithTelemetry)
        m_telemetryStatus->setText(colored(BadColor, tr("The telemetry stopped: the link to the chair was lost.")));
    if (m_result->text().contains(QLatin1String(BadColor)))
        m_result->setText(m_result->text() + QStringLiteral("<br>") + colored(BadColor, tr("The link to the chair was lost.") + QLatin1Char(' ') + what, true));
    else
        showResult(false, tr("The link to the chair was lost."), what);
    updateState();
}

void DspPanel::showIdentity()
{
    const IdentityInfo &i = m_link->identity();
    QStringList caps;
    if (i.capabilities & CapTelemetry)
        caps << tr("telemetry");
    if (i.capabilities & CapFlash)
        caps << tr("flash");
    if (i.capabilities & CapSipPuff)
        caps << tr("sip-and-puff");
    const QString rows = QStringLiteral("<table cellspacing='2'>"
                                        "<tr><td>%1</td><td><b>%2</b></td></tr><tr><td>%3</td><td><b>%4</b></td></tr>"
                                        "<tr><td>%5</td><td><b>%6</b></td></tr><tr><td>%7</td><td><b>%8</b></td></tr>"
                                        "<tr><td>%9</td><td><b>%10</b></td></tr></table>")
                             .arg(tr("Serial number:").toHtmlEscaped(), QString::fromLatin1(i.serial).toHtmlEscaped(),
                                  tr("Firmware:").toHtmlEscaped(),
                                  QStringLiteral("%1.%2.%3").arg(i.firmwareMajor).arg(i.firmwareMinor).arg(i.firmwarePatch),
                                  tr("Protocol:").toHtmlEscaped(),
                                  tr("%1.%2 (this workbench: %3.%4)").arg(i.protocolMajor).arg(i.protocolMinor).arg(ProtocolMajor).arg(ProtocolMinor).toHtmlEscaped(),
                                  tr("Capabilities:").toHtmlEscaped(),
                                  (caps.isEmpty() ? tr("none") : caps.join(QStringLiteral(", "))).toHtmlEscaped(),
                                  tr("Parameters:").toHtmlEscaped(), QString::number(i.paramCount));
    m_identity->setText(rows);
}

void DspPanel::showResult(bool good, const QString &headline, const QString &detail)
{
    QString html = colored(good ? GoodColor : BadColor, headline, true);
    if (!detail.isEmpty())
        html += QStringLiteral("<br><span style='color:#444444'>%1</span>").arg(detail.toHtmlEscaped());
    m_result->setText(html);
}

QString DspPanel::confirmationText(const ParamValues &values) const
{
    QString rows;
    const auto &table = paramTable();
    for (std::size_t i = 0; i < table.size(); ++i)
        rows += QStringLiteral("<tr><td>%1</td><td align='right' style='font-family:monospace'>&nbsp;%2</td><td>&nbsp;%3</td></tr>")
                    .arg(paramLabel(table[i]).toHtmlEscaped(), number(values[i]).toHtmlEscaped(), unitWords(table[i]).toHtmlEscaped());
    return QStringLiteral("<table cellspacing='1'>%1</table>").arg(rows);
}

void DspPanel::push()
{
    if (m_busy || !m_link->isOpen() || !m_document)
        return;
    if (const QStringList wrong = m_document->wrongEntries(); !wrong.isEmpty()) {
        showResult(false, tr("These parameters cannot be pushed: a field holds a wrong entry."),
                   tr("%1 Nothing was sent. Correct the red fields, then push again.").arg(wrong.join(QLatin1Char(' '))));
        return;
    }
    if (const auto invalid = wheelchair::validateChairSetup(m_document->setup())) {
        showResult(false, tr("These parameters cannot be pushed."), tr("%1 Nothing was sent.").arg(*invalid));
        return;
    }
    // The braking check of the profile being pushed (the active one): over its limit only with a confirmation that
    // names the distance and the limit; "No" sends nothing.
    const wheelchair::ChairSetup &setup = m_document->setup();
    const wheelchair::DrivingProfile profile = wheelchair::activeProfileOf(setup);
    const wheelchair::BrakingCheckResult braking = wheelchair::profileBrakingCheck(setup, profile);
    if (!braking.ok()) {
        showResult(false, tr("The braking check of profile \"%1\" failed.").arg(profile.name),
                   tr("%1 Nothing was sent.").arg(braking.error));
        return;
    }
    if (braking.overLimit()) {
        const QString btitle = tr("Over the braking-distance limit");
        const QString btext = tr("<p>Driving profile \"%1\": %2</p>").arg(profile.name.toHtmlEscaped(), braking.confirmationText().toHtmlEscaped());
        bool pushAnyway = false;
        if (m_confirm) {
            pushAnyway = m_confirm(btitle, btext);
        } else {
            QMessageBox box(QMessageBox::Warning, btitle, btext, QMessageBox::Yes | QMessageBox::No, this);
            box.setObjectName(QStringLiteral("brakingConfirmDialog"));
            box.setTextFormat(Qt::RichText);
            box.setDefaultButton(QMessageBox::No);
            pushAnyway = box.exec() == QMessageBox::Yes;
        }
        if (!pushAnyway) {
            emit statusMessage(tr("Push cancelled: profile \"%1\" is over its braking-distance limit; nothing was sent.").arg(profile.name));
            return;
        }
    }
    const io::ChairConfig config = io::chairConfigOf(m_document->setup());
    const QString title = tr("Push to the chair?");
    const QString text = tr("<p>Write these %1 values to %2, check each answer and commit them to its flash?</p>%3"
                            "<p>The chair's previous parameters are overwritten.</p>")
                             .arg(paramTable().size())
                             .arg(m_portLabel.toHtmlEscaped(), confirmationText(config.values));
    bool ok = false;
    if (m_confirm) {
        ok = m_confirm(title, text);
    } else {
        QMessageBox box(QMessageBox::Question, title, text, QMessageBox::Yes | QMessageBox::Cancel, this);
        box.setObjectName(QStringLiteral("dspConfirmDialog"));
        box.setTextFormat(Qt::RichText);
        box.button(QMessageBox::Yes)->setText(tr("Write and commit"));
        box.setDefaultButton(QMessageBox::Cancel);
        ok = box.exec() == QMessageBox::Yes;
    }
    if (!ok) {
        emit statusMessage(tr("Push cancelled: nothing was sent."));
        return;
    }
    if (!m_link->isOpen()) // the link broke while the dialog was open
        return;
    DspRequest q;
    q.op = DspRequest::Op::Push;
    q.values = config.values;
    if (!m_link->start(q))
        return;
    m_pushing = config;
    m_progress->setRange(0, 0);
    m_progress->setValue(0);
    m_progress->setVisible(true);
    m_progressShown.invalidate();
    setBusy(true);
    m_result->setText(tr("Writing %1 parameters and reading each one back...").arg(paramTable().size()).toHtmlEscaped());
}

void DspPanel::onPushFinished(const DspPushResult &r)
{
    m_lastPush = r;
    showPushResult(r);
    if (r.verified) {
        m_deviceValues = ParamValues{};
        for (const DspParamCheck &c : r.checks)
            m_deviceValues->push_back(c.held);
    }
    auditPush(r.verified ? QStringLiteral("verified") : QStringLiteral("not-verified"), r.verified ? tr("Verified.") : r.error,
              QJsonObject{{QStringLiteral("committed"), r.committed},
                          {QStringLiteral("expectedHash"), hex8(r.expectedHash)},
                          {QStringLiteral("flashHash"), hex8(r.flashHash)},
                          {QStringLiteral("retries"), r.retries}});
    m_pushing.reset();
    emit statusMessage(r.verified ? tr("Chair parameters verified.") : tr("Chair parameters NOT verified."));
    onLinkLost();
    updateState();
}

void DspPanel::showPushResult(const DspPushResult &r)
{
    m_tables->setCurrentWidget(m_pushTable);
    TableRefill refill(m_pushTable);
    refill.setRowCount(int(r.checks.size()));
    for (int row = 0; row < int(r.checks.size()); ++row) {
        const DspParamCheck &c = r.checks[std::size_t(row)];
        const ParamSpec *spec = findParam(c.id);
        Cell cells[4] = {spec ? paramCell(*spec) : textCell(c.key), numberCell(c.sent), numberCell(c.held),
                         textCell(c.ok ? tr("ok") : writeStatusText(c.status), Qt::AlignCenter)};
        for (int col = 0; col < 4; ++col) {
            cells[col].highlight = !c.ok;
            refill.set(row, col, cells[col]);
        }
    }
    m_hashes->setText(r.committed ? tr("Committed to flash. Expected hash %1, flash hash %2%3; %4 retries.")
                                        .arg(hex8(r.expectedHash), hex8(r.flashHash),
                                             r.flashHash == r.expectedHash ? tr(" (equal)") : tr(" (DIFFERENT)"))
                                        .arg(r.retries)
                                  : tr("Not committed: the chair's flash still holds its previous set. Expected hash %1; %2 "
                                       "retries.")
                                        .arg(hex8(r.expectedHash))
                                        .arg(r.retries));
    if (r.verified)
        showResult(true, tr("Verified: the chair holds exactly the workbench's %1 parameters, in RAM and in flash.").arg(r.checks.size()),
                   QString());
    else
        showResult(false, tr("NOT verified: do not drive the chair with these settings."), r.error);
    updateState();
}

void DspPanel::readFromChair()
{
    if (m_busy || !m_link->isOpen())
        return;
    DspRequest q;
    q.op = DspRequest::Op::ReadAll;
    q.withHashes = true;
    if (!m_link->start(q))
        return;
    setBusy(true);
    m_result->setText(tr("Reading %1 parameters...").arg(paramTable().size()).toHtmlEscaped());
}

void DspPanel::onReadFinished(const DspOpResult &r)
{
    if (!r.values || !r.hashes) {
        showResult(false, tr("The chair's parameters could not be read."), r.error);
        onLinkLost();
        updateState();
        return;
    }
    m_deviceValues = *r.values;
    const DspHashInfo held = *r.hashes;
    m_hashes->setText(held.dirty ? tr("RAM hash %1, flash hash %2: the chair has changes that are not committed (lost at "
                                      "power-off).")
                                       .arg(hex8(held.ram), hex8(held.flash))
                                 : tr("RAM hash %1 equals the flash hash: what the chair holds is committed.").arg(hex8(held.ram)));
    m_tables->setCurrentWidget(m_compareTable);
    showComparison();
}

void DspPanel::showComparison()
{
    if (!m_deviceValues || !m_document)
        return;
    const ParamComparison c = compareParamSets(io::chairConfigOf(m_document->setup()).values, *m_deviceValues);
    TableRefill refill(m_compareTable);
    refill.setRowCount(int(c.rows.size()));
    for (int row = 0; row < int(c.rows.size()); ++row) {
        const ParamComparisonRow &r = c.rows[std::size_t(row)];
        Cell cells[3] = {paramCell(*r.spec), numberCell(r.document), numberCell(r.device)};
        for (int col = 0; col < 3; ++col) {
            cells[col].highlight = cells[col].bold = r.differs;
            refill.set(row, col, cells[col]);
        }
    }
    if (c.differences == 0)
        showResult(true, tr("The chair holds exactly the workbench's parameters."), QString());
    else
        showResult(false, tr("Parameters that differ from the chair: %1 (highlighted).").arg(c.differences),
                   tr("Push to the chair to send the workbench's values, or use the chair's values here."));
    m_useChair->setEnabled(c.differences > 0);
    updateState();
}

void DspPanel::useChairValues()
{
    if (!m_deviceValues || !m_document)
        return;
    const wheelchair::ChairSetup before = m_document->setup();
    io::ChairConfig config = io::chairConfigOf(before);
    config.values = *m_deviceValues;
    wheelchair::ChairSetup after = io::chairSetupOf(config);
    // Not DSP parameters: the workbench's own stay. (Turning while moving is one since protocol 2.0: the chair's.)
    after.sipPuff.baselineTimeConstantS = before.sipPuff.baselineTimeConstantS;
    m_document->setSetup(after);
    emit statusMessage(tr("The workbench now has the values read from the chair."));
}

void DspPanel::setTelemetry(bool on)
{
    if (!m_link->isOpen() || m_busy || on == m_telemetryOn) {
        const QSignalBlocker block(m_telemetry);
        m_telemetry->setChecked(m_telemetryOn);
        updateState();
        return;
    }
    DspRequest q;
    q.op = DspRequest::Op::Telemetry;
    q.enable = on;
    if (!m_link->start(q))
        return;
    setBusy(true);
}

void DspPanel::onTelemetrySwitched(const DspOpResult &r)
{
    if (m_disconnectAfterTelemetry) {
        finishDisconnect();
        return;
    }
    if (!r.ok) {
        const bool on = !m_telemetryOn;
        m_telemetryStatus->setText(colored(BadColor, on ? tr("The telemetry could not be started: %1").arg(r.error)
                                                        : tr("The telemetry could not be stopped: %1").arg(r.error)));
        const QSignalBlocker block(m_telemetry);
        m_telemetry->setChecked(m_telemetryOn);
        onLinkLost();
        updateState();
        return;
    }
    const bool on = r.telemetryOn;
    m_telemetryOn = on;
    {
        const QSignalBlocker block(m_telemetry);
        m_telemetry->setChecked(on);
    }
    if (on) {
        m_recorder.reset();
        m_hostClock.start();
        m_telemetryStatus->clear();
        m_redrawTimer.start();
    } else {
        m_redrawTimer.stop();
        redrawTelemetry();
        flushTelemetryCount();
    }
    updateState();
}

void DspPanel::addTelemetrySample(const TelemetrySample &sample)
{
    if (!m_hostClock.isValid())
        m_hostClock.start();
    m_recorder.add(sample, m_hostClock.nsecsElapsed() / 1e9);
    m_calibration->addSample(sample.timeMs / 1000.0, sample.flow);
}

void DspPanel::followProfilePressure()
{
    const wheelchair::SipPuffPressure p = wheelchair::activeProfileOf(m_document->setup()).pressure;
    if (m_calibrationFrom == p)
        return; // unchanged: the lines being dragged stay where they are
    m_calibrationFrom = p;
    m_calibration->setPressure(p); // the profile's hPa, exact
}

void DspPanel::usePressureThresholds(const wheelchair::SipPuffPressure &pressure)
{
    if (!m_document)
        return;
    // Into the active driving profile, in hPa with the sensor's scale (the profile holds both), then onto the setup's
    // fractions: the scale the thresholds were dragged on is the one they are converted with.
    wheelchair::ChairSetup s = m_document->setup();
    wheelchair::DrivingProfile p = wheelchair::activeProfileOf(s);
    p.pressure = pressure;
    s.profiles.activeProfile() = p;
    wheelchair::applyProfile(s, p);
    m_document->setSetup(s);
    emit statusMessage(tr("Sip-and-puff thresholds set from %1 hPa (soft), %2 hPa (deadband), %3 hPa (hard; 0: none): push to "
                          "send them to the chair.")
                           .arg(number(pressure.softThresholdHpa), number(pressure.deadbandHpa), number(pressure.hardThresholdHpa)));
}

void DspPanel::redrawTelemetry()
{
    QElapsedTimer cost;
    cost.start();
    const double now = m_hostClock.isValid() ? m_hostClock.nsecsElapsed() / 1e9 : 0.0;
    const TelemetryStats s = m_recorder.stats(now);
    const QLocale l;
    m_rate->setText(tr("%1 samples/s (stated %2)").arg(l.toString(s.rateHz, 'f', 1)).arg(1000 / TelemetryPeriodMs));
    m_counters->setText(tr("received %1, gaps %2, dropped %3").arg(l.toString(s.received), l.toString(s.gaps), l.toString(s.dropped)));
    m_lastCommand->setText(s.lastCommand ? tr("last command: %1 (%2 decoded)").arg(commandWords(*s.lastCommand)).arg(s.commandCount)
                                         : tr("last command: none"));
    if (m_telemetryOn && s.received > 0 && s.silentS > TelemetrySilenceS)
        m_telemetryStatus->setText(colored(BadColor, tr("No telemetry for %1 s: the chair stopped sending. Check the cable and "
                                                        "the chair's power; stop and start the telemetry, or connect again.")
                                                         .arg(l.toString(s.silentS, 'f', 1))));
    else if (m_telemetryOn && s.received == 0 && now > TelemetrySilenceS)
        m_telemetryStatus->setText(colored(BadColor, tr("No telemetry has arrived: the chair does not send it. Check the "
                                                        "cable and the chair's power.")));
    else if (s.restarts > 0)
        m_telemetryStatus->setText(colored(BadColor, tr("The chair restarted while sending (its counter went back); restarts: %1.")
                                                         .arg(s.restarts)));
    else
        m_telemetryStatus->clear();
    if (m_heldFlow != 0)
        m_flowHeld->setText((m_heldFlow > 0 ? tr("puffing %1 s") : tr("sipping %1 s")).arg(l.toString(m_flowClock.elapsed() / 1000.0, 'f', 1)));

    if (!isVisible()) { // another view is shown: the buffer keeps filling, the plots wait
        emit telemetryRedrawn(cost.nsecsElapsed() / 1e6);
        return;
    }
    m_recorder.window(PlotWindowS, m_columns);
    const double end = m_columns.size() ? m_columns.tS.back() : PlotWindowS;
    m_leftPlot->setSeriesData(0, m_columns.tS, m_columns.refLeftRadS);
    m_leftPlot->setSeriesData(1, m_columns.tS, m_columns.wheelLeftRadS);
    m_rightPlot->setSeriesData(0, m_columns.tS, m_columns.refRightRadS);
    m_rightPlot->setSeriesData(1, m_columns.tS, m_columns.wheelRightRadS);
    m_dutyPlot->setSeriesData(0, m_columns.tS, m_columns.dutyLeft);
    m_dutyPlot->setSeriesData(1, m_columns.tS, m_columns.dutyRight);
    m_flowPlot->setSeriesData(0, m_columns.tS, m_columns.flow);
    m_flowPlot->setSeriesData(1, m_columns.tS, m_columns.command);
    m_calibration->showTrace(m_columns.tS, m_columns.flow, PlotWindowS);
    for (StripChart *p : {m_leftPlot, m_rightPlot, m_dutyPlot, m_flowPlot})
        p->redraw(std::max(end, PlotWindowS), PlotWindowS);
    emit telemetryRedrawn(cost.nsecsElapsed() / 1e6);
}

void DspPanel::holdFlow(int sign)
{
    if (!m_chair)
        return;
    m_heldFlow = sign;
    m_flowClock.start();
    m_chair->setLiveFlow(sign * m_chair->status().pulseFlow);
    m_flowHeld->setText(sign > 0 ? tr("puffing...") : tr("sipping..."));
}

void DspPanel::releaseFlow()
{
    if (!m_chair || m_heldFlow == 0)
        return;
    m_chair->setLiveFlow(std::nullopt);
    const QString held = QLocale().toString(m_flowClock.elapsed() / 1000.0, 'f', 2);
    m_flowHeld->setText(m_heldFlow > 0 ? tr("puffed for %1 s").arg(held) : tr("sipped for %1 s").arg(held));
    m_heldFlow = 0;
}

void DspPanel::onExchanged(const QByteArray &bytes, bool outgoing)
{
    if (outgoing) {
        flushTelemetryCount();
        const auto events = FrameDecoder{}.feed(bytes);
        for (const auto &ev : events)
            if (ev.frame)
                consoleLine(QStringLiteral("-> ") + frameConsoleLine(*ev.frame), true);
        return;
    }
    for (const auto &ev : m_consoleDecoder.feed(bytes)) {
        if (ev.error) {
            flushTelemetryCount();
            consoleLine(tr("<- damaged frame: %1").arg(nackCodeText(std::uint8_t(ev.error->code))), false);
        } else if (ev.frame->type == std::uint8_t(MsgType::TelemetryData)) {
            ++m_unshownTelemetryFrames; // 50 a second: counted, not printed one by one
        } else {
            flushTelemetryCount();
            consoleLine(QStringLiteral("<- ") + frameConsoleLine(*ev.frame), false);
        }
    }
}

void DspPanel::flushTelemetryCount()
{
    if (m_unshownTelemetryFrames == 0)
        return;
    consoleLine(tr("<- TELEMETRY_DATA frames: %1").arg(m_unshownTelemetryFrames), false);
    m_unshownTelemetryFrames = 0;
}

void DspPanel::consoleLine(const QString &text, bool outgoing)
{
    m_console->addLine(text, outgoing);
}

} // namespace rehab::widgets
