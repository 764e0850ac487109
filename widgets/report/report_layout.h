// SPDX-License-Identifier: GPL-3.0-or-later
// What the PDF reports share: A4 pages drawn offscreen, a top-to-bottom flow of titles, tables and plots, the footer.
#pragma once

#include <QColor>
#include <QDate>
#include <QDateTime>
#include <QFont>
#include <QList>
#include <QPair>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

class QPainter;
class QPdfWriter;

namespace rehab::widgets {

class ResponsePlot;

/// Who prepared the report, where and for which session: the clinician's part of a document for the record.
struct ClinicianFields {
    QString preparedBy;
    QString clinic;
    QDate sessionDate; ///< invalid: the day the report is written
};

/// A date in the report's language, in words ("December 17, 2026", "17 de dezembro de 2026"): never a short
/// numeric date that reads differently in each country.
QString reportDateText(const QDate &date);
/// The date in words and the time (24 h).
QString reportDateTimeText(const QDateTime &when);

/// A top-to-bottom flow of blocks on A4 pages, with a footer (text and page number) on each page.
/// One painter unit is one CSS pixel (96 dpi): the plots draw at their on-screen scale.
class PageFlow {
public:
    PageFlow(QPdfWriter &writer, QPainter &painter, QString footer);

    double width() const { return m_area.width(); }
    QFont body() const { return m_body; }
    QPainter &painter() { return m_p; }

    /// Starts a new page unless h more units fit on this one.
    void ensure(double h);
    void newPage();
    void finish();

    void title(const QString &text, const QString &sub);
    void heading(const QString &text);
    void paragraph(const QString &text, const QColor &color = QColor(0x20, 0x20, 0x20), bool small = false);
    /// Two columns, key and value.
    void table(const QList<QPair<QString, QString>> &rows, const QColor &valueColor = QColor(0x10, 0x10, 0x10));
    /// Several columns under a header row (repeated after a page break); widths are fractions of the page width.
    void grid(const QStringList &header, const QList<QStringList> &rows, const QList<double> &columnFractions);
    void plot(ResponsePlot &plot, const QString &caption, int h);
    /// A block of height h for the caller to draw into (on this page when it fits, else on the next).
    QRectF reserve(double h);
    /// The session's rows: prepared by, clinic, session date (the fallback when the fields have none).
    void clinicianTable(const ClinicianFields &fields, const QDate &fallbackDate);
    /// The closing block: the name, a line to sign on and a line for the date, kept together on one page.
    void signatureBlock(const ClinicianFields &fields);

private:
    void drawFooter();

    QPdfWriter &m_writer;
    QPainter &m_p;
    QString m_footer;
    QRectF m_area;
    QFont m_body;
    double m_y = 0.0;
    int m_page = 1;
};

/// Writes an A4 PDF through QSaveFile (the old file stays when anything fails): sets up the writer and the
/// painter, lets body fill the pages, finishes the last page. Returns the error, if any.
std::optional<QString> writeReportPdf(const QString &pdfPath, const QString &documentTitle, const QString &version,
                                      const QString &footer, const std::function<void(PageFlow &)> &body);

} // namespace rehab::widgets
