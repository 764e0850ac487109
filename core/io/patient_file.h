// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: versioned JSON, written atomically; version 2 is a whole session (patient, specifications, simulation).
#pragma once

#include "core/eenm/eenm_study.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace rehab::io {

/// 1: the patient only (beta, xi, wn, name, ID, notes). 2: a session: the patient, the specifications, the
/// design method and the simulation options.
constexpr int PatientFileVersion = 2;
inline constexpr const char *PatientFileFormat = "rehab-workbench/patient";

struct PatientFileResult {
    std::optional<eenm::Patient> patient;
    /// The whole session, its patient included. A version 1 file gives the default specifications and
    /// simulation (StudySpec{}) around its patient.
    eenm::StudySpec session;
    int version = 0; ///< the format version the file was written in
    QString error;

    /// False for version 1 files: the specifications are the defaults, not the file's.
    bool hasSpecifications() const { return version >= 2; }
};

/// The session as a version 2 file.
QByteArray patientToJson(const eenm::StudySpec &session);
PatientFileResult patientFromJson(const QByteArray &json);

PatientFileResult readPatientFile(const QString &path);
/// Writes through QSaveFile: the old file stays intact if anything fails. Returns the error, if any.
std::optional<QString> writePatientFile(const QString &path, const eenm::StudySpec &session);
/// A patient with the default specifications and simulation (e.g. one identified from a recording).
std::optional<QString> writePatientFile(const QString &path, const eenm::Patient &p);

} // namespace rehab::io
