// SPDX-License-Identifier: GPL-3.0-or-later
// Chair configuration files: the DSP's parameter set as versioned JSON, written atomically, newer versions refused.
#pragma once

#include "core/device/dsp_protocol.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace rehab::io {

constexpr int ChairFileVersion = 1;
inline constexpr const char *ChairFileFormat = "rehab-workbench/chair";

/// {"format": "rehab-workbench/chair", "version": 1, "name": "...", "parameters": {"wheel_radius_m": 0.17, ...}}.
/// Parameters are keyed as in docs/dsp-protocol.md; a missing one takes the protocol's default.
struct ChairConfig {
    QString name;
    device::dsp::ParamValues values = device::dsp::defaultParamValues();
};

struct ChairFileResult {
    std::optional<ChairConfig> config;
    QString error;
    QStringList defaulted; ///< keys absent from the file, given their defaults
};

QByteArray chairToJson(const ChairConfig &c);
ChairFileResult chairFromJson(const QByteArray &json);
ChairFileResult readChairFile(const QString &path);
/// Through QSaveFile: the old file stays intact if anything fails. The error, if any.
std::optional<QString> writeChairFile(const QString &path, const ChairConfig &c);

} // namespace rehab::io
