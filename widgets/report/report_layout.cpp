// SPDX-License-Identifier: GPL-3.0-or-later
// What the PDF reports share: A4 pages drawn offscreen, a top-to-bottom flow of titles, tables and plots, the footer.
#include "widgets/report/report_layout.h"

#include "widgets/plot/response_plot.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>

namespace rehab::widgets {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::widgets", text);
}

constexpr int Dpi = 96;
constexpr double FooterHeight = 34; ///< two lines of the footer's font and the rule above them
const QColor HeaderColor(0x1f, 0x3f, 0x6f);
const QColor ShadeColor(0xf0, 0xf3, 0xf8);
} // namespace

QString reportDateText(const QDate &date)
{
    // QLocale's long format without the weekday: "December 17, 2026" / "17 de dezembro de 2026"
    QString format = QLocale().dateFormat(QLocale::LongFormat);
    static const QRegularExpression weekday(QStringLiteral("^\\s*dddd[,\\s]*"));
    format.remove(weekday);
    return QLocale().toString(date, format);
}

QString reportDateTimeText(const QDateTime &when)
{
    return QStringLiteral("%1, %2").arg(reportDateText(when.date()), when.time().toString(QStringLiteral("HH:mm")));
}

PageFlow::PageFlow(QPdfWriter &writer, QPainter &painter, QString footer)
    : m_writer(writer)
    , m_p(painter)
    , m_footer(std::move(footer))
{
    const QRect page = writer.pageLayout().paintRectPixels(Dpi);
    m_area = QRectF(0, 0, page.width(), page.height() - FooterHeight);
    m_y = m_area.top();
    m_body = QFont(QStringLiteral("DejaVu Sans"));
    m_body.setPointSizeF(9.5);
}

void PageFlow::ensure(double h)
{
    if (m_y + h > m_area.bottom())
        newPage();
}

void PageFlow::newPage()
{
    drawFooter();
    m_writer.newPage();
    ++m_page;
    m_y = m_area.top();
}

void PageFlow::finish()
{
    drawFooter();
}

void PageFlow::title(const QString &text, const QString &sub)
{
    QFont f = m_body;
    f.setPointSizeF(18);
    f.setBold(true);
    m_p.setFont(f);
    m_p.setPen(HeaderColor);
    const QRectF r = m_p.boundingRect(QRectF(0, m_y, width(), 200), Qt::TextWordWrap, text);
    m_p.drawText(r, Qt::TextWordWrap, text);
    m_y = r.bottom() + 2;
    paragraph(sub, QColor(0x55, 0x55, 0x55));
    m_p.setPen(QPen(HeaderColor, 1.5));
    m_p.drawLine(QPointF(0, m_y), QPointF(width(), m_y));
    m_y += 8;
}

void PageFlow::heading(const QString &text)
{
    QFont f = m_body;
    f.setPointSizeF(12.5);
    f.setBold(true);
    m_p.setFont(f);
    const double h = QFontMetricsF(f, &m_writer).height();
    ensure(h + 60); // never a heading alone at the bottom
    m_y += 6;
    m_p.setPen(HeaderColor);
    m_p.drawText(QRectF(0, m_y, width(), h), Qt::AlignLeft | Qt::AlignVCenter, text);
    m_y += h + 4;
}

void PageFlow::paragraph(const QString &text, const QColor &color, bool small)
{
    QFont f = m_body;
    if (small)
        f.setPointSizeF(8.5);
    m_p.setFont(f);
    const QRectF r = m_p.boundingRect(QRectF(0, 0, width(), 10000), Qt::TextWordWrap, text);
    ensure(r.height());
    m_p.setPen(color);
    m_p.drawText(QRectF(0, m_y, width(), r.height()), Qt::TextWordWrap, text);
    m_y += r.height() + 4;
}

void PageFlow::table(const QList<QPair<QString, QString>> &rows, const QColor &valueColor)
{
    m_p.setFont(m_body);
    const double keyW = width() * 0.38, pad = 3;
    bool shade = false;
    for (const auto &[key, value] : rows) {
        const QRectF kr = m_p.boundingRect(QRectF(0, 0, keyW - 2 * pad, 10000), Qt::TextWordWrap, key);
        const QRectF vr = m_p.boundingRect(QRectF(0, 0, width() - keyW - 2 * pad, 10000), Qt::TextWordWrap, value);
        const double h = std::max(kr.height(), vr.height()) + 2 * pad;
        ensure(h);
        if (shade)
            m_p.fillRect(QRectF(0, m_y, width(), h), ShadeColor);
        shade = !shade;
        m_p.setPen(QColor(0x40, 0x40, 0x40));
        m_p.drawText(QRectF(pad, m_y + pad, keyW - 2 * pad, h), Qt::TextWordWrap, key);
        m_p.setPen(valueColor);
        m_p.drawText(QRectF(keyW + pad, m_y + pad, width() - keyW - 2 * pad, h), Qt::TextWordWrap, value);
        m_y += h;
    }
    m_y += 6;
}

void PageFlow::grid(const QStringList &header, const QList<QStringList> &rows, const QList<double> &columnFractions)
{
    const double pad = 3;
    QList<double> lefts, widths;
    double x = 0;
    for (double f : columnFractions) {
        lefts.append(x);
        widths.append(f * width());
        x += f * width();
    }
    auto rowHeight = [&](const QStringList &cells) {
        double h = 0;
        for (int c = 0; c < cells.size() && c < widths.size(); ++c)
            h = std::max(h, m_p.boundingRect(QRectF(0, 0, widths[c] - 2 * pad, 10000), Qt::TextWordWrap, cells[c]).height());
        return h + 2 * pad;
    };
    auto drawRow = [&](const QStringList &cells, double h, const QColor &color) {
        m_p.setPen(color);
        for (int c = 0; c < cells.size() && c < widths.size(); ++c)
            m_p.drawText(QRectF(lefts[c] + pad, m_y + pad, widths[c] - 2 * pad, h), Qt::TextWordWrap, cells[c]);
    };
    QFont bold = m_body;
    bold.setBold(true);
    auto drawHeader = [&] {
        m_p.setFont(bold);
        const double h = rowHeight(header);
        m_p.fillRect(QRectF(0, m_y, width(), h), QColor(0xdd, 0xe5, 0xf0));
        drawRow(header, h, HeaderColor);
        m_y += h;
        m_p.setFont(m_body);
    };
    m_p.setFont(bold);
    const double headerH = rowHeight(header);
    m_p.setFont(m_body);
    ensure(headerH + (rows.isEmpty() ? 0.0 : rowHeight(rows.first())));
    drawHeader();
    bool shade = false;
    for (const QStringList &cells : rows) {
        const double h = rowHeight(cells);
        if (m_y + h > m_area.bottom()) {
            newPage();
            drawHeader();
            shade = false;
        }
        if (shade)
            m_p.fillRect(QRectF(0, m_y, width(), h), ShadeColor);
        shade = !shade;
        drawRow(cells, h, QColor(0x10, 0x10, 0x10));
        m_y += h;
    }
    m_y += 6;
}

void PageFlow::plot(ResponsePlot &plot, const QString &caption, int h)
{
    ensure(h + 24);
    plot.renderTo(&m_p, 0, m_y, int(width()), h);
    m_y += h + 2;
    paragraph(caption, QColor(0x55, 0x55, 0x55), true);
}

QRectF PageFlow::reserve(double h)
{
    ensure(h);
    const QRectF r(0, m_y, width(), h);
    m_y += h + 2;
    return r;
}

void PageFlow::clinicianTable(const ClinicianFields &fields, const QDate &fallbackDate)
{
    // explicit contexts: lupdate would file a tr() inside a member function under the class
    const QString none = QCoreApplication::translate("rehab::widgets", "(not given)");
    const QDate date = fields.sessionDate.isValid() ? fields.sessionDate : fallbackDate;
    table({{QCoreApplication::translate("rehab::widgets", "Prepared by"), fields.preparedBy.trimmed().isEmpty() ? none : fields.preparedBy.trimmed()},
           {QCoreApplication::translate("rehab::widgets", "Clinic"), fields.clinic.trimmed().isEmpty() ? none : fields.clinic.trimmed()},
           {QCoreApplication::translate("rehab::widgets", "Session date"), reportDateText(date)}});
}

void PageFlow::signatureBlock(const ClinicianFields &fields)
{
    QFont f = m_body;
    const QFontMetricsF fm(f, &m_writer);
    const double lineGap = 34, h = fm.height() * 3 + lineGap + 16;
    ensure(h + 10);
    m_y += 10;
    m_p.setFont(f);
    m_p.setPen(QColor(0x20, 0x20, 0x20));
    const QString who = fields.preparedBy.trimmed();
    m_p.drawText(QRectF(0, m_y, width(), fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                 who.isEmpty() ? QCoreApplication::translate("rehab::widgets", "Prepared by:") : QCoreApplication::translate("rehab::widgets", "Prepared by: %1").arg(who));
    m_y += fm.height() + lineGap;
    const double signW = width() * 0.58, dateX = width() * 0.66;
    m_p.setPen(QPen(QColor(0x20, 0x20, 0x20), 0.8));
    m_p.drawLine(QPointF(0, m_y), QPointF(signW, m_y));
    m_p.drawLine(QPointF(dateX, m_y), QPointF(width(), m_y));
    m_y += 2;
    QFont small = m_body;
    small.setPointSizeF(8.5);
    m_p.setFont(small);
    m_p.setPen(QColor(0x40, 0x40, 0x40));
    m_p.drawText(QRectF(0, m_y, signW, fm.height()), Qt::AlignLeft | Qt::AlignTop, QCoreApplication::translate("rehab::widgets", "Signature"));
    m_p.drawText(QRectF(dateX, m_y, width() - dateX, fm.height()), Qt::AlignLeft | Qt::AlignTop, QCoreApplication::translate("rehab::widgets", "Date"));
    m_y += fm.height() + 8;
}

void PageFlow::drawFooter()
{
    m_p.save(); // a block continued on the next page keeps its font and pen
    QFont f = m_body;
    f.setPointSizeF(7.5);
    m_p.setFont(f);
    m_p.setPen(QColor(0x70, 0x70, 0x70));
    const QRectF r(0, m_area.bottom() + 6, width(), FooterHeight - 6);
    m_p.drawLine(QPointF(0, r.top() - 2), QPointF(width(), r.top() - 2));
    // an explicit context: lupdate would file a tr() inside a member function under the class
    const QString page = QCoreApplication::translate("rehab::widgets", "Page %1").arg(m_page);
    const QFontMetricsF fm(f, &m_writer);
    // the whole footer, on two lines when one is not enough (a footer is never cut off)
    const QRectF text(r.left(), r.top(), r.width() - fm.horizontalAdvance(page) - 16, r.height());
    m_p.drawText(text, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, m_footer);
    m_p.drawText(r, Qt::AlignRight | Qt::AlignTop, page);
    m_p.restore();
}

std::optional<QString> writeReportPdf(const QString &pdfPath, const QString &documentTitle, const QString &version,
                                      const QString &footer, const std::function<void(PageFlow &)> &body)
{
    QSaveFile file(pdfPath);
    if (!file.open(QIODevice::WriteOnly))
        return tr("Cannot write the report to %1: %2. Choose another folder.").arg(pdfPath, file.errorString());
    {
        QPdfWriter writer(&file);
        writer.setResolution(Dpi);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(16, 14, 16, 12),
                                         QPageLayout::Millimeter));
        writer.setTitle(documentTitle);
        writer.setCreator(QStringLiteral("Rehab Control Workbench %1").arg(version));
        QPainter painter;
        if (!painter.begin(&writer))
            return tr("Cannot start the PDF for %1.").arg(pdfPath);
        painter.setRenderHint(QPainter::Antialiasing);
        PageFlow flow(writer, painter, footer);
        body(flow);
        flow.finish();
        if (!painter.end())
            return tr("Could not finish the PDF for %1.").arg(pdfPath);
    }
    if (!file.commit())
        return tr("Cannot write the report to %1: %2. Choose another folder.").arg(pdfPath, file.errorString());
    return std::nullopt;
}

} // namespace rehab::widgets
