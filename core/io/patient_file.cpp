// SPDX-License-Identifier: GPL-3.0-or-later
// Patient files: versioned JSON, written atomically.
#include "core/io/patient_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace rehab::io {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::io", text);
}
} // namespace

QByteArray patientToJson(const eenm::Patient &p)
{
    QJsonObject patient{{QStringLiteral("id"), p.id},         {QStringLiteral("name"), p.name},
                        {QStringLiteral("notes"), p.notes},   {QStringLiteral("beta"), p.beta},
                        {QStringLiteral("xi"), p.xi},         {QStringLiteral("wnRadS"), p.wnRadS}};
    QJsonObject root{{QStringLiteral("format"), QLatin1String(PatientFileFormat)},
                     {QStringLiteral("version"), PatientFileVersion},
                     {QStringLiteral("patient"), patient}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

PatientFileResult patientFromJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return {std::nullopt, tr("This is not a patient file: the JSON is malformed (%1 at byte %2).")
                                  .arg(pe.errorString())
                                  .arg(pe.offset)};
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(PatientFileFormat))
        return {std::nullopt, tr("This is not a patient file of Rehab Control Workbench (no \"format\": \"%1\").")
                                  .arg(QLatin1String(PatientFileFormat))};
    const int version = root.value(QStringLiteral("version")).toInt(-1);
    if (version > PatientFileVersion)
        return {std::nullopt, tr("This patient file was written by a newer version of Rehab Control Workbench "
                                 "(file format %1; this version reads up to %2). Update the program to open it.")
                                  .arg(version)
                                  .arg(PatientFileVersion)};
    if (version < 1)
        return {std::nullopt, tr("This patient file has no valid format version.")};
    const QJsonObject o = root.value(QStringLiteral("patient")).toObject();
    eenm::Patient p;
    p.id = o.value(QStringLiteral("id")).toString();
    p.name = o.value(QStringLiteral("name")).toString();
    p.notes = o.value(QStringLiteral("notes")).toString();
    const char *fields[] = {"beta", "xi", "wnRadS"};
    double *targets[] = {&p.beta, &p.xi, &p.wnRadS};
    for (int i = 0; i < 3; ++i) {
        const QJsonValue v = o.value(QLatin1String(fields[i]));
        if (!v.isDouble())
            return {std::nullopt, tr("The patient file has no number for \"%1\".").arg(QLatin1String(fields[i]))};
        *targets[i] = v.toDouble();
    }
    if (auto e = eenm::validatePatient(p))
        return {std::nullopt, tr("The patient file holds invalid parameters: %1").arg(*e)};
    return {p, {}};
}

PatientFileResult readPatientFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {std::nullopt, tr("Cannot open the patient file %1: %2.").arg(path, f.errorString())};
    constexpr qint64 MaxPatientFileBytes = 1 << 20;
    if (f.size() > MaxPatientFileBytes)
        return {std::nullopt, tr("%1 is too large to be a patient file.").arg(path)};
    return patientFromJson(f.readAll());
}

std::optional<QString> writePatientFile(const QString &path, const eenm::Patient &p)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return tr("Cannot write %1: %2.").arg(path, f.errorString());
    f.write(patientToJson(p));
    if (!f.commit())
        return tr("Cannot save %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

} // namespace rehab::io
