// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: round trip of the whole session, version 1 files, atomic save, refusal of bad and newer files.
#include "core/io/patient_file.h"

#include <QtTest>

using namespace rehab::io;
using namespace rehab::eenm;
using namespace rehab::control;

Q_DECLARE_METATYPE(rehab::eenm::StudySpec)

namespace {
void compareSessions(const StudySpec &a, const StudySpec &b)
{
    QCOMPARE(a.patient.name, b.patient.name);
    QCOMPARE(a.patient.id, b.patient.id);
    QCOMPARE(a.patient.notes, b.patient.notes);
    QCOMPARE(a.patient.beta, b.patient.beta);
    QCOMPARE(a.patient.xi, b.patient.xi);
    QCOMPARE(a.patient.wnRadS, b.patient.wnRadS);
    QCOMPARE(a.clockMHz, b.clockMHz);
    QCOMPARE(a.precisionFraction, b.precisionFraction);
    QCOMPARE(a.design.samplingTimeS, b.design.samplingTimeS);
    QCOMPARE(a.design.settlingTimeS, b.design.settlingTimeS);
    QCOMPARE(a.design.method, b.design.method);
    QCOMPARE(a.design.psi, b.design.psi);
    QCOMPARE(a.design.overshootPct, b.design.overshootPct);
    QCOMPARE(a.design.alpha, b.design.alpha);
    const SimulationOptions &x = a.simulation, &y = b.simulation;
    QCOMPARE(x.durationS, y.durationS);
    QCOMPARE(x.setpoint, y.setpoint);
    QCOMPARE(x.derivative, y.derivative);
    QCOMPARE(x.arithmetic, y.arithmetic);
    QCOMPARE(x.interruptTimeAsDelay, y.interruptTimeAsDelay);
    QCOMPARE(x.computationDelayS, y.computationDelayS);
    for (const auto &[c, d] : {std::pair{x.adc, y.adc}, std::pair{x.dac, y.dac}}) {
        QCOMPARE(c.enabled, d.enabled);
        QCOMPARE(c.bits, d.bits);
        QCOMPARE(c.lowV, d.lowV);
        QCOMPARE(c.highV, d.highV);
        QCOMPARE(c.codeOffset, d.codeOffset);
        QCOMPARE(c.rounding, d.rounding);
        QCOMPARE(c.overflow, d.overflow);
    }
    QCOMPARE(x.metrics.settlingBand, y.metrics.settlingBand);
    QCOMPARE(x.metrics.riseLow, y.metrics.riseLow);
    QCOMPARE(x.metrics.riseHigh, y.metrics.riseHigh);
    QCOMPARE(x.gainsAsFirmwareReadsThem, y.gainsAsFirmwareReadsThem);
    QCOMPARE(x.samplePeriodFromTimer, y.samplePeriodFromTimer);
    QCOMPARE(x.outputLimitV, y.outputLimitV);
    QCOMPARE(x.antiWindup, y.antiWindup);
    QCOMPARE(x.limitOutsideController, y.limitOutsideController);
    QCOMPARE(x.gainsOverride.has_value(), y.gainsOverride.has_value());
    if (x.gainsOverride) {
        QCOMPARE(x.gainsOverride->kp, y.gainsOverride->kp);
        QCOMPARE(x.gainsOverride->ki, y.gainsOverride->ki);
        QCOMPARE(x.gainsOverride->kd, y.gainsOverride->kd);
    }
}

QByteArray withReplaced(QByteArray json, const char *from, const char *to)
{
    return json.replace(from, to);
}
} // namespace

class TestPatientFile : public QObject {
    Q_OBJECT
private slots:
    void roundTrip();
    void sessionRoundTrip_data();
    void sessionRoundTrip();
    void versionOneStillOpens();
    void stimulationLimitsRoundTrip();
    void versionTwoWithoutStimulationOpens();
    void badStimulationRefused_data();
    void badStimulationRefused();
    void interruptDelayFlag();
    void refusals_data();
    void refusals();
    void missingFile();
};

void TestPatientFile::roundTrip()
{
    QTemporaryDir dir;
    Patient p;
    p.id = QStringLiteral("HC-0042");
    p.name = QStringLiteral("João da Silva");
    p.notes = QStringLiteral("Sóleo esquerdo; joelho e tornozelo a 90°.");
    p.beta = 32.1;
    p.xi = 0.65;
    p.wnRadS = 14.5;
    const QString path = dir.filePath(QStringLiteral("p.json"));
    QVERIFY(!writePatientFile(path, p));
    const PatientFileResult r = readPatientFile(path);
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE(r.patient->name, p.name);
    QCOMPARE(r.patient->notes, p.notes);
    QCOMPARE(r.patient->id, p.id);
    QCOMPARE(r.patient->beta, p.beta);
    QCOMPARE(r.patient->xi, p.xi);
    QCOMPARE(r.patient->wnRadS, p.wnRadS);
    // Saving again replaces the file whole.
    p.beta = 20.0;
    QVERIFY(!writePatientFile(path, p));
    QCOMPARE(readPatientFile(path).patient->beta, 20.0);
}

void TestPatientFile::sessionRoundTrip_data()
{
    QTest::addColumn<StudySpec>("session");
    StudySpec maria;
    maria.patient = {QStringLiteral("HC-2031"), QStringLiteral("Maria Aparecida Souza"), QStringLiteral("Quadríceps"), 32.1,
                     0.65, 14.5};
    maria.design.settlingTimeS = 3.0;
    maria.design.samplingTimeS = 0.002;
    maria.clockMHz = 20.0;
    maria.simulation = firmwareSimulation();
    maria.simulation.durationS = 7.5;
    maria.simulation.metrics.settlingBand = 0.01;
    QTest::newRow("firmware, 3 s, 1 % band") << maria;

    StudySpec analog = maria;
    analog.design.method = DesignMethod::AnalogPolePlacement;
    analog.design.alpha = 3.5;
    analog.design.overshootPct = 4.0;
    analog.precisionFraction = 0.005;
    analog.simulation = idealSimulation();
    analog.simulation.derivative = DerivativeOn::Measurement;
    analog.simulation.arithmetic = Arithmetic::Float32;
    analog.simulation.outputLimitV = 0.06;
    analog.simulation.antiWindup = AntiWindup::BackCalculation;
    analog.simulation.gainsOverride = PidGains{0.2, 3.5, 0.001};
    analog.simulation.dac.enabled = true;
    analog.simulation.dac.bits = 12;
    analog.simulation.dac.lowV = -0.2;
    analog.simulation.dac.highV = 0.2;
    analog.simulation.dac.codeOffset = 2047;
    analog.simulation.dac.rounding = Rounding::Nearest;
    analog.simulation.dac.overflow = Overflow::Clamp;
    QTest::newRow("analog, limit, gains override, custom D/A") << analog;

    StudySpec outside = maria;
    outside.simulation.outputLimitV = 0.05;
    outside.simulation.antiWindup = AntiWindup::None;
    outside.simulation.limitOutsideController = true;
    QTest::newRow("limit after the D/A") << outside;
}

void TestPatientFile::sessionRoundTrip()
{
    QFETCH(StudySpec, session);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("maria.json"));
    QCOMPARE(writePatientFile(path, session), std::nullopt);
    const PatientFileResult r = readPatientFile(path);
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE(r.version, 2);
    QVERIFY(r.hasSpecifications());
    compareSessions(r.session, session);
    // the file differs from the defaults where the session does (the check cannot pass by reading defaults)
    QVERIFY(r.session.design.settlingTimeS != StudySpec{}.design.settlingTimeS);
}

/// The firmware preset's "interrupt routine as the delay" is saved; a file written before the key existed keeps none.
void TestPatientFile::interruptDelayFlag()
{
    StudySpec s;
    s.simulation = firmwareSimulation();
    QVERIFY(s.simulation.interruptTimeAsDelay);
    const QByteArray withFlag = patientToJson(s);
    QVERIFY(withFlag.contains("\"interruptTimeAsDelay\": true"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.json"));
    QByteArray old = withFlag;
    old.replace("\"interruptTimeAsDelay\": true,", "");
    old.replace("\"interruptTimeAsDelay\": true", "");
    QVERIFY(!old.contains("interruptTimeAsDelay"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(old);
    f.close();
    const PatientFileResult r = readPatientFile(path);
    QVERIFY2(r.patient, qPrintable(r.error));
    QVERIFY(!r.session.simulation.interruptTimeAsDelay);
    QCOMPARE(computationDelayFor(r.session.simulation, r.session.clockMHz).sourceKey(), QStringLiteral("none"));

    // present but not true or false: refused, naming the key (not read as false: the loop would lose its delay)
    QByteArray wrong = withFlag;
    wrong.replace("\"interruptTimeAsDelay\": true", "\"interruptTimeAsDelay\": \"yes\"");
    QVERIFY(wrong.contains("\"yes\""));
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(wrong);
    f.close();
    const PatientFileResult bad = readPatientFile(path);
    QVERIFY(!bad.patient);
    QVERIFY2(bad.error.contains(QStringLiteral("interruptTimeAsDelay")), qPrintable(bad.error));
}

void TestPatientFile::versionOneStillOpens()
{
    const PatientFileResult r = readPatientFile(QStringLiteral(REHAB_TEST_DATA_DIR "/io/patient_v1_maria.json"));
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE(r.version, 1);
    QVERIFY(!r.hasSpecifications());
    QCOMPARE(r.patient->name, QStringLiteral("Maria Aparecida Souza"));
    QCOMPARE(r.patient->id, QStringLiteral("HC-2031"));
    QCOMPARE(r.patient->beta, 32.1);
    StudySpec defaults;
    defaults.patient = *r.patient;
    compareSessions(r.session, defaults);
}

void TestPatientFile::stimulationLimitsRoundTrip()
{
    StudySpec s;
    s.patient = *presetPatient(QStringLiteral("p2"));
    StimulationSettings st;
    st.stimulator.modulation = Modulation::Amplitude;
    st.stimulator.pulseWidthUs = 250.0;
    st.stimulator.currentMinMa = 5.0;
    st.stimulator.currentMaxMa = 60.0;
    st.stimulator.biphasic = false;
    st.recruitment.shape = RecruitmentCurve::Shape::Sigmoid;
    st.recruitment.thresholdUc = 3.5;
    st.recruitment.saturationUc = 12.25;
    st.recruitment.maxForceN = 21.5;
    st.envelope.maxCurrentMa = 60.0;
    st.envelope.maxChargePerPhaseUc = 15.0;
    st.envelope.electrodeAreaCm2 = 16.0;
    st.envelope.maxChargeDensityUcPerCm2 = 0.9;
    st.envelope.maxCurrentStepMa = 2.5;
    st.envelope.setBy = QStringLiteral("Dra. Ana Lúcia Prado, CREFITO-3 12345");
    s.stimulation = st;
    const PatientFileResult r = patientFromJson(patientToJson(s));
    QVERIFY2(r.patient, qPrintable(r.error));
    compareSessions(r.session, s);
    QVERIFY(r.session.stimulation);
    const StimulationSettings &g = *r.session.stimulation;
    QCOMPARE(g.stimulator.modulation, Modulation::Amplitude);
    QCOMPARE(g.stimulator.pulseWidthUs, 250.0);
    QCOMPARE(g.stimulator.currentMinMa, 5.0);
    QCOMPARE(g.stimulator.currentMaxMa, 60.0);
    QCOMPARE(g.stimulator.biphasic, false);
    QCOMPARE(g.recruitment.shape, RecruitmentCurve::Shape::Sigmoid);
    QCOMPARE(g.recruitment.thresholdUc, 3.5);
    QCOMPARE(g.recruitment.saturationUc, 12.25);
    QCOMPARE(g.recruitment.maxForceN, 21.5);
    QCOMPARE(g.envelope.maxCurrentMa, 60.0);
    QCOMPARE(g.envelope.maxChargePerPhaseUc, 15.0);
    QCOMPARE(g.envelope.electrodeAreaCm2, 16.0);
    QCOMPARE(g.envelope.maxChargeDensityUcPerCm2, 0.9);
    QCOMPARE(g.envelope.maxCurrentStepMa, 2.5);
    QCOMPARE(g.envelope.maxEnergyPerPulseMj, 300.0);
    QCOMPARE(g.envelope.setBy, st.envelope.setBy);
}

void TestPatientFile::versionTwoWithoutStimulationOpens()
{
    StudySpec s;
    s.patient = *presetPatient(QStringLiteral("p1"));
    const QByteArray json = patientToJson(s);
    QVERIFY(!json.contains("stimulation")); // nothing written when there is nothing to keep
    const PatientFileResult r = patientFromJson(json);
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE(r.version, 2);
    QVERIFY(!r.session.stimulation);
}

void TestPatientFile::badStimulationRefused_data()
{
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("unknown modulation") << QByteArray(R"("modulation": "pw")") << QByteArray(R"("modulation": "burst")")
                                        << "stimulation.stimulator.modulation";
    QTest::newRow("limit not a number") << QByteArray(R"("maxEnergyPerPulseMj": 300)") << QByteArray(R"("maxEnergyPerPulseMj": "high")")
                                        << "stimulation.envelope.maxEnergyPerPulseMj";
    QTest::newRow("zero limit") << QByteArray(R"("maxCurrentMa": 130)") << QByteArray(R"("maxCurrentMa": 0)") << "safety envelope";
    QTest::newRow("saturation below threshold") << QByteArray(R"("saturationUc": 16)") << QByteArray(R"("saturationUc": 2)")
                                                << "recruitment curve";
}

void TestPatientFile::badStimulationRefused()
{
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(QString, mentions);
    StudySpec s;
    s.stimulation = StimulationSettings{};
    QByteArray json = patientToJson(s);
    QVERIFY2(json.contains(from), json.constData());
    const PatientFileResult r = patientFromJson(json.replace(from, to));
    QVERIFY(!r.patient);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

void TestPatientFile::refusals_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("not JSON") << QByteArray("{beta: 3") << "malformed";
    QTest::newRow("other format") << QByteArray(R"({"format":"x","version":1})") << "not a patient file";
    QTest::newRow("newer version")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":7,"patient":{"beta":1,"xi":1,"wnRadS":1}})")
        << "newer version";
    QTest::newRow("missing beta")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"xi":1,"wnRadS":1}})") << "beta";
    QTest::newRow("negative xi")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"beta":1,"xi":-1,"wnRadS":1}})")
        << "xi";
    const QByteArray v2 = patientToJson(StudySpec{});
    QTest::newRow("version 3") << withReplaced(v2, "\"version\": 2", "\"version\": 3") << "newer version";
    QTest::newRow("fractional version") << withReplaced(v2, "\"version\": 2", "\"version\": 1.5") << "no valid format version";
    QTest::newRow("v2 without specifications")
        << withReplaced(v2, "\"specifications\"", "\"specs\"") << "specifications";
    QTest::newRow("v2 settling time as text")
        << withReplaced(v2, "\"settlingTimeS\": 4", "\"settlingTimeS\": \"4\"") << "specifications.settlingTimeS";
    QTest::newRow("v2 unknown method") << withReplaced(v2, "\"zplane\"", "\"bode\"") << "specifications.method";
    QTest::newRow("v2 negative settling time")
        << withReplaced(v2, "\"settlingTimeS\": 4", "\"settlingTimeS\": -4") << "specifications";
    QTest::newRow("v2 zero duration") << withReplaced(v2, "\"durationS\": 10", "\"durationS\": 0") << "simulated time";
    QTest::newRow("v2 band of 150 %")
        << withReplaced(v2, "\"settlingBand\": 0.02", "\"settlingBand\": 1.5") << "settling band";
    QTest::newRow("v2 A/D of 40 bits") << withReplaced(v2, "\"bits\": 10", "\"bits\": 40") << "simulation.adc.bits";
    QTest::newRow("string number")
        << QByteArray(R"({"format":"rehab-workbench/patient","version":1,"patient":{"beta":"3","xi":1,"wnRadS":1}})")
        << "beta";
}

void TestPatientFile::refusals()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, mentions);
    const PatientFileResult r = patientFromJson(json);
    QVERIFY(!r.patient);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

void TestPatientFile::missingFile()
{
    const PatientFileResult r = readPatientFile(QStringLiteral("/nonexistent/dir/p.json"));
    QVERIFY(!r.patient);
    QVERIFY(r.error.contains(QLatin1String("/nonexistent/dir/p.json")));
    QVERIFY(writePatientFile(QStringLiteral("/nonexistent/dir/p.json"), Patient{}));
    QVERIFY(writePatientFile(QStringLiteral("/nonexistent/dir/p.json"), StudySpec{}));
}

QTEST_GUILESS_MAIN(TestPatientFile)
#include "tst_patient_file.moc"
