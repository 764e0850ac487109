// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/device/frame_console.h"

#include <QColor>
#include <QFontDatabase>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextCharFormat>
#include <QTextCursor>

#include <cstddef>

namespace rehab::widgets {

namespace {
const QColor OutgoingColor(0x15, 0x5d, 0xc0);
const QColor IncomingColor(0x20, 0x20, 0x20);
} // namespace

FrameConsole::FrameConsole(int maxLines, QWidget *parent)
    : QPlainTextEdit(parent)
{
    setReadOnly(true);
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setMaximumBlockCount(maxLines);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    m_flushTimer.setSingleShot(true);
    m_flushTimer.setInterval(FlushMs);
    connect(&m_flushTimer, &QTimer::timeout, this, &FrameConsole::flush);
}

void FrameConsole::addLine(const QString &text, bool outgoing)
{
    m_pending.push_back({text, outgoing});
    // Hidden, the lines wait (the newest maximumBlockCount() of them) until the console is shown.
    if (m_pending.size() > std::size_t(2 * maximumBlockCount()))
        m_pending.erase(m_pending.begin(), m_pending.end() - maximumBlockCount());
    if (isVisible() && !m_flushTimer.isActive())
        m_flushTimer.start();
}

void FrameConsole::flush()
{
    m_flushTimer.stop();
    if (m_pending.empty())
        return;
    QScrollBar *bar = verticalScrollBar();
    const bool followEnd = bar->value() == bar->maximum();
    QTextCursor cursor(document());
    cursor.movePosition(QTextCursor::End);
    cursor.beginEditBlock();
    QTextCharFormat format;
    for (const Line &line : m_pending) {
        if (!document()->isEmpty())
            cursor.insertBlock();
        format.setForeground(line.outgoing ? OutgoingColor : IncomingColor);
        cursor.insertText(line.text, format);
    }
    cursor.endEditBlock();
    m_pending.clear();
    if (followEnd)
        bar->setValue(bar->maximum());
}

void FrameConsole::clearLines()
{
    m_flushTimer.stop();
    m_pending.clear();
    clear();
}

void FrameConsole::showEvent(QShowEvent *event)
{
    flush();
    QPlainTextEdit::showEvent(event);
}

} // namespace rehab::widgets
