// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl device push|read`: configure the PIC18F4520 stimulator over a serial port, verified, and read it back.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"
#include "study_options.h"
#include "wheelchair_device_command.h"

#include "core/device/audit_log.h"
#include "core/device/pic18_readback.h"
#include "core/device/pic18_session.h"
#include "core/eenm/pic_timer.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QSerialPortInfo>

#include <cstdio>

namespace rehab::cli {

using namespace rehab::device;

namespace {
QJsonObject configJson(const Pic18Config &c)
{
    QJsonObject o;
    for (Pic18Field f : Pic18Fields)
        o.insert(fieldName(f), printableValue(c[f]));
    return o;
}

QJsonObject readoutJson(const Pic18Readout &r)
{
    QJsonObject fields;
    const Pic18Config eff = r.effective();
    for (Pic18Field f : Pic18Fields) {
        const ReadoutField &rf = r[f];
        QJsonObject o{{QStringLiteral("stored"), rf.stored}, {QStringLiteral("effective"), printableValue(eff[f])}};
        if (rf.stored) {
            o.insert(QStringLiteral("value"), printableValue(rf.value));
            o.insert(QStringLiteral("label"), fieldName(f));
            o.insert(QStringLiteral("firmwareLabel"), rf.label); // the real firmware prints "Y = 10000" for N
        }
        fields.insert(fieldName(f), o);
    }
    return fields;
}

void printError(const QString &s)
{
    std::fprintf(stderr, "rehabctl: %s\n", qPrintable(s));
}

QJsonObject heldJson(const std::vector<Pic18FieldHeld> &held)
{
    QJsonObject fields;
    for (const Pic18FieldHeld &h : held)
        fields.insert(fieldName(h.field), QJsonObject{{QStringLiteral("sent"), printableValue(h.sent)},
                                                      {QStringLiteral("stored"), h.stored},
                                                      {QStringLiteral("holds"), printableValue(h.held)},
                                                      {QStringLiteral("asSent"), h.asSent}});
    return fields;
}

/// After a failed push that reached the board: its boot readout, compared with what was sent (text or JSON).
QJsonObject readBackAfterFault(const SerialSettings &settings, const Pic18Config &sent, int waitMs, bool json)
{
    printError(QStringLiteral("To see what the board now holds: disconnect the electrodes, set SW1 to normal and reset "
                              "the board within %1 s; its boot readout is read back (--readback-wait 0 skips this).")
                   .arg(waitMs / 1000.0));
    Pic18ReadBackOptions options;
    options.waitMs = waitMs;
    const Pic18ReadResult r = readBackBoard(settings, options);
    QJsonObject o{{QStringLiteral("ok"), r.ok()}};
    if (!r.readout) {
        o.insert(QStringLiteral("error"), r.error);
        printError(r.error);
        return o;
    }
    const std::vector<Pic18FieldHeld> held = compareHeldWithSent(sent, *r.readout);
    o.insert(QStringLiteral("fields"), heldJson(held));
    if (!json) {
        printLine(QStringLiteral("The board now holds (its boot readout), field by field:"));
        for (const QString &line : describeHeld(held))
            printLine(line);
    }
    return o;
}

SerialSettings portSettings(const QCommandLineParser &p)
{
    if (!p.isSet(QStringLiteral("port")) || p.value(QStringLiteral("port")).isEmpty())
        throw UsageError(QStringLiteral("--port is required: the serial port of the board (e.g. /dev/ttyUSB0) or the link of "
                                        "`rehabctl devsim pic18f4520`"));
    SerialSettings s;
    s.portName = p.value(QStringLiteral("port"));
    return s;
}

double timeScaleOption(const QCommandLineParser &p)
{
    const double scale = doubleOption(p, QStringLiteral("time-scale"), 1.0);
    if (!(scale > 0.0 && scale <= 100.0))
        throw UsageError(QStringLiteral("--time-scale must be above 0 and at most 100 (1 for a real board)"));
    return scale;
}

int waitMsOption(const QCommandLineParser &p)
{
    const double s = doubleOption(p, QStringLiteral("wait"), Pic18Timeouts::PromptWaitMs / 1000.0);
    if (!(s > 0.0 && s <= 3600.0))
        throw UsageError(QStringLiteral("--wait must be above 0 and at most 3600 s"));
    return int(s * 1000.0);
}

/// The configuration from explicit --kp --ki --kd (with --ts, --y, --increments, --t0con) or from the design.
Pic18Config configFromOptions(const QCommandLineParser &p, QString &patient)
{
    const bool explicitGains = p.isSet(QStringLiteral("kp")) || p.isSet(QStringLiteral("ki")) || p.isSet(QStringLiteral("kd"));
    Pic18Values v;
    std::optional<eenm::PicTimerResult> timer; // the study's, when the gains come from the design
    const eenm::StudySpec spec = studySpecFromOptions(p, false);
    v.tsS = spec.design.samplingTimeS;
    v.setpoint = doubleOption(p, QStringLiteral("y"), 1.0);
    if (explicitGains) {
        if (!(p.isSet(QStringLiteral("kp")) && p.isSet(QStringLiteral("ki")) && p.isSet(QStringLiteral("kd"))))
            throw UsageError(QStringLiteral("--kp, --ki and --kd go together; give all three, or none to use the design"));
        v.kp = *optionalDouble(p, QStringLiteral("kp"));
        v.ki = *optionalDouble(p, QStringLiteral("ki"));
        v.kd = *optionalDouble(p, QStringLiteral("kd"));
        patient = p.isSet(QStringLiteral("preset")) || p.isSet(QStringLiteral("patient")) || p.isSet(QStringLiteral("beta"))
                      ? (spec.patient.id.isEmpty() ? spec.patient.name : spec.patient.id)
                      : QString();
    } else {
        const eenm::StudyResult r = runStudyOrThrow(spec);
        const control::PidGains &g = r.design.design->gains;
        v.kp = g.kp;
        v.ki = g.ki;
        v.kd = g.kd;
        timer = r.timer;
        patient = spec.patient.id.isEmpty() ? spec.patient.name : spec.patient.id;
    }
    const bool explicitTimer = p.isSet(QStringLiteral("increments")) || p.isSet(QStringLiteral("t0con"));
    if (explicitTimer) {
        if (!(p.isSet(QStringLiteral("increments")) && p.isSet(QStringLiteral("t0con"))))
            throw UsageError(QStringLiteral("--increments and --t0con go together; give both, or none to compute them from "
                                            "--ts and --clock-mhz"));
        bool ok = false;
        v.increments = p.value(QStringLiteral("increments")).toLong(&ok);
        if (!ok)
            throw UsageError(QStringLiteral("--increments: \"%1\" is not a whole number").arg(p.value(QStringLiteral("increments"))));
        v.t0conCode = p.value(QStringLiteral("t0con"));
    } else {
        const eenm::PicTimerResult t = timer ? *timer : eenm::picTimer0(v.tsS, spec.clockMHz);
        if (!t.config)
            throw UsageError(t.error);
        if (!t.config->matchesRequest && !t.config->warning.isEmpty())
            std::fprintf(stderr, "rehabctl: warning: %s\n", qPrintable(t.config->warning));
        v.increments = t.config->increments;
        v.t0conCode = t.config->t0conCode;
    }
    const Pic18ConfigResult c = makePic18Config(v, spec.clockMHz);
    if (!c.config)
        throw UsageError(c.error);
    if (!explicitGains)
        noteAveragePatient(p);
    return *c.config;
}

Option boardPortOption()
{
    return opt("port", "Serial port of the board, or the link of a virtual board.", "path").unit("path").def("required").range("a serial port or a devsim link");
}

Option pic18DeviceOption()
{
    return opt("device", "The device: pic18f4520 (the stimulator) or wheelchair (the chair's DSP).", "name", "pic18f4520")
        .unit("none")
        .range("pic18f4520|wheelchair");
}

Options pushOptions()
{
    Options o{pic18DeviceOption()};
    o << designOptions();
    o << Options{
        boardPortOption(),
        opt("kp", "Kp to send instead of the design's; give --ki and --kd with it.", "K").unit("none").def("the design's").range("what the firmware's 11 characters hold"),
        opt("ki", "Ki to send instead of the design's.", "K").unit("1/s").def("the design's").range("what the firmware's 11 characters hold"),
        opt("kd", "Kd to send instead of the design's.", "K").unit("s").def("the design's").range("what the firmware's 11 characters hold"),
        opt("y", "Setpoint Y to send.", "value").unit("V of force signal").def("1").range("what the firmware's 11 characters hold"),
        opt("increments", "Timer 0 increments N to send instead of the ones computed from --ts and --clock-mhz; give --t0con with it.", "N").unit("increments").def("computed").range("1 to 65536"),
        opt("t0con", "T0CON code to send (08 without prescaler, 00 .. 07 for 2 .. 256).", "code").unit("none").def("computed").range("00 to 08"),
        opt("wait", "How long to wait for the board's prompt.", "seconds").unit("s").def("60").range("above 0, at most 3600"),
        flag("no-send-c", "Never send `C` when the prompt was missed; only answer the prompt."),
        opt("time-scale", "Scale every timeout (for a virtual board faster than real time).", "factor").unit("none").def("1").range("above 0, at most 100"),
        opt("audit-log", "Audit log file.", "file").unit("path").def("device-audit.jsonl in the user's data folder").range("a writable file"),
        flag("dry-run", "Show what would be sent, and send nothing."),
        opt("readback-wait", "After a failed push, how long to wait for the board's boot readout (0: do not read back).", "seconds").unit("s").def("60").range("0 to 3600"),
    };
    return o;
}

int runPush(const QCommandLineParser &p)
{
    QString patient;
    const Pic18Config config = configFromOptions(p, patient);
    const bool json = p.isSet(QStringLiteral("json"));
    if (p.isSet(QStringLiteral("dry-run"))) {
        if (json)
            printJson(QJsonObject{{QStringLiteral("sent"), configJson(config)}, {QStringLiteral("dryRun"), true}});
        else
            printLine(QStringLiteral("Would send: %1 (%2 characters)").arg(describeConfig(config)).arg(Pic18TotalChars));
        return ExitOk;
    }
    const SerialSettings settings = portSettings(p);
    Pic18ProtocolOptions options = Pic18ProtocolOptions{}.scaled(timeScaleOption(p));
    options.promptWaitMs = waitMsOption(p);
    options.sendCWhenPromptMissed = !p.isSet(QStringLiteral("no-send-c"));
    const QString auditPath = p.isSet(QStringLiteral("audit-log")) ? p.value(QStringLiteral("audit-log")) : defaultAuditLogPath();
    const double readbackS = doubleOption(p, QStringLiteral("readback-wait"), Pic18Timeouts::PromptWaitMs / 1000.0);
    if (!(readbackS >= 0.0 && readbackS <= 3600.0))
        throw UsageError(QStringLiteral("--readback-wait must be 0 .. 3600 s"));

    if (!json) {
        printLine(QStringLiteral("Sending %1 to %2").arg(describeConfig(config), settings.portName));
        printLine(QStringLiteral("Set SW1 to config (RE0 = 0) and reset the board; waiting up to %1 s for its prompt.")
                      .arg(options.promptWaitMs / 1000.0));
    }
    Pic18Session session;
    QObject::connect(&session, &Pic18Session::progress, [&](int done, int total, const QString &) {
        if (json)
            return;
        for (Pic18Field f : Pic18Fields)
            if (done == fieldPushOffset(f) + fieldWidth(f))
                std::fprintf(stderr, "  %s stored and echoed (%d/%d characters)\n", qPrintable(fieldName(f)), done, total);
    });
    Pic18PushResult result;
    QEventLoop loop;
    bool done = false;
    QObject::connect(&session, &Pic18Session::pushFinished, [&](const Pic18PushResult &r) {
        result = r;
        done = true;
        loop.quit();
    });
    QElapsedTimer clock;
    clock.start();
    session.startPush(settings, config, options);
    if (!done)
        loop.exec();
    const qint64 elapsedMs = clock.elapsed();

    if (!json && !result.verified())
        printError(result.message);
    std::optional<QJsonObject> readBack;
    if (result.outcome == Pic18PushResult::Outcome::Failed && result.boardTouched && readbackS > 0.0)
        readBack = readBackAfterFault(settings, config, int(readbackS * 1000.0), json);

    AuditEntry entry = auditEntryForPush(settings.portName, patient, result);
    if (readBack)
        entry.details.insert(QStringLiteral("readBack"), *readBack);
    entry.details.insert(QStringLiteral("elapsedMs"), double(elapsedMs));
    const auto auditError = appendAuditEntry(entry, auditPath);

    if (json) {
        QJsonObject o{{QStringLiteral("port"), settings.portName},
                      {QStringLiteral("patient"), patient},
                      {QStringLiteral("sent"), configJson(config)},
                      {QStringLiteral("result"), outcomeKey(result.outcome)},
                      {QStringLiteral("verified"), result.verified()},
                      {QStringLiteral("message"), result.message},
                      {QStringLiteral("boardState"), result.boardState},
                      {QStringLiteral("confirmedChars"), result.confirmedChars},
                      {QStringLiteral("elapsedMs"), double(elapsedMs)},
                      {QStringLiteral("auditLog"), auditPath},
                      {QStringLiteral("timingMs"), QJsonObject{{QStringLiteral("cSent"), double(result.timing.cSentMs)},
                                                               {QStringLiteral("firstChar"), double(result.timing.firstCharMs)},
                                                               {QStringLiteral("lastEcho"), double(result.timing.lastEchoMs)},
                                                               {QStringLiteral("finished"), double(result.timing.finishedMs)},
                                                               {QStringLiteral("echoWaitTotal"), double(result.timing.echoWaitTotalMs)},
                                                               {QStringLiteral("echoWaitMax"), double(result.timing.echoWaitMaxMs)}}}};
        if (!result.error.isEmpty())
            o.insert(QStringLiteral("error"), result.error);
        if (result.readout)
            o.insert(QStringLiteral("readout"), readoutJson(*result.readout));
        if (result.verification) {
            QJsonArray diffs;
            for (const FieldDifference &d : result.verification->differences)
                diffs.append(fieldName(d.field));
            o.insert(QStringLiteral("differingFields"), diffs);
        }
        if (auditError)
            o.insert(QStringLiteral("auditError"), *auditError);
        if (readBack)
            o.insert(QStringLiteral("readBack"), *readBack);
        printJson(o);
    } else {
        if (result.verified())
            printLine(result.message);
        const auto &t = result.timing;
        printLine(QStringLiteral("(%1 characters confirmed; %2 s in all%3)")
                      .arg(result.confirmedChars)
                      .arg(elapsedMs / 1000.0, 0, 'f', 2)
                      .arg(t.firstCharMs >= 0 && t.lastEchoMs >= t.firstCharMs
                               ? QStringLiteral(", first character to last echo %1 s, echo wait %2 ms per character")
                                     .arg((t.lastEchoMs - t.firstCharMs) / 1000.0, 0, 'f', 2)
                                     .arg(t.echoWaitTotalMs / double(std::max(1, result.confirmedChars)), 0, 'f', 1)
                               : QString()));
    }
    if (auditError)
        std::fprintf(stderr, "rehabctl: warning: %s\n", qPrintable(*auditError));
    return result.verified() ? ExitOk : ExitFailure;
}

Options readOptions()
{
    return {pic18DeviceOption(), boardPortOption(),
            opt("wait", "How long to wait for the readout.", "seconds").unit("s").def("60").range("above 0, at most 3600"),
            flag("json", "Print JSON instead of text.")};
}

int runRead(const QCommandLineParser &p)
{
    const SerialSettings settings = portSettings(p);
    const int waitMs = waitMsOption(p);
    const bool json = p.isSet(QStringLiteral("json"));
    if (!json)
        printLine(QStringLiteral("Reset the board; waiting up to %1 s for its boot readout on %2.").arg(waitMs / 1000.0).arg(settings.portName));
    const Pic18ReadResult r = Pic18Session::read(settings, waitMs);
    if (json) {
        QJsonObject o{{QStringLiteral("port"), settings.portName}, {QStringLiteral("ok"), r.ok()}};
        if (r.readout) {
            o.insert(QStringLiteral("fields"), readoutJson(*r.readout));
            o.insert(QStringLiteral("allStored"), r.readout->allStored());
        } else {
            o.insert(QStringLiteral("error"), r.error);
        }
        printJson(o);
    } else if (r.readout) {
        const Pic18Config eff = r.readout->effective();
        for (Pic18Field f : Pic18Fields) {
            const ReadoutField &rf = (*r.readout)[f];
            printLine(rf.stored ? QStringLiteral("%1 = %2").arg(fieldName(f), printableValue(rf.value))
                                : QStringLiteral("%1 not stored: the firmware uses its default %2").arg(fieldName(f), printableValue(eff[f])));
        }
    } else {
        printError(r.error);
    }
    return r.ok() ? ExitOk : ExitFailure;
}

int runPorts(const QCommandLineParser &p)
{
    QJsonArray ports;
    const auto infos = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo &info : infos) {
        ports.append(QJsonObject{{QStringLiteral("port"), info.systemLocation()},
                                 {QStringLiteral("description"), info.description()},
                                 {QStringLiteral("manufacturer"), info.manufacturer()}});
        if (!p.isSet(QStringLiteral("json")))
            printLine(QStringLiteral("%1  %2").arg(info.systemLocation(), info.description()).trimmed());
    }
    if (p.isSet(QStringLiteral("json")))
        printJson(QJsonObject{{QStringLiteral("ports"), ports}});
    else if (infos.isEmpty())
        printError(QStringLiteral("No serial port found. A virtual board's link (rehabctl devsim pic18f4520 --link PATH) "
                                  "is not listed: give its path as --port."));
    return ExitOk;
}

/// Each command prints every error itself, once, on stderr; the link's own log of it would repeat it
/// (QT_LOGGING_RULES="rehab.device.warning=true" shows it again).
template <int (*Run)(const QCommandLineParser &)> int quietLink(const QCommandLineParser &p)
{
    QLoggingCategory::setFilterRules(QStringLiteral("rehab.device.warning=false"));
    return Run(p);
}
} // namespace

std::vector<Command> deviceCommands()
{
    const QString g = QStringLiteral("device");
    const QString dev = QStringLiteral("device");
    const QString pic = QStringLiteral("pic18f4520");
    const QString chair = QStringLiteral("wheelchair");
    return {
        {g, QStringLiteral("push"), QStringLiteral("Push a PID configuration to the PIC18F4520 stimulator and verify it."), pushOptions(),
         QStringLiteral("rehabctl device push --preset avg --port /dev/ttyUSB0"), quietLink<runPush>, dev, pic},
        {g, QStringLiteral("push"),
         QStringLiteral("Push a chair configuration to the wheelchair DSP, read each value back, commit and verify the parameter-set hash."),
         wheelchairDevicePushOptions(), QStringLiteral("rehabctl device push --device wheelchair --port /dev/ttyUSB0 --config chair.json"),
         quietLink<runWheelchairDevicePush>, dev, chair},
        {g, QStringLiteral("read"), QStringLiteral("Wait for the PIC18F4520's boot readout and print its configuration."), readOptions(),
         QStringLiteral("rehabctl device read --port /dev/ttyUSB0 --json"), quietLink<runRead>, dev, pic},
        {g, QStringLiteral("read"), QStringLiteral("Read the wheelchair DSP's identity, parameters and hashes."), wheelchairDeviceReadOptions(),
         QStringLiteral("rehabctl device read --device wheelchair --port /dev/ttyUSB0"), quietLink<runWheelchairDeviceRead>, dev, chair},
        {g, QStringLiteral("ports"), QStringLiteral("List the serial ports of this computer (give one as --port)."),
         Options{flag("json", "Print JSON instead of text.")}, QStringLiteral("rehabctl device ports --json"), quietLink<runPorts>},
    };
}

} // namespace rehab::cli
