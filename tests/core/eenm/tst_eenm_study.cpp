// SPDX-License-Identifier: GPL-3.0-or-later
// The whole study: the thesis's settling times, the firmware preset, warnings a clinician must see.
#include "core/eenm/eenm_study.h"
#include "core/io/study_json.h"

#include <QtTest>

using namespace rehab::eenm;
using namespace rehab::control;

class TestEenmStudy : public QObject {
    Q_OBJECT
private slots:
    void patient4SettlesInFourSeconds();
    void idealSettlingMatchesSpecification_data();
    void idealSettlingMatchesSpecification();
    void firmwarePresetIsTheFirmware();
    void firmwareRunsCloseToTheDesign_data();
    void firmwareRunsCloseToTheDesign();
    void derivativeOnErrorWrapsTheDac();
    void timerMismatchIsWarned();
    void negativeAnalogGainsAreReported();
    void badInputIsAnError();
    void unmodelledDacRangeIsWarned();
    void configurationDigestCoversEveryInput();
    void configurationDigestIgnoresTheLanguage_data();
    void configurationDigestIgnoresTheLanguage();
};

namespace {
/// A language in which every preset name reads differently (as pt_BR's "Paciente 4 ...").
class RenamingTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char *context, const char *source, const char *, int) const override
    {
        return QLatin1String(context) == QLatin1String("rehab::eenm") ? QStringLiteral("Traduzido: ") + QLatin1String(source)
                                                                       : QString();
    }
};
} // namespace

static StudySpec specFor(const char *preset, double te)
{
    StudySpec s;
    s.patient = *presetPatient(QLatin1String(preset));
    s.design.settlingTimeS = te;
    return s;
}

void TestEenmStudy::patient4SettlesInFourSeconds()
{
    // Figure 4.4: "4.003 seconds for the 1 % criterion".
    StudySpec s = specFor("p4", 4.0);
    s.simulation.metrics.settlingBand = 0.01;
    const StudyResult r = runStudy(s);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QVERIFY(r.metrics.settled);
    QCOMPARE_LT(std::abs(r.metrics.settlingTimeS - 4.003), 0.005);
    QCOMPARE_LT(r.metrics.overshootPct, 1e-6);
    QVERIFY(r.warnings.empty());
}

void TestEenmStudy::idealSettlingMatchesSpecification_data()
{
    QTest::addColumn<QString>("preset");
    QTest::addColumn<double>("te");
    for (const char *p : {"avg", "p1", "p2", "p3", "p4"})
        for (double te : {1.0, 3.0, 4.0})
            QTest::newRow(qPrintable(QStringLiteral("%1 te=%2").arg(QLatin1String(p)).arg(te))) << QString::fromLatin1(p) << te;
}

void TestEenmStudy::idealSettlingMatchesSpecification()
{
    // The design puts the dominant pole at exp(-4.6 Ts / te): 1 % settling at te, within a few samples.
    QFETCH(QString, preset);
    QFETCH(double, te);
    StudySpec s = specFor(preset.toLatin1().constData(), te);
    s.simulation.metrics.settlingBand = 0.01;
    s.simulation.durationS = 3 * te;
    const StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    QCOMPARE_LT(std::abs(r.metrics.settlingTimeS - te), 0.01 * te);
    QCOMPARE_LT(std::abs(r.metrics.steadyStateError), 1e-4);
}

void TestEenmStudy::firmwarePresetIsTheFirmware()
{
    const SimulationOptions f = firmwareSimulation();
    QCOMPARE(f.arithmetic, Arithmetic::Float32);
    QCOMPARE(f.derivative, DerivativeOn::Measurement);
    QVERIFY(f.adc.enabled && f.dac.enabled);
    QCOMPARE(f.adc.bits, 10);
    QCOMPARE(f.adc.lowV, -0.1);
    QCOMPARE(f.adc.highV, 1.1);
    QCOMPARE(f.adc.codeOffset, 0x55);
    QCOMPARE(f.dac.bits, 10);
    QCOMPARE(f.dac.lowV, -0.1);
    QCOMPARE(f.dac.highV, 0.1);
    QCOMPARE(f.dac.codeOffset, 0x1FF);
    QCOMPARE(f.dac.overflow, Overflow::Wrap);
    QCOMPARE(f.dac.rounding, Rounding::TowardZero);
    QVERIFY(f.gainsAsFirmwareReadsThem);
    const SimulationOptions i = idealSimulation();
    QVERIFY(!i.adc.enabled && !i.dac.enabled);
    QCOMPARE(i.arithmetic, Arithmetic::Double);
    QCOMPARE(i.derivative, DerivativeOn::Error);
}

void TestEenmStudy::firmwareRunsCloseToTheDesign_data()
{
    QTest::addColumn<QString>("preset");
    for (const char *p : {"p1", "p2", "p3", "p4"})
        QTest::newRow(p) << QString::fromLatin1(p);
}

void TestEenmStudy::firmwareRunsCloseToTheDesign()
{
    // Figures 4.16-4.19: the PIC holds the force with a settling time "practically equal to 4 s".
    QFETCH(QString, preset);
    StudySpec s = specFor(preset.toLatin1().constData(), 4.0);
    s.simulation = firmwareSimulation();
    s.simulation.metrics.settlingBand = 0.01;
    const StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    QVERIFY(r.metrics.settled);
    QCOMPARE_LT(std::abs(r.metrics.settlingTimeS - 4.0), 0.35);
    // The A/D quantum is 1.2/1024 V: the loop cannot hold better than about one step.
    QCOMPARE_LT(std::abs(r.metrics.steadyStateError), 2.0 * 1.2 / 1024);
    QVERIFY(r.loop->events.empty());
    // The simulated gains are those the firmware parses from 11 characters.
    QCOMPARE(r.simulatedGains.kp, QString::number(r.design.design->gains.kp, 'e', 4).toDouble());
}

void TestEenmStudy::derivativeOnErrorWrapsTheDac()
{
    // At the step, (Kd/Ts) e jumps to ~0.24 V, beyond the +0.1 V of the D/A: the 10-bit code wraps around.
    StudySpec s = specFor("avg", 3.0);
    s.simulation = firmwareSimulation();
    s.simulation.derivative = DerivativeOn::Error;
    const StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    QVERIFY(!r.loop->events.empty());
    QCOMPARE(r.loop->events.front().kind, LoopEvent::Kind::DacWrap);
    QCOMPARE(r.loop->events.front().startS, 0.0);
    QCOMPARE_GT(r.loop->events.front().worstValue, 0.1);
    bool warned = false;
    for (const auto &w : r.warnings)
        warned = warned || w.code == QLatin1String("dac-wrap");
    QVERIFY(warned);
}

void TestEenmStudy::timerMismatchIsWarned()
{
    StudySpec s = specFor("avg", 4.0);
    s.design.samplingTimeS = 1.00001e-3;
    const StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    bool warned = false;
    for (const auto &w : r.warnings)
        warned = warned || w.code == QLatin1String("timer-mismatch");
    QVERIFY(warned);
}

void TestEenmStudy::negativeAnalogGainsAreReported()
{
    StudySpec s = specFor("avg", 4.0);
    s.design.method = DesignMethod::AnalogPolePlacement;
    const StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    QVERIFY(!r.design.design->gainsNonNegative);
    QCOMPARE(r.warnings.front().code, QStringLiteral("negative-gain"));
}

void TestEenmStudy::badInputIsAnError()
{
    StudySpec s = specFor("avg", 4.0);
    s.patient.wnRadS = -3.0;
    const StudyResult r = runStudy(s);
    QVERIFY(!r.ok());
    QVERIFY(r.error.contains(QLatin1String("wn")));
}

void TestEenmStudy::unmodelledDacRangeIsWarned()
{
    // A 0.05 s design asks for 0.26 V at the step; the D/A is not modelled but its range is known.
    StudySpec s = specFor("avg", 0.05);
    s.simulation.derivative = DerivativeOn::Measurement;
    s.simulation.durationS = 1.0;
    StudyResult r = runStudy(s);
    QVERIFY(r.ok());
    QVERIFY(!r.warnings.empty());
    QCOMPARE(r.warnings.back().code, QStringLiteral("u-beyond-dac-range"));
    // The design's own idealisation (derivative on the error) is not warned about, nor a gentle design.
    s.simulation.derivative = DerivativeOn::Error;
    for (const auto &w : runStudy(s).warnings)
        QVERIFY(w.code != QLatin1String("u-beyond-dac-range"));
    s = specFor("avg", 4.0);
    s.simulation.derivative = DerivativeOn::Measurement;
    QVERIFY(runStudy(s).warnings.empty());
}

void TestEenmStudy::configurationDigestCoversEveryInput()
{
    StudySpec s = specFor("avg", 4.0);
    const QString base = rehab::io::studySpecSha256(s);
    QCOMPARE(base.size(), 64);
    QCOMPARE(rehab::io::studySpecSha256(s), base);
    s.simulation.outputLimitV = 0.05;
    const QString limited = rehab::io::studySpecSha256(s);
    QVERIFY(limited != base);
    s.simulation.antiWindup = AntiWindup::BackCalculation;
    QVERIFY(rehab::io::studySpecSha256(s) != limited);
    s = specFor("avg", 4.0);
    s.patient.beta += 1e-9;
    QVERIFY(rehab::io::studySpecSha256(s) != base);
}

void TestEenmStudy::configurationDigestIgnoresTheLanguage_data()
{
    QTest::addColumn<QString>("preset");
    for (const PatientPreset &p : patientPresets())
        QTest::newRow(p.key) << QString::fromLatin1(p.key);
}

void TestEenmStudy::configurationDigestIgnoresTheLanguage()
{
    QFETCH(QString, preset);
    StudySpec s;
    s.patient = *presetPatient(preset);
    const QString english = rehab::io::studySpecSha256(s);
    RenamingTranslator translator;
    QVERIFY(QCoreApplication::installTranslator(&translator));
    StudySpec translated;
    translated.patient = *presetPatient(preset);
    QVERIFY(translated.patient.name.startsWith(QLatin1String("Traduzido: "))); // the name really is translated
    QCOMPARE(rehab::io::studySpecSha256(translated), english);
    QCOMPARE(rehab::io::studySpecSha256(s), english); // the English name of a preset, read in another language
    QCoreApplication::removeTranslator(&translator);
    // the patient's identity is hashed: a real name or another ID changes the digest
    translated.patient.name = QStringLiteral("Maria Aparecida Souza");
    QVERIFY(rehab::io::studySpecSha256(translated) != english);
    s.patient.id = QStringLiteral("HC-2031");
    QVERIFY(rehab::io::studySpecSha256(s) != english);
}

QTEST_GUILESS_MAIN(TestEenmStudy)
#include "tst_eenm_study.moc"
