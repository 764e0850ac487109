// SPDX-License-Identifier: GPL-3.0-or-later
// Numeric CSV tables: reading measured recordings and writing simulated ones.
#include "core/io/csv.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QSaveFile>

#include <cmath>

namespace rehab::io {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::io", text);
}
constexpr qint64 MaxCsvBytes = qint64{512} << 20;
} // namespace

CsvReadResult parseCsv(const QString &text, int minColumns)
{
    CsvTable t;
    const QStringList lines = text.split(QRegularExpression(QStringLiteral("\r\n|\r|\n")));
    QChar sep;
    int width = -1;
    for (int ln = 0; ln < lines.size(); ++ln) {
        const QString line = lines[ln].trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        if (sep.isNull())
            sep = line.contains(QLatin1Char(',')) ? QLatin1Char(',')
                  : line.contains(QLatin1Char(';')) ? QLatin1Char(';')
                  : line.contains(QLatin1Char('\t')) ? QLatin1Char('\t')
                                                     : QLatin1Char(',');
        const QStringList cells = line.split(sep);
        std::vector<double> values;
        bool numeric = true;
        bool anyNumber = false;
        for (const QString &c : cells) {
            bool ok = false;
            const double v = c.trimmed().toDouble(&ok);
            anyNumber = anyNumber || ok;
            if (!ok || !std::isfinite(v))
                numeric = false;
            values.push_back(v);
        }
        if (!numeric) {
            // A first row without a single number is the header; anything else is a bad cell.
            if (width < 0 && t.header.isEmpty() && !anyNumber) {
                for (const QString &c : cells)
                    t.header << c.trimmed();
                continue;
            }
            return {std::nullopt, tr("Line %1 of the CSV has a cell that is not a finite number: \"%2\".")
                                      .arg(ln + 1)
                                      .arg(line.left(80))};
        }
        if (width < 0) {
            width = static_cast<int>(values.size());
            if (width < minColumns)
                return {std::nullopt, tr("The CSV has %1 columns; at least %2 are needed.").arg(width).arg(minColumns)};
            t.columns.assign(static_cast<std::size_t>(width), {});
        } else if (static_cast<int>(values.size()) != width) {
            return {std::nullopt, tr("Line %1 of the CSV has %2 columns where the first data line has %3.")
                                      .arg(ln + 1)
                                      .arg(values.size())
                                      .arg(width)};
        }
        for (int c = 0; c < width; ++c)
            t.columns[static_cast<std::size_t>(c)].push_back(values[static_cast<std::size_t>(c)]);
    }
    if (width < 0)
        return {std::nullopt, tr("The CSV has no data rows.")};
    return {t, {}};
}

CsvReadResult readCsvFile(const QString &path, int minColumns)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {std::nullopt, tr("Cannot open %1: %2.").arg(path, f.errorString())};
    if (f.size() > MaxCsvBytes)
        return {std::nullopt, tr("%1 is larger than 512 MiB; split the recording.").arg(path)};
    return parseCsv(QString::fromUtf8(f.readAll()), minColumns);
}

QString formatCsv(const QStringList &header, const std::vector<const std::vector<double> *> &columns)
{
    QString out = header.join(QLatin1Char(',')) + QLatin1Char('\n');
    const std::size_t rows = columns.empty() ? 0 : columns.front()->size();
    out.reserve(static_cast<qsizetype>(rows * columns.size() * 14));
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (c)
                out += QLatin1Char(',');
            const auto &col = *columns[c];
            out += r < col.size() ? QString::number(col[r], 'g', 17) : QString();
        }
        out += QLatin1Char('\n');
    }
    return out;
}

std::optional<QString> writeCsvFile(const QString &path, const QStringList &header,
                                    const std::vector<const std::vector<double> *> &columns)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return tr("Cannot write %1: %2.").arg(path, f.errorString());
    f.write(formatCsv(header, columns).toUtf8());
    if (!f.commit())
        return tr("Cannot save %1: %2.").arg(path, f.errorString());
    return std::nullopt;
}

} // namespace rehab::io
