// SPDX-License-Identifier: GPL-3.0-or-later
// The Stimulation view of the EENM-PID tab: modulation law, recruitment curve, pulse train and the safety envelope.
#include "widgets/eenm/stimulation_view.h"

#include "core/eenm/pid_design.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rehab::widgets {

using namespace rehab::eenm;

StimulationRun computeStimulationRun(const StudySpec &study, const StimulationSettings &settings)
{
    StimulationRun run;
    run.law = checkStimulator(settings.stimulator, settings.envelope);
    if (!run.law.checked) { // an invalid stimulator or envelope: nothing is within anything
        run.error = run.law.error;
        return run;
    }
    if (!run.law.within())
        return run;
    if (auto e = validateRecruitment(settings.recruitment)) {
        run.error = *e;
        return run;
    }
    const DesignResult design = designPid(study.patient, study.design);
    if (!design.design) {
        run.error = design.error;
        return run;
    }
    PulseSimulationSpec spec;
    spec.patient = study.patient;
    spec.gains = study.simulation.gainsOverride.value_or(design.design->gains);
    spec.samplingTimeS = study.design.samplingTimeS;
    spec.durationS = study.simulation.durationS;
    spec.setpointN = study.simulation.setpoint;
    spec.metrics = study.simulation.metrics;
    spec.stimulator = settings.stimulator;
    spec.recruitment = settings.recruitment;
    spec.envelope = settings.envelope;
    spec.linearize = true;
    run.linearized = simulatePulses(spec);
    spec.linearize = false;
    run.direct = simulatePulses(spec);
    if (!run.linearized->ok())
        run.error = run.linearized->error;
    return run;
}

void fillRecruitmentPlot(ResponsePlot &plot, const StimulationSettings &s)
{
    plot.clear();
    std::vector<double> pw, force;
    for (int i = 0; i <= 200; ++i) {
        const double w = s.stimulator.pulseWidthMaxUs * i / 200.0;
        pw.push_back(w);
        force.push_back(s.recruitment.maxForceN * s.recruitment.activation(s.stimulator.currentMa * w * 1e-3));
    }
    plot.addSeries(StimulationView::tr("Recruitment curve"), pw, force, QColor(0x1f, 0x77, 0xb4));
    const double th = s.recruitment.thresholdUc * 1e3 / s.stimulator.currentMa;
    const double sat = s.recruitment.saturationUc * 1e3 / s.stimulator.currentMa;
    plot.addSeries(StimulationView::tr("Threshold and saturation"), {th, sat}, {0.0, s.recruitment.maxForceN},
                   QColor(0xd6, 0x27, 0x28), ResponsePlot::Style::Points, 6.0);
    plot.finish();
}

bool fillStimulationForcePlot(ResponsePlot &plot, const StimulationRun &run, bool lin, double setpoint)
{
    plot.clear();
    const std::optional<PulseSimulationResult> &shown = lin ? run.linearized : run.direct;
    const std::optional<PulseSimulationResult> &other = lin ? run.direct : run.linearized;
    if (!(shown && shown->ok() && other && other->ok()))
        return false;
    plot.addSeries(lin ? StimulationView::tr("Force, linearized") : StimulationView::tr("Force, without linearization"),
                   shown->loop.t, shown->loop.y, QColor(0x1f, 0x77, 0xb4));
    plot.addSeries(lin ? StimulationView::tr("Force, without linearization") : StimulationView::tr("Force, linearized"),
                   other->loop.t, other->loop.y, QColor(0x99, 0x99, 0x99), ResponsePlot::Style::Dashed);
    plot.addLevel(StimulationView::tr("Setpoint"), setpoint, 0.0, shown->loop.t.back(), QColor(0x2c, 0xa0, 0x2c));
    plot.finish();
    return true;
}

StimulationView::StimulationView(QWidget *parent)
    : QWidget(parent)
{
    auto *form = new QFormLayout;
    m_modulation = new QComboBox(this);
    m_modulation->setObjectName(QStringLiteral("stimModulationCombo"));
    m_modulation->addItem(tr("Pulse width"), QStringLiteral("pw"));
    m_modulation->addItem(tr("Amplitude (current)"), QStringLiteral("amplitude"));
    m_modulation->addItem(tr("Frequency"), QStringLiteral("frequency"));
    m_modulation->setToolTip(tr("The pulse parameter the controller's D/A voltage (0 to 0.1 V) sets; the other two stay fixed."));
    form->addRow(tr("Modulation:"), m_modulation);
    const auto spin = [this, form](const char *name, double min, double max, int decimals, double step, double value,
                                   const QString &suffix, const QString &label, const QString &tip, QFormLayout *into) {
        CheckedSpinBox *s = makeSpinBox(this, name, min, max, decimals, step, suffix);
        s->setValue(value);
        s->setToolTip(tip);
        // named in the messages as its label says (the form is nested: the field cannot find its label itself)
        s->setAccessibleName(QString(label).remove(QLatin1Char('&')).remove(QLatin1Char(':')).trimmed());
        (into ? into : form)->addRow(label, s);
        connect(s, &QDoubleSpinBox::valueChanged, this, [this, s] { edited(s); });
        connect(s, &CheckedSpinBox::entryEdited, this, [this, s] { edited(s); }); // a wrong entry too: it blocks
        return s;
    };
    const StimulationSettings d;
    m_pw = spin("stimPulseWidthSpin", 20, 500, 0, 10, d.stimulator.pulseWidthUs, tr(" µs"), tr("Pulse width:"),
                tr("Per phase, when the pulse width is not modulated."), nullptr);
    m_current = spin("stimCurrentSpin", 1, 130, 1, 1, d.stimulator.currentMa, tr(" mA"), tr("Current:"),
                     tr("When the current is not modulated; the recruitment curve's pulse widths are at this current."), nullptr);
    m_frequency = spin("stimFrequencySpin", 10, 100, 1, 1, d.stimulator.frequencyHz, tr(" Hz"), tr("Frequency:"),
                       tr("The pulse rate when it is not modulated; the muscle model's nominal rate."), nullptr);
    m_shape = new QComboBox(this);
    m_shape->setObjectName(QStringLiteral("stimCurveCombo"));
    m_shape->addItem(tr("Piecewise linear"), QStringLiteral("linear"));
    m_shape->addItem(tr("Sigmoid"), QStringLiteral("sigmoid"));
    form->addRow(tr("Recruitment curve:"), m_shape);
    // the patient's curve in charge per phase, as identified: the stimulator's current does not rescale it
    m_threshold = spin("stimThresholdSpin", 0, 500, 2, 0.5, d.recruitment.thresholdUc, tr(" µC"), tr("Threshold:"),
                       tr("No force below this charge per phase (100 µs at 40 mA is only a typical figure: identify the patient's)."), nullptr);
    m_saturation = spin("stimSaturationSpin", 0.01, 1000, 2, 0.5, d.recruitment.saturationUc, tr(" µC"), tr("Saturation:"),
                        tr("The plateau force above this charge per phase."), nullptr);
    m_curveHint = new QLabel(this);
    m_curveHint->setObjectName(QStringLiteral("stimCurveHintLabel"));
    m_curveHint->setWordWrap(true);
    form->addRow(m_curveHint);
    m_maxForce = spin("stimMaxForceSpin", 0.01, 1000, 2, 0.1, d.recruitment.maxForceN, tr(" N"), tr("Plateau force:"),
                      tr("The force at full recruitment."), nullptr);
    m_linearize = new QCheckBox(tr("Linearize (inverse of the recruitment curve)"), this);
    m_linearize->setObjectName(QStringLiteral("stimLinearizeCheck"));
    m_linearize->setChecked(true);
    m_linearize->setToolTip(tr("The controller's output passes through the inverse of the recruitment curve, so that the "
                               "PID designed on the linear model sees a linear plant again."));
    form->addRow(m_linearize);

    auto *envelopeBox = new QGroupBox(tr("Safety envelope (the patient's limits)"), this);
    auto *env = new QFormLayout(envelopeBox);
    m_maxPw = spin("stimMaxPulseWidthSpin", 1, 1000, 0, 10, d.envelope.maxPulseWidthUs, tr(" µs"), tr("Largest pulse width:"), QString(), env);
    m_maxCurrent = spin("stimMaxCurrentSpin", 1, 500, 1, 1, d.envelope.maxCurrentMa, tr(" mA"), tr("Largest current:"), QString(), env);
    m_maxFrequency = spin("stimMaxFrequencySpin", 1, 200, 1, 1, d.envelope.maxFrequencyHz, tr(" Hz"), tr("Largest frequency:"), QString(), env);
    m_maxCharge = spin("stimMaxChargeSpin", 0.1, 500, 2, 1, d.envelope.maxChargePerPhaseUc, tr(" µC"), tr("Largest charge per phase:"),
                       tr("Q = I × PW"), env);
    m_area = spin("stimElectrodeAreaSpin", 0.1, 500, 1, 1, d.envelope.electrodeAreaCm2, tr(" cm²"), tr("Electrode area:"), QString(), env);
    m_maxDensity = spin("stimMaxDensitySpin", 0.01, 100, 2, 0.1, d.envelope.maxChargeDensityUcPerCm2, tr(" µC/cm²"),
                        tr("Largest charge density:"), tr("Charge per phase over the electrode area."), env);
    m_maxEnergy = spin("stimMaxEnergySpin", 0.01, 300, 2, 1, d.envelope.maxEnergyPerPulseMj, tr(" mJ"), tr("Largest energy per pulse:"),
                       tr("Into 500 Ω; IEC 60601-2-10 allows at most 300 mJ."), env);
    m_slew = spin("stimSlewSpin", 0.1, 500, 1, 1, d.envelope.maxPulseWidthStepUs, tr(" µs"), tr("Largest step per pulse:"),
                  tr("Slew limit of the pulse width (in pulse width modulation); a step becomes a ramp. The stop is never rate-limited."), env);
    m_setBy = new QLineEdit(this);
    m_setBy->setObjectName(QStringLiteral("stimSetByEdit"));
    m_setBy->setPlaceholderText(tr("Clinician's name"));
    env->addRow(tr("Set by:"), m_setBy);

    m_verdict = new QLabel(this);
    m_verdict->setObjectName(QStringLiteral("stimVerdictLabel"));
    m_verdict->setWordWrap(true);
    m_verdict->setTextFormat(Qt::RichText);
    m_margins = new QTableWidget(0, 5, this);
    m_margins->setObjectName(QStringLiteral("stimMarginsTable"));
    m_margins->setHorizontalHeaderLabels({tr("Envelope limit"), tr("Largest pulse"), tr("Limit value"), tr("Margin"), tr("Margin %")});
    m_margins->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_margins->horizontalHeader()->setStretchLastSection(true);
    m_margins->verticalHeader()->hide();
    m_margins->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_margins->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_margins->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);

    m_recruitment = new ResponsePlot(this);
    m_recruitment->setObjectName(QStringLiteral("stimRecruitmentPlot"));
    m_recruitment->setAxisLabels(tr("Pulse width [µs]"), tr("Force [N]"));
    m_recruitment->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_recruitment->setMinimumHeight(220);
    m_force = new ResponsePlot(this);
    m_force->setObjectName(QStringLiteral("stimForcePlot"));
    m_force->setAxisLabels(tr("Time [s]"), tr("Force [N]"));
    m_force->setLegendCorner(Qt::AlignRight | Qt::AlignBottom);
    m_force->setMinimumHeight(260);
    m_pulses = new ResponsePlot(this);
    m_pulses->setObjectName(QStringLiteral("stimPulsePlot"));
    m_pulses->setAxisLabels(tr("Time [s]"), tr("Pulse width [µs]"));
    m_pulses->setLegendAbove(2);
    m_pulses->setMinimumHeight(200);

    // one column that scrolls: the tab's middle is narrow at 1280 px; wide screens put the controls beside the plots
    auto *controls = new QWidget(this);
    auto *controlsLayout = new QVBoxLayout(controls);
    controlsLayout->addLayout(form);
    controlsLayout->addWidget(envelopeBox);
    controlsLayout->addStretch();
    auto *results = new QWidget(this);
    auto *resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    resultsLayout->addWidget(m_verdict);
    resultsLayout->addWidget(m_margins);
    resultsLayout->addWidget(m_recruitment);
    resultsLayout->addWidget(m_force);
    resultsLayout->addWidget(m_pulses);
    auto *content = new QWidget(this);
    auto *grid = new QGridLayout(content);
    grid->addWidget(controls, 0, 0);
    grid->addWidget(results, 1, 0);
    m_wideLayout = [grid, controls, results](bool wide) {
        grid->removeWidget(controls);
        grid->removeWidget(results);
        grid->addWidget(controls, 0, 0, Qt::AlignTop);
        grid->addWidget(results, wide ? 0 : 1, wide ? 1 : 0);
        grid->setColumnStretch(1, wide ? 1 : 0);
    };
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll);

    connect(m_modulation, &QComboBox::currentIndexChanged, this, [this] { edited(m_modulation); });
    connect(m_shape, &QComboBox::currentIndexChanged, this, [this] { edited(m_shape); });
    connect(m_setBy, &QLineEdit::textEdited, this, [this] { edited(m_setBy); });
    connect(m_linearize, &QCheckBox::toggled, this, &StimulationView::showRun);
    resetSettings();
}

QList<CheckedSpinBox *> StimulationView::fields() const
{
    return {m_pw,     m_current, m_frequency, m_threshold, m_saturation, m_maxForce, m_maxPw,
            m_maxCurrent, m_maxFrequency, m_maxCharge, m_area, m_maxDensity, m_maxEnergy, m_slew};
}

bool StimulationView::isAcceptable() const
{
    for (const CheckedSpinBox *f : fields())
        if (!f->isAcceptable())
            return false;
    return true;
}

QStringList StimulationView::problems() const
{
    QStringList out;
    for (const CheckedSpinBox *f : fields())
        if (auto p = f->problem())
            out << *p;
    return out;
}

StimulationSettings StimulationView::settings() const
{
    StimulationSettings s = m_base;
    const auto take = [this](const CheckedSpinBox *field, double &into) {
        if (m_edited.contains(field))
            into = field->value();
    };
    if (m_edited.contains(m_modulation))
        s.stimulator.modulation = modulationFromKey(m_modulation->currentData().toString()).value_or(Modulation::PulseWidth);
    take(m_pw, s.stimulator.pulseWidthUs);
    take(m_current, s.stimulator.currentMa);
    take(m_frequency, s.stimulator.frequencyHz);
    if (m_edited.contains(m_shape))
        s.recruitment.shape = recruitmentShapeFromKey(m_shape->currentData().toString()).value_or(RecruitmentCurve::Shape::PiecewiseLinear);
    take(m_threshold, s.recruitment.thresholdUc);
    take(m_saturation, s.recruitment.saturationUc);
    take(m_maxForce, s.recruitment.maxForceN);
    SafetyEnvelope &e = s.envelope;
    take(m_maxPw, e.maxPulseWidthUs);
    take(m_maxCurrent, e.maxCurrentMa);
    take(m_maxFrequency, e.maxFrequencyHz);
    take(m_maxCharge, e.maxChargePerPhaseUc);
    take(m_area, e.electrodeAreaCm2);
    take(m_maxDensity, e.maxChargeDensityUcPerCm2);
    take(m_maxEnergy, e.maxEnergyPerPulseMj);
    take(m_slew, e.maxPulseWidthStepUs);
    if (m_edited.contains(m_setBy))
        e.setBy = m_setBy->text();
    return s;
}

void StimulationView::setSettings(const StimulationSettings &s)
{
    const QSignalBlocker blockers[] = {QSignalBlocker(m_modulation), QSignalBlocker(m_shape), QSignalBlocker(m_pw),
                                       QSignalBlocker(m_current), QSignalBlocker(m_frequency), QSignalBlocker(m_threshold),
                                       QSignalBlocker(m_saturation), QSignalBlocker(m_maxForce), QSignalBlocker(m_maxPw),
                                       QSignalBlocker(m_maxCurrent), QSignalBlocker(m_maxFrequency), QSignalBlocker(m_maxCharge),
                                       QSignalBlocker(m_area), QSignalBlocker(m_maxDensity), QSignalBlocker(m_maxEnergy),
                                       QSignalBlocker(m_slew)};
    m_base = s;
    m_edited.clear();
    followLimits(s); // before the values: a file's value outside the ranges is shown flagged, never clamped
    m_modulation->setCurrentIndex(m_modulation->findData(modulationKey(s.stimulator.modulation)));
    m_shape->setCurrentIndex(m_shape->findData(recruitmentShapeKey(s.recruitment.shape)));
    // kept and flagged, never clamped or rounded: a value the field cannot hold stays the file's
    m_pw->showValue(s.stimulator.pulseWidthUs);
    m_current->showValue(s.stimulator.currentMa);
    m_frequency->showValue(s.stimulator.frequencyHz);
    m_threshold->showValue(s.recruitment.thresholdUc);
    m_saturation->showValue(s.recruitment.saturationUc);
    m_maxForce->showValue(s.recruitment.maxForceN);
    m_maxPw->showValue(s.envelope.maxPulseWidthUs);
    m_maxCurrent->showValue(s.envelope.maxCurrentMa);
    m_maxFrequency->showValue(s.envelope.maxFrequencyHz);
    m_maxCharge->showValue(s.envelope.maxChargePerPhaseUc);
    m_area->showValue(s.envelope.electrodeAreaCm2);
    m_maxDensity->showValue(s.envelope.maxChargeDensityUcPerCm2);
    m_maxEnergy->showValue(s.envelope.maxEnergyPerPulseMj);
    m_slew->showValue(s.envelope.maxPulseWidthStepUs);
    m_setBy->setText(s.envelope.setBy);
    m_kept = true;
    if (isVisible())
        recompute();
    else
        m_dirty = true;
}

void StimulationView::resetSettings()
{
    setSettings(StimulationSettings{});
    m_kept = false;
}

void StimulationView::edited(QObject *field)
{
    m_edited.insert(field);
    m_kept = true;
    emit changed();
    recompute();
}

void StimulationView::nominalChanged(const StudySpec &spec)
{
    m_spec = spec;
    if (isVisible())
        recompute();
    else
        m_dirty = true;
}

void StimulationView::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    const bool wide = width() >= WideLayoutPx;
    if (wide != m_wide || !m_layoutSet) {
        m_wide = wide;
        m_layoutSet = true;
        m_wideLayout(wide);
    }
}

void StimulationView::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_dirty)
        recompute();
}

void StimulationView::followLimits(const StimulationSettings &s)
{
    const StimulatorSpec &st = s.stimulator;
    const SafetyEnvelope &e = s.envelope;
    struct Limit {
        CheckedSpinBox *field;
        Modulation modulation;
        double lo, hi, envelopeMax;
        const char *loName, *hiName, *envelopeName;
    };
    const Limit limits[] = {
        {m_pw, Modulation::PulseWidth, st.pulseWidthMinUs, st.pulseWidthMaxUs, e.maxPulseWidthUs,
         QT_TR_NOOP("the stimulator's shortest pulse width"), QT_TR_NOOP("the stimulator's longest pulse width"),
         QT_TR_NOOP("the safety envelope's largest pulse width")},
        {m_current, Modulation::Amplitude, st.currentMinMa, st.currentMaxMa, e.maxCurrentMa,
         QT_TR_NOOP("the stimulator's smallest current"), QT_TR_NOOP("the stimulator's largest current"),
         QT_TR_NOOP("the safety envelope's largest current")},
        {m_frequency, Modulation::Frequency, st.frequencyMinHz, st.frequencyMaxHz, e.maxFrequencyHz,
         QT_TR_NOOP("the stimulator's lowest frequency"), QT_TR_NOOP("the stimulator's highest frequency"),
         QT_TR_NOOP("the safety envelope's largest frequency")},
    };
    for (const Limit &l : limits) {
        if (!(l.lo > 0.0) || !(l.hi >= l.lo) || !std::isfinite(l.hi))
            continue; // an invalid stimulator: its own error says so, the field keeps its range
        // the modulated parameter's fixed value is not used; the law's largest pulse is checked against the envelope
        const bool envelopeFirst = st.modulation != l.modulation && l.envelopeMax > 0.0 && l.envelopeMax < l.hi;
        // (an envelope below the stimulator's smallest value leaves that one value, named by the envelope)
        l.field->setLimits(l.lo, envelopeFirst ? std::max(l.lo, l.envelopeMax) : l.hi, tr(l.loName),
                           tr(envelopeFirst ? l.envelopeName : l.hiName));
    }
}

void StimulationView::recompute()
{
    m_dirty = false;
    followLimits(settings()); // the ranges first: a field they accept again gives its entry to this run, not its last value
    const StimulationSettings s = settings();
    m_run = {};
    if (!isAcceptable()) { // an entry the field cannot use: nothing checked, nothing simulated
        m_run.error = tr("Not checked: these entries cannot be used. %1").arg(problems().join(QLatin1Char(' ')));
        showRun();
        return;
    }
    // the law's largest pulse against the envelope needs no recruitment curve: always checked
    m_run = computeStimulationRun(m_spec, s);
    showRun();
}

void StimulationView::showRun()
{
    const QLocale locale;
    const auto n = [&locale](double v) { return locale.toString(v, 'g', 4); };
    m_margins->setRowCount(int(m_run.law.margins.size()));
    for (int i = 0; i < int(m_run.law.margins.size()); ++i) {
        const LimitMargin &m = m_run.law.margins[std::size_t(i)];
        const QString unit = QString(m.unit).replace(QStringLiteral("uC"), QStringLiteral("µC")).replace(QStringLiteral("us"), QStringLiteral("µs")).replace(QStringLiteral("cm2"), QStringLiteral("cm²"));
        const QStringList cells{limitName(m.key), n(m.value) + u' ' + unit, n(m.limit) + u' ' + unit, n(m.margin) + u' ' + unit,
                                locale.toString(m.marginPct, 'f', 1) + QStringLiteral(" %")};
        for (int c = 0; c < cells.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (m.exceeded())
                item->setForeground(QColor(0xc0, 0x20, 0x20));
            m_margins->setItem(i, c, item);
        }
    }
    const SafetyEnvelope env = settings().envelope;
    const QString who = env.setBy.isEmpty() ? tr("limits set by: (not entered)") : tr("limits set by %1").arg(env.setBy.toHtmlEscaped());
    if (!m_run.error.isEmpty()) {
        m_verdict->setText(QStringLiteral("<b style='color:#c02020'>%1</b>").arg(m_run.error.toHtmlEscaped()));
    } else if (!m_run.law.within()) {
        m_verdict->setText(QStringLiteral("<b style='color:#c02020'>%1</b><br>%2<br><i>%3</i>")
                               .arg(tr("Refused: the stimulator's largest pulse is outside the safety envelope. Nothing is clamped."),
                                    m_run.law.violations().join(QStringLiteral("<br>")).toHtmlEscaped(), who));
    } else {
        m_verdict->setText(QStringLiteral("<b style='color:#207020'>%1</b> <i>(%2)</i>")
                               .arg(tr("Within the safety envelope: every pulse the law makes is inside every limit."), who));
    }

    const StimulationSettings s = settings();
    m_curveHint->setText(tr("Threshold %1 µs and saturation %2 µs at the fixed current of %3 mA.")
                             .arg(n(s.recruitment.thresholdUc * 1e3 / s.stimulator.currentMa),
                                  n(s.recruitment.saturationUc * 1e3 / s.stimulator.currentMa), n(s.stimulator.currentMa)));
    fillRecruitmentPlot(*m_recruitment, s);
    m_pulses->clear();
    const bool lin = m_linearize->isChecked();
    const std::optional<PulseSimulationResult> &shown = lin ? m_run.linearized : m_run.direct;
    const std::optional<PulseSimulationResult> &other = lin ? m_run.direct : m_run.linearized;
    if (shown && shown->ok() && other && other->ok()) {
        fillStimulationForcePlot(*m_force, m_run, lin, m_spec.simulation.setpoint);
        const bool pwMode = s.stimulator.modulation == Modulation::PulseWidth;
        const bool ampMode = s.stimulator.modulation == Modulation::Amplitude;
        const std::vector<double> &value = pwMode ? shown->pulses.pulseWidthUs : ampMode ? shown->pulses.currentMa : shown->pulses.frequencyHz;
        m_pulses->setAxisLabels(tr("Time [s]"), pwMode ? tr("Pulse width [µs]") : ampMode ? tr("Current [mA]") : tr("Frequency [Hz]"));
        m_pulses->addSeries(tr("Pulses (%1 delivered)").arg(shown->pulses.t.size()), shown->pulses.t, value,
                            QColor(0xff, 0x7f, 0x0e), ResponsePlot::Style::Points, 3.0);
        if (pwMode)
            m_pulses->addLevel(tr("Threshold"), s.recruitment.thresholdUc * 1e3 / s.stimulator.currentMa, 0.0, shown->loop.t.back(),
                               QColor(0xd6, 0x27, 0x28));
        m_force->setPlaceholder(QString());
    } else {
        m_force->clear();
        m_force->setPlaceholder(tr("No simulation: the stimulation is refused or cannot run."));
        m_pulses->setPlaceholder(tr("No pulses."));
    }
    if (!(shown && shown->ok() && other && other->ok()))
        m_force->finish();
    m_pulses->finish();
}

} // namespace rehab::widgets
