// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: versioned JSON, written atomically.
#pragma once

#include "core/eenm/patient.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace rehab::io {

constexpr int PatientFileVersion = 1;
inline constexpr const char *PatientFileFormat = "rehab-workbench/patient";

struct PatientFileResult {
    std::optional<eenm::Patient> patient;
    QString error;
};

QByteArray patientToJson(const eenm::Patient &p);
PatientFileResult patientFromJson(const QByteArray &json);

PatientFileResult readPatientFile(const QString &path);
/// Writes through QSaveFile: the old file stays intact if anything fails. Returns the error, if any.
std::optional<QString> writePatientFile(const QString &path, const eenm::Patient &p);

} // namespace rehab::io
