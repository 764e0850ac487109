// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: versioned JSON, written atomically; version 2 is a whole session (patient, specifications, simulation).
#include "core/io/patient_file.h"

#include "core/io/study_json.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStringList>

#include <cmath>

namespace rehab::io {

using namespace rehab::control;
using namespace rehab::eenm;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::io", text);
}

/// Reads the fields of one object; the first missing or mistyped field becomes the error.
class FieldReader {
public:
    FieldReader(const QJsonObject &o, QString path, QString &error)
        : m_o(o)
        , m_path(std::move(path))
        , m_error(error)
    {
    }

    double number(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            fail(key, tr("a number"));
            return 0.0;
        }
        return v.toDouble();
    }
    std::optional<double> optionalNumber(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isNull() || v.isUndefined())
            return std::nullopt;
        return number(key);
    }
    int integer(const char *key, int lo, int hi)
    {
        const double v = number(key);
        if (m_error.isEmpty() && (v != std::floor(v) || v < lo || v > hi))
            fail(key, tr("a whole number from %1 to %2").arg(lo).arg(hi));
        return int(v);
    }
    bool boolean(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isBool())
            fail(key, tr("true or false"));
        return v.toBool();
    }
    /// Index of the value in choices, or 0 with the error set.
    int choice(const char *key, std::initializer_list<const char *> choices)
    {
        const QString s = m_o.value(QLatin1String(key)).toString();
        int i = 0;
        QStringList names;
        for (const char *c : choices) {
            if (s == QLatin1String(c))
                return i;
            names.append(QLatin1String(c));
            ++i;
        }
        fail(key, names.join(QStringLiteral(", ")));
        return 0;
    }
    QJsonObject object(const char *key)
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isObject())
            fail(key, tr("an object"));
        return v.toObject();
    }
    QString path(const char *key) const { return m_path.isEmpty() ? QLatin1String(key) : m_path + u'.' + QLatin1String(key); }
    bool ok() const { return m_error.isEmpty(); }

private:
    void fail(const char *key, const QString &expected)
    {
        if (m_error.isEmpty())
            m_error = tr("The patient file has no valid \"%1\" (expected %2).").arg(path(key), expected);
    }

    QJsonObject m_o;
    QString m_path;
    QString &m_error;
};

ConverterSpec converterFromJson(const QJsonObject &o, const QString &path, QString &error)
{
    FieldReader f(o, path, error);
    ConverterSpec c;
    c.enabled = f.boolean("enabled");
    c.bits = f.integer("bits", 1, 24);
    const QJsonArray range = o.value(QStringLiteral("range")).toArray();
    if (range.size() != 2 || !range[0].isDouble() || !range[1].isDouble() || !(range[0].toDouble() < range[1].toDouble())) {
        if (error.isEmpty())
            error = tr("The patient file has no valid \"%1\" (expected [low, high] in volts, low below high).")
                        .arg(f.path("range"));
    } else {
        c.lowV = range[0].toDouble();
        c.highV = range[1].toDouble();
    }
    c.codeOffset = f.integer("codeOffset", -(1 << 24), 1 << 24);
    c.rounding = Rounding(f.choice("rounding", {"toward-zero", "floor", "nearest"}));
    c.overflow = f.choice("overflow", {"clamp", "wrap"}) == 1 ? Overflow::Wrap : Overflow::Clamp;
    return c;
}

QJsonObject specificationsToJson(const StudySpec &s)
{
    return {{QStringLiteral("clockMHz"), s.clockMHz},
            {QStringLiteral("samplingTimeS"), s.design.samplingTimeS},
            {QStringLiteral("settlingTimeS"), s.design.settlingTimeS},
            {QStringLiteral("method"), designMethodKey(s.design.method)},
            {QStringLiteral("psi"), s.design.psi},
            {QStringLiteral("overshootPct"), s.design.overshootPct},
            {QStringLiteral("alpha"), s.design.alpha},
            {QStringLiteral("precisionFraction"), s.precisionFraction}};
}

QJsonObject simulationOptionsToJson(const SimulationOptions &o)
{
    QJsonObject sim{
        {QStringLiteral("durationS"), o.durationS},
        {QStringLiteral("setpoint"), o.setpoint},
        {QStringLiteral("derivative"), o.derivative == DerivativeOn::Measurement ? QStringLiteral("measurement")
                                                                                 : QStringLiteral("error")},
        {QStringLiteral("arithmetic"), o.arithmetic == Arithmetic::Float32 ? QStringLiteral("float32") : QStringLiteral("double")},
        {QStringLiteral("adc"), converterToJson(o.adc)},
        {QStringLiteral("dac"), converterToJson(o.dac)},
        {QStringLiteral("settlingBand"), o.metrics.settlingBand},
        {QStringLiteral("riseLow"), o.metrics.riseLow},
        {QStringLiteral("riseHigh"), o.metrics.riseHigh},
        {QStringLiteral("gainsAsFirmwareReadsThem"), o.gainsAsFirmwareReadsThem},
        {QStringLiteral("samplePeriodFromTimer"), o.samplePeriodFromTimer},
        {QStringLiteral("outputLimitV"), o.outputLimitV ? QJsonValue(*o.outputLimitV) : QJsonValue(QJsonValue::Null)},
        {QStringLiteral("antiWindup"), o.antiWindup == AntiWindup::None                     ? QStringLiteral("none")
                                       : o.antiWindup == AntiWindup::ConditionalIntegration ? QStringLiteral("conditional")
                                                                                            : QStringLiteral("back-calculation")},
        {QStringLiteral("limitOutsideController"), o.limitOutsideController},
        {QStringLiteral("computationDelayS"), o.computationDelayS ? QJsonValue(*o.computationDelayS) : QJsonValue(QJsonValue::Null)},
        {QStringLiteral("interruptTimeAsDelay"), o.interruptTimeAsDelay},
    };
    sim.insert(QStringLiteral("gainsOverride"),
               o.gainsOverride ? QJsonValue(QJsonObject{{QStringLiteral("Kp"), o.gainsOverride->kp},
                                                        {QStringLiteral("Ki"), o.gainsOverride->ki},
                                                        {QStringLiteral("Kd"), o.gainsOverride->kd}})
                               : QJsonValue(QJsonValue::Null));
    return sim;
}

/// The specifications and simulation of a version 2 file; the error names the first bad field.
QString readSession(const QJsonObject &root, StudySpec &s)
{
    QString error;
    FieldReader top(root, QString(), error);
    const QJsonObject spec = top.object("specifications");
    const QJsonObject sim = top.object("simulation");
    if (!error.isEmpty())
        return error;

    FieldReader f(spec, QStringLiteral("specifications"), error);
    s.clockMHz = f.number("clockMHz");
    s.design.samplingTimeS = f.number("samplingTimeS");
    s.design.settlingTimeS = f.number("settlingTimeS");
    s.design.method = f.choice("method", {"zplane", "analog"}) == 1 ? DesignMethod::AnalogPolePlacement : DesignMethod::ZPlane;
    s.design.psi = f.number("psi");
    s.design.overshootPct = f.number("overshootPct");
    s.design.alpha = f.number("alpha");
    s.precisionFraction = f.number("precisionFraction");
    if (!error.isEmpty())
        return error;
    if (!(s.clockMHz > 0.0))
        return tr("The patient file's microcontroller clock must be above 0 MHz (got %1).").arg(s.clockMHz);
    if (!(s.precisionFraction > 0.0))
        return tr("The patient file's sizing precision must be above 0 (got %1).").arg(s.precisionFraction);
    if (auto e = validateDesignSpec(s.design))
        return tr("The patient file holds invalid specifications: %1").arg(*e);

    SimulationOptions &o = s.simulation;
    FieldReader g(sim, QStringLiteral("simulation"), error);
    o.durationS = g.number("durationS");
    o.setpoint = g.number("setpoint");
    o.derivative = g.choice("derivative", {"error", "measurement"}) == 1 ? DerivativeOn::Measurement : DerivativeOn::Error;
    o.arithmetic = g.choice("arithmetic", {"double", "float32"}) == 1 ? Arithmetic::Float32 : Arithmetic::Double;
    const QJsonObject adc = g.object("adc");
    const QJsonObject dac = g.object("dac");
    o.metrics.settlingBand = g.number("settlingBand");
    o.metrics.riseLow = g.number("riseLow");
    o.metrics.riseHigh = g.number("riseHigh");
    o.gainsAsFirmwareReadsThem = g.boolean("gainsAsFirmwareReadsThem");
    o.samplePeriodFromTimer = g.boolean("samplePeriodFromTimer");
    o.outputLimitV = g.optionalNumber("outputLimitV");
    o.antiWindup = AntiWindup(g.choice("antiWindup", {"none", "conditional", "back-calculation"}));
    o.limitOutsideController = g.boolean("limitOutsideController");
    o.computationDelayS = g.optionalNumber("computationDelayS"); // absent in files written before it existed
    // absent in files written before it existed: those simulated no interrupt time, and keep doing so
    o.interruptTimeAsDelay = sim.contains(QStringLiteral("interruptTimeAsDelay")) && g.boolean("interruptTimeAsDelay");
    if (!error.isEmpty())
        return error;
    o.adc = converterFromJson(adc, QStringLiteral("simulation.adc"), error);
    o.dac = converterFromJson(dac, QStringLiteral("simulation.dac"), error);
    const QJsonValue override = sim.value(QStringLiteral("gainsOverride"));
    if (override.isObject()) {
        FieldReader k(override.toObject(), QStringLiteral("simulation.gainsOverride"), error);
        o.gainsOverride = PidGains{k.number("Kp"), k.number("Ki"), k.number("Kd")};
    } else if (!override.isNull() && !override.isUndefined() && error.isEmpty()) {
        error = tr("The patient file has no valid \"%1\" (expected %2).")
                    .arg(QStringLiteral("simulation.gainsOverride"), tr("an object or null"));
    }
    if (!error.isEmpty())
        return error;
    if (!(o.durationS > 0.0))
        return tr("The patient file's simulated time must be above 0 s (got %1).").arg(o.durationS);
    if (!(o.metrics.settlingBand > 0.0 && o.metrics.settlingBand < 1.0))
        return tr("The patient file's settling band must be a fraction above 0 and below 1 (got %1).")
            .arg(o.metrics.settlingBand);
    if (!(o.metrics.riseLow >= 0.0 && o.metrics.riseLow < o.metrics.riseHigh && o.metrics.riseHigh <= 1.0))
        return tr("The patient file's rise-time levels must satisfy 0 <= low < high <= 1 (got %1 and %2).")
            .arg(o.metrics.riseLow)
            .arg(o.metrics.riseHigh);
    if (o.outputLimitV && !(*o.outputLimitV > 0.0))
        return tr("The patient file's output limit must be above 0 V (got %1).").arg(*o.outputLimitV);
    if (o.computationDelayS && !(*o.computationDelayS >= 0.0 && std::isfinite(*o.computationDelayS)))
        return tr("The patient file's computation delay must be 0 s or more (got %1).").arg(*o.computationDelayS);
    return {};
}
} // namespace

namespace {
QJsonObject stimulationToJson(const StimulationSettings &st)
{
    const StimulatorSpec &m = st.stimulator;
    const RecruitmentCurve &c = st.recruitment;
    const SafetyEnvelope &e = st.envelope;
    return {{QStringLiteral("stimulator"),
             QJsonObject{{QStringLiteral("modulation"), modulationKey(m.modulation)},
                         {QStringLiteral("inputRangeV"), QJsonArray{m.inputMinV, m.inputMaxV}},
                         {QStringLiteral("pulseWidthRangeUs"), QJsonArray{m.pulseWidthMinUs, m.pulseWidthMaxUs}},
                         {QStringLiteral("currentRangeMa"), QJsonArray{m.currentMinMa, m.currentMaxMa}},
                         {QStringLiteral("frequencyRangeHz"), QJsonArray{m.frequencyMinHz, m.frequencyMaxHz}},
                         {QStringLiteral("pulseWidthUs"), m.pulseWidthUs},
                         {QStringLiteral("currentMa"), m.currentMa},
                         {QStringLiteral("frequencyHz"), m.frequencyHz},
                         {QStringLiteral("biphasic"), m.biphasic},
                         {QStringLiteral("interphaseGapUs"), m.interphaseGapUs}}},
            {QStringLiteral("recruitment"),
             QJsonObject{{QStringLiteral("shape"), recruitmentShapeKey(c.shape)},
                         {QStringLiteral("thresholdUc"), c.thresholdUc},
                         {QStringLiteral("saturationUc"), c.saturationUc},
                         {QStringLiteral("maxForceN"), c.maxForceN}}},
            {QStringLiteral("envelope"),
             QJsonObject{{QStringLiteral("maxPulseWidthUs"), e.maxPulseWidthUs},
                         {QStringLiteral("maxCurrentMa"), e.maxCurrentMa},
                         {QStringLiteral("maxFrequencyHz"), e.maxFrequencyHz},
                         {QStringLiteral("maxChargePerPhaseUc"), e.maxChargePerPhaseUc},
                         {QStringLiteral("electrodeAreaCm2"), e.electrodeAreaCm2},
                         {QStringLiteral("maxChargeDensityUcPerCm2"), e.maxChargeDensityUcPerCm2},
                         {QStringLiteral("maxEnergyPerPulseMj"), e.maxEnergyPerPulseMj},
                         {QStringLiteral("loadOhm"), e.loadOhm},
                         {QStringLiteral("maxPulseWidthStepUs"), e.maxPulseWidthStepUs},
                         {QStringLiteral("maxCurrentStepMa"), e.maxCurrentStepMa},
                         {QStringLiteral("maxFrequencyStepHz"), e.maxFrequencyStepHz},
                         {QStringLiteral("setBy"), e.setBy}}}};
}

/// The optional "stimulation" object of a version 2 file; the error names the first bad field.
QString readStimulation(const QJsonObject &o, StimulationSettings &st)
{
    QString error;
    FieldReader top(o, QStringLiteral("stimulation"), error);
    const QJsonObject sm = top.object("stimulator");
    const QJsonObject rc = top.object("recruitment");
    const QJsonObject en = top.object("envelope");
    if (!error.isEmpty())
        return error;
    const auto pair = [&](const QJsonObject &obj, const char *key, const QString &path, double &lo, double &hi) {
        const QJsonArray a = obj.value(QLatin1String(key)).toArray();
        if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) {
            if (error.isEmpty())
                error = tr("The patient file has no valid \"%1.%2\" (expected [low, high]).").arg(path, QLatin1String(key));
            return;
        }
        lo = a[0].toDouble();
        hi = a[1].toDouble();
    };
    StimulatorSpec &m = st.stimulator;
    FieldReader f(sm, QStringLiteral("stimulation.stimulator"), error);
    m.modulation = Modulation(f.choice("modulation", {"pw", "amplitude", "frequency"}));
    pair(sm, "inputRangeV", QStringLiteral("stimulation.stimulator"), m.inputMinV, m.inputMaxV);
    pair(sm, "pulseWidthRangeUs", QStringLiteral("stimulation.stimulator"), m.pulseWidthMinUs, m.pulseWidthMaxUs);
    pair(sm, "currentRangeMa", QStringLiteral("stimulation.stimulator"), m.currentMinMa, m.currentMaxMa);
    pair(sm, "frequencyRangeHz", QStringLiteral("stimulation.stimulator"), m.frequencyMinHz, m.frequencyMaxHz);
    m.pulseWidthUs = f.number("pulseWidthUs");
    m.currentMa = f.number("currentMa");
    m.frequencyHz = f.number("frequencyHz");
    m.biphasic = f.boolean("biphasic");
    m.interphaseGapUs = f.number("interphaseGapUs");
    RecruitmentCurve &c = st.recruitment;
    FieldReader g(rc, QStringLiteral("stimulation.recruitment"), error);
    c.shape = g.choice("shape", {"linear", "sigmoid"}) == 1 ? RecruitmentCurve::Shape::Sigmoid : RecruitmentCurve::Shape::PiecewiseLinear;
    c.thresholdUc = g.number("thresholdUc");
    c.saturationUc = g.number("saturationUc");
    c.maxForceN = g.number("maxForceN");
    SafetyEnvelope &e = st.envelope;
    FieldReader h(en, QStringLiteral("stimulation.envelope"), error);
    e.maxPulseWidthUs = h.number("maxPulseWidthUs");
    e.maxCurrentMa = h.number("maxCurrentMa");
    e.maxFrequencyHz = h.number("maxFrequencyHz");
    e.maxChargePerPhaseUc = h.number("maxChargePerPhaseUc");
    e.electrodeAreaCm2 = h.number("electrodeAreaCm2");
    e.maxChargeDensityUcPerCm2 = h.number("maxChargeDensityUcPerCm2");
    e.maxEnergyPerPulseMj = h.number("maxEnergyPerPulseMj");
    e.loadOhm = h.number("loadOhm");
    e.maxPulseWidthStepUs = h.number("maxPulseWidthStepUs");
    e.maxCurrentStepMa = h.number("maxCurrentStepMa");
    e.maxFrequencyStepHz = h.number("maxFrequencyStepHz");
    e.setBy = en.value(QStringLiteral("setBy")).toString();
    if (!error.isEmpty())
        return error;
    for (const auto &problem : {validateStimulator(m), validateRecruitment(c), validateEnvelope(e)})
        if (problem)
            return tr("The patient file's stimulation settings are invalid: %1").arg(*problem);
    return {};
}
} // namespace

QByteArray patientToJson(const StudySpec &s)
{
    const Patient &p = s.patient;
    QJsonObject patient{{QStringLiteral("id"), p.id},         {QStringLiteral("name"), p.name},
                        {QStringLiteral("notes"), p.notes},   {QStringLiteral("beta"), p.beta},
                        {QStringLiteral("xi"), p.xi},         {QStringLiteral("wnRadS"), p.wnRadS}};
    QJsonObject root{{QStringLiteral("format"), QLatin1String(PatientFileFormat)},
                     {QStringLiteral("version"), PatientFileVersion},
                     {QStringLiteral("patient"), patient},
                     {QStringLiteral("specifications"), specificationsToJson(s)},
                     {QStringLiteral("simulation"), simulationOptionsToJson(s.simulation)}};
    if (s.stimulation) // an optional section of version 2: files without it open as before
        root.insert(QStringLiteral("stimulation"), stimulationToJson(*s.stimulation));
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

PatientFileResult patientFromJson(const QByteArray &json)
{
    PatientFileResult r;
    const auto fail = [&r](const QString &error) {
        r.patient.reset();
        r.error = error;
        return r;
    };
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return fail(tr("This is not a patient file: the JSON is malformed (%1 at byte %2).").arg(pe.errorString()).arg(pe.offset));
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(PatientFileFormat))
        return fail(tr("This is not a patient file of Rehab Control Workbench (no \"format\": \"%1\").")
                        .arg(QLatin1String(PatientFileFormat)));
    const QJsonValue versionValue = root.value(QStringLiteral("version"));
    const int version = versionValue.isDouble() && versionValue.toDouble() == std::floor(versionValue.toDouble())
                            ? versionValue.toInt(-1)
                            : -1;
    if (version > PatientFileVersion)
        return fail(tr("This patient file was written by a newer version of Rehab Control Workbench "
                       "(file format %1; this version reads up to %2). Update the program to open it.")
                        .arg(version)
                        .arg(PatientFileVersion));
    if (version < 1)
        return fail(tr("This patient file has no valid format version."));
    const QJsonObject o = root.value(QStringLiteral("patient")).toObject();
    Patient p;
    p.id = o.value(QStringLiteral("id")).toString();
    p.name = o.value(QStringLiteral("name")).toString();
    p.notes = o.value(QStringLiteral("notes")).toString();
    const char *fields[] = {"beta", "xi", "wnRadS"};
    double *targets[] = {&p.beta, &p.xi, &p.wnRadS};
    for (int i = 0; i < 3; ++i) {
        const QJsonValue v = o.value(QLatin1String(fields[i]));
        if (!v.isDouble())
            return fail(tr("The patient file has no number for \"%1\".").arg(QLatin1String(fields[i])));
        *targets[i] = v.toDouble();
    }
    if (auto e = validatePatient(p))
        return fail(tr("The patient file holds invalid parameters: %1").arg(*e));
    r.session = StudySpec{};
    if (version >= 2) {
        const QString e = readSession(root, r.session);
        if (!e.isEmpty())
            return fail(e);
        if (root.contains(QStringLiteral("stimulation"))) {
            StimulationSettings st;
            const QString se = readStimulation(root.value(QStringLiteral("stimulation")).toObject(), st);
            if (!se.isEmpty())
                return fail(se);
            r.session.stimulation = st;
        }
    }
    r.session.patient = p;
    r.patient = p;
    r.version = version;
    return r;
}

PatientFileResult readPatientFile(const QString &path)
{
    QFile f(path);
    PatientFileResult r;
    if (!f.open(QIODevice::ReadOnly)) {
        r.error = tr("Cannot open the patient file %1: %2.").arg(path, f.errorString());
        return r;
    }
    constexpr qint64 MaxPatientFileBytes = 1 << 20;
    if (f.size() > MaxPatientFileBytes) {
        r.error = tr("%1 is too large to be a patient file.").arg(path);
        return r;
    }
    return patientFromJson(f.readAll());
}

std::optional<QString> writePatientFile(const QString &path, const StudySpec &session)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return tr("Cannot write %1: %2.").arg(path, f.errorString());
    f.write(patientToJson(session));
    if (!f.commit())
        return tr("Cannot save %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

std::optional<QString> writePatientFile(const QString &path, const Patient &p)
{
    StudySpec s;
    s.patient = p;
    return writePatientFile(path, s);
}

} // namespace rehab::io
