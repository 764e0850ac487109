// SPDX-License-Identifier: GPL-3.0-or-later
// Motion recordings and simulated motion responses as CSV: the column names, the time order, the file.
#include "core/io/motion_recording_csv.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>

namespace rehab::io {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

/// "V [m/s]" -> "v", "Time (s)" -> "time".
QString columnKey(const QString &name)
{
    static const QRegularExpression unit(QStringLiteral("\\s*(\\[[^\\]]*\\]|\\([^)]*\\))\\s*$"));
    QString k = name.trimmed().toLower();
    k.remove(unit);
    return k.trimmed();
}

} // namespace

wheelchair::MotionRecordingResult motionRecordingFromTable(const CsvTable &table, const wheelchair::ChairGeometry &g)
{
    wheelchair::MotionRecordingResult r;
    const QString formats = tr("Name the columns in the first line: t [s] and v [m/s], w [rad/s] or the wheel speeds "
                               "wl, wr [rad/s], e.g. \"t,v,w\" or \"t,wl,wr\".");
    if (table.header.isEmpty()) {
        r.error = tr("The recording has no header row. %1").arg(formats);
        return r;
    }
    if (std::size_t(table.header.size()) != table.columns.size()) {
        r.error = tr("The header names %1 columns but the data rows have %2; give every column a name.")
                      .arg(table.header.size())
                      .arg(table.columns.size());
        return r;
    }
    int tCol = -1, vCol = -1, wCol = -1, wlCol = -1, wrCol = -1;
    wheelchair::MotionRecording rec;
    for (int c = 0; c < table.header.size(); ++c) {
        const QString k = columnKey(table.header[c]);
        int *slot = k == QLatin1String("t") || k == QLatin1String("time") ? &tCol
                    : k == QLatin1String("v")                              ? &vCol
                    : k == QLatin1String("w")                              ? &wCol
                    : k == QLatin1String("wl")                             ? &wlCol
                    : k == QLatin1String("wr")                             ? &wrCol
                                                                           : nullptr;
        if (!slot) {
            rec.ignoredColumns << table.header[c];
            continue;
        }
        if (*slot >= 0) {
            r.error = tr("The recording has two columns for \"%1\" (columns %2 and %3); keep one.")
                          .arg(k)
                          .arg(*slot + 1)
                          .arg(c + 1);
            return r;
        }
        *slot = c;
    }
    if (tCol < 0) {
        r.error = tr("The recording has no time column. %1").arg(formats);
        return r;
    }
    if ((wlCol >= 0) != (wrCol >= 0) && (vCol < 0 || wCol < 0)) {
        r.error = tr("The recording gives only one wheel speed (%1); give both wl and wr, or v and w.")
                      .arg(table.header[wlCol >= 0 ? wlCol : wrCol]);
        return r;
    }
    const bool wheels = wlCol >= 0 && wrCol >= 0;
    if (!wheels && (wlCol >= 0 || wrCol >= 0))
        rec.ignoredColumns << table.header[wlCol >= 0 ? wlCol : wrCol];
    if (vCol < 0 && wCol < 0 && !wheels) {
        r.error = tr("The recording has a time column but no speed. %1").arg(formats);
        return r;
    }
    const std::size_t n = table.rowCount();
    if (n < std::size_t(wheelchair::MinMotionRecordingSamples)) {
        r.error = tr("The recording has %1 samples; at least %2 are needed.").arg(n).arg(wheelchair::MinMotionRecordingSamples);
        return r;
    }
    const auto column = [&](int c) { return table.columns[std::size_t(c)]; };
    rec.t = column(tCol);
    for (std::size_t i = 1; i < n; ++i)
        if (!(rec.t[i] > rec.t[i - 1])) {
            r.error = tr("The time does not increase at data row %1 (t = %2 s after %3 s): the rows must be in time "
                         "order, without repeated times.")
                          .arg(i + 1)
                          .arg(QLocale().toString(rec.t[i], 'g', 9), QLocale().toString(rec.t[i - 1], 'g', 9));
            return r;
        }
    if (wheels) {
        rec.leftWheelRadS = column(wlCol);
        rec.rightWheelRadS = column(wrCol);
    }
    if (vCol >= 0 || wheels) {
        rec.vFromWheels = vCol < 0;
        rec.vMS = vCol >= 0 ? column(vCol) : std::vector<double>(n);
    }
    if (wCol >= 0 || wheels) {
        rec.wFromWheels = wCol < 0;
        rec.wRadS = wCol >= 0 ? column(wCol) : std::vector<double>(n);
    }
    return wheelchair::completeMotionRecording(std::move(rec), g);
}

wheelchair::MotionRecordingResult readMotionRecording(const QString &path, const wheelchair::ChairGeometry &g)
{
    const CsvReadResult csv = readCsvFile(path, 2);
    if (!csv.table)
        return {std::nullopt, QStringLiteral("%1: %2").arg(QFileInfo(path).fileName(), csv.error)};
    wheelchair::MotionRecordingResult r = motionRecordingFromTable(*csv.table, g);
    if (!r.recording)
        r.error = QStringLiteral("%1: %2").arg(QFileInfo(path).fileName(), r.error);
    return r;
}

std::optional<QString> writeMotionResponsesCsv(const QString &path, const wheelchair::MotionStepResult &linear,
                                               const wheelchair::MotionStepResult &angular)
{
    if (!linear.error.isEmpty() || !angular.error.isEmpty() || linear.t.empty())
        return tr("There is no simulated response to export; fix the chair's parameters first.");
    if (linear.t != angular.t)
        return tr("The linear and angular responses were simulated over different times; simulate them again.");
    return writeCsvFile(path,
                            {QStringLiteral("t"), QStringLiteral("linear_v_ref"), QStringLiteral("linear_v"),
                             QStringLiteral("linear_w"), QStringLiteral("linear_wl"), QStringLiteral("linear_wr"),
                             QStringLiteral("linear_ul"), QStringLiteral("linear_ur"), QStringLiteral("angular_w_ref"),
                             QStringLiteral("angular_w"), QStringLiteral("angular_v"), QStringLiteral("angular_wl"),
                             QStringLiteral("angular_wr"), QStringLiteral("angular_ul"), QStringLiteral("angular_ur")},
                            {&linear.t, &linear.vReferenceMS, &linear.vMS, &linear.wRadS, &linear.leftWheelRadS,
                             &linear.rightWheelRadS, &linear.leftVoltageV, &linear.rightVoltageV, &angular.wReferenceRadS,
                             &angular.wRadS, &angular.vMS, &angular.leftWheelRadS, &angular.rightWheelRadS,
                             &angular.leftVoltageV, &angular.rightVoltageV});
}

} // namespace rehab::io
