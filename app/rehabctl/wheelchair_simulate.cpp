// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl wheelchair simulate`: the chair driven by commands or a flow recording, with the distance after each stop.
#include "wheelchair_common.h"

#include "core/io/chair_file.h"
#include "core/io/flow_recording.h"
#include "core/wheelchair/chair_study.h"
#include "core/wheelchair/sip_puff_hpa.h"

namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");

std::optional<PidGains> gainsOption(const QCommandLineParser &p)
{
    const auto kp = optionalDouble(p, QStringLiteral("kp"));
    const auto ki = optionalDouble(p, QStringLiteral("ki"));
    const auto kd = optionalDouble(p, QStringLiteral("kd"));
    if (!kp && !ki && !kd)
        return std::nullopt;
    if (!kp || !ki)
        throw UsageError(QStringLiteral("give both --kp and --ki (and optionally --kd) to override the speed-loop gains"));
    return PidGains{*kp, *ki, kd.value_or(0.0)};
}

QJsonObject poseJson(const Pose &pose)
{
    return QJsonObject{{QStringLiteral("x"), pose.xM}, {QStringLiteral("y"), pose.yM}, {QStringLiteral("heading"), pose.headingRad}};
}

int runSimulate(const QCommandLineParser &p)
{
    const bool hasCommands = p.isSet(QStringLiteral("commands"));
    const bool hasFlow = p.isSet(QStringLiteral("flow"));
    if (hasCommands == hasFlow)
        throw UsageError(QStringLiteral("give exactly one of --commands \"forward@0,left@3,stop@5\" or --flow FILE"));
    // The example chair (the paper's motors) with the options given: one chair study, its drive only.
    ChairStudySpec spec;
    spec.loops = false;
    spec.regions = false;
    spec.motionCommands.clear();
    ChairSetup &setup = spec.setup;
    // --chair FILE [--profile NAME]: that chair (motors, loops) driving with that profile (default: its active one).
    const bool hasChair = p.isSet(QStringLiteral("chair"));
    if (p.isSet(QStringLiteral("profile")) && !hasChair)
        throw UsageError(QStringLiteral("--profile NAME needs --chair FILE (the chair file that holds the profile)"));
    if (hasChair) {
        const io::ChairFileResult file = io::readChairFile(p.value(QStringLiteral("chair")));
        if (!file.config)
            throw UsageError(QStringLiteral("--chair: %1").arg(file.error));
        setup = io::chairSetupOf(*file.config);
        int index = setup.profiles.active;
        if (p.isSet(QStringLiteral("profile"))) {
            index = setup.profiles.indexOf(p.value(QStringLiteral("profile")));
            if (index < 0) {
                QStringList names;
                for (const DrivingProfile &d : setup.profiles.profiles)
                    names << QStringLiteral("\"%1\"").arg(d.name);
                throw UsageError(QStringLiteral("--profile: the chair has no profile \"%1\"; its profiles: %2")
                                     .arg(p.value(QStringLiteral("profile")), names.join(QStringLiteral(", "))));
            }
        }
        selectProfile(setup, index);
        applyProfile(spec, setup.profiles.activeProfile()); // its ramps, tremor damping and braking check
    }
    const QString flowPath = p.value(QStringLiteral("flow"));
    if (hasCommands) {
        const CommandListResult c = parseCommandList(p.value(QStringLiteral("commands")));
        if (!c.error.isEmpty())
            throw UsageError(QStringLiteral("--commands: %1").arg(c.error));
        spec.commands = c.commands;
    } else {
        if (!hasChair) // with --chair the decoder is the profile's
            setup.sipPuff = decoderParams(p);
        const io::FlowRecordingReadResult rec = io::readFlowRecording(flowPath);
        if (!rec.recording)
            throw UsageError(QStringLiteral("%1: %2").arg(flowPath, rec.error));
        spec.flowTimeS = rec.recording->tS;
        spec.flow = rec.recording->flow;
        if (rec.recording->unit == io::FlowUnit::Hpa) // a pressure_hpa recording: into the sensor units the decoder reads
            for (double &x : spec.flow)
                x = rawOfPressureHpa(x, setup.sipPuff.fullScale, activeProfileOf(setup).pressure.sensorFullScaleHpa);
    }
    spec.driveDurationS = optionalDouble(p, QStringLiteral("duration"));
    const double ts = doubleOption(p, QStringLiteral("ts"), setup.leftLoop.samplingTimeS);
    setup.speeds.cruiseSpeedMS = doubleOption(p, QStringLiteral("cruise"), setup.speeds.cruiseSpeedMS);
    setup.speeds.reverseSpeedMS = doubleOption(p, QStringLiteral("reverse"), setup.speeds.reverseSpeedMS);
    setup.speeds.turnRateRadS = doubleOption(p, QStringLiteral("turn-rate"), setup.speeds.turnRateRadS);
    if (p.isSet(QStringLiteral("turn-while-moving")))
        setup.speeds.turnWhileMoving = true;
    const std::optional<PidGains> gains = gainsOption(p);
    for (const MotorSide side : {MotorSide::Left, MotorSide::Right}) {
        if (hasChair && !gains && !p.isSet(QStringLiteral("ts")))
            break; // the chair file's loops
        MotorLoopSetup &loop = setup.loop(side);
        loop.samplingTimeS = ts;
        loop.gains = gains.value_or(ts > 0.0 ? defaultSpeedGains(setup.motor(side), ts) : PidGains{});
        loop.controller = loop.gains.kd != 0.0 ? ControllerKind::PID : ControllerKind::PI;
    }
    if (const auto d = optionalDouble(p, QStringLiteral("delay-s")); d && ts > 0.0) {
        if (const auto e = computationDelayProblem(*d, ts))
            throw UsageError(QStringLiteral("--delay-s: %1").arg(*e));
        setup.leftLoop.computationDelayS = setup.rightLoop.computationDelayS = *d;
    }
    if (const auto a = optionalDouble(p, QStringLiteral("accel-mps2")); a || !hasChair)
        spec.accelerationMS2 = a;
    if (const auto d = optionalDouble(p, QStringLiteral("decel-mps2")); d || !hasChair)
        spec.decelerationMS2 = d;
    spec.tremorDampingPercent = doubleOption(p, QStringLiteral("tremor-damping"), spec.tremorDampingPercent);
    if (spec.braking) // the profile's braking check, of the speeds, ramps and damping this run drives with
        spec.braking = brakingSpecFor(spec, spec.braking->limitM);
    const ChairStudyResult study = runChairStudy(spec);
    if (!study.ok())
        throw UsageError(study.error);
    if (study.decoded && !study.decoded->error.isEmpty())
        throw UsageError(QStringLiteral("%1: %2").arg(flowPath, study.decoded->error));
    const DriveSimResult &r = *study.drive;
    if (!r.error.isEmpty())
        throw UsageError(r.error);
    const DriveSimParams params = driveParamsFor(spec, study.driveDurationS);
    const double durationS = study.driveDurationS;
    if (p.isSet(QStringLiteral("csv"))) {
        std::vector<std::vector<double>> cols(14);
        for (const DriveSample &s : r.trace) {
            const double row[14] = {s.tS, s.pose.xM, s.pose.yM, s.pose.headingRad, s.reference.vMS, s.reference.wRadS,
                                    s.measured.vMS, s.measured.wRadS, s.wheelReference.leftRadS, s.wheelReference.rightRadS,
                                    s.wheel.leftRadS, s.wheel.rightRadS, s.leftVoltage, s.rightVoltage};
            for (int i = 0; i < 14; ++i)
                cols[static_cast<std::size_t>(i)].push_back(row[i]);
        }
        std::vector<const std::vector<double> *> ptrs;
        for (const auto &c : cols)
            ptrs.push_back(&c);
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("csv")),
                                      {QStringLiteral("t"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("heading"),
                                       QStringLiteral("v_ref"), QStringLiteral("w_ref"), QStringLiteral("v"), QStringLiteral("w"),
                                       QStringLiteral("wl_ref"), QStringLiteral("wr_ref"), QStringLiteral("wl"), QStringLiteral("wr"),
                                       QStringLiteral("ul"), QStringLiteral("ur")},
                                      ptrs))
            throw UsageError(QStringLiteral("--csv: %1").arg(*e));
    }
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("finalPose"), QJsonObject{{QStringLiteral("x"), r.finalPose.xM},
                                                          {QStringLiteral("y"), r.finalPose.yM},
                                                          {QStringLiteral("heading"), r.finalPose.headingRad}});
        o.insert(QStringLiteral("distanceM"), r.distanceM);
        o.insert(QStringLiteral("durationS"), durationS);
        o.insert(QStringLiteral("samplingTimeS"), params.samplingTimeS);
        o.insert(QStringLiteral("delayS"), params.leftComputationDelayS);
        o.insert(QStringLiteral("accelerationMS2"), params.accelerationMS2.value_or(params.chair.maxAccelerationMS2));
        o.insert(QStringLiteral("decelerationMS2"),
                 params.decelerationMS2.value_or(params.accelerationMS2.value_or(params.chair.maxAccelerationMS2)));
        o.insert(QStringLiteral("tremorDampingPercent"), params.tremorDampingPercent);
        o.insert(QStringLiteral("turnWhileMoving"), params.speeds.turnWhileMoving);
        if (hasChair)
            o.insert(QStringLiteral("profile"), setup.profiles.activeProfile().name);
        if (study.braking && study.braking->ok() && hasChair)
            o.insert(QStringLiteral("braking"), QJsonObject{{QStringLiteral("forwardStoppingDistanceM"), study.braking->forward.stoppingDistanceM},
                                                            {QStringLiteral("reverseStoppingDistanceM"), study.braking->reverse.stoppingDistanceM},
                                                            {QStringLiteral("limitM"), study.braking->limitM},
                                                            {QStringLiteral("overLimit"), study.braking->overLimit()}});
        QJsonArray stops;
        for (const StopDistance &st : r.stops)
            stops.append(QJsonObject{{QStringLiteral("t"), st.commandTimeS},
                                     {QStringLiteral("speedMS"), st.speedAtCommandMS},
                                     {QStringLiteral("stoppingDistanceM"), st.stoppingDistanceM},
                                     {QStringLiteral("stoppingTimeS"), st.stoppingTimeS},
                                     {QStringLiteral("standstillTimeS"), st.standstillTimeS},
                                     {QStringLiteral("reached"), st.reached},
                                     {QStringLiteral("poseAtCommand"), poseJson(st.poseAtCommand)},
                                     {QStringLiteral("poseAtStandstill"), poseJson(st.poseAtStandstill)}});
        o.insert(QStringLiteral("stops"), stops);
        o.insert(QStringLiteral("standstill"), QStringLiteral("both drive wheels below 1 mm/s at the rim, and their references"));
        o.insert(QStringLiteral("samples"), static_cast<qint64>(r.trace.size()));
        QJsonArray cmds;
        for (const TimedCommand &c : r.commands)
            cmds.append(QJsonObject{{QStringLiteral("t"), c.tS}, {QStringLiteral("command"), driveCommandKey(c.command)}});
        o.insert(QStringLiteral("commands"), cmds);
        auto gains = [](const PidGains &g) {
            return QJsonObject{{QStringLiteral("kp"), g.kp}, {QStringLiteral("ki"), g.ki}, {QStringLiteral("kd"), g.kd}};
        };
        o.insert(QStringLiteral("gains"), QJsonObject{{QStringLiteral("left"), gains(r.leftGains)}, {QStringLiteral("right"), gains(r.rightGains)}});
        o.insert(QStringLiteral("saturatedS"), QJsonObject{{QStringLiteral("left"), r.leftSaturatedS}, {QStringLiteral("right"), r.rightSaturatedS}});
        o.insert(QStringLiteral("frame"), QStringLiteral("x along the initial heading, y to the left, heading counterclockwise; "
                                                         "the paper's W = R/D (wl - wr) is positive for a right turn"));
        if (study.decoded)
            o.insert(QStringLiteral("rejected"), rejectedJson(*study.decoded));
        if (p.isSet(QStringLiteral("csv")))
            o.insert(QStringLiteral("csv"), p.value(QStringLiteral("csv")));
        printJson(o);
    } else {
        printLine(QStringLiteral("%1 commands over %2 s: final x = %3 m, y = %4 m, heading = %5 rad, path %6 m")
                      .arg(r.commands.size())
                      .arg(durationS)
                      .arg(r.finalPose.xM, 0, 'f', 3)
                      .arg(r.finalPose.yM, 0, 'f', 3)
                      .arg(r.finalPose.headingRad, 0, 'f', 3)
                      .arg(r.distanceM, 0, 'f', 3));
        printLine(QStringLiteral("PWM at its limit: left %1 s, right %2 s").arg(r.leftSaturatedS).arg(r.rightSaturatedS));
        if (hasChair && study.braking && study.braking->ok())
            printLine(QStringLiteral("profile \"%1\": braking from its top speeds %2 m forward, %3 m in reverse, limit %4 m%5")
                          .arg(setup.profiles.activeProfile().name)
                          .arg(study.braking->forward.stoppingDistanceM, 0, 'f', 3)
                          .arg(study.braking->reverse.stoppingDistanceM, 0, 'f', 3)
                          .arg(study.braking->limitM, 0, 'f', 2)
                          .arg(study.braking->overLimit() ? QStringLiteral(": OVER THE LIMIT") : QString()));
        for (const StopDistance &st : r.stops)
            printLine(st.reached ? QStringLiteral("stop at %1 s from %2 m/s: %3 m to standstill in %4 s")
                                       .arg(st.commandTimeS)
                                       .arg(st.speedAtCommandMS, 0, 'f', 3)
                                       .arg(st.stoppingDistanceM, 0, 'f', 3)
                                       .arg(st.stoppingTimeS, 0, 'f', 3)
                                 : QStringLiteral("stop at %1 s from %2 m/s: %3 m, still moving after %4 s (a later command or the end)")
                                       .arg(st.commandTimeS)
                                       .arg(st.speedAtCommandMS, 0, 'f', 3)
                                       .arg(st.stoppingDistanceM, 0, 'f', 3)
                                       .arg(st.stoppingTimeS, 0, 'f', 3));
    }
    return ExitOk;
}
} // namespace

Command wheelchairSimulateCommand()
{
    Options o = Options{
        opt("commands", "Command list, e.g. \"forward@0,left@3,stop@5\"; or give --flow.", "LIST").unit("command@s").def("none").range("forward|backward|left|right|stop @ times in order"),
        opt("flow", "Flow recording (time, flow) to decode into commands; or give --commands.", "FILE").unit("path").def("none").range("a CSV of 2 columns"),
        opt("chair", "Chair file (rehab-workbench/chair JSON): its motors, speed loops and driving profiles; the options "
                     "below still override it, except the decoder's (the profile's).", "FILE")
            .unit("path")
            .def("the example chair (the paper's motors)")
            .range("a chair file, version 1 to 3"),
        opt("profile", "Drive with the chair file's driving profile of this name (its speeds, ramps, deceleration, tremor "
                       "damping, thresholds, turning rule and braking limit); needs --chair.", "NAME")
            .unit("text")
            .def("the file's active profile")
            .range("a profile name of the file"),
        opt("duration", "Simulated time.", "S").unit("s").def("last command + 5 s, or the recording + 2 s").range("above 0"),
        opt("ts", "Control period.", "SECONDS").unit("s").def("0.001").range("above 0"),
        opt("cruise", "Forward speed.", "MS").unit("m/s").def("0.6").range("above 0"),
        opt("reverse", "Backward speed.", "MS").unit("m/s").def("0.3").range("above 0"),
        opt("turn-rate", "Turn rate.", "RADS").unit("rad/s").def("0.5").range("above 0"),
        flag("turn-while-moving", "Left/right keep the current speed instead of turning on the spot."),
        opt("kp", "Speed-loop Kp for both motors; give --ki with it.", "K").unit("V.s/rad").def("pole placement per motor").range("finite"),
        opt("ki", "Speed-loop Ki for both motors.", "K").unit("V/rad").def("pole placement per motor").range("finite"),
        opt("kd", "Speed-loop Kd for both motors.", "K").unit("V.s^2/rad").def("0").range("finite"),
        opt("delay-s", "The DSP's computation time: the voltage computed from a sample reaches both motors this long "
                       "after it (whole periods and the fraction of one, exactly).", "TAU")
            .unit("s")
            .def("0")
            .range("0 to 10 sampling periods (0 to 0.01 s at the default --ts)"),
        opt("accel-mps2", "The ramp on the V reference while the speed grows.", "A").unit("m/s^2").def("0.6 (the chair's ramp)").range("above 0, at most 5"),
        opt("decel-mps2", "The ramp on the V reference while the speed shrinks (after stop, or a slower command).", "A")
            .unit("m/s^2")
            .def("the acceleration")
            .range("above 0, at most 5"),
        opt("tremor-damping", "A first-order low-pass on the command before the ramps, time constant PCT % of 1 s (stronger damping, longer stopping distance).", "PCT")
            .unit("%")
            .def("0")
            .range("0 to 100"),
        opt("csv", "Write the trajectory (t, x, y, heading, v_ref, w_ref, v, w, wheel speeds, voltages).", "FILE").unit("path").def("none").range("a writable file"),
    };
    o << decoderOptions();
    o << Options{flag("json", "Print JSON.")};
    return {QStringLiteral("wheelchair"), QStringLiteral("simulate"), QStringLiteral("Simulate the chair driven by commands or a flow recording."), o,
            QStringLiteral("rehabctl wheelchair simulate --commands \"forward@0,stop@4\" --decel-mps2 0.8 --tremor-damping 20 --json"), runSimulate};
}

} // namespace rehab::cli
