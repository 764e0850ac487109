// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl wheelchair decode`: a sip-and-puff flow (or hPa pressure) recording into drive commands.
#include "wheelchair_common.h"

#include "core/io/flow_recording.h"
#include "core/wheelchair/sip_puff_hpa.h"

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");
const QString ThresholdHpa = QStringLiteral("threshold-hpa");
const QString HysteresisHpa = QStringLiteral("hysteresis-hpa");
const QString HardHpa = QStringLiteral("hard-threshold-hpa");
const QString SensorHpa = QStringLiteral("sensor-full-scale-hpa");
const QString Hard = QStringLiteral("hard-threshold");

/// The recording: by its header (t_s and flow or pressure_hpa, core/io/flow_recording); a file whose header names
/// neither is read as today, its first two columns as time and flow.
io::FlowRecording readRecording(const QString &path)
{
    io::FlowRecordingReadResult r = io::readFlowRecording(path);
    if (r.recording)
        return *r.recording;
    const io::CsvTable table = readTable(path, 2, "time [s], flow");
    return {table.columns[0], table.columns[1], io::FlowUnit::Flow};
}

struct DecodeSetup {
    SipPuffParams params;                   ///< what decodeSipPuff gets (fullScale in the recording's unit)
    std::optional<SipPuffPressure> pressure; ///< the thresholds in hPa, when a sensor scale in hPa is known
};

/// The rules: a pressure_hpa recording is in hPa (--full-scale, a flow scale, is refused; --sensor-full-scale-hpa,
/// default 20 hPa, turns fractional thresholds into hPa); a flow recording takes thresholds in hPa only with
/// --sensor-full-scale-hpa (the pressure that reads as --full-scale); thresholds are given in hPa or as fractions,
/// not both.
DecodeSetup decodeSetup(const QCommandLineParser &p, io::FlowUnit unit, const QString &path)
{
    const bool inHpa = p.isSet(ThresholdHpa) || p.isSet(HysteresisHpa) || p.isSet(HardHpa);
    const bool inFractions = p.isSet(QStringLiteral("threshold")) || p.isSet(QStringLiteral("hysteresis")) || p.isSet(Hard);
    if (inHpa && inFractions)
        throw UsageError(QStringLiteral("give the thresholds in hPa (--threshold-hpa, --hysteresis-hpa, --hard-threshold-hpa) "
                                        "or as fractions of the full scale (--threshold, --hysteresis, --hard-threshold), not both"));
    if (unit == io::FlowUnit::Hpa && p.isSet(QStringLiteral("full-scale")))
        throw UsageError(QStringLiteral("%1 is a pressure recording in hPa (pressure_hpa): --full-scale is the scale of a "
                                        "flow column; give the sensor's full scale with --sensor-full-scale-hpa")
                             .arg(path));
    if (unit == io::FlowUnit::Flow && inHpa && !p.isSet(SensorHpa))
        throw UsageError(QStringLiteral("%1 is a normalized flow recording (not pressure_hpa): thresholds in hPa need "
                                        "--sensor-full-scale-hpa, the pressure that reads as the flow's full scale (--full-scale)")
                             .arg(path));
    SipPuffParams params = decoderParams(p);
    params.hardThreshold = doubleOption(p, Hard, 0.0);
    if (auto e = validateSipPuffParams(params))
        throw UsageError(*e);
    if (!p.isSet(SensorHpa) && unit == io::FlowUnit::Flow)
        return {params, std::nullopt};

    SipPuffPressure pressure;
    pressure.sensorFullScaleHpa = doubleOption(p, SensorHpa, pressure.sensorFullScaleHpa);
    if (inHpa) {
        pressure.softThresholdHpa = doubleOption(p, ThresholdHpa, pressure.softThresholdHpa);
        pressure.deadbandHpa = doubleOption(p, HysteresisHpa, pressure.deadbandHpa);
        pressure.hardThresholdHpa = doubleOption(p, HardHpa, pressure.hardThresholdHpa);
    } else {
        pressure = pressureThresholdsOf(params, pressure.sensorFullScaleHpa);
    }
    if (auto e = validateSipPuffPressure(pressure))
        throw UsageError(*e);
    if (unit == io::FlowUnit::Hpa) {
        params = sipPuffParamsForHpa({pressure, params});
    } else {
        params = withPressureThresholds(params, pressure); // the flow's own full scale is kept
    }
    if (auto e = validateSipPuffParams(params))
        throw UsageError(*e);
    return {params, pressure};
}

int runDecode(const QCommandLineParser &p)
{
    const QString path = requiredValue(p, "csv", "the flow recording (t_s, flow) or pressure recording (t_s, pressure_hpa)");
    const io::FlowRecording rec = readRecording(path);
    const DecodeSetup setup = decodeSetup(p, rec.unit, path);
    const DecodeResult r = decodeSipPuff(rec.tS, rec.flow, setup.params);
    if (!r.error.isEmpty())
        throw UsageError(QStringLiteral("%1: %2").arg(path, r.error));
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("unit"), io::flowUnitKey(rec.unit));
        QJsonObject th{{QStringLiteral("fullScale"), setup.params.fullScale},
                       {QStringLiteral("threshold"), setup.params.threshold},
                       {QStringLiteral("hysteresis"), setup.params.hysteresis},
                       {QStringLiteral("hardThreshold"), setup.params.hardThreshold}};
        if (setup.pressure) {
            th.insert(QStringLiteral("sensorFullScaleHpa"), setup.pressure->sensorFullScaleHpa);
            th.insert(QStringLiteral("softThresholdHpa"), setup.pressure->softThresholdHpa);
            th.insert(QStringLiteral("deadbandHpa"), setup.pressure->deadbandHpa);
            th.insert(QStringLiteral("hardThresholdHpa"), setup.pressure->hardThresholdHpa);
        }
        o.insert(QStringLiteral("thresholds"), th);
        o.insert(QStringLiteral("commands"), commandsJson(r));
        o.insert(QStringLiteral("rejected"), rejectedJson(r));
        printJson(o);
    } else {
        for (const DecodedCommand &c : r.commands)
            printLine(c.hard ? QStringLiteral("%1 s  %2  (hard %3: stop at once)").arg(c.tS, 8, 'f', 3).arg(driveCommandKey(c.command), -8).arg(pulseKindKey(c.kind))
                             : QStringLiteral("%1 s  %2  (%3 of %4 s)")
                                   .arg(c.tS, 8, 'f', 3)
                                   .arg(driveCommandKey(c.command), -8)
                                   .arg(pulseKindKey(c.kind))
                                   .arg(c.durationS, 0, 'f', 3));
        for (const RejectedPulse &x : r.rejected)
            printLine(QStringLiteral("%1 s  rejected: %2").arg(x.startS, 8, 'f', 3).arg(x.reason));
    }
    return ExitOk;
}

} // namespace

Command wheelchairDecodeCommand()
{
    Options o = Options{opt("csv", "Recording: t_s [s] and flow (normalized, puff positive, sip negative) or pressure_hpa [hPa].", "FILE").unit("path").def("required").range("a CSV of 2 columns")};
    o << decoderOptions();
    o << Options{
        opt("hard-threshold", "Hard level, fraction of full scale: a pulse passing it stops at once (0: none).", "F").unit("none").def("0").range("0, or above the threshold and at most 1"),
        opt("sensor-full-scale-hpa", "Pressure that reads as the sensor's full scale (needed for hPa thresholds on a flow recording).", "HPA").unit("hPa").def("20 for pressure_hpa, none for flow").range("above 0"),
        opt("threshold-hpa", "Soft threshold: a pulse starts when |p| passes it.", "HPA").unit("hPa").def("4").range("above 0, below the sensor's full scale"),
        opt("hysteresis-hpa", "Deadband: a pulse ends when |p| falls below the soft threshold minus it.", "HPA").unit("hPa").def("1").range("0 or above, below the soft threshold"),
        opt("hard-threshold-hpa", "Hard threshold: a pulse whose |p| passes it stops the chair at once (0: none).", "HPA").unit("hPa").def("0").range("0, or above the soft threshold and at most the full scale"),
        flag("json", "Print JSON.")};
    return {QStringLiteral("wheelchair"), QStringLiteral("decode"), QStringLiteral("Decode a sip-and-puff flow or pressure recording into drive commands."), o,
            QStringLiteral("rehabctl wheelchair decode --csv pressure.csv --threshold-hpa 4 --hysteresis-hpa 1 --hard-threshold-hpa 15 --json"), runDecode};
}

} // namespace rehab::cli
