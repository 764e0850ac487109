// SPDX-License-Identifier: GPL-3.0-or-later
// The `rehabctl eenm` contract: JSON keys, CSV columns, and one clear line with exit code 2 on bad input.
#include "../support/cli_harness.h"

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>

#include <QDir>
#include <QElapsedTimer>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cerrno>
#include <vector>

extern char **environ;

class TestRehabctlEenm : public QObject {
    Q_OBJECT
private slots:
    void designJson();
    void designByParameters();
    void simulateJsonAndCsv();
    void longCsvRunIsStreamed();
    void csvRunTooLongIsRefusedBeforeItStarts();
    void firmwareAndIdeal();
    void deviceVerdictInJson_data();
    void deviceVerdictInJson();
    void notSettledIsNullWithAFlag();
    void patientFile();
    void sessionFileIsTheSpecification_data();
    void sessionFileIsTheSpecification();
    void sessionFileSimulation_data();
    void sessionFileSimulation();
    void badInput_data();
    void badInput();
    void textOutput();
    void robustnessAndFatigue();
    void timing();
    void identify();
    void margins();
    void budget();

private:
    using Run = rehab::test::CliRun;
    static Run rehabctl(const QStringList &args, const QString &lcAll = QString())
    {
        QProcessEnvironment env;
        if (!lcAll.isEmpty()) {
            env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("LC_ALL"), lcAll);
            env.insert(QStringLiteral("LANG"), lcAll);
        }
        return rehab::test::runRehabctl(args, 60000, env);
    }
    /// Runs rehabctl with stdout to `out` and returns the child's own peak resident set (KiB, from wait4), or -1.
    static long peakRssKb(const QStringList &args, const QString &out)
    {
        std::vector<QByteArray> bytes{rehab::test::rehabctlPath().toLocal8Bit()};
        for (const QString &a : args)
            bytes.push_back(a.toLocal8Bit());
        std::vector<char *> argv;
        for (QByteArray &b : bytes)
            argv.push_back(b.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_addopen(&files, 1, out.toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        pid_t pid = 0;
        const int started = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&files);
        if (started != 0)
            return -1;
        int status = 0;
        rusage usage{};
        while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
        }
        return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? usage.ru_maxrss : -1;
    }
    static QJsonObject json(const QByteArray &b)
    {
        QJsonParseError e;
        const QJsonDocument d = QJsonDocument::fromJson(b, &e);
        return d.object();
    }
};

void TestRehabctlEenm::designJson()
{
    const Run r = rehabctl({"eenm", "design", "--preset", "avg", "--settling", "3", "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = json(r.out);
    const QJsonObject g = o.value("gains").toObject();
    QCOMPARE_LT(std::abs(g.value("Kp").toDouble() - 4.7605e-3), 4.7605e-3 * 5e-4);
    QCOMPARE_LT(std::abs(g.value("Ki").toDouble() - 5.0198e-2), 5.0198e-2 * 5e-4);
    QCOMPARE_LT(std::abs(g.value("Kd").toDouble() - 2.3969e-4), 2.3969e-4 * 5e-4);
    QCOMPARE_LT(std::abs(g.value("Ti").toDouble() - 9.4835e-2), 9.4835e-2 * 5e-4);
    QCOMPARE_LT(std::abs(g.value("Td").toDouble() - 5.0349e-2), 5.0349e-2 * 5e-4);
    const QJsonObject t = o.value("timer").toObject();
    QCOMPARE(t.value("increments").toInt(), 10000);
    QCOMPARE(t.value("prescaler").toInt(), 1);
    QCOMPARE(t.value("t0con").toString(), QStringLiteral("08"));
    QCOMPARE(t.value("actualTs").toDouble(), 1e-3);
    QCOMPARE(o.value("wordLengthBits").toInt(), 16);
    QCOMPARE(o.value("converters").toObject().value("adcBits").toInt(), 7);
    QCOMPARE(o.value("converters").toObject().value("dacBits").toInt(), 10);
    QVERIFY(o.value("warnings").isArray());
    // the ideal loop's derivative kick at the step is explained; nothing stops the design being sent
    for (const QJsonValue &d : o.value("diagnostics").toArray())
        QCOMPARE(d.toObject().value("severity").toString(), QStringLiteral("note"));
    QCOMPARE(o.value("canBeSent").toBool(), true);
    QCOMPARE(o.value("firmwareFields").toObject().value("Kp").toString(), QStringLiteral("4.7604e-003"));
    QCOMPARE(o.value("firmwareFields").toObject().value("N").toString(), QStringLiteral("10000"));
}

void TestRehabctlEenm::designByParameters()
{
    const Run r = rehabctl({"eenm", "design", "--beta", "32.1", "--xi", "0.65", "--wn", "14.5", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE_LT(std::abs(json(r.out).value("gains").toObject().value("Kd").toDouble() - 1.6861e-4), 1.6861e-4 * 5e-4);
    const Run slow = rehabctl({"eenm", "design", "--preset", "p1", "--ts", "0.1", "--clock-mhz", "40", "--json"});
    QCOMPARE(slow.exitCode, 0);
    const QJsonObject t = json(slow.out).value("timer").toObject();
    QCOMPARE(t.value("prescaler").toInt(), 16);
    QCOMPARE(t.value("t0con").toString(), QStringLiteral("03"));
    QCOMPARE(t.value("increments").toInt(), 62500);
}

void TestRehabctlEenm::simulateJsonAndCsv()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath("trace.csv");
    const Run r = rehabctl({"eenm", "simulate", "--preset", "p4", "--settling-band", "0.01", "--duration", "8", "--csv", csv, "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = json(r.out);
    const QJsonObject m = o.value("metrics").toObject();
    for (const char *k : {"riseTime", "settlingTime", "overshootPct", "peak", "peakTime", "steadyStateError"})
        QVERIFY2(m.contains(QLatin1String(k)), k);
    QCOMPARE_LT(std::abs(m.value("settlingTime").toDouble() - 4.0), 0.01);
    QCOMPARE(o.value("ranges").toObject().value("y").toArray().size(), 2);
    QCOMPARE(o.value("ranges").toObject().value("u").toArray().size(), 2);
    QVERIFY(o.value("events").isArray());
    QVERIFY(o.value("warnings").isArray());
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    QCOMPARE(lines.first(), QByteArray("t,r,y,u,e"));
    QCOMPARE(lines.size(), 8001 + 2); // header, 8001 samples, final newline
}

void TestRehabctlEenm::longCsvRunIsStreamed()
{
    // AddressSanitizer keeps freed memory in quarantine (256 MB): keep it small, so what is measured is what is kept.
    QByteArray asan = qgetenv("ASAN_OPTIONS");
    qputenv("ASAN_OPTIONS", asan + (asan.isEmpty() ? "" : ":") + "quarantine_size_mb=4");
    QTemporaryDir dir;
    const auto run = [&](const char *duration, const QString &name) {
        return peakRssKb({"eenm", "simulate", "--preset", "avg", "--ts", "0.0001", "--duration", duration,
                          "--csv", dir.filePath(name), "--json"},
                         dir.filePath(name + ".json"));
    };
    const long shortRun = run("5", "short.csv");  //  50 001 rows
    const long longRun = run("50", "long.csv");   // 500 001 rows: a stored run keeps ~100 MB more (3 traces + text)
    qputenv("ASAN_OPTIONS", asan);
    QVERIFY(shortRun > 0 && longRun > 0);
    QVERIFY2(longRun - shortRun < 24 * 1024,
             qPrintable(QStringLiteral("peak RSS %1 KiB for 50 001 rows, %2 KiB for 500 001").arg(shortRun).arg(longRun)));
    QFile f(dir.filePath("long.csv"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    qint64 lines = 0;
    QByteArray last;
    while (!f.atEnd()) {
        const QByteArray line = f.readLine();
        ++lines;
        last = line;
    }
    QCOMPARE(lines, 500001 + 1);
    QVERIFY2(last.startsWith("50,1,") || last.startsWith("50.000000000000"), last.constData()); // t = 50 s
    QFile j(dir.filePath("long.csv.json"));
    QVERIFY(j.open(QIODevice::ReadOnly));
    const QJsonObject o = json(j.readAll());
    QCOMPARE(o.value("samples").toInteger(), 500001);
    QVERIFY(o.value("metrics").toObject().value("settlingTime").isDouble());
}

void TestRehabctlEenm::csvRunTooLongIsRefusedBeforeItStarts()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath("hours.csv");
    QElapsedTimer clock;
    clock.start();
    const Run r = rehabctl({"eenm", "simulate", "--preset", "avg", "--ts", "0.0001", "--duration", "36000", "--csv", csv});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--csv:") && r.err.contains("50 million samples"), r.err.constData());
    QVERIFY(!QFile::exists(csv));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 0); // no temporary file left either
    QCOMPARE_LT(clock.elapsed(), 10000);                         // refused, not run
}

void TestRehabctlEenm::firmwareAndIdeal()
{
    const Run fw = rehabctl({"eenm", "simulate", "--preset", "avg", "--settling", "3", "--firmware", "--derivative", "error", "--json"});
    QCOMPARE(fw.exitCode, 0);
    const QJsonObject o = json(fw.out);
    const QJsonArray events = o.value("events").toArray();
    QVERIFY(!events.isEmpty());
    QCOMPARE(events.first().toObject().value("kind").toString(), QStringLiteral("dac-wrap"));
    QVERIFY(o.value("warningCodes").toArray().contains(QStringLiteral("dac-wrap")));
    const Run ideal = rehabctl({"eenm", "simulate", "--preset", "avg", "--ideal", "--json"});
    QCOMPARE(ideal.exitCode, 0);
    QVERIFY(json(ideal.out).value("events").toArray().isEmpty());
    const Run override = rehabctl({"eenm", "simulate", "--preset", "avg", "--kp", "0.01", "--ki", "0", "--kd", "0", "--json"});
    QCOMPARE(override.exitCode, 0);
    // Proportional only: steady-state error 1/(1 + 30.5 * 0.01)
    QCOMPARE_LT(std::abs(json(override.out).value("metrics").toObject().value("steadyStateError").toDouble() - 1.0 / 1.305), 1e-3);
}

void TestRehabctlEenm::deviceVerdictInJson_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<bool>("canBeSent");
    for (const char *te : {"0.01", "4"}) {
        const bool ok = QLatin1String(te) == QLatin1String("4");
        const QStringList common{"--preset", "avg", "--settling", QLatin1String(te), "--json"};
        QTest::newRow(qPrintable(QStringLiteral("design te=%1").arg(QLatin1String(te)))) << (QStringList{"eenm", "design"} + common) << ok;
        QTest::newRow(qPrintable(QStringLiteral("simulate --ideal te=%1").arg(QLatin1String(te))))
            << (QStringList{"eenm", "simulate", "--ideal"} + common) << ok;
        QTest::newRow(qPrintable(QStringLiteral("simulate --firmware te=%1").arg(QLatin1String(te))))
            << (QStringList{"eenm", "simulate", "--firmware"} + common) << ok;
    }
}

void TestRehabctlEenm::deviceVerdictInJson()
{
    // design and simulate carry the same verdict keys: the firmware's run of the gains, whatever the preset
    QFETCH(QStringList, args);
    QFETCH(bool, canBeSent);
    const Run r = rehabctl(args);
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = json(r.out);
    for (const char *k : {"warnings", "warningCodes", "diagnostics", "canBeSent", "device"})
        QVERIFY2(o.contains(QLatin1String(k)), k);
    QCOMPARE(o.value("canBeSent").toBool(), canBeSent);
    const QJsonObject device = o.value("device").toObject();
    QCOMPARE(device.value("preset").toString(), QStringLiteral("firmware"));
    QCOMPARE(device.value("canBeSent").toBool(), canBeSent);
    QCOMPARE(device.value("simulated").toBool(), true);
    QCOMPARE(device.value("u").toArray().size(), 2);
    QVERIFY(device.value("metrics").toObject().contains(QStringLiteral("settled")));
    bool danger = false;
    for (const QJsonValue &v : o.value("diagnostics").toArray()) {
        const QJsonObject d = v.toObject();
        QVERIFY(d.contains(QStringLiteral("code")) && d.contains(QStringLiteral("message")));
        const QString severity = d.value("severity").toString();
        QVERIFY2(QStringList({"danger", "warning", "note"}).contains(severity), qPrintable(severity));
        danger |= d.value("code").toString() == QStringLiteral("dac-wrap") && severity == QStringLiteral("danger");
    }
    QCOMPARE(danger, !canBeSent);
    bool deviceDanger = false;
    for (const QJsonValue &v : device.value("findings").toArray())
        deviceDanger |= v.toObject().value("code").toString() == QStringLiteral("dac-wrap");
    QCOMPARE(deviceDanger, !canBeSent);
    if (args.contains(QStringLiteral("simulate")))
        QCOMPARE(o.value("design").toObject().value("canBeSent").toBool(), canBeSent);
}

void TestRehabctlEenm::notSettledIsNullWithAFlag()
{
    // a tiny integral gain: the force still creeps up at 10 s, 70 % short of the setpoint; before, "9.8 s"
    const Run r = rehabctl({"eenm", "simulate", "--preset", "avg", "--kp", "0.001", "--ki", "0.001", "--kd", "0", "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject m = json(r.out).value("metrics").toObject();
    QVERIFY(m.contains(QStringLiteral("settlingTime")));
    QVERIFY2(m.value("settlingTime").isNull(), qPrintable(QString::number(m.value("settlingTime").toDouble())));
    QCOMPARE(m.value("settled").toBool(true), false);
    QCOMPARE_GT(m.value("steadyStateError").toDouble(), 0.6);
    QVERIFY(json(r.out).value("warningCodes").toArray().contains(QStringLiteral("not-settled")));
    const Run text = rehabctl({"eenm", "simulate", "--preset", "avg", "--kp", "0.001", "--ki", "0.001", "--kd", "0"});
    QCOMPARE(text.exitCode, 0);
    QVERIFY2(text.out.contains("Settling time (2 % band) = not settled"), text.out.constData());
}

void TestRehabctlEenm::patientFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("p.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format":"rehab-workbench/patient","version":1,"patient":{"name":"X","beta":27,"xi":0.63,"wnRadS":15.8}})");
    f.close();
    const Run r = rehabctl({"eenm", "design", "--patient", path, "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE_LT(std::abs(json(r.out).value("gains").toObject().value("Kp").toDouble() - 3.3503e-3), 3.3503e-3 * 5e-4);
}

void TestRehabctlEenm::sessionFileIsTheSpecification_data()
{
    QTest::addColumn<QStringList>("overrides");
    QTest::addColumn<double>("settlingS");
    QTest::addColumn<double>("tsS");
    QTest::addColumn<double>("clockMHz");
    QTest::newRow("as saved") << QStringList{} << 3.0 << 0.002 << 20.0;
    QTest::newRow("--settling overrides") << QStringList{"--settling", "5"} << 5.0 << 0.002 << 20.0;
    QTest::newRow("--ts and --clock-mhz override") << QStringList{"--ts", "0.001", "--clock-mhz", "40"} << 3.0 << 0.001 << 40.0;
}

void TestRehabctlEenm::sessionFileIsTheSpecification()
{
    QFETCH(QStringList, overrides);
    QFETCH(double, settlingS);
    QFETCH(double, tsS);
    QFETCH(double, clockMHz);
    QTemporaryDir dir;
    const QString path = dir.filePath("maria.json");
    const Run saved = rehabctl({"eenm", "design", "--preset", "p4", "--settling", "3", "--ts", "0.002", "--clock-mhz", "20",
                                "--psi", "1.2", "--save-patient", path});
    QVERIFY2(saved.exitCode == 0, saved.err.constData());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject file = json(f.readAll());
    QCOMPARE(file.value("version").toInt(), 2);
    QCOMPARE(file.value("specifications").toObject().value("settlingTimeS").toDouble(), 3.0);

    const Run r = rehabctl(QStringList{"eenm", "design", "--patient", path, "--json"} + overrides);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject spec = json(r.out).value("spec").toObject();
    const QJsonObject design = spec.value("design").toObject();
    QCOMPARE(design.value("settlingTimeS").toDouble(), settlingS);
    QCOMPARE(design.value("samplingTimeS").toDouble(), tsS);
    QCOMPARE(design.value("psi").toDouble(), 1.2); // never overridden here: always the file's
    QCOMPARE(spec.value("clockMHz").toDouble(), clockMHz);
    QCOMPARE(spec.value("patient").toObject().value("beta").toDouble(), 32.1);
    // the same session given on the command line designs the same gains
    QStringList explicitArgs{"eenm", "design", "--preset", "p4", "--psi", "1.2", "--json", "--settling",
                             QString::number(settlingS), "--ts", QString::number(tsS), "--clock-mhz", QString::number(clockMHz)};
    const Run same = rehabctl(explicitArgs);
    QCOMPARE(same.exitCode, 0);
    QCOMPARE(json(r.out).value("gains").toObject(), json(same.out).value("gains").toObject());
}

void TestRehabctlEenm::sessionFileSimulation_data()
{
    QTest::addColumn<QStringList>("overrides");
    QTest::addColumn<QString>("derivative");
    QTest::addColumn<double>("durationS");
    QTest::addColumn<double>("band");
    QTest::newRow("as saved") << QStringList{} << "measurement" << 6.0 << 0.01;
    QTest::newRow("--duration overrides") << QStringList{"--duration", "8"} << "measurement" << 8.0 << 0.01;
    QTest::newRow("--ideal keeps duration and band") << QStringList{"--ideal"} << "error" << 6.0 << 0.01;
    QTest::newRow("--derivative overrides") << QStringList{"--derivative", "error", "--settling-band", "0.05"} << "error"
                                            << 6.0 << 0.05;
}

void TestRehabctlEenm::sessionFileSimulation()
{
    QFETCH(QStringList, overrides);
    QFETCH(QString, derivative);
    QFETCH(double, durationS);
    QFETCH(double, band);
    QTemporaryDir dir;
    const QString path = dir.filePath("session.json");
    QCOMPARE(rehabctl({"eenm", "design", "--preset", "p2", "--settling", "3", "--save-patient", path}).exitCode, 0);
    // the session's simulation as the workbench saves it: derivative on the measurement, 6 s, 1 % band
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QJsonObject root = json(f.readAll());
    f.close();
    QJsonObject sim = root.value("simulation").toObject();
    sim.insert("derivative", "measurement");
    sim.insert("durationS", 6.0);
    sim.insert("settlingBand", 0.01);
    root.insert("simulation", sim);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(root).toJson());
    f.close();

    const Run r = rehabctl(QStringList{"eenm", "simulate", "--patient", path, "--json"} + overrides);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject spec = json(r.out).value("spec").toObject();
    QCOMPARE(spec.value("design").toObject().value("settlingTimeS").toDouble(), 3.0);
    QCOMPARE(spec.value("simulation").toObject().value("derivative").toString(), derivative);
    QCOMPARE(spec.value("simulation").toObject().value("durationS").toDouble(), durationS);
    QCOMPARE(spec.value("simulation").toObject().value("settlingBand").toDouble(), band);

    // saving again from the file keeps its simulation options
    const QString again = dir.filePath("again.json");
    QCOMPARE(rehabctl({"eenm", "design", "--patient", path, "--settling", "4", "--save-patient", again}).exitCode, 0);
    QFile g(again);
    QVERIFY(g.open(QIODevice::ReadOnly));
    const QJsonObject copy = json(g.readAll());
    QCOMPARE(copy.value("simulation").toObject().value("derivative").toString(), QStringLiteral("measurement"));
    QCOMPARE(copy.value("specifications").toObject().value("settlingTimeS").toDouble(), 4.0);
}

void TestRehabctlEenm::badInput_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("NaN beta") << QStringList{"eenm", "design", "--beta", "nan", "--xi", "0.7", "--wn", "14"} << "--beta";
    QTest::newRow("zero xi") << QStringList{"eenm", "design", "--beta", "30", "--xi", "0", "--wn", "14"} << "xi";
    QTest::newRow("negative wn") << QStringList{"eenm", "design", "--beta", "30", "--xi", "0.7", "--wn", "-1"} << "wn";
    QTest::newRow("partial plant") << QStringList{"eenm", "design", "--beta", "30"} << "--xi";
    QTest::newRow("zero Ts") << QStringList{"eenm", "design", "--ts", "0"} << "Ts";
    QTest::newRow("negative settling") << QStringList{"eenm", "design", "--settling", "-4"} << "settling";
    QTest::newRow("settling of 3 samples") << QStringList{"eenm", "design", "--settling", "0.003"} << "samples";
    QTest::newRow("unknown preset") << QStringList{"eenm", "design", "--preset", "p9"} << "p9";
    QTest::newRow("malformed file") << QStringList{"eenm", "design", "--patient", "/dev/null"} << "--patient";
    QTest::newRow("missing file") << QStringList{"eenm", "design", "--patient", "/no/such.json"} << "/no/such.json";
    QTest::newRow("negative gains") << QStringList{"eenm", "design", "--method", "analog"} << "negative";
    QTest::newRow("unknown method") << QStringList{"eenm", "design", "--method", "magic"} << "--method";
    QTest::newRow("bad range") << QStringList{"eenm", "simulate", "--dac-range", "1:0"} << "--dac-range";
    QTest::newRow("bad bits") << QStringList{"eenm", "simulate", "--adc-bits", "99"} << "--adc-bits";
    QTest::newRow("bad band") << QStringList{"eenm", "simulate", "--settling-band", "2"} << "--settling-band";
    QTest::newRow("unknown option") << QStringList{"eenm", "design", "--frobnicate"} << "frobnicate";
    QTest::newRow("unknown command") << QStringList{"eenm", "tune"} << "tune";
    QTest::newRow("both presets") << QStringList{"eenm", "simulate", "--firmware", "--ideal"} << "--firmware";
    QTest::newRow("huge clock") << QStringList{"eenm", "design", "--clock-mhz", "inf"} << "--clock-mhz";
}

void TestRehabctlEenm::badInput()
{
    QFETCH(QStringList, args);
    QFETCH(QString, mentions);
    const Run r = rehabctl(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    const QString err = QString::fromUtf8(r.err).trimmed();
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.contains(mentions), qPrintable(err));
    QVERIFY(err.startsWith(QLatin1String("rehabctl: ")));
}

void TestRehabctlEenm::textOutput()
{
    const Run r = rehabctl({"eenm", "simulate", "--preset", "avg", "--firmware"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("Kp = 3.5"));
    QVERIFY(r.out.contains("Settling time"));
    QVERIFY(r.out.contains("T0CON code 08"));
}

void TestRehabctlEenm::timing()
{
    // a short period against a fast specification: the delay matters within the sweep
    const QStringList args{"eenm", "timing", "--preset", "avg", "--ts", "0.02", "--settling", "0.3", "--duration", "1.2",
                           "--max-delay-s", "0.06", "--points", "7", "--jitter-s", "0:0.018", "--runs", "20", "--seed", "3",
                           "--json"};
    const Run a = rehabctl(args);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.out, rehabctl(args).out); // same seed, same runs
    const QJsonObject o = json(a.out);
    QCOMPARE(o.value("samplingTime").toDouble(), 0.02);
    const QJsonArray points = o.value("points").toArray();
    QCOMPARE(points.size(), 7);
    QCOMPARE(points.last().toObject().value("delay").toDouble(), 0.06);
    QCOMPARE(points.last().toObject().value("periods").toDouble(), 3.0);
    for (const char *key : {"settlingTime", "overshootPct", "meetsSpec", "phaseMarginDeg", "gainMarginDb", "delayMargin",
                            "sensitivityPeak", "settled", "stable"})
        QVERIFY2(points.first().toObject().contains(QLatin1String(key)), key);
    QVERIFY(!o.value("keepsSpecOverSweep").toBool());
    const double largest = o.value("largestDelay").toDouble();
    QVERIFY(largest > 0.0 && largest < 0.06);
    QCOMPARE(o.value("largestDelayPeriods").toDouble(), largest / 0.02);
    const QJsonObject jitter = o.value("jitter").toObject();
    QCOMPARE(jitter.value("runs").toInt(), 20);
    QCOMPARE(jitter.value("levels").toInt(), 64);
    QVERIFY(jitter.value("settlingTime").toObject().contains("p95"));
    QVERIFY(o.value("nominal").toObject().value("delay").toDouble() == 0.0);
    QCOMPARE(rehabctl({"eenm", "timing", "--jitter-s", "0.0005:0.0015"}).exitCode, 2);
    QCOMPARE(rehabctl({"eenm", "timing", "--runs", "5"}).exitCode, 2); // --runs needs --jitter-s
    QCOMPARE(rehabctl({"eenm", "timing", "--max-delay-s", "-1"}).exitCode, 2);
}

void TestRehabctlEenm::robustnessAndFatigue()
{
    const QStringList args{"eenm", "robustness", "--preset", "p2", "--samples", "30", "--seed", "5", "--beta-range", "25:35", "--json"};
    const Run a = rehabctl(args);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.out, rehabctl(args).out); // same seed, same family
    const QJsonObject o = json(a.out);
    QCOMPARE(o.value("plants").toInt(), 30);
    QVERIFY(o.value("settlingTime").toObject().contains("p95"));
    QVERIFY(o.value("worst").toObject().value("patient").toObject().value("beta").toDouble() >= 25.0);
    const Run grid = rehabctl({"eenm", "robustness", "--grid", "2", "--xi-range", "10%", "--json"});
    QCOMPARE(grid.exitCode, 0);
    QCOMPARE(json(grid.out).value("plants").toInt(), 8);
    QCOMPARE(rehabctl({"eenm", "robustness", "--beta-range", "-1:3"}).exitCode, 2);
    // The recruitment curve's spread: 0 % is the family without one; a low plateau loses the force.
    QCOMPARE(json(rehabctl(args + QStringList{"--threshold-spread", "0%"}).out), o);
    QCOMPARE(o.value("neverReachSetpoint").toInt(), 0);
    const Run weak = rehabctl({"eenm", "robustness", "--grid", "2", "--beta-range", "0%", "--xi-range", "0%",
                               "--wn-range", "0%", "--plateau-spread", "70%", "--threshold-spread", "25", "--json"});
    QCOMPARE(weak.exitCode, 0);
    const QJsonObject w = json(weak.out);
    QCOMPARE(w.value("plants").toInt(), 32);
    QCOMPARE(w.value("neverReachSetpoint").toInt(), 16); // the plateau 0.915 N < 1 N, whatever the threshold
    QCOMPARE(w.value("recruitmentSpread").toObject().value("plateauPct").toDouble(), 70.0);
    QCOMPARE(w.value("recruitmentSpread").toObject().value("thresholdPct").toDouble(), 25.0);
    QCOMPARE(w.value("nominalRecruitment").toObject().value("thresholdUc").toDouble(), 4.0);
    QVERIFY(!w.value("worst").toObject().value("reachesSetpoint").toBool());
    QCOMPARE(rehabctl({"eenm", "robustness", "--saturation-spread", "100%"}).exitCode, 2);
    QCOMPARE(rehabctl({"eenm", "robustness", "--plateau-spread", "x"}).exitCode, 2);
    QCOMPARE(rehabctl({"eenm", "robustness", "--grid", "3", "--samples", "3"}).exitCode, 2);
    // the verdict's numbers are written with '.' even when the system speaks Portuguese
    const Run pt = rehabctl(args, QStringLiteral("pt_BR.UTF-8"));
    QCOMPARE(pt.exitCode, 0);
    QString share;
    for (const QJsonValue v : json(pt.out).value("verdict").toArray())
        if (v.toObject().value("code").toString() == QLatin1String("family-share"))
            share = v.toObject().value("message").toString();
    QVERIFY2(share.contains(QRegularExpression(QStringLiteral("^\\d+\\.\\d % of the 30 patients"))), qPrintable(share));

    // The firmware ignores the clinician's limit: the integrator winds up until the D/A wraps around.
    const Run fw = rehabctl({"eenm", "fatigue", "--firmware", "--output-limit", "0.04", "--json"});
    QCOMPARE(fw.exitCode, 1);
    QCOMPARE(json(fw.out).value("holdsForce").toBool(), false);
    const Run aw = rehabctl({"eenm", "fatigue", "--output-limit", "0.06", "--anti-windup", "conditional", "--final-fraction", "0.7", "--json"});
    QCOMPARE(aw.exitCode, 0);
    QVERIFY(json(aw.out).value("holdsForce").toBool());
}

void TestRehabctlEenm::identify()
{
    // A recording made by the simulator itself: patient 3 stimulated by the ideal loop, sampled at 1 ms.
    QTemporaryDir dir;
    const QString trace = dir.filePath("trace.csv");
    QCOMPARE(rehabctl({"eenm", "simulate", "--preset", "p3", "--duration", "3", "--csv", trace}).exitCode, 0);
    QFile in(trace);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray rec = "time,stimulus,force\n";
    for (const QByteArray &line : in.readAll().split('\n').mid(1)) {
        const QList<QByteArray> c = line.split(',');
        if (c.size() == 5)
            rec += c[0] + ',' + c[3] + ',' + c[2] + '\n'; // t, u (the stimulus), y (the force)
    }
    const QString recording = dir.filePath("recording.csv");
    QFile out(recording);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(rec);
    out.close();
    const QString saved = dir.filePath("identified.json");
    const Run r = rehabctl({"eenm", "identify", "--csv", recording, "--save-patient", saved, "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = json(r.out);
    QCOMPARE_LT(std::abs(o.value("beta").toDouble() / 27.0 - 1), 1e-3);
    QCOMPARE_LT(std::abs(o.value("xi").toDouble() / 0.63 - 1), 1e-3);
    QCOMPARE_LT(std::abs(o.value("wn").toDouble() / 15.8 - 1), 1e-3);
    QCOMPARE_LT(o.value("nrmse").toDouble(), 0.1);
    QCOMPARE(rehabctl({"eenm", "design", "--patient", saved}).exitCode, 0);
    QCOMPARE(rehabctl({"eenm", "identify", "--csv", trace}).exitCode, 2); // the u column is not a step: refused
    QCOMPARE(rehabctl({"eenm", "identify"}).exitCode, 2);
}

/// `eenm margins`: the keys of the issue, the design's margins (as tst_margins checks them against SciPy), and the
/// findings of hand-tuned gains.
void TestRehabctlEenm::margins()
{
    // The SciPy references (make_margins.py) have no computation delay: --delay-s 0 instead of the interrupt routine's.
    const Run designed = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                   QStringLiteral("--delay-s"), QStringLiteral("0"), QStringLiteral("--json")});
    QCOMPARE(designed.exitCode, 0);
    const QJsonObject d = designed.json();
    for (const char *key : {"gainMargin", "gainMarginDb", "phaseMarginDeg", "gainCrossoverRadS", "phaseCrossoverRadS",
                            "delayMarginS", "sensitivityPeak", "bandwidthRadS", "stable", "kp", "ki", "kd", "ts", "findings"})
        QVERIFY2(d.contains(QLatin1String(key)), key);
    QVERIFY(d.value(QStringLiteral("stable")).toBool());
    QVERIFY(std::abs(d.value(QStringLiteral("phaseMarginDeg")).toDouble() - 89.9342945) < 1e-5);
    QVERIFY(d.value(QStringLiteral("findings")).toArray().isEmpty());

    const Run tuned = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                QStringLiteral("--kp"), QStringLiteral("0.2"), QStringLiteral("--ki"), QStringLiteral("1"),
                                QStringLiteral("--kd"), QStringLiteral("0"), QStringLiteral("--delay-s"), QStringLiteral("0"),
                                QStringLiteral("--json")});
    QCOMPARE(tuned.exitCode, 0);
    const QJsonObject t = tuned.json();
    QCOMPARE(t.value(QStringLiteral("kp")).toDouble(), 0.2);
    QVERIFY(std::abs(t.value(QStringLiteral("phaseMarginDeg")).toDouble() - 24.65) < 0.01);
    QStringList codes;
    for (const QJsonValue &f : t.value(QStringLiteral("findings")).toArray())
        codes << f.toObject().value(QStringLiteral("code")).toString();
    QCOMPARE(codes, QStringList({QStringLiteral("phase-margin"), QStringLiteral("sensitivity-peak")}));

    const Run text = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                               QStringLiteral("--kp"), QStringLiteral("0.02"), QStringLiteral("--ki"), QStringLiteral("3")});
    QCOMPARE(text.exitCode, 0);
    QVERIFY2(text.out.contains("UNSTABLE (2 poles") && text.out.contains("Danger:"), text.out.constData());
    const Run bad = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                              QStringLiteral("--kp"), QStringLiteral("nan")});
    QCOMPARE(bad.exitCode, 2);

    // The computation delay: a whole period takes wc Ts of phase (exactly: z^-1 on the unit circle), and the
    // design, the simulation and the margins all see it.
    const Run late = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                               QStringLiteral("--kp"), QStringLiteral("0.2"), QStringLiteral("--ki"), QStringLiteral("1"),
                               QStringLiteral("--kd"), QStringLiteral("0"), QStringLiteral("--delay-s"), QStringLiteral("0.001"),
                               QStringLiteral("--json")});
    QCOMPARE(late.exitCode, 0);
    const QJsonObject l = late.json();
    QCOMPARE(l.value(QStringLiteral("delayS")).toDouble(), 0.001);
    const double wc = t.value(QStringLiteral("gainCrossoverRadS")).toDouble();
    QVERIFY(std::abs(l.value(QStringLiteral("gainCrossoverRadS")).toDouble() - wc) < 1e-9 * wc);
    const double expected = t.value(QStringLiteral("phaseMarginDeg")).toDouble() - wc * 0.001 * 180.0 / M_PI;
    QVERIFY2(std::abs(l.value(QStringLiteral("phaseMarginDeg")).toDouble() - expected) < 1e-7,
             qPrintable(QString::number(l.value(QStringLiteral("phaseMarginDeg")).toDouble(), 'g', 12)));
    const Run sim = rehabctl({QStringLiteral("eenm"), QStringLiteral("simulate"), QStringLiteral("--preset"), QStringLiteral("avg"),
                              QStringLiteral("--delay-s"), QStringLiteral("0.0005"), QStringLiteral("--json")});
    QCOMPARE(sim.exitCode, 0);
    const QJsonObject s = sim.json();
    QCOMPARE(s.value(QStringLiteral("spec")).toObject().value(QStringLiteral("simulation")).toObject().value(QStringLiteral("computationDelayS")).toDouble(), 0.0005);
    const Run simNone = rehabctl({QStringLiteral("eenm"), QStringLiteral("simulate"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                  QStringLiteral("--delay-s"), QStringLiteral("0"), QStringLiteral("--json")});
    QVERIFY(s.value(QStringLiteral("margins")).toObject().value(QStringLiteral("phaseMarginDeg")).toDouble()
            < simNone.json().value(QStringLiteral("margins")).toObject().value(QStringLiteral("phaseMarginDeg")).toDouble());
    // a session's delay (patient file version 2) is the margins' and the simulation's, whatever preset is chosen
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("late.json"));
    QCOMPARE(rehabctl({QStringLiteral("eenm"), QStringLiteral("design"), QStringLiteral("--preset"), QStringLiteral("avg"),
                       QStringLiteral("--save-patient"), path})
                 .exitCode,
             0);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    file.close();
    QJsonObject simulation = root.value(QStringLiteral("simulation")).toObject();
    simulation.insert(QStringLiteral("computationDelayS"), 0.001);
    root.insert(QStringLiteral("simulation"), simulation);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QJsonDocument(root).toJson());
    file.close();
    const Run fromFile = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--patient"), path,
                                   QStringLiteral("--kp"), QStringLiteral("0.2"), QStringLiteral("--ki"), QStringLiteral("1"),
                                   QStringLiteral("--kd"), QStringLiteral("0"), QStringLiteral("--json")});
    QCOMPARE(fromFile.exitCode, 0);
    QCOMPARE(fromFile.json().value(QStringLiteral("delayS")).toDouble(), 0.001);
    QCOMPARE(fromFile.json().value(QStringLiteral("phaseMarginDeg")).toDouble(), l.value(QStringLiteral("phaseMarginDeg")).toDouble());
    const Run fileSim = rehabctl({QStringLiteral("eenm"), QStringLiteral("simulate"), QStringLiteral("--patient"), path,
                                  QStringLiteral("--firmware"), QStringLiteral("--json")});
    QCOMPARE(fileSim.exitCode, 0);
    QCOMPARE(fileSim.json().value(QStringLiteral("spec")).toObject().value(QStringLiteral("simulation")).toObject()
                 .value(QStringLiteral("computationDelayS")).toDouble(),
             0.001);

    const Run tooLate = rehabctl({QStringLiteral("eenm"), QStringLiteral("simulate"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                  QStringLiteral("--delay-s"), QStringLiteral("0.02")});
    QCOMPARE(tooLate.exitCode, 2);
    QVERIFY2(tooLate.err.contains("--delay-s must be 0 to 10 sampling periods"), tooLate.err.constData());
}

void TestRehabctlEenm::budget()
{
    const auto run = [](const QStringList &extra) {
        return rehabctl(QStringList{QStringLiteral("eenm"), QStringLiteral("budget"), QStringLiteral("--preset"),
                                    QStringLiteral("avg"), QStringLiteral("--json")} + extra);
    };
    // The thesis: 1 ms at 40 MHz; 8010 cycles (docs/eenm-engine.md), 801.0 us, 808.8 us at most.
    const Run thesis = run({});
    QCOMPARE(thesis.exitCode, 0);
    const QJsonObject b = thesis.json();
    for (const char *key : {"rows", "totalCycles", "totalUs", "lowUs", "highUs", "periodUs", "fits", "idleFraction"})
        QVERIFY2(b.contains(QLatin1String(key)), key);
    QCOMPARE(b.value(QStringLiteral("totalCycles")).toDouble(), 8010.0);
    QVERIFY(std::abs(b.value(QStringLiteral("totalUs")).toDouble() - 801.0) < 1e-9);
    QVERIFY(std::abs(b.value(QStringLiteral("lowUs")).toDouble() - 300.8) < 1e-9);
    QVERIFY(std::abs(b.value(QStringLiteral("highUs")).toDouble() - 808.8) < 1e-9);
    QCOMPARE(b.value(QStringLiteral("periodUs")).toDouble(), 1000.0);
    QVERIFY(b.value(QStringLiteral("fits")).toBool());
    QVERIFY(std::abs(b.value(QStringLiteral("idleFraction")).toDouble() - 0.199) < 1e-9);
    double sum = 0.0;
    for (const QJsonValue &v : b.value(QStringLiteral("rows")).toArray()) {
        const QJsonObject r = v.toObject();
        for (const char *key : {"operation", "count", "cyclesEach", "cycles", "us"})
            QVERIFY2(r.contains(QLatin1String(key)), key);
        QCOMPARE(r.value(QStringLiteral("cycles")).toDouble(),
                 r.value(QStringLiteral("count")).toDouble() * r.value(QStringLiteral("cyclesEach")).toDouble());
        sum += r.value(QStringLiteral("cycles")).toDouble();
    }
    QCOMPARE(sum, 8010.0);
    // 50 us at 4 MHz overruns: exit 1, the finding names the remedy
    const Run slow = run({QStringLiteral("--ts"), QStringLiteral("0.00005"), QStringLiteral("--clock-mhz"), QStringLiteral("4")});
    QCOMPARE(slow.exitCode, 1);
    const QJsonObject s = slow.json();
    QVERIFY(!s.value(QStringLiteral("fits")).toBool());
    QCOMPARE(s.value(QStringLiteral("highUs")).toDouble(), 8088.0);
    const QJsonArray findings = s.value(QStringLiteral("findings")).toArray();
    QCOMPARE(findings.size(), 1);
    QCOMPARE(findings.at(0).toObject().value(QStringLiteral("code")).toString(), QStringLiteral("isr-overrun"));
    const Run text = rehabctl({QStringLiteral("eenm"), QStringLiteral("budget"), QStringLiteral("--preset"), QStringLiteral("avg"),
                               QStringLiteral("--ts"), QStringLiteral("0.005"), QStringLiteral("--clock-mhz"), QStringLiteral("4")});
    QCOMPARE(text.exitCode, 1);
    QVERIFY2(text.out.contains("OVERRUN") && text.out.contains("or the clock to 7.2 MHz"), text.out.constData());
    // up to 8088 cycles at 4 MHz = 8088 us in a 5000 us period: 1.62 periods, not "-60.2 % idle"
    QVERIFY2(text.out.contains("the routine takes up to 1.62 periods") && !text.out.contains("% idle"), text.out.constData());
    QCOMPARE(run({QStringLiteral("--clock-mhz"), QStringLiteral("0")}).exitCode, 2);

    // eenm design --json: the margins' delay is the interrupt routine's at the clock, 762.5 us at 40 MHz
    const Run design = rehabctl({QStringLiteral("eenm"), QStringLiteral("design"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                 QStringLiteral("--json")});
    QCOMPARE(design.exitCode, 0);
    const QJsonObject md = design.json().value(QStringLiteral("marginsComputationDelay")).toObject();
    QCOMPARE(md.value(QStringLiteral("source")).toString(), QStringLiteral("interrupt-routine"));
    QVERIFY(std::abs(md.value(QStringLiteral("seconds")).toDouble() - 762.5e-6) < 1e-12);
    QVERIFY(md.value(QStringLiteral("description")).toString().contains(QLatin1String("40 MHz")));
    const Run entered = rehabctl({QStringLiteral("eenm"), QStringLiteral("simulate"), QStringLiteral("--preset"), QStringLiteral("avg"),
                                  QStringLiteral("--firmware"), QStringLiteral("--delay-s"), QStringLiteral("0.0002"),
                                  QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--json")});
    QCOMPARE(entered.exitCode, 0);
    QCOMPARE(entered.json().value(QStringLiteral("computationDelay")).toObject().value(QStringLiteral("source")).toString(),
             QStringLiteral("entered"));
    // eenm margins takes the same default
    const Run m = rehabctl({QStringLiteral("eenm"), QStringLiteral("margins"), QStringLiteral("--preset"), QStringLiteral("avg"),
                            QStringLiteral("--json")});
    QCOMPARE(m.exitCode, 0);
    QVERIFY(std::abs(m.json().value(QStringLiteral("delayS")).toDouble() - 762.5e-6) < 1e-12);
}

QTEST_GUILESS_MAIN(TestRehabctlEenm)
#include "tst_rehabctl_eenm.moc"
