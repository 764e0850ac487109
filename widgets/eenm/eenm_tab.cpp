// SPDX-License-Identifier: GPL-3.0-or-later
// The EENM-PID tab: patient and specification panels, design & simulate (debounced), results, plots, files.
#include "widgets/eenm/eenm_tab.h"

#include "core/io/csv.h"
#include "core/io/patient_file.h"
#include "widgets/device/pic18_panel.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/eenm/identify_dialog.h"
#include "widgets/eenm/patient_panel.h"
#include "widgets/eenm/results_panel.h"
#include "widgets/eenm/robustness_view.h"
#include "widgets/eenm/stimulation_view.h"
#include "widgets/eenm/timing_view.h"
#include "widgets/eenm/spec_panel.h"
#include "widgets/plot/response_plot.h"
#include "widgets/report/eenm_report.h"
#include "widgets/spin_box.h"

#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace rehab::widgets {

using namespace rehab::eenm;

namespace {
constexpr int ComboFirstShowSlackPx = 6;
constexpr int RightColumnMinPx = 340;
}

EenmTab::EenmTab(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("eenmTab"));
    m_patient = new PatientPanel(this);
    m_spec = new SpecPanel(this);
    m_results = new ResultsPanel(this);
    m_forcePlot = new ResponsePlot(this);
    m_forcePlot->setObjectName(QStringLiteral("forcePlot"));
    m_controlPlot = new ResponsePlot(this);
    m_controlPlot->setObjectName(QStringLiteral("controlPlot"));

    auto *left = new QWidget(this);
    auto *lv = new QVBoxLayout(left);
    lv->setContentsMargins(0, 0, 0, 0);
    lv->addWidget(m_patient);
    lv->addWidget(m_spec);
    lv->addStretch(1);
    auto *leftScroll = new QScrollArea(this);
    leftScroll->setWidget(left);
    leftScroll->setWidgetResizable(true);
    leftScroll->setFrameShape(QFrame::NoFrame);
    // As wide as the patient's and the specification's fields need (the preset's name, the anti-windup modes),
    // plus the scroll bar and the few pixels the combo boxes add when they are first shown.
    left->ensurePolished();
    leftScroll->setMinimumWidth(left->minimumSizeHint().width() + leftScroll->verticalScrollBar()->sizeHint().width()
                                + ComboFirstShowSlackPx);

    auto *design = new QPushButton(tr("&Design && simulate"), this);
    design->setObjectName(QStringLiteral("designButton"));
    design->setDefault(true);
    design->setToolTip(tr("Compute the PID gains and simulate the loop now (F5). This also happens by itself "
                          "after every change."));
    connect(design, &QPushButton::clicked, this, &EenmTab::designNow);
    m_compareButton = new QPushButton(tr("Add to c&omparison"), this);
    m_compareButton->setObjectName(QStringLiteral("compareButton"));
    m_compareButton->setToolTip(tr("Keep this response on the plots to compare it with other patients or designs "
                                   "(up to %1).")
                                    .arg(MaxComparisons));
    connect(m_compareButton, &QPushButton::clicked, this, &EenmTab::addComparison);
    auto *clearCompare = new QPushButton(tr("C&lear comparison"), this);
    clearCompare->setObjectName(QStringLiteral("clearCompareButton"));
    clearCompare->setToolTip(tr("Remove the kept responses and the imported measurement from the plots."));
    connect(clearCompare, &QPushButton::clicked, this, &EenmTab::clearComparisons);
    auto *reset = new QPushButton(tr("&Reset zoom"), this);
    reset->setObjectName(QStringLiteral("resetZoomButton"));
    reset->setToolTip(tr("Show all the data again (Ctrl+0, or double-click a plot)."));
    connect(reset, &QPushButton::clicked, this, &EenmTab::resetZoom);

    // two rows: on one row the four buttons made the step view 531 px wide in pt_BR, and the window wider than a
    // 1280 px screen
    auto *buttons = new QGridLayout;
    buttons->addWidget(design, 0, 0);
    buttons->addWidget(m_compareButton, 0, 1);
    buttons->addWidget(clearCompare, 1, 1);
    buttons->addWidget(reset, 1, 3);
    buttons->setColumnStretch(2, 1);

    m_staleLabel = new QLabel(this);
    m_staleLabel->setObjectName(QStringLiteral("staleLabel"));
    m_staleLabel->setWordWrap(true);
    m_staleLabel->setStyleSheet(QStringLiteral("QLabel { background:#fde2e2; color:#8b0000; border:1px solid #c02020;"
                                               " padding:4px; }"));
    m_staleLabel->hide();

    auto *plots = new QSplitter(Qt::Vertical, this);
    plots->addWidget(m_forcePlot);
    plots->addWidget(m_controlPlot);
    // the same height each: the force plot's legend above its axes is the longer (markers, the study's label), and
    // at 3:2 the controller's axes kept about 100 px at 1280x800
    plots->setStretchFactor(0, 1);
    plots->setStretchFactor(1, 1);
    auto *center = new QWidget(this);
    auto *cv = new QVBoxLayout(center);
    cv->setContentsMargins(0, 0, 0, 0);
    cv->addLayout(buttons);
    cv->addWidget(m_staleLabel);
    cv->addWidget(plots, 1);
    // The step response, the family of patients, the tiring muscle, the loop in frequency, and the stimulator this
    // design is sent to.
    auto *views = new QTabWidget(this);
    views->setObjectName(QStringLiteral("eenmViews"));
    views->addTab(center, tr("Step response"));
    m_robustness = new RobustnessView(this);
    m_fatigue = new FatigueView(this);
    views->addTab(m_robustness, tr("Robustness"));
    views->addTab(m_fatigue, tr("Fatigue"));
    // the loop the margins are of, in frequency: redrawn with every design, as the step response
    m_frequency = new FrequencyView(this);
    views->addTab(m_frequency, tr("Frequency"));
    // how late the controller can be: recomputed on a worker when shown and whenever the study changes
    m_timing = new TimingView(this);
    views->addTab(m_timing, tr("Timing"));
    m_timing->setSpecProvider([this] { return studySpec(); });
    connect(m_timing, &TimingView::statusMessage, this, &EenmTab::statusMessage);
    m_robustness->setSpecProvider([this] { return studySpec(); });
    m_fatigue->setSpecProvider([this] { return studySpec(); });
    connect(m_robustness, &RobustnessView::statusMessage, this, &EenmTab::statusMessage);
    connect(m_fatigue, &FatigueView::statusMessage, this, &EenmTab::statusMessage);
    connect(m_patient, &PatientPanel::identifyRequested, this, &EenmTab::identifyInteractive);
    auto *device = new Pic18Panel(this);
    device->setRequestSource([this] {
        if (designPending())
            designNow();
        if (m_stale) { // never the last valid design while the fields show other values
            Pic18PushRequest r;
            r.config.error = tr("Fix the fields marked in red first: the last valid design is not what the "
                                "fields show.");
            return r;
        }
        return pic18RequestForStudy(m_lastSpec, m_result);
    });
    connect(device, &Pic18Panel::statusMessage, this, &EenmTab::statusMessage);
    // the stimulator: the device, and the pulses it gives the patient inside the safety envelope (a seventh view
    // would not fit the tab bar at 1280 px)
    auto *stimulator = new QTabWidget(this);
    stimulator->setObjectName(QStringLiteral("stimulatorViews"));
    stimulator->setDocumentMode(true);
    stimulator->addTab(device, tr("Device"));
    m_stimulation = new StimulationView(this); // pulses on the skin: modulation, recruitment, the safety envelope
    m_stimulation->setObjectName(QStringLiteral("stimulationView"));
    stimulator->addTab(m_stimulation, tr("Stimulation"));
    views->addTab(stimulator, tr("Stimulator"));

    auto *rightScroll = new QScrollArea(this);
    rightScroll->setWidget(m_results);
    rightScroll->setWidgetResizable(true);
    rightScroll->setFrameShape(QFrame::NoFrame);
    // the gains with their Copy buttons and the metrics without scrolling sideways, plus the vertical scroll bar
    m_results->ensurePolished();
    // (at least RightColumnMinPx: the implementation's names, "Timer 0 increments N", on one or two lines)
    rightScroll->setMinimumWidth(std::max(RightColumnMinPx, m_results->minimumSizeHint().width()
                                                                + rightScroll->verticalScrollBar()->sizeHint().width()
                                                                + ComboFirstShowSlackPx));

    auto *split = new QSplitter(Qt::Horizontal, this);
    split->setObjectName(QStringLiteral("eenmSplitter"));
    split->addWidget(leftScroll);
    split->addWidget(views);
    split->addWidget(rightScroll);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setStretchFactor(2, 0);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(split);

    m_debounce.setSingleShot(true);
    m_debounce.setInterval(DebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &EenmTab::designNow);
    connect(m_patient, &PatientPanel::changed, this, [this] {
        setModified(true);
        scheduleDesign();
    });
    connect(m_spec, &SpecPanel::changed, this, [this] {
        setModified(true); // the specifications are part of the saved session
        scheduleDesign();
    });
    connect(m_stimulation, &StimulationView::changed, this, [this] {
        setModified(true); // the stimulation settings are saved with the patient
        scheduleDesign();  // a wrong entry marks the design stale, naming the field; fixed, it designs again
    });

    // every field of the tab takes the wheel only when focused; the wheel scrolls the panels
    guardWheelIn(this);
    designNow();
}

StudySpec EenmTab::studySpec() const
{
    StudySpec s = m_spec->spec();
    s.patient = m_patient->patient();
    if (m_stimulation && m_stimulation->hasSettings())
        s.stimulation = m_stimulation->settings();
    return s;
}

void EenmTab::setStudySpec(const StudySpec &spec)
{
    m_patient->setPatient(spec.patient);
    m_spec->setSpec(spec);
    if (spec.stimulation)
        m_stimulation->setSettings(*spec.stimulation);
    else
        m_stimulation->resetSettings(); // never the previous patient's limits
    designNow();
}

void EenmTab::setModified(bool modified)
{
    if (m_modified == modified)
        return;
    m_modified = modified;
    emit modifiedChanged(modified);
}

void EenmTab::scheduleDesign()
{
    m_debounce.start();
}

bool EenmTab::inputsAcceptable() const
{
    return m_patient->isAcceptable() && m_spec->isAcceptable() && m_stimulation->isAcceptable();
}

void EenmTab::setStale(bool stale)
{
    m_stale = stale;
    if (stale) {
        QStringList lines = m_patient->problems() + m_spec->problems() + m_stimulation->problems();
        for (QString &l : lines)
            l = l.toHtmlEscaped();
        m_staleLabel->setText(QStringLiteral("<b>%1</b><br>%2<br>%3")
                                  .arg(tr("Not designed: these entries cannot be used."), lines.join(QStringLiteral("<br>")),
                                       tr("The gains, results and plots are still those of the last valid entries.")));
    }
    m_staleLabel->setVisible(stale);
    m_results->setEnabled(!stale);
    m_frequency->setEnabled(!stale); // the last valid design's margins, greyed as the results are
    m_compareButton->setEnabled(!stale && comparisonCount() < MaxComparisons && m_result.loop.has_value());
}

void EenmTab::designNow()
{
    m_debounce.stop();
    if (!inputsAcceptable()) { // not used until fixed; the last valid design stays, marked stale
        setStale(true);
        return;
    }
    QElapsedTimer clock;
    clock.start();
    m_lastSpec = studySpec();
    m_result = runStudy(m_lastSpec);
    m_results->showResult(m_lastSpec, m_result);
    m_frequency->showStudy(m_result);
    m_robustness->nominalChanged(m_lastSpec);
    m_fatigue->nominalChanged(m_lastSpec);
    m_timing->nominalChanged(m_lastSpec);
    m_stimulation->nominalChanged(m_lastSpec);
    setStale(false);
    redraw();
    const double ms = double(clock.nsecsElapsed()) / 1e6;
    emit designed(ms);
}

void EenmTab::redraw()
{
    fillForcePlot(*m_forcePlot, m_lastSpec, m_result, m_comparisons, m_measured ? &*m_measured : nullptr);
    fillControlPlot(*m_controlPlot, m_lastSpec, m_result, m_comparisons);
    m_compareButton->setEnabled(!m_stale && comparisonCount() < MaxComparisons && m_result.loop.has_value());
}

void EenmTab::resetZoom()
{
    m_forcePlot->resetView();
    m_controlPlot->resetView();
}

void EenmTab::copyGains()
{
    m_results->copyAllGains();
    emit statusMessage(tr("Gains copied to the clipboard."));
}

bool EenmTab::addComparison()
{
    if (m_stale || comparisonCount() >= MaxComparisons || !m_result.loop)
        return false;
    const control::LoopTrace &t = m_result.loop->trace;
    m_comparisons.push_back({studyLabel(m_lastSpec), t.t, t.y, t.u});
    redraw();
    emit statusMessage(tr("Response kept for comparison (%1 of %2).").arg(comparisonCount()).arg(MaxComparisons));
    return true;
}

void EenmTab::clearComparisons()
{
    m_comparisons.clear();
    m_measured.reset();
    redraw();
}

void EenmTab::adoptPath(const QString &path)
{
    m_path = path;
    emit patientPathChanged(m_path);
}

void EenmTab::newPatient()
{
    Patient p = *presetPatient(QStringLiteral("avg"));
    p.name.clear();
    p.id.clear();
    m_patient->setPatient(p);
    StudySpec defaults;
    defaults.patient = p;
    m_spec->setSpec(defaults); // a new session starts from the default specifications
    m_stimulation->resetSettings(); // and the default stimulation, not the previous patient's limits
    m_openedVersion = 0;
    m_path.clear();
    emit patientPathChanged(m_path);
    setModified(false);
    designNow();
}

std::optional<QString> EenmTab::openPatient(const QString &path)
{
    const io::PatientFileResult file = io::readPatientFile(path);
    if (!file.patient)
        return file.error;
    m_patient->setPatient(file.session.patient);
    m_spec->setSpec(file.session);
    if (file.session.stimulation) // the patient's limits and who set them
        m_stimulation->setSettings(*file.session.stimulation);
    else
        m_stimulation->resetSettings(); // never the previous patient's limits
    m_openedVersion = file.version;
    m_path = path;
    emit patientPathChanged(m_path);
    setModified(false);
    designNow();
    return std::nullopt;
}

std::optional<QString> EenmTab::savePatient(const QString &path)
{
    if (!m_patient->isAcceptable())
        return tr("The patient cannot be saved: %1").arg(m_patient->problems().join(QLatin1Char(' ')));
    if (!m_stimulation->isAcceptable())
        return tr("The patient cannot be saved: %1").arg(m_stimulation->problems().join(QLatin1Char(' ')));
    if (auto e = io::writePatientFile(path, studySpec()))
        return e;
    m_path = path;
    emit patientPathChanged(m_path);
    setModified(false);
    return std::nullopt;
}

std::optional<QString> EenmTab::importMeasured(const QString &path)
{
    const io::CsvReadResult csv = io::readCsvFile(path, 2);
    if (!csv.table)
        return csv.error;
    const io::CsvTable &table = *csv.table;
    int tCol = 0, yCol = 1;
    for (int i = 0; i < table.header.size(); ++i) {
        const QString h = table.header[i].trimmed().toLower();
        if (h == QLatin1String("t") || h.startsWith(QLatin1String("t_")) || h.startsWith(QLatin1String("time")))
            tCol = i;
        else if (h == QLatin1String("y") || h.startsWith(QLatin1String("force")))
            yCol = i;
    }
    if (tCol == yCol)
        yCol = tCol == 0 ? 1 : 0;
    m_measured = OverlayTrace{tr("Measured: %1").arg(QFileInfo(path).fileName()), table.columns[std::size_t(tCol)],
                              table.columns[std::size_t(yCol)], {}};
    redraw();
    emit statusMessage(tr("Imported %1 measured samples from %2.").arg(table.rowCount()).arg(QFileInfo(path).fileName()));
    return std::nullopt;
}

std::optional<QString> EenmTab::exportTraceCsv(const QString &path) const
{
    if (m_stale)
        return tr("No export of values that are not shown: fix the fields marked in red first.");
    if (!m_result.loop)
        return tr("There is no simulated response to export; fix the design first.");
    const control::LoopTrace &t = m_result.loop->trace;
    return io::writeCsvFile(path,
                            {QStringLiteral("t"), QStringLiteral("r"), QStringLiteral("y"), QStringLiteral("u"),
                             QStringLiteral("u_applied"), QStringLiteral("e")},
                            {&t.t, &t.r, &t.y, &t.u, &t.uApplied, &t.e});
}

std::optional<QString> EenmTab::exportReport(const QString &path, const ClinicianFields &clinician)
{
    if (m_debounce.isActive())
        designNow();
    if (!m_stimulation->isAcceptable())
        return tr("No report of values that are not shown: %1").arg(m_stimulation->problems().join(QLatin1Char(' ')));
    if (m_stale)
        return tr("No report of values that are not shown: fix the fields marked in red first.");
    ReportOptions options;
    options.clinician = clinician;
    options.robustness = m_robustness->currentRun();
    options.fatigue = m_fatigue->currentRun();
    options.timing = m_timing->currentRun(); // only a run of the study shown, never a greyed one
    StudySpec spec = m_lastSpec;
    if (m_stimulation->hasSettings()) { // the settings the view shows now, with the run they gave
        m_stimulation->recompute();
        spec.stimulation = m_stimulation->settings();
        options.stimulation = &m_stimulation->currentRun();
    }
    return writeEenmReport(path, spec, m_result, options);
}

std::optional<QString> EenmTab::identifyFromRecording(const QString &path,
                                                      const std::function<bool(IdentifyDialog &)> &confirm)
{
    IdentifyDialog dialog(m_patient->patient(), this);
    if (auto e = dialog.load(path))
        return e;
    const bool apply = confirm ? confirm(dialog) : dialog.exec() == QDialog::Accepted;
    const auto p = dialog.patientToApply();
    if (!apply || !p)
        return std::nullopt;
    m_patient->setPatient(*p);
    setModified(true);
    designNow();
    emit statusMessage(tr("Patient parameters identified from %1 (NRMSE %2 %).")
                           .arg(QFileInfo(path).fileName())
                           .arg(QLocale().toString(dialog.identification().nrmsePct, 'f', 2)));
    return std::nullopt;
}

void EenmTab::identifyInteractive()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Identify from recording"), QString(),
                                                      tr("CSV files: time, stimulus, force (*.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto e = identifyFromRecording(path))
        QMessageBox::warning(this, tr("Cannot identify the patient"), *e);
}

} // namespace rehab::widgets
