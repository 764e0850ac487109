// SPDX-License-Identifier: GPL-3.0-or-later
// Sip-and-puff recordings as CSV: a time column in seconds and a flow column in sensor units or a pressure in hPa.
#include "core/io/flow_recording.h"

#include "core/io/csv.h"

#include <QCoreApplication>
#include <QStringList>

namespace rehab::io {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::io", text);
}

FlowRecordingReadResult fromTable(const CsvReadResult &csv)
{
    if (!csv.table)
        return {std::nullopt, csv.error};
    const CsvTable &table = *csv.table;
    int timeColumn = 0, flowColumn = 1;
    FlowUnit unit = FlowUnit::Flow;
    if (!table.header.isEmpty()) {
        const QStringList timeNames{QStringLiteral("t_s"), QStringLiteral("t"), QStringLiteral("time"), QStringLiteral("time_s")};
        timeColumn = flowColumn = -1;
        for (int c = 0; c < table.header.size(); ++c) {
            const QString name = table.header[c].toLower();
            if (timeColumn < 0 && timeNames.contains(name))
                timeColumn = c;
            else if (flowColumn < 0 && (name == QLatin1String("flow") || name == QLatin1String("pressure_hpa"))) {
                flowColumn = c;
                unit = name == QLatin1String("flow") ? FlowUnit::Flow : FlowUnit::Hpa;
            }
        }
        if (timeColumn < 0 || flowColumn < 0 || std::max(timeColumn, flowColumn) >= int(table.columns.size()))
            return {std::nullopt, tr("The flow recording needs a \"t_s\" column and a \"flow\" or \"pressure_hpa\" "
                                     "column (found: %1).")
                                      .arg(table.header.join(QStringLiteral(", ")))};
    }
    FlowRecording r;
    r.tS = table.columns[std::size_t(timeColumn)];
    r.flow = table.columns[std::size_t(flowColumn)];
    r.unit = unit;
    if (r.tS.size() < 2)
        return {std::nullopt, tr("The flow recording has fewer than two samples.")};
    for (std::size_t i = 1; i < r.tS.size(); ++i)
        if (!(r.tS[i] > r.tS[i - 1]))
            return {std::nullopt, tr("The time column of the flow recording must increase on every row (data row %1 "
                                     "does not).")
                                      .arg(i + 1)};
    return {std::move(r), {}};
}
} // namespace

QString flowUnitKey(FlowUnit u)
{
    return u == FlowUnit::Hpa ? QStringLiteral("hPa") : QStringLiteral("flow");
}

FlowRecordingReadResult parseFlowRecording(const QString &text)
{
    return fromTable(parseCsv(text, 2));
}

FlowRecordingReadResult readFlowRecording(const QString &path)
{
    return fromTable(readCsvFile(path, 2));
}

std::optional<QString> writeFlowRecording(const QString &path, const FlowRecording &recording)
{
    if (recording.tS.size() != recording.flow.size())
        return tr("The time and flow columns have different lengths.");
    const QString column = recording.unit == FlowUnit::Hpa ? QStringLiteral("pressure_hpa") : QStringLiteral("flow");
    return writeCsvFile(path, {QStringLiteral("t_s"), column}, {&recording.tS, &recording.flow});
}

} // namespace rehab::io
