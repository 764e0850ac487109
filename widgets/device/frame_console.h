// SPDX-License-Identifier: GPL-3.0-or-later
// The hex console of a device panel: the frames exchanged, one per line, outgoing in blue.
#pragma once

#include <QPlainTextEdit>
#include <QString>
#include <QTimer>

#include <vector>

namespace rehab::widgets {

/// A read-only console of frame lines. Lines are shown in batches, at most every FlushMs, at once when asked
/// (flush()), and when the console is shown after being hidden: a push exchanges ~110 frames in ~15 ms, and laying
/// the text out once per frame held the GUI thread for most of that time.
class FrameConsole : public QPlainTextEdit {
    Q_OBJECT

public:
    static constexpr int FlushMs = 50;

    explicit FrameConsole(int maxLines, QWidget *parent = nullptr);

    void addLine(const QString &text, bool outgoing);
    /// Shows the lines not yet shown.
    void flush();
    /// Forgets every line, shown or not.
    void clearLines();

protected:
    void showEvent(QShowEvent *event) override;

private:
    struct Line {
        QString text;
        bool outgoing;
    };
    std::vector<Line> m_pending;
    QTimer m_flushTimer;
};

} // namespace rehab::widgets
