// SPDX-License-Identifier: GPL-3.0-or-later
// Numeric CSV tables: reading measured recordings and writing simulated ones.
#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace rehab::io {

struct CsvTable {
    QStringList header;                      ///< empty when the file has no header row
    std::vector<std::vector<double>> columns; ///< columns[c][row]
    std::size_t rowCount() const { return columns.empty() ? 0 : columns.front().size(); }
};

struct CsvReadResult {
    std::optional<CsvTable> table;
    QString error; ///< names the line and column of the first bad cell
};

/// Comma, semicolon or tab separated; an optional header row of names; '#' starts a comment line.
CsvReadResult parseCsv(const QString &text, int minColumns = 1);
CsvReadResult readCsvFile(const QString &path, int minColumns = 1);

/// Writes the columns (equal lengths) under the header, with full double precision, atomically.
std::optional<QString> writeCsvFile(const QString &path, const QStringList &header,
                                    const std::vector<const std::vector<double> *> &columns);
QString formatCsv(const QStringList &header, const std::vector<const std::vector<double> *> &columns);

} // namespace rehab::io
