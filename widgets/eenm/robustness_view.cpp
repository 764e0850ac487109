// SPDX-License-Identifier: GPL-3.0-or-later
// The Robustness and Fatigue views of the EENM-PID tab: one design over a family of patients, a tiring muscle.
#include "widgets/eenm/robustness_view.h"

#include "core/io/study_json.h"
#include "widgets/eenm/clinician_words.h"
#include "widgets/live_run.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFrame>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSizePolicy>
#include <QSplitter>
#include <QTextBrowser>
#include <QShowEvent>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rehab::widgets {

using namespace rehab::eenm;

namespace {
CheckedSpinBox *percentSpin(QWidget *parent, const char *name, const QString &accessibleName, const QString &tip)
{
    CheckedSpinBox *s = makeSpinBox(parent, name, 0.0, 95.0, 1, 5.0, QStringLiteral(" %"));
    s->setAccelerated(false);
    s->setPrefix(QStringLiteral("± "));
    s->setValue(20.0);
    s->setAccessibleName(accessibleName);
    s->setToolTip(tip);
    return s;
}

/// A field of the views: kept and flagged when wrong, named in the messages as its label says.
CheckedSpinBox *field(QWidget *parent, const char *name, double min, double max, int decimals, double step,
                      const QString &suffix, double value, const QString &accessibleName)
{
    CheckedSpinBox *s = makeSpinBox(parent, name, min, max, decimals, step, suffix);
    s->setAccelerated(false);
    s->setValue(value);
    s->setAccessibleName(accessibleName);
    return s;
}

/// The problems of the enabled boxes, one line each.
QStringList problemsOf(std::initializer_list<const CheckedSpinBox *> boxes)
{
    QStringList out;
    for (const CheckedSpinBox *b : boxes)
        if (b->isEnabled())
            if (const auto e = b->problem())
                out << *e;
    return out;
}

QString redText(const QString &text)
{
    return QStringLiteral("<span style=\"color:#c02020\">%1</span>").arg(text.toHtmlEscaped());
}

/// A label and its field at (row, pair) of a grid of label and field columns; the field spans `pairs` pairs.
void addField(QGridLayout *grid, int row, int pair, const QString &label, QWidget *field, int pairs = 1)
{
    auto *l = new QLabel(label, grid->parentWidget());
    l->setBuddy(field);
    grid->addWidget(l, row, 2 * pair, Qt::AlignRight);
    grid->addWidget(field, row, 2 * pair + 1, 1, 2 * pairs - 1);
}

QTextBrowser *verdictBox(QWidget *parent, const char *name)
{
    auto *b = new QTextBrowser(parent);
    b->setObjectName(QLatin1String(name));
    b->setMinimumHeight(60);
    b->setOpenLinks(false);
    return b;
}
} // namespace

QString nominalKey(const StudySpec &spec)
{
    return io::studySpecSha256(spec); // covers the output limit and anti-windup too
}

std::optional<std::vector<std::pair<double, double>>> parseSetpointSteps(const QString &text, QString *error)
{
    std::vector<std::pair<double, double>> steps;
    const QStringList items = text.split(QRegularExpression(QStringLiteral("[,;]")), Qt::SkipEmptyParts);
    for (const QString &raw : items) {
        const QString item = raw.trimmed();
        if (item.isEmpty())
            continue;
        const QStringList parts = item.split(QLatin1Char(':'));
        bool okT = false, okV = false;
        const double t = parts.size() == 2 ? parts[0].trimmed().toDouble(&okT) : 0.0;
        const double v = parts.size() == 2 ? parts[1].trimmed().toDouble(&okV) : 0.0;
        if (!okT || !okV || !(t >= 0.0) || !std::isfinite(v)) {
            if (error)
                *error = QCoreApplication::translate("rehab::widgets",
                                                     "Cannot read the setpoint step \"%1\": write time:value, e.g. "
                                                     "30:0.8, 60:0.5 (seconds and volts).")
                             .arg(item);
            return std::nullopt;
        }
        steps.emplace_back(t, v);
    }
    std::sort(steps.begin(), steps.end());
    return steps;
}

// ---------------------------------------------------------------------------------------------------------------

RobustnessView::RobustnessView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("robustnessView"));
    auto *family = new QGroupBox(tr("Family of patients"), this);
    auto *grid = new QGridLayout(family);
    m_beta = percentSpin(this, "robustnessBetaSpin", tr("β range"),
                         tr("Uncertainty of the static gain β, around the patient's value."));
    m_xi = percentSpin(this, "robustnessXiSpin", tr("ξ range"),
                       tr("Uncertainty of the damping ξ, around the patient's value."));
    m_wn = percentSpin(this, "robustnessWnSpin", tr("ωn range"),
                       tr("Uncertainty of the natural frequency ωn, around the patient's value."));
    m_sampling = new QComboBox(this);
    m_sampling->setObjectName(QStringLiteral("robustnessSamplingCombo"));
    m_sampling->addItem(tr("Monte Carlo"));
    m_sampling->addItem(tr("Grid"));
    m_sampling->setToolTip(tr("Monte Carlo draws patients at random in the ranges (the same seed gives the same "
                              "patients); the grid takes every combination of evenly spaced values."));
    m_samples = field(this, "robustnessSamplesSpin", 1, 20000, 0, 1, QString(), 200, tr("Patients"));
    m_samples->setToolTip(tr("How many patients to draw (200 take about a tenth of a second)."));
    m_seed = field(this, "robustnessSeedSpin", 0, 2147483647, 0, 1, QString(), 1, tr("Seed"));
    m_seed->setToolTip(tr("The random seed: the same seed gives the same family."));
    m_grid = field(this, "robustnessGridSpin", 1, 21, 0, 1, QString(), 5, tr("Grid points"));
    m_grid->setToolTip(tr("Values per parameter; the grid has this number cubed patients, times this number again for "
                          "each recruitment spread set."));
    const QString curveTip = tr("The controller linearizes with the nominal recruitment curve (the patient's, from "
                                "Stimulator > Stimulation); the patients' own curves spread by this much around it.");
    m_threshold = percentSpin(this, "robustnessThresholdSpin", tr("Threshold spread"),
                              tr("Uncertainty of the recruitment threshold. A patient whose threshold lies above the "
                                 "nominal one gets no force until the integrator crosses the difference. ") + curveTip);
    m_saturation = percentSpin(this, "robustnessSaturationSpin", tr("Saturation spread"),
                               tr("Uncertainty of the recruitment saturation: a steeper or flatter curve is a higher "
                                  "or lower muscle gain. ") + curveTip);
    m_plateau = percentSpin(this, "robustnessPlateauSpin", tr("Plateau spread"),
                            tr("Uncertainty of the plateau force: a weaker patient may not reach the setpoint at "
                               "all. ") + curveTip);
    for (CheckedSpinBox *c : {m_threshold, m_saturation, m_plateau})
        c->setValue(0.0);
    m_runButton = new QPushButton(tr("&Recompute now"), this);
    m_runButton->setObjectName(QStringLiteral("robustnessRunButton"));
    m_runButton->setToolTip(tr("The family is recomputed by itself after every change; this runs it again at once."));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("robustnessStatus"));
    m_status->setWordWrap(true);
    // rows of two label and field pairs (the ranges, then how the family is drawn), the status below: three pairs
    // a row made the view 599 px wide in pt_BR
    addField(grid, 0, 0, tr("β range:"), m_beta);
    addField(grid, 0, 1, tr("ξ range:"), m_xi);
    addField(grid, 1, 0, tr("ωn range:"), m_wn);
    addField(grid, 1, 1, tr("Sampling:"), m_sampling);
    addField(grid, 2, 0, tr("Patients:"), m_samples);
    addField(grid, 2, 1, tr("Seed:"), m_seed);
    addField(grid, 3, 1, tr("Grid points:"), m_grid);
    grid->addWidget(m_runButton, 3, 0, 1, 2);
    // the recruitment curve's spreads below; rows closer together, so that the plots keep their height
    addField(grid, 4, 0, tr("Threshold spread:"), m_threshold);
    addField(grid, 4, 1, tr("Saturation spread:"), m_saturation);
    addField(grid, 5, 0, tr("Plateau spread:"), m_plateau);
    grid->setVerticalSpacing(2);
    // the hint on a row of its own across the whole box, not squeezed into the last column
    grid->addWidget(m_status, 6, 0, 1, 5);
    grid->setColumnStretch(4, 1);

    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("robustnessSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto *summaryScroll = new QScrollArea(this);
    summaryScroll->setWidget(m_summary);
    summaryScroll->setWidgetResizable(true);
    summaryScroll->setFrameShape(QFrame::NoFrame);
    m_verdict = verdictBox(this, "robustnessVerdict");

    m_envelope = new ResponsePlot(this);
    m_envelope->setObjectName(QStringLiteral("robustnessEnvelopePlot"));
    m_scatter = new ResponsePlot(this);
    m_scatter->setObjectName(QStringLiteral("robustnessScatterPlot"));
    // the plots one above the other across the whole width; below them the verdict (DANGER lines first) beside
    // the numbers
    auto *text = new QWidget(this);
    auto *tv = new QHBoxLayout(text);
    tv->setContentsMargins(0, 0, 0, 0);
    tv->addWidget(m_verdict, 1);
    tv->addWidget(summaryScroll, 1);
    summaryScroll->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    auto *plots = new QSplitter(Qt::Vertical, this);
    m_results = plots;
    plots->addWidget(m_envelope);
    plots->addWidget(m_scatter);
    plots->addWidget(text);
    plots->setStretchFactor(0, 10); // the text a little less than before the recruitment fields' row: it scrolls
    plots->setStretchFactor(1, 8);
    plots->setStretchFactor(2, 5);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(family);
    layout->addWidget(plots, 1);

    m_live = new LiveRun(DebounceMs, this);
    m_state = std::make_unique<LiveViewState>(*this, *m_live, m_results);
    connect(m_live, &LiveRun::due, this, &RobustnessView::run);
    connect(m_runButton, &QPushButton::clicked, this, &RobustnessView::run);
    connect(m_sampling, &QComboBox::currentIndexChanged, this, &RobustnessView::updateSampling);
    updateSampling();
    for (CheckedSpinBox *s : {m_beta, m_xi, m_wn, m_samples, m_seed, m_grid, m_threshold, m_saturation, m_plateau}) {
        // a wrong entry too: refused
        connect(s, &QDoubleSpinBox::valueChanged, this, &RobustnessView::schedule);
        connect(s, &CheckedSpinBox::entryEdited, this, &RobustnessView::schedule);
    }
    connect(m_sampling, &QComboBox::currentIndexChanged, this, &RobustnessView::schedule);
    m_status->setText(tr("The family is simulated when this view is shown, and again after every change."));
    fillEnvelopePlot(*m_envelope, RobustnessRun{});
    fillMetricsScatter(*m_scatter, RobustnessRun{});
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

RobustnessView::~RobustnessView() = default;

void RobustnessView::updateSampling()
{
    const bool grid = m_sampling->currentIndex() == 1;
    m_samples->setEnabled(!grid);
    m_seed->setEnabled(!grid);
    m_grid->setEnabled(grid);
}

void RobustnessView::setRanges(double betaPct, double xiPct, double wnPct)
{
    m_beta->setValue(betaPct);
    m_xi->setValue(xiPct);
    m_wn->setValue(wnPct);
}

void RobustnessView::setMonteCarlo(int samples, std::uint64_t seed)
{
    m_sampling->setCurrentIndex(0);
    m_samples->setValue(samples);
    m_seed->setValue(int(seed));
}

void RobustnessView::setGrid(int points)
{
    m_sampling->setCurrentIndex(1);
    m_grid->setValue(points);
}

void RobustnessView::setRecruitmentSpread(double thresholdPct, double saturationPct, double plateauPct)
{
    m_threshold->setValue(thresholdPct);
    m_saturation->setValue(saturationPct);
    m_plateau->setValue(plateauPct);
}

RobustnessSpec RobustnessView::robustnessSpec() const
{
    const StudySpec nominal = m_provider ? m_provider() : StudySpec{};
    RobustnessSpec s = robustnessAroundNominal(nominal, m_beta->value(), m_xi->value(), m_wn->value());
    s.sampling = m_sampling->currentIndex() == 1 ? FamilySampling::Grid : FamilySampling::MonteCarlo;
    s.samples = int(m_samples->value());
    s.seed = std::uint64_t(m_seed->value());
    s.gridPoints = int(m_grid->value());
    s.recruitment = {m_threshold->value(), m_saturation->value(), m_plateau->value()};
    return s;
}

void RobustnessView::nominalChanged(const StudySpec &spec)
{
    const auto runKey = m_run ? std::optional<QString>(nominalKey(m_run->spec.nominal)) : std::nullopt;
    if (m_state->nominalChanged(nominalKey(spec), runKey) == LiveViewState::Nominal::OutOfDate)
        m_status->setText(tr("The patient or the design changed since this run: it is simulated again when this "
                             "view is shown. The report leaves an out-of-date run out."));
}

void RobustnessView::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_state->shown(m_run.has_value());
}

void RobustnessView::schedule()
{
    m_state->schedule(m_run.has_value());
}

void RobustnessView::setStale(bool stale)
{
    m_state->setStale(stale, m_run.has_value());
}

QStringList RobustnessView::problems() const
{
    return problemsOf({m_beta, m_xi, m_wn, m_samples, m_seed, m_grid, m_threshold, m_saturation, m_plateau});
}

void RobustnessView::run()
{
    m_live->drop(); // a run still going is of older inputs: whatever it hands over is dropped
    m_state->dirty = false;
    m_state->running = false;
    setStale(true);
    if (const QStringList wrong = problems(); !wrong.isEmpty()) {
        m_status->setText(redText(tr("Not computed: %1 Correct the red fields.").arg(wrong.join(QLatin1Char(' ')))));
        return;
    }
    const RobustnessSpec spec = robustnessSpec();
    const double b = m_beta->value(), x = m_xi->value(), w = m_wn->value();
    // the first patients of the same seeded draw (the grid: a coarser grid), shown while the rest computes
    std::optional<RobustnessSpec> preview;
    if (spec.sampling == FamilySampling::MonteCarlo && spec.samples > PreviewPatients) {
        preview = spec;
        preview->samples = PreviewPatients;
    } else if (const int axes = 3 + (spec.recruitment.thresholdPct > 0.0) + (spec.recruitment.saturationPct > 0.0) +
                                (spec.recruitment.plateauPct > 0.0);
               spec.sampling == FamilySampling::Grid && std::pow(double(spec.gridPoints), axes) > PreviewPatients) {
        preview = spec;
        preview->gridPoints = int(std::floor(std::pow(double(PreviewPatients), 1.0 / axes) + 1e-9));
    }
    m_state->running = true;
    if (!preview)
        m_status->setText(tr("Simulating the family…"));
    else if (preview->sampling == FamilySampling::Grid)
        m_status->setText(tr("Simulating a coarser grid first, then the whole family…"));
    else
        m_status->setText(tr("Simulating the first %1 patients, then the whole family…").arg(preview->samples));
    m_live->start([this, spec, preview, b, x, w](const std::atomic<bool> &cancelled, const LiveRun::Deliver &deliver) {
        if (preview) {
            auto first = std::make_shared<RobustnessRun>(computeRobustnessRun(*preview, b, x, w, &cancelled));
            if (cancelled)
                return;
            deliver([this, first] { showRun(std::move(*first), true); });
            if (!first->result.ok())
                return; // the whole family would fail the same way
        }
        auto all = std::make_shared<RobustnessRun>(computeRobustnessRun(spec, b, x, w, &cancelled));
        if (!cancelled)
            deliver([this, all] { showRun(std::move(*all), false); });
    });
    emit started();
}

void RobustnessView::showRun(RobustnessRun run, bool preview)
{
    if (!preview || !run.result.ok())
        m_state->running = false;
    if (!run.result.ok()) {
        m_status->setText(QStringLiteral("<span style=\"color:#c02020\">%1</span>").arg(run.result.error.toHtmlEscaped()));
        m_run.reset();
        m_preview = false;
        setStale(false);
        m_summary->clear();
        m_verdict->clear();
        fillEnvelopePlot(*m_envelope, RobustnessRun{});
        fillMetricsScatter(*m_scatter, RobustnessRun{});
        emit finished();
        return;
    }
    m_run = std::move(run);
    m_preview = preview;
    const RobustnessResult &r = m_run->result;
    m_state->current = m_state->nominalKey.isEmpty() || nominalKey(m_run->spec.nominal) == m_state->nominalKey;
    if (preview && m_run->spec.sampling == FamilySampling::Grid)
        m_status->setText(tr("A coarser grid of %1 patients shown (simulated in %2 ms); simulating the whole family…")
                              .arg(r.members.size())
                              .arg(QLocale().toString(m_run->elapsedMs, 'f', 0)));
    else if (preview)
        m_status->setText(tr("First %1 patients shown (simulated in %2 ms); simulating the whole family…")
                              .arg(r.members.size())
                              .arg(QLocale().toString(m_run->elapsedMs, 'f', 0)));
    else
        m_status->setText(tr("%1 patients simulated in %2 ms.").arg(r.members.size()).arg(QLocale().toString(m_run->elapsedMs, 'f', 0)));
    QString s = QStringLiteral("<b>%1</b><br>").arg(familyDescription(*m_run).toHtmlEscaped());
    s += tr("Meeting the specification: <b>%1 %</b>").arg(QLocale().toString(r.shareMeetingSpec * 100.0, 'f', 1)) + QStringLiteral("<br>");
    s += tr("Unstable or never settling: %1").arg(r.unstable) + QStringLiteral("<br>");
    s += tr("D/A wrap-around: %1").arg(r.dacWrapPlants) + QStringLiteral("<br>");
    s += tr("Never reaching the setpoint: %1").arg(r.neverReachSetpoint) + QStringLiteral("<br>");
    s += tr("Gains: Kp = %1, Ki = %2, Kd = %3")
             .arg(numberText(r.gains.kp), numberText(r.gains.ki), numberText(r.gains.kd)) +
         QStringLiteral("<br><br>");
    s += QStringLiteral("<b>%1</b> %2<br>").arg(tr("Settling time [s]:"), distributionText(r.settlingTimeS));
    s += QStringLiteral("<b>%1</b> %2<br>").arg(tr("Overshoot [%]:"), distributionText(r.overshootPct, 3));
    s += QStringLiteral("<b>%1</b> %2<br>").arg(tr("Steady-state error:"), distributionText(r.steadyStateError, 3));
    s += QStringLiteral("<b>%1</b> %2").arg(tr("Peak output [V]:"), distributionText(r.peakOutputV, 4));
    if (r.worst) {
        const FamilyMember &w = r.members[*r.worst];
        s += QStringLiteral("<br><br>") +
             tr("Worst patient: %1 (settling time %2, overshoot %3 %)")
                 .arg(w.patient.name.toHtmlEscaped(), settlingText(w.outcome.metrics),
                      numberText(w.outcome.metrics.overshootPct, QString(), 3));
    }
    m_summary->setText(s);
    m_verdict->setHtml(verdictHtml(r.verdict));
    fillEnvelopePlot(*m_envelope, *m_run);
    fillMetricsScatter(*m_scatter, *m_run);
    setStale(false);
    if (preview) {
        emit previewShown();
        return;
    }
    emit statusMessage(tr("Robustness: %1 % of %2 patients meet the specification.")
                           .arg(QLocale().toString(r.shareMeetingSpec * 100.0, 'f', 1))
                           .arg(r.members.size()));
    emit finished();
}

// ---------------------------------------------------------------------------------------------------------------

FatigueView::FatigueView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("fatigueView"));
    auto *box = new QGroupBox(tr("Fatigue scenario"), this);
    auto *grid = new QGridLayout(box);
    m_profile = new QComboBox(this);
    m_profile->setObjectName(QStringLiteral("fatigueProfileCombo"));
    m_profile->addItem(tr("Exponential"));
    m_profile->addItem(tr("Linear"));
    m_profile->setToolTip(tr("How the muscle's gain β falls over the session."));
    m_final = field(this, "fatigueFinalSpin", 1.0, 100.0, 1, 1.0, QStringLiteral(" %"), 60.0, tr("Final β"));
    m_final->setToolTip(tr("β falls to this share of its value at the start."));
    m_time = field(this, "fatigueTimeSpin", 0.1, 100000.0, 1, 1.0, tr(" s"), 60.0, tr("Fatigue time"));
    m_time->setToolTip(tr("Linear: the time at which β reaches its final value. Exponential: the time constant."));
    m_duration = field(this, "fatigueDurationSpin", 0.5, 3600.0, 1, 1.0, tr(" s"), 120.0, tr("Session"));
    m_duration->setToolTip(tr("How long the simulated session lasts."));
    m_steps = new QLineEdit(this);
    m_steps->setObjectName(QStringLiteral("fatigueStepsEdit"));
    m_steps->setPlaceholderText(tr("e.g. 40:0.8, 80:1"));
    m_steps->setToolTip(tr("Optional setpoint changes as time:value pairs (seconds, volts); empty: hold the "
                           "setpoint of the specifications."));
    m_runButton = new QPushButton(tr("Recompute &now"), this);
    m_runButton->setObjectName(QStringLiteral("fatigueRunButton"));
    m_runButton->setToolTip(tr("The session is simulated again by itself after every change; this runs it again at once."));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("fatigueStatus"));
    m_status->setWordWrap(true);
    // two pairs a row (three made the view 618 px wide in pt_BR)
    addField(grid, 0, 0, tr("Profile:"), m_profile);
    addField(grid, 0, 1, tr("Final β:"), m_final);
    addField(grid, 1, 0, tr("Fatigue time:"), m_time);
    addField(grid, 1, 1, tr("Session:"), m_duration);
    addField(grid, 2, 0, tr("Setpoint steps:"), m_steps, 2);
    grid->addWidget(m_runButton, 3, 0, 1, 2);
    grid->addWidget(m_status, 4, 0, 1, 5);
    grid->setColumnStretch(4, 1);
    m_verdict = verdictBox(this, "fatigueVerdict");

    m_force = new ResponsePlot(this);
    m_force->setObjectName(QStringLiteral("fatigueForcePlot"));
    m_stimulus = new ResponsePlot(this);
    m_stimulus->setObjectName(QStringLiteral("fatigueStimulusPlot"));
    m_beta = new ResponsePlot(this);
    m_beta->setObjectName(QStringLiteral("fatigueBetaPlot"));
    auto *plots = new QSplitter(Qt::Vertical, this);
    m_results = plots;
    plots->addWidget(m_force);
    plots->addWidget(m_stimulus);
    plots->addWidget(m_beta);
    plots->addWidget(m_verdict);
    plots->setStretchFactor(0, 6);
    plots->setStretchFactor(1, 4);
    plots->setStretchFactor(2, 2);
    plots->setStretchFactor(3, 2);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(box);
    layout->addWidget(plots, 1);
    m_live = new LiveRun(DebounceMs, this);
    m_state = std::make_unique<LiveViewState>(*this, *m_live, m_results);
    connect(m_live, &LiveRun::due, this, &FatigueView::run);
    connect(m_runButton, &QPushButton::clicked, this, &FatigueView::run);
    for (CheckedSpinBox *s : {m_final, m_time, m_duration}) {
        connect(s, &QDoubleSpinBox::valueChanged, this, &FatigueView::schedule);
        connect(s, &CheckedSpinBox::entryEdited, this, &FatigueView::schedule);
    }
    connect(m_profile, &QComboBox::currentIndexChanged, this, &FatigueView::schedule);
    connect(m_steps, &QLineEdit::textChanged, this, &FatigueView::schedule);
    m_status->setText(tr("The session is simulated when this view is shown, and again after every change."));
    const FatigueRun empty;
    fillFatigueForcePlot(*m_force, empty);
    fillFatigueStimulusPlot(*m_stimulus, empty);
    fillFatigueBetaPlot(*m_beta, empty);
    guardWheelIn(this); // the wheel only when focused, also where the view is used on its own
}

FatigueView::~FatigueView() = default;

void FatigueView::nominalChanged(const StudySpec &spec)
{
    const auto runKey = m_run ? std::optional<QString>(nominalKey(m_run->spec.nominal)) : std::nullopt;
    if (m_state->nominalChanged(nominalKey(spec), runKey) == LiveViewState::Nominal::OutOfDate)
        m_status->setText(tr("The patient or the design changed since this run: it is simulated again when this "
                             "view is shown. The report leaves an out-of-date run out."));
}

void FatigueView::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_state->shown(m_run.has_value());
}

void FatigueView::schedule()
{
    m_state->schedule(m_run.has_value());
}

void FatigueView::setStale(bool stale)
{
    m_state->setStale(stale, m_run.has_value());
}

std::optional<FatigueSpec> FatigueView::fatigueSpec(QString *error) const
{
    if (const QStringList wrong = problemsOf({m_final, m_time, m_duration}); !wrong.isEmpty()) {
        if (error)
            *error = tr("Not computed: %1 Correct the red fields.").arg(wrong.join(QLatin1Char(' ')));
        return std::nullopt;
    }
    FatigueSpec f;
    f.nominal = m_provider ? m_provider() : StudySpec{};
    f.profile = m_profile->currentIndex() == 1 ? FatigueProfile::Linear : FatigueProfile::Exponential;
    f.finalFraction = m_final->value() / 100.0;
    f.overTimeS = m_time->value();
    f.durationS = m_duration->value();
    const auto steps = parseSetpointSteps(m_steps->text(), error);
    if (!steps)
        return std::nullopt;
    f.setpointSteps = *steps;
    return f;
}

void FatigueView::run()
{
    m_live->drop();
    m_state->dirty = false;
    m_state->running = false;
    setStale(true);
    QString error;
    const auto spec = fatigueSpec(&error);
    if (!spec) {
        m_status->setText(QStringLiteral("<span style=\"color:#c02020\">%1</span>").arg(error.toHtmlEscaped()));
        return;
    }
    m_state->running = true;
    m_status->setText(tr("Simulating the session…"));
    const FatigueSpec f = *spec;
    m_live->start([this, f](const std::atomic<bool> &cancelled, const LiveRun::Deliver &deliver) {
        auto r = std::make_shared<FatigueRun>(computeFatigueRun(f));
        if (!cancelled) // one simulation, not cut short: a result of older inputs is dropped
            deliver([this, r] { showRun(std::move(*r)); });
    });
    emit started();
}

void FatigueView::showRun(FatigueRun run)
{
    m_state->running = false;
    if (!run.result.ok()) {
        m_status->setText(QStringLiteral("<span style=\"color:#c02020\">%1</span>").arg(run.result.error.toHtmlEscaped()));
        m_run.reset();
        setStale(false);
        m_verdict->clear();
        emit finished();
        return;
    }
    m_run = std::move(run);
    m_state->current = m_state->nominalKey.isEmpty() || nominalKey(m_run->spec.nominal) == m_state->nominalKey;
    m_status->setText(tr("Session of %1 s simulated in %2 ms.")
                          .arg(numberText(m_run->spec.durationS))
                          .arg(QLocale().toString(m_run->elapsedMs, 'f', 0)));
    m_verdict->setHtml(verdictHtml(m_run->result.verdict));
    fillFatigueForcePlot(*m_force, *m_run);
    fillFatigueStimulusPlot(*m_stimulus, *m_run);
    fillFatigueBetaPlot(*m_beta, *m_run);
    setStale(false);
    emit finished();
}

} // namespace rehab::widgets
