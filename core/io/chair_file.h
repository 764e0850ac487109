// SPDX-License-Identifier: GPL-3.0-or-later
// Chair configuration files: the DSP's parameter set as versioned JSON, written atomically, newer versions refused.
#pragma once

#include "core/device/dsp_protocol.h"
#include "core/wheelchair/chair_setup.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace rehab::io {

constexpr int ChairFileVersion = 3;
inline constexpr const char *ChairFileFormat = "rehab-workbench/chair";

/// {"format": "rehab-workbench/chair", "version": 3, "name": "...", "parameters": {"wheel_radius_m": 0.17, ...},
///  "motors": {"left": {"gain_rad_s_per_v": 31.59, "time_constant_s": 0.0991, "controller": "pi"}, "right": {...}},
///  "profiles": [{"name": "Standard", "max_forward_speed_m_s": 0.6, ...}], "active_profile": "Standard",
///  "attendant_profile": null}.
/// Parameters are keyed as in docs/dsp-protocol.md; a missing one takes the protocol's default. The motors are
/// the workbench's models (the DSP does not hold them); version 1 files have none and get the paper's motors.
/// Version 3 adds the driving profiles (docs/driving-profiles.md): the parameters the active profile sets are written
/// from it and, on reading, taken from it (the profile wins over "parameters"). Versions 1 and 2 get one profile
/// made from their parameters (and version 2's "commands": {"turn_while_moving"}).
struct ChairConfig {
    QString name;
    device::dsp::ParamValues values = device::dsp::defaultParamValues();
    wheelchair::MotorModel leftMotor = wheelchair::paperLeftMotor();
    wheelchair::MotorModel rightMotor = wheelchair::paperRightMotor();
    control::ControllerKind leftController = control::ControllerKind::PI;
    control::ControllerKind rightController = control::ControllerKind::PI;
    /// Each speed loop's computation delay (MotorLoopSetup::computationDelayS; the protocol has no parameter for
    /// it), under "motors": {"left": {"computation_delay_s": 0}}; absent in older files: 0. No version change:
    /// older workbenches ignore the key.
    double leftComputationDelayS = 0.0;
    double rightComputationDelayS = 0.0;
    /// The driving profiles, exact (doubles as set; the DSP's copy of the active one is `values`, in float32).
    wheelchair::ChairProfiles profiles;
};

/// The parameters the profile sets (speeds, ramps, thresholds as fractions, windows in ms), as the device holds them.
void setProfileParams(device::dsp::ParamValues &values, const wheelchair::DrivingProfile &p);
/// `base` with the fields a parameter set holds taken from `values`, where they differ from `base` as the device
/// holds it (so a profile that the set already carries stays bit-exact; a value read from the chair wins).
wheelchair::DrivingProfile profileWithParams(wheelchair::DrivingProfile base, const device::dsp::ParamValues &values);

/// The setup as the file and the DSP hold it (each value rounded as the device stores it).
ChairConfig chairConfigOf(const wheelchair::ChairSetup &s);
/// The setup a configuration describes.
wheelchair::ChairSetup chairSetupOf(const ChairConfig &c);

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
