// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl wheelchair decode`: a sip-and-puff flow recording into drive commands.
#include "wheelchair_common.h"


namespace rehab::cli {

using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
const QString Json = QStringLiteral("json");

int runDecode(const QCommandLineParser &p)
{
    const QString path = requiredValue(p, "csv", "the flow recording (time, flow)");
    const SipPuffParams params = decoderParams(p);
    const DecodeResult r = decodeFile(path, params);
    if (p.isSet(Json)) {
        QJsonObject o;
        o.insert(QStringLiteral("commands"), commandsJson(r));
        o.insert(QStringLiteral("rejected"), rejectedJson(r));
        printJson(o);
    } else {
        for (const DecodedCommand &c : r.commands)
            printLine(QStringLiteral("%1 s  %2  (%3 of %4 s)")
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
    Options o = Options{opt("csv", "Flow recording: columns time [s], flow (puff positive, sip negative).", "FILE").unit("path").def("required").range("a CSV of 2 columns")};
    o << decoderOptions();
    o << Options{flag("json", "Print JSON.")};
    return {QStringLiteral("wheelchair"), QStringLiteral("decode"), QStringLiteral("Decode a sip-and-puff flow recording into drive commands."), o,
            QStringLiteral("rehabctl wheelchair decode --csv flow.csv --threshold 0.2 --json"), runDecode};
}

} // namespace rehab::cli
