// SPDX-License-Identifier: GPL-3.0-or-later
// Chair configuration files: the DSP's parameter set as versioned JSON, written atomically, newer versions refused.
#include "core/io/chair_file.h"

#include "core/i18n.h"
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

namespace rehab::io {

using namespace rehab::device::dsp;

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::io::ChairFile", "rehab::io"}, s);
}
} // namespace

QByteArray chairToJson(const ChairConfig &c)
{
    QJsonObject params;
    const auto &table = paramTable();
    for (std::size_t i = 0; i < table.size() && i < c.values.size(); ++i)
        params.insert(QLatin1String(table[i].key), c.values[i]);
    QJsonObject o{{QStringLiteral("format"), QLatin1String(ChairFileFormat)},
                  {QStringLiteral("version"), ChairFileVersion},
                  {QStringLiteral("name"), c.name},
                  {QStringLiteral("parameters"), params}};
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

ChairFileResult chairFromJson(const QByteArray &json)
{
    ChairFileResult r;
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        r.error = tr("Not a chair file: the JSON is invalid (%1).").arg(pe.errorString());
        return r;
    }
    const QJsonObject o = doc.object();
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(ChairFileFormat)) {
        r.error = tr("Not a chair file: \"format\" must be \"%1\".").arg(QLatin1String(ChairFileFormat));
        return r;
    }
    const int version = o.value(QStringLiteral("version")).toInt(0);
    if (version < 1) {
        r.error = tr("The chair file has no valid \"version\".");
        return r;
    }
    if (version > ChairFileVersion) {
        r.error = tr("The chair file is version %1; this workbench reads up to version %2. Update the workbench.")
                      .arg(version)
                      .arg(ChairFileVersion);
        return r;
    }
    ChairConfig c;
    c.name = o.value(QStringLiteral("name")).toString();
    const QJsonObject params = o.value(QStringLiteral("parameters")).toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        const ParamSpec *spec = findParam(it.key());
        if (!spec) {
            r.error = tr("The chair file has an unknown parameter \"%1\".").arg(it.key());
            return r;
        }
        if (!it.value().isDouble() || !std::isfinite(it.value().toDouble())) {
            r.error = tr("The chair file's parameter \"%1\" is not a number.").arg(it.key());
            return r;
        }
        const double v = it.value().toDouble();
        if (v < spec->minValue || v > spec->maxValue) {
            r.error = tr("The chair file's %1 = %2 is outside %3 .. %4 %5.")
                          .arg(it.key())
                          .arg(v)
                          .arg(spec->minValue)
                          .arg(spec->maxValue)
                          .arg(QLatin1String(spec->unit));
            return r;
        }
        c.values[std::size_t(spec - paramTable().data())] = representable(spec->type, v);
    }
    for (const ParamSpec &p : paramTable())
        if (!params.contains(QLatin1String(p.key)))
            r.defaulted << QLatin1String(p.key);
    if (auto e = wheelchair::validateSipPuffParams(sipPuffParams(c.values))) {
        r.error = tr("The chair file's sip-and-puff parameters are inconsistent: %1").arg(*e);
        return r;
    }
    r.config = c;
    return r;
}

ChairFileResult readChairFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        ChairFileResult r;
        r.error = tr("Cannot read the chair file %1: %2.").arg(path, f.errorString());
        return r;
    }
    return chairFromJson(f.readAll());
}

std::optional<QString> writeChairFile(const QString &path, const ChairConfig &c)
{
    QSaveFile f(path);
    const QByteArray bytes = chairToJson(c);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return tr("Cannot write the chair file %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

} // namespace rehab::io
