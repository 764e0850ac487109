// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces the `rehabctl wheelchair` commands share: plant and gain options, tables, the sip-and-puff decoder's options.
#pragma once

#include "cli_common.h"
#include "registry.h"

#include "core/control/stability_region.h"
#include "core/io/csv.h"
#include "core/wheelchair/sip_puff_decoder.h"

#include <QJsonArray>

namespace rehab::cli {

/// The option's value; throws "--NAME is required: WHAT" when it is missing or empty.
QString requiredValue(const QCommandLineParser &p, const char *name, const char *what);
/// "1 3 3 1", "1,3,3,1" or "[1, 3, 3, 1]": coefficients in descending powers.
control::Polynomial coefficientsOption(const QCommandLineParser &p, const char *name);
control::ControllerKind controllerOption(const QCommandLineParser &p, const QStringList &allowed);
/// --ts: 0 (continuous) when not given.
double samplingTimeOption(const QCommandLineParser &p);
/// LO:HI:N, N from 1 to maxCount, LO <= HI.
std::vector<double> gridOption(const QCommandLineParser &p, const QString &name, int maxCount);
QJsonArray intervalsJson(const control::GainSet &s);
QString intervalsText(const control::GainSet &s);
QJsonArray descendingJson(const control::Polynomial &p);
control::TransferFunction plantOptions(const QCommandLineParser &p);
/// --num, --den, --ts.
Options plantOptionList();
io::CsvTable readTable(const QString &path, int minColumns, const char *what);
/// --full-scale, --threshold, ... of the sip-and-puff decoder.
Options decoderOptions();
wheelchair::SipPuffParams decoderParams(const QCommandLineParser &p);
wheelchair::DecodeResult decodeFile(const QString &path, const wheelchair::SipPuffParams &params);
QJsonArray commandsJson(const wheelchair::DecodeResult &r);
QJsonArray rejectedJson(const wheelchair::DecodeResult &r);

Command controlStabilityCommand();
Command controlRegionCommand();
Command wheelchairIdentifyCommand();
Command wheelchairDecodeCommand();
Command wheelchairSimulateCommand();
Command wheelchairMarginsCommand();
Command wheelchairBudgetCommand();

} // namespace rehab::cli
