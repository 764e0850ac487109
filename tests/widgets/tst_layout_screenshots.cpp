// SPDX-License-Identifier: GPL-3.0-or-later
// Every view of both tabs at 1280x800 and 1920x1080, en and pt_BR: no clipped text, no squeezed widget, no hidden data.
#include "widgets/eenm/robustness_view.h"
#include "widgets/eenm/timing_view.h"
#include "core/io/flow_recording.h"
#include "widgets/device/pressure_calibration.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/motion_view.h"
#include "widgets/wheelchair/sip_puff_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include "widget_test_util.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QHash>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QTextLayout>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTextDocument>
#include <QToolButton>
#include <QtTest>

#include <qcustomplot.h>

#include <functional>
#include <memory>

using namespace rehab;
using namespace rehab::widgets;

namespace {

const QString MeasuredExample = QStringLiteral(REHAB_TEST_DATA_DIR "/../../resources/examples/chair_forward_measured.csv");

/// One view of the workbench: the main tab, the view tab inside it (by object name of the inner QTabWidget and the
/// page's index), and what to do to reach the state shown (a live pulse, an open log).
struct ViewSpec {
    const char *key;
    int mainTab;
    const char *innerTabs;
    int innerIndex;
    const char *state = nullptr;
};

const ViewSpec Views[] = {
    {"eenm.step", 0, "eenmViews", 0},
    {"eenm.robustness", 0, "eenmViews", 1},
    {"eenm.fatigue", 0, "eenmViews", 2},
    {"eenm.frequency", 0, "eenmViews", 3},
    {"eenm.timing", 0, "eenmViews", 4},
    {"eenm.stimulator", 0, "eenmViews", 5},
    {"eenm.stimulation", 0, "eenmViews", 5, "pulses"}, // the Stimulator view's Stimulation tab
    {"chair.speedLoops", 1, "wheelchairViews", 0},
    {"chair.speedLoopsFrequency", 1, "wheelchairViews", 0, "frequency"}, // scrolled to the left motor's Bode
    {"chair.motion", 1, "wheelchairViews", 1},
    {"chair.motionMeasured", 1, "wheelchairViews", 1, "measured"},
    {"chair.sipPuff", 1, "wheelchairViews", 2},
    {"chair.sipPuffLive", 1, "wheelchairViews", 2, "live"},
    {"chair.device", 1, "wheelchairViews", 3},
    {"chair.deviceFrames", 1, "wheelchairViews", 3, "frames"},
    {"chair.deviceCalibration", 1, "wheelchairViews", 3, "calibration"}, // the Device view's calibration tab, decoded
};

/// Plots that must keep room for their data: the height of the axis rectangle, in px, whatever their legends take.
struct PlotRoom {
    const char *view;
    const char *plot; ///< the object name of the ResponsePlot
    int minAxisHeightPx;
};

const PlotRoom PlotRooms[] = {
    {"chair.deviceCalibration", "pressureCalibration", 100},
    {"eenm.step", "forcePlot", 160},
    {"eenm.step", "controlPlot", 160}, // the issue: its legend above took three rows, and it kept about 90 px
    {"eenm.timing", "timingSettlingPlot", 100},
    {"eenm.timing", "timingMarginPlot", 100},
    {"eenm.stimulation", "stimForcePlot", 100},
    {"eenm.stimulation", "stimPulsePlot", 60},
};

/// Views that cannot pass yet: their findings are printed as warnings instead of failing. Each entry names the
/// widget and what it needs; remove it once its view is fixed, and the test guards it too.
const char *const KnownFailures[] = {
    "", // none: every view of both tabs passes at 1280x800 and 1920x1080 in en and pt_BR
};

// Only at 1280x800.
const char *const KnownFailuresAt1280x800[] = {
    "", // none
};

bool isKnownFailure(const QString &key, QSize size)
{
    for (const char *k : KnownFailures)
        if (key == QLatin1String(k))
            return true;
    if (size == QSize(1280, 800))
        for (const char *k : KnownFailuresAt1280x800)
            if (key == QLatin1String(k))
                return true;
    return false;
}

QString describe(const QWidget *w)
{
    QString name = w->objectName();
    for (const QWidget *p = w->parentWidget(); name.isEmpty() && p; p = p->parentWidget())
        if (!p->objectName().isEmpty())
            name = QStringLiteral("(in %1)").arg(p->objectName());
    return QStringLiteral("%1 %2").arg(QString::fromLatin1(w->metaObject()->className()), name);
}

/// The text as drawn: "&&" is one "&", a single "&" marks the mnemonic and is not drawn.
QString withoutMnemonic(const QString &text)
{
    QString out;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == QLatin1Char('&') && i + 1 < text.size()) {
            ++i;
        }
        out += text[i];
    }
    return out;
}

/// True when `text` has a mnemonic "&x" (not "&&").
bool hasMnemonic(const QString &text)
{
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        if (text[i] == QLatin1Char('&')) {
            if (text[i + 1] != QLatin1Char('&'))
                return true;
            ++i;
        }
    }
    return false;
}

constexpr int Slack = 1; ///< pixels of rounding allowed

class LayoutChecker {
public:
    QStringList findings;

    void checkWindow(QWidget *window)
    {
        const QList<QWidget *> all = window->findChildren<QWidget *>();
        for (QWidget *w : all) {
            if (!w->isVisible() || w->isWindow())
                continue;
            if (auto *l = qobject_cast<QLabel *>(w))
                checkLabel(l);
            else if (auto *b = qobject_cast<QAbstractButton *>(w))
                checkButton(b);
            else if (auto *g = qobject_cast<QGroupBox *>(w))
                checkGroupBox(g);
            else if (auto *h = qobject_cast<QHeaderView *>(w))
                checkHeader(h);
            else if (auto *t = qobject_cast<QTabBar *>(w))
                checkTabBar(t);
            else if (auto *e = qobject_cast<QLineEdit *>(w))
                checkLineEdit(e);
            else if (auto *c = qobject_cast<QComboBox *>(w))
                checkCombo(c);
            if (auto *v = qobject_cast<QTableView *>(w))
                checkCells(v);
            if (auto *p = qobject_cast<QCustomPlot *>(w))
                checkPlot(p);
            checkMinimumSize(w);
        }
    }

private:
    void add(const QWidget *w, const QString &what) { findings << QStringLiteral("%1: %2").arg(describe(w), what); }

    void checkLabel(QLabel *l)
    {
        const QString raw = l->text();
        if (raw.isEmpty())
            return;
        QRect cr = l->contentsRect();
        const int m = l->margin();
        cr.adjust(m, m, -m, -m);
        const QFontMetrics fm = l->fontMetrics();
        int indent = l->indent();
        if (indent < 0 && l->frameWidth() > 0)
            indent = fm.horizontalAdvance(QLatin1Char('x')) / 2;
        if (indent > 0)
            cr.setWidth(cr.width() - indent);
        const bool rich = l->textFormat() == Qt::RichText
                          || (l->textFormat() == Qt::AutoText && Qt::mightBeRichText(raw));
        if (rich) {
            QTextDocument doc;
            doc.setDefaultFont(l->font());
            doc.setDocumentMargin(0);
            doc.setHtml(raw);
            const QString plain = doc.toPlainText().simplified();
            if (l->wordWrap()) {
                doc.setTextWidth(cr.width());
                if (doc.idealWidth() > cr.width() + Slack)
                    add(l, QStringLiteral("\"%1\" has a word %2 px wide in %3 px").arg(plain).arg(doc.idealWidth()).arg(cr.width()));
                if (doc.size().height() > cr.height() + 2 * Slack)
                    add(l, QStringLiteral("\"%1\" needs %2 px of height, has %3").arg(plain).arg(doc.size().height()).arg(cr.height()));
            } else {
                if (doc.idealWidth() > cr.width() + Slack)
                    add(l, QStringLiteral("\"%1\" needs %2 px, has %3").arg(plain).arg(doc.idealWidth()).arg(cr.width()));
            }
            return;
        }
        if (hasMnemonic(raw) && !l->buddy()) {
            add(l, QStringLiteral("\"%1\" shows a literal & (a mnemonic without a buddy)").arg(raw));
            return;
        }
        const QString text = l->buddy() ? withoutMnemonic(raw) : raw;
        if (l->wordWrap()) {
            const QRect br = fm.boundingRect(QRect(0, 0, cr.width(), 100000), Qt::TextWordWrap, text);
            if (br.width() > cr.width() + Slack)
                add(l, QStringLiteral("\"%1\" has a word %2 px wide in %3 px").arg(text).arg(br.width()).arg(cr.width()));
            if (br.height() > cr.height() + Slack)
                add(l, QStringLiteral("\"%1\" needs %2 px of height, has %3").arg(text).arg(br.height()).arg(cr.height()));
            const qsizetype words = text.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts).size();
            const int lines = br.height() / qMax(1, fm.lineSpacing());
            if (words >= 4 && lines * 10 >= words * 7)
                add(l, QStringLiteral("\"%1\" is squeezed to about one word per line (%2 px wide)").arg(text).arg(cr.width()));
            return;
        }
        const QStringList lines = text.split(QLatin1Char('\n'));
        for (const QString &line : lines) {
            const int need = fm.horizontalAdvance(line);
            if (need > cr.width() + Slack) {
                add(l, QStringLiteral("\"%1\" needs %2 px, has %3").arg(line).arg(need).arg(cr.width()));
                return;
            }
        }
        if (int(lines.size()) * fm.height() > cr.height() + 2 * Slack)
            add(l, QStringLiteral("\"%1\" needs %2 px of height, has %3").arg(text).arg(lines.size() * fm.height()).arg(cr.height()));
    }

    void checkButton(QAbstractButton *b)
    {
        const QString text = withoutMnemonic(b->text());
        if (text.isEmpty())
            return;
        const QFontMetrics fm = b->fontMetrics();
        int need = fm.horizontalAdvance(text);
        const QStyle *s = b->style();
        if (qobject_cast<QCheckBox *>(b))
            need += s->pixelMetric(QStyle::PM_IndicatorWidth, nullptr, b) + s->pixelMetric(QStyle::PM_CheckBoxLabelSpacing, nullptr, b);
        else if (qobject_cast<QRadioButton *>(b))
            need += s->pixelMetric(QStyle::PM_ExclusiveIndicatorWidth, nullptr, b)
                    + s->pixelMetric(QStyle::PM_RadioButtonLabelSpacing, nullptr, b);
        else if (auto *tb = qobject_cast<QToolButton *>(b); tb && tb->toolButtonStyle() == Qt::ToolButtonIconOnly)
            return;
        else
            need += 2 * s->pixelMetric(QStyle::PM_ButtonMargin, nullptr, b) / 2;
        if (!b->icon().isNull() || (qobject_cast<QToolButton *>(b) && qobject_cast<QToolButton *>(b)->arrowType() != Qt::NoArrow))
            need += b->iconSize().width();
        if (need > b->width() + Slack)
            add(b, QStringLiteral("\"%1\" needs %2 px, has %3").arg(text).arg(need).arg(b->width()));
        if (fm.height() > b->height() + Slack)
            add(b, QStringLiteral("\"%1\" needs %2 px of height, has %3").arg(text).arg(fm.height()).arg(b->height()));
    }

    /// A read-only field or a spin box shows its whole text; an editable text field (a name) may scroll, but it
    /// shows its start.
    void checkLineEdit(QLineEdit *e)
    {
        const QString text = e->displayText();
        if (text.isEmpty())
            return;
        const QMargins tm = e->textMargins();
        const int frame = e->hasFrame() ? e->style()->pixelMetric(QStyle::PM_DefaultFrameWidth, nullptr, e) : 0;
        const int room = e->contentsRect().width() - tm.left() - tm.right() - 2 * frame - 2 * 2; // QLineEdit's 2 px side margin
        const int need = e->fontMetrics().horizontalAdvance(text);
        const bool mayScroll = !e->isReadOnly() && !qobject_cast<QAbstractSpinBox *>(e->parentWidget());
        if (need > room + Slack && !mayScroll) {
            add(e, QStringLiteral("\"%1\" needs %2 px, has %3").arg(text).arg(need).arg(room));
            return;
        }
        // It fits, yet a field scrolled to its cursor (set while it was narrow) hides its start: "verage patient".
        const int expectedX = e->fontMetrics().horizontalAdvance(text.left(e->cursorPosition()));
        const int startX = e->inputMethodQuery(Qt::ImCursorRectangle).toRect().center().x() - expectedX;
        if (e->alignment() & Qt::AlignLeft && startX < e->contentsRect().left() - Slack)
            add(e, QStringLiteral("\"%1\" is scrolled %2 px to the left: its start is hidden").arg(text).arg(e->contentsRect().left() - startX));
    }

    void checkCombo(QComboBox *c)
    {
        const QString text = c->currentText();
        if (text.isEmpty() || c->isEditable())
            return;
        QStyleOptionComboBox opt;
        opt.initFrom(c);
        opt.editable = false;
        opt.frame = c->hasFrame();
        opt.currentText = text;
        opt.subControls = QStyle::SC_All;
        const QRect field = c->style()->subControlRect(QStyle::CC_ComboBox, &opt, QStyle::SC_ComboBoxEditField, c);
        int need = c->fontMetrics().horizontalAdvance(text);
        if (!c->itemIcon(c->currentIndex()).isNull())
            need += c->iconSize().width() + 4;
        if (need > field.width() + Slack)
            add(c, QStringLiteral("\"%1\" needs %2 px, has %3").arg(text).arg(need).arg(field.width()));
    }

    void checkGroupBox(QGroupBox *g)
    {
        const QString title = withoutMnemonic(g->title());
        if (title.isEmpty())
            return;
        int need = g->fontMetrics().horizontalAdvance(title) + 8;
        if (g->isCheckable())
            need += g->style()->pixelMetric(QStyle::PM_IndicatorWidth, nullptr, g) + 6;
        if (need > g->width() + Slack)
            add(g, QStringLiteral("title \"%1\" needs %2 px, has %3").arg(title).arg(need).arg(g->width()));
    }

    void checkHeader(QHeaderView *h)
    {
        auto *model = h->model();
        if (!model)
            return;
        const int margin = h->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h);
        auto *view = qobject_cast<QAbstractScrollArea *>(h->parentWidget());
        const bool scrolls = view
                             && (h->orientation() == Qt::Horizontal ? view->horizontalScrollBar()
                                                                    : view->verticalScrollBar())
                                    ->isVisible();
        const int extent = h->orientation() == Qt::Horizontal ? h->width() : h->height();
        for (int i = 0; i < h->count(); ++i) {
            if (h->isSectionHidden(i))
                continue;
            const QString text = model->headerData(i, h->orientation(), Qt::DisplayRole).toString();
            if (text.isEmpty())
                continue;
            const QVariant fontVariant = model->headerData(i, h->orientation(), Qt::FontRole);
            const QFontMetrics fm(fontVariant.isValid() ? fontVariant.value<QFont>() : h->font());
            const int size = h->sectionSize(i);
            const int pos = h->sectionViewportPosition(i);
            if (!scrolls && pos + size > extent + Slack) {
                add(h, QStringLiteral("section \"%1\" ends at %2 px, beyond the %3 px shown").arg(text).arg(pos + size).arg(extent));
                continue;
            }
            const QStringList lines = text.split(QLatin1Char('\n'));
            if (h->orientation() == Qt::Horizontal) {
                for (const QString &line : lines) {
                    const int need = fm.horizontalAdvance(line) + 2 * margin;
                    if (need > size + Slack) {
                        add(h, QStringLiteral("section \"%1\" needs %2 px, has %3").arg(line).arg(need).arg(size));
                        break;
                    }
                }
                const int needH = int(lines.size()) * fm.height() + margin;
                if (needH > h->height() + Slack)
                    add(h, QStringLiteral("section \"%1\" needs %2 px of height, has %3").arg(text).arg(needH).arg(h->height()));
            } else {
                int need = 0;
                for (const QString &line : lines)
                    need = qMax(need, fm.horizontalAdvance(line) + 2 * margin);
                if (need > h->width() + Slack)
                    add(h, QStringLiteral("row \"%1\" needs %2 px, has %3").arg(text).arg(need).arg(h->width()));
                const int needH = int(lines.size()) * fm.height();
                if (needH > size + Slack)
                    add(h, QStringLiteral("row \"%1\" needs %2 px of height, has %3").arg(text).arg(needH).arg(size));
            }
        }
    }

    /// The room the view's delegate gives the text of `index`, and the font it draws it with: the cell less the
    /// style's text margins on both sides (QCommonStyle's viewItemDrawText), in the item's font over the view's.
    /// Nothing is left to spare: a text wider than that is elided.
    static std::pair<QRect, QFont> textRoom(QTableView *v, const QModelIndex &index)
    {
        const QRect cell = v->visualRect(index);
        const int margin = v->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, v) + 1;
        QFont font = v->font();
        if (const QVariant f = index.data(Qt::FontRole); f.isValid())
            font = f.value<QFont>().resolve(font);
        return {cell.adjusted(margin, 0, -margin, 0), font};
    }

    /// The width of one line as the item view lays it out and compares it with the room (QTextLayout, unrounded).
    static qreal lineWidth(const QString &line, const QFont &font)
    {
        QTextLayout layout(line, font);
        layout.beginLayout();
        QTextLine l = layout.createLine();
        l.setLineWidth(1e6);
        layout.endLayout();
        return l.naturalTextWidth();
    }

    void checkCells(QTableView *v)
    {
        auto *model = v->model();
        if (!model)
            return;
        const QRect shown = v->viewport()->rect();
        const bool scrolls = v->horizontalScrollBar()->isVisible();
        for (int r = 0; r < qMin(model->rowCount(), 60); ++r) {
            for (int c = 0; c < model->columnCount(); ++c) {
                const QModelIndex index = model->index(r, c);
                const QString text = index.data(Qt::DisplayRole).toString();
                const QRect rect = v->visualRect(index);
                if (text.isEmpty() || v->isRowHidden(r) || v->isColumnHidden(c) || !rect.intersects(shown))
                    continue;
                if (!scrolls && rect.right() > shown.right() + Slack) {
                    add(v, QStringLiteral("cell \"%1\" ends beyond the %2 px shown").arg(text).arg(shown.width()));
                    continue;
                }
                // measured as the delegate draws it: its font, its text rectangle; no slack, an elided text is cut
                const auto [room, font] = textRoom(v, index);
                const QFontMetrics fm(font);
                qreal need = 0;
                const QStringList lines = text.split(QLatin1Char('\n'));
                for (const QString &line : lines)
                    need = qMax(need, lineWidth(line, font));
                if (need > room.width() && !v->wordWrap()) {
                    add(v, QStringLiteral("cell \"%1\" needs %2 px, has %3").arg(text).arg(need).arg(room.width()));
                } else if (need > room.width()) {
                    const QRect br = fm.boundingRect(QRect(0, 0, room.width(), 100000), Qt::TextWordWrap, text);
                    if (br.width() > room.width() || br.height() > room.height())
                        add(v, QStringLiteral("cell \"%1\" needs %2x%3 px, has %4x%5")
                                   .arg(text).arg(br.width()).arg(br.height()).arg(room.width()).arg(room.height()));
                }
                if (int(lines.size()) * fm.height() > room.height() + Slack)
                    add(v, QStringLiteral("cell \"%1\" needs %2 px of height, has %3").arg(text).arg(lines.size() * fm.height()).arg(room.height()));
            }
        }
    }

    void checkTabBar(QTabBar *t)
    {
        const int space = t->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, t);
        for (int i = 0; i < t->count(); ++i) {
            if (!t->isTabVisible(i))
                continue;
            const QString text = withoutMnemonic(t->tabText(i));
            const QRect rect = t->tabRect(i);
            const int need = t->fontMetrics().horizontalAdvance(text) + space;
            if (need > rect.width() + Slack)
                add(t, QStringLiteral("tab \"%1\" needs %2 px, has %3").arg(text).arg(need).arg(rect.width()));
            else if (rect.right() > t->width() + Slack || rect.left() < -Slack)
                add(t, QStringLiteral("tab \"%1\" is scrolled out of the %2 px bar").arg(text).arg(t->width()));
        }
    }

    void checkMinimumSize(QWidget *w)
    {
        // Scroll bars, viewports and the editors of item views size themselves.
        if (qobject_cast<QScrollBar *>(w) || w->objectName().startsWith(QLatin1String("qt_")))
            return;
        const QSize hint = w->minimumSizeHint();
        if (hint.width() > 0 && w->width() + Slack < hint.width())
            add(w, QStringLiteral("%1 px wide, narrower than its minimum size hint %2 px").arg(w->width()).arg(hint.width()));
    }

    /// A legend inside the axis rect must not cover any drawn line or point of the data.
    void checkPlot(QCustomPlot *plot)
    {
        int points = 0;
        for (int i = 0; i < plot->plottableCount(); ++i) {
            QCPAbstractPlottable *p = plot->plottable(i);
            if (auto *g = qobject_cast<QCPGraph *>(p))
                points += g->dataCount();
            else if (auto *c = qobject_cast<QCPCurve *>(p))
                points += c->dataCount();
            else if (auto *m = qobject_cast<QCPColorMap *>(p))
                points += m->data()->keySize() * m->data()->valueSize();
            else if (auto *b = qobject_cast<QCPBars *>(p))
                points += b->dataCount();
        }
        const QString plotName = describe(plot);
        if (points == 0 && plot->xAxis && plot->xAxis->visible()) {
            findings << QStringLiteral("%1: an empty plot shows bare axes and %2 legend entries").arg(plotName).arg(plot->legend->itemCount());
            return;
        }
        QCPLegend *legend = plot->legend;
        if (!legend || !legend->visible() || legend->itemCount() == 0 || !plot->axisRect())
            return;
        // Every entry whole and inside the plot: a legend row wider than the plot cuts its last entries off.
        for (int i = 0; i < legend->itemCount(); ++i) {
            QCPAbstractLegendItem *item = legend->item(i);
            if (!item)
                continue; // an empty cell of a wrapped legend
            const QRect r = item->outerRect();
            const int need = item->minimumOuterSizeHint().width();
            auto *pi = qobject_cast<QCPPlottableLegendItem *>(item);
            const QString name = pi ? pi->plottable()->name() : QStringLiteral("#%1").arg(i);
            if (r.width() + Slack < need || r.right() > plot->width() + Slack || r.left() < -Slack
                || r.bottom() > plot->height() + Slack || r.top() < -Slack) {
                findings << QStringLiteral("%1: the legend entry \"%2\" is cut off (%3 px of %4 shown, at x %5..%6 in a "
                                           "plot %7 px wide)")
                                .arg(plotName, name)
                                .arg(qMax(0, qMin(r.right(), plot->width()) - qMax(r.left(), 0)))
                                .arg(need).arg(r.left()).arg(r.right()).arg(plot->width());
                return;
            }
        }
        if (legend->layout() != plot->axisRect()->insetLayout())
            return; // outside the axis rect: it covers nothing
        const QRectF box = QRectF(legend->outerRect()).adjusted(1, 1, -1, -1);
        const QRectF area = plot->axisRect()->rect();
        for (int i = 0; i < plot->graphCount(); ++i) {
            QCPGraph *g = plot->graph(i);
            if (!g->visible() || g->brush().style() != Qt::NoBrush)
                continue; // shaded bands are background, not data
            bool isFillEdge = false;
            for (int j = 0; j < plot->graphCount(); ++j)
                isFillEdge = isFillEdge || plot->graph(j)->channelFillGraph() == g;
            if (isFillEdge)
                continue;
            QPointF prev;
            bool havePrev = false;
            const bool lines = g->lineStyle() != QCPGraph::lsNone;
            for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
                const QPointF pt(g->keyAxis()->coordToPixel(it->key), g->valueAxis()->coordToPixel(it->value));
                if (!std::isfinite(it->value)) {
                    havePrev = false;
                    continue;
                }
                const bool hit = lines && havePrev ? segmentCrosses(prev, pt, box, area) : (area.contains(pt) && box.contains(pt));
                if (hit) {
                    findings << QStringLiteral("%1: the legend (%2,%3 %4x%5) covers the data of \"%6\" near (%7, %8)")
                                    .arg(plotName)
                                    .arg(box.x()).arg(box.y()).arg(box.width()).arg(box.height())
                                    .arg(g->name()).arg(it->key).arg(it->value);
                    return;
                }
                prev = pt;
                havePrev = true;
            }
        }
    }

    /// Liang-Barsky: does the segment a-b, clipped to `area`, pass through `box`?
    static bool segmentCrosses(QPointF a, QPointF b, const QRectF &box, const QRectF &area)
    {
        const QRectF r = box.intersected(area);
        if (r.isEmpty())
            return false;
        double t0 = 0.0, t1 = 1.0;
        const double dx = b.x() - a.x(), dy = b.y() - a.y();
        const double p[4] = {-dx, dx, -dy, dy};
        const double q[4] = {a.x() - r.left(), r.right() - a.x(), a.y() - r.top(), r.bottom() - a.y()};
        for (int k = 0; k < 4; ++k) {
            if (p[k] == 0.0) {
                if (q[k] < 0.0)
                    return false;
            } else {
                const double t = q[k] / p[k];
                if (p[k] < 0.0)
                    t0 = std::max(t0, t);
                else
                    t1 = std::min(t1, t);
            }
        }
        return t0 <= t1;
    }
};

/// For REHAB_LAYOUT_DEBUG: the widgets whose minimum width (or height) is near the window's, the chain that makes it.
void dumpMinimumSizes(const QWidget *w, int depth = 0)
{
    if (depth > 14 || !w->isVisibleTo(w->window()))
        return;
    const QSize m = w->minimumSizeHint(), mn = w->minimumSize();
    if (m.width() >= 150 || mn.width() >= 150 || m.height() >= 300)
        qInfo("%*s%s min hint %dx%d min %dx%d", depth * 2, "", qPrintable(describe(w)), m.width(), m.height(), mn.width(), mn.height());
    for (const QObject *o : w->children())
        if (auto *c = qobject_cast<const QWidget *>(o); c && !c->isWindow())
            dumpMinimumSizes(c, depth + 1);
}

void settle()
{
    for (int i = 0; i < 4; ++i) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QCoreApplication::processEvents();
    }
}

} // namespace

class TestLayoutScreenshots : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<MainWindow> m_window;
    QString m_language;
    double m_liveNowS = 0.0;

    MainWindow *windowIn(const QString &language)
    {
        if (!m_window || m_language != language) {
            m_window.reset();
            if (!installTranslations(language))
                return nullptr;
            QLocale::setDefault(language == QLatin1String("pt_BR") ? QLocale(QLocale::Portuguese, QLocale::Brazil)
                                                                   : QLocale(QLocale::English, QLocale::UnitedStates));
            m_window = std::make_unique<MainWindow>();
            m_language = language;
            m_window->show();
            if (!QTest::qWaitForWindowExposed(m_window.get()))
                return nullptr;
        }
        return m_window.get();
    }

    /// The calibration tab as after a session: the example hPa recording as the trace (raw units of full scale 1),
    /// recorded and decoded, a hard level set.
    static void showCalibration(widgets::PressureCalibration *c)
    {
        QVERIFY(c);
        const io::FlowRecordingReadResult r =
            io::readFlowRecording(QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/sip_puff_pressure_hpa.csv"));
        QVERIFY2(r.recording, qPrintable(r.error));
        c->setRawFullScale(1.0);
        c->setPressure({20.0, 4.0, 1.0, 14.0});
        std::vector<double> raw;
        for (double p : r.recording->flow)
            raw.push_back(p / 20.0);
        auto *record = c->findChild<QPushButton *>(QStringLiteral("recordPressureButton"));
        if (!c->isRecording())
            record->click();
        for (std::size_t i = 0; i < raw.size(); ++i)
            c->addSample(r.recording->tS[i], raw[i]);
        record->click();
        c->findChild<QPushButton *>(QStringLiteral("decodePressureButton"))->click();
        c->showTrace(r.recording->tS, raw, 20.0);
    }

    /// Drives the sip-and-puff view live with a controlled clock: a long puff that ends at the newest sample.
    void driveLive(SipPuffView *view)
    {
        m_liveNowS = 1000.0;
        view->setLiveClock([this] { return m_liveNowS; });
        view->findChild<QPushButton *>(QStringLiteral("liveButton"))->click();
        auto *pad = view->findChild<QLabel *>(QStringLiteral("livePad"));
        m_liveNowS += 1.0;
        QTest::keyPress(pad, Qt::Key_Up);
        m_liveNowS += 2.0;
        QTRY_VERIFY(view->recording().tS.size() >= 280);
    }

    void stopLive(SipPuffView *view)
    {
        auto *pad = view->findChild<QLabel *>(QStringLiteral("livePad"));
        QTest::keyRelease(pad, Qt::Key_Up);
        view->setLive(false);
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void cleanupTestCase()
    {
        m_window.reset();
        installTranslations(QStringLiteral("en"));
        QLocale::setDefault(QLocale::c());
    }

    /// The window fits a 1280x800 screen with room for a taskbar: Qt would otherwise make it larger than the screen.
    void windowFitsSmallScreen_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }

    void windowFitsSmallScreen()
    {
        QFETCH(QString, language);
        MainWindow *w = windowIn(language);
        QVERIFY(w);
        w->resize(1280, 760);
        // every view of both tabs shown once, as a user would, so that each has laid out its content
        for (const ViewSpec &spec : Views) {
            w->tabs()->setCurrentIndex(spec.mainTab);
            w->findChild<QTabWidget *>(QLatin1String(spec.innerTabs))->setCurrentIndex(spec.innerIndex);
            settle();
        }
        if (qEnvironmentVariableIsSet("REHAB_LAYOUT_DEBUG"))
            for (const ViewSpec &spec : Views) {
                w->tabs()->setCurrentIndex(spec.mainTab);
                w->findChild<QTabWidget *>(QLatin1String(spec.innerTabs))->setCurrentIndex(spec.innerIndex);
                settle();
                qInfo("== %s", spec.key);
                dumpMinimumSizes(w);
            }
        const QSize hint = w->minimumSizeHint();
        QVERIFY2(hint.width() <= 1280, qPrintable(QStringLiteral("the window needs %1 px of width").arg(hint.width())));
        QVERIFY2(hint.height() <= 760, qPrintable(QStringLiteral("the window needs %1 px of height").arg(hint.height())));
        QCOMPARE(w->size(), QSize(1280, 760));
    }

    void everyViewFits_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<int>("view");
        for (const char *language : {"en", "pt_BR"})
            for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)})
                for (int v = 0; v < int(std::size(Views)); ++v)
                    QTest::addRow("%dx%d/%s/%s", size.width(), size.height(), language, Views[v].key)
                        << QString::fromLatin1(language) << size << v;
    }

    void everyViewFits()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QFETCH(int, view);
        const ViewSpec &spec = Views[view];
        MainWindow *w = windowIn(language);
        QVERIFY(w);
        w->resize(size);
        w->tabs()->setCurrentIndex(spec.mainTab);
        auto *inner = w->findChild<QTabWidget *>(QLatin1String(spec.innerTabs));
        QVERIFY(inner);
        inner->setCurrentIndex(spec.innerIndex);
        const QByteArray state(spec.state ? spec.state : "");
        auto *sipPuff = w->findChild<SipPuffView *>(QStringLiteral("sipPuffView"));
        QToolButton *frames = w->findChild<QToolButton *>(QStringLiteral("consoleToggle"));
        if (state == "live")
            driveLive(sipPuff);
        if (auto *stimulator = w->findChild<QTabWidget *>(QStringLiteral("stimulatorViews")))
            stimulator->setCurrentIndex(state == "pulses" ? 1 : 0);
        if (state == "frames") {
            QVERIFY(frames);
            frames->setChecked(true);
        }
        if (auto *telemetryTabs = w->findChild<QTabWidget *>(QStringLiteral("telemetryTabs")))
            telemetryTabs->setCurrentIndex(state == "calibration" ? 1 : 0);
        if (state == "calibration")
            showCalibration(w->findChild<widgets::PressureCalibration *>(QStringLiteral("pressureCalibration")));
        if (state == "frequency" || spec.innerTabs == QByteArray("wheelchairViews")) {
            auto *loops = w->findChild<QWidget *>(QStringLiteral("speedLoopView"));
            auto *scroll = loops ? loops->findChild<QScrollArea *>() : nullptr;
            auto *freq = loops ? loops->findChild<QWidget *>(QStringLiteral("leftFrequencyView")) : nullptr;
            QVERIFY(scroll && freq);
            if (state == "frequency") {
                settle();
                scroll->ensureWidgetVisible(freq, 0, 0);
            } else {
                scroll->verticalScrollBar()->setValue(0);
            }
        }
        auto *motion = w->findChild<MotionView *>(QStringLiteral("motionView"));
        if (state == "measured")
            QVERIFY(!motion->importMeasured(MeasuredExample));
        if (auto *timing = w->findChild<TimingView *>(QStringLiteral("timingView")); timing && timing->isVisible())
            QTRY_VERIFY_WITH_TIMEOUT(timing->currentRun() && !timing->isRunning(), 20000); // computed on a worker
        if (auto *rv = w->findChild<RobustnessView *>(QStringLiteral("robustnessView")); rv && rv->isVisible())
            QTRY_VERIFY_WITH_TIMEOUT(rv->currentRun() && !rv->isRunning(), 20000); // recomputed when shown
        if (auto *fv = w->findChild<FatigueView *>(QStringLiteral("fatigueView")); fv && fv->isVisible())
            QTRY_VERIFY_WITH_TIMEOUT(fv->currentRun() && !fv->isRunning(), 20000);
        settle();
        for (QCustomPlot *plot : w->findChildren<QCustomPlot *>())
            if (plot->isVisible())
                plot->replot(QCustomPlot::rpImmediateRefresh);
        const QImage image = w->grab().toImage();
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!dir.isEmpty())
            QVERIFY(image.save(QDir(dir).filePath(QStringLiteral("layout_%1_%2x%3_%4.png")
                                                      .arg(QLatin1String(spec.key))
                                                      .arg(size.width())
                                                      .arg(size.height())
                                                      .arg(language))));
        // the lower half of the EENM results (digital implementation, interrupt routine, margins), to look at too
        if (!dir.isEmpty() && QLatin1String(spec.key) == QLatin1String("eenm.step")) {
            QWidget *results = w->findChild<QWidget *>(QStringLiteral("resultsPanel"));
            QScrollArea *area = nullptr;
            for (QWidget *p = results; p && !area; p = p->parentWidget())
                area = qobject_cast<QScrollArea *>(p);
            QVERIFY(area);
            QScrollBar *bar = area->verticalScrollBar();
            const int was = bar->value();
            bar->setValue(bar->maximum());
            settle();
            QVERIFY(w->grab().toImage().save(QDir(dir).filePath(QStringLiteral("layout_eenm.stepResultsBottom_%1x%2_%3.png")
                                                                   .arg(size.width())
                                                                   .arg(size.height())
                                                                   .arg(language))));
            // and the interrupt routine's table, opened
            auto *isrButton = w->findChild<QToolButton *>(QStringLiteral("isrTableButton"));
            QVERIFY(isrButton);
            isrButton->click();
            settle();
            bar->setValue(bar->maximum());
            settle();
            QVERIFY(w->grab().toImage().save(QDir(dir).filePath(QStringLiteral("layout_eenm.stepResultsIsr_%1x%2_%3.png")
                                                                   .arg(size.width())
                                                                   .arg(size.height())
                                                                   .arg(language))));
            isrButton->click();
            bar->setValue(was);
            settle();
        }
        LayoutChecker checker;
        if (qEnvironmentVariableIsSet("REHAB_LAYOUT_DEBUG")) {
            for (QTabWidget *tw : w->findChildren<QTabWidget *>())
                for (int i = 0; i < tw->count(); ++i)
                    qInfo("%s[%d] min %d hint %d", qPrintable(tw->objectName()), i, tw->widget(i)->minimumSizeHint().width(), tw->widget(i)->sizeHint().width());
        }
        // The window cannot be smaller than its largest page needs. Charge this view with what the window would
        // need if it were the only page of both tab widgets, so that a wide view of another row fails there.
        const auto widest = [](const QTabWidget *tabs) {
            int most = 0;
            for (int i = 0; i < tabs->count(); ++i)
                most = qMax(most, tabs->widget(i)->minimumSizeHint().width());
            return most;
        };
        const int innerSlack = widest(inner) - inner->currentWidget()->minimumSizeHint().width();
        const int tabIf = w->tabs()->currentWidget()->minimumSizeHint().width() - innerSlack;
        const int windowNeeds = w->minimumSizeHint().width() - qMax(0, widest(w->tabs()) - tabIf);
        if (windowNeeds > size.width() + Slack)
            checker.findings << QStringLiteral("this view needs a window %1 px wide, more than %2 px")
                                    .arg(windowNeeds).arg(size.width());
        if (w->minimumSizeHint().height() > size.height() + Slack)
            checker.findings << QStringLiteral("the window needs %1 px of height, more than %2 px")
                                    .arg(w->minimumSizeHint().height()).arg(size.height());
        checker.checkWindow(w);
        for (const PlotRoom &room : PlotRooms) {
            if (QLatin1String(room.view) != QLatin1String(spec.key))
                continue;
            auto *holder = w->findChild<QWidget *>(QLatin1String(room.plot));
            auto *plot = holder ? holder->findChild<QCustomPlot *>() : nullptr;
            QVERIFY2(plot, room.plot);
            const int h = plot->axisRect()->rect().height();
            if (h < room.minAxisHeightPx)
                checker.findings << QStringLiteral("%1: the axes are %2 px high, less than %3 px (the plot is %4 px, "
                                                   "its legend %5 px)")
                                        .arg(QLatin1String(room.plot)).arg(h).arg(room.minAxisHeightPx)
                                        .arg(plot->height()).arg(plot->legend->outerRect().height());
        }
        // The chair's parameter column keeps one width in every wheelchair view.
        if (spec.mainTab == 1) {
            auto *side = w->findChild<QScrollArea *>(QStringLiteral("chairParametersScroll"));
            QVERIFY(side);
            const QString key = QStringLiteral("%1/%2x%3").arg(language).arg(size.width()).arg(size.height());
            if (!m_sideWidth.contains(key))
                m_sideWidth[key] = side->width();
            else if (m_sideWidth[key] != side->width())
                checker.findings << QStringLiteral("the chair's parameter column is %1 px wide here, %2 px in the other views")
                                        .arg(side->width()).arg(m_sideWidth[key]);
        }
        if (state == "live")
            stopLive(sipPuff);
        if (state == "frames")
            frames->setChecked(false);
        if (state == "measured")
            motion->clearMeasured();

        const QString report = checker.findings.join(QLatin1String("\n  "));
        if (isKnownFailure(QLatin1String(spec.key), size)) {
            if (!checker.findings.isEmpty())
                qWarning("known failure (KnownFailures), %lld findings:\n  %s", qlonglong(checker.findings.size()), qPrintable(report));
            else
                qWarning("%s passes now: remove it from KnownFailures", spec.key);
            return;
        }
        QVERIFY2(checker.findings.isEmpty(), qPrintable(QStringLiteral("%1 findings:\n  %2").arg(checker.findings.size()).arg(report)));
    }

private:
    QHash<QString, int> m_sideWidth;
};

QTEST_MAIN(TestLayoutScreenshots)
#include "tst_layout_screenshots.moc"
