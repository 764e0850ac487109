// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the widget tests: isolated settings, typing into spin boxes, answering message boxes and file dialogs,
// finding a child widget and a plot's series, a report's text.
#pragma once

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include "widgets/plot/response_plot.h"

#include <functional>

namespace rehab::test {

/// The child of `parent` named `name`, of type T; stops the test program when there is none (a renamed widget).
template <typename T>
T *child(const QObject *parent, const QString &name)
{
    T *c = parent->findChild<T *>(name);
    if (!c)
        qFatal("no child %s", qPrintable(name));
    return c;
}
template <typename T>
T *child(const QObject &parent, const QString &name)
{
    return child<T>(&parent, name);
}

/// The first series of `plot` whose legend name starts with `prefix`, or null.
inline const widgets::PlotSeriesData *seriesStarting(const widgets::ResponsePlot &plot, const QString &prefix)
{
    for (const widgets::PlotSeriesData &s : plot.series())
        if (s.name.startsWith(prefix))
            return &s;
    return nullptr;
}
inline const widgets::PlotSeriesData *seriesStarting(const widgets::ResponsePlot *plot, const QString &prefix)
{
    return seriesStarting(*plot, prefix);
}

/// What `program` printed (standard output, then error); its exit code in *exitCode. Stops the test program when it
/// does not finish within a minute.
inline QString runProgram(const QString &program, const QStringList &args, int *exitCode = nullptr)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000))
        qFatal("%s did not finish", qPrintable(program));
    if (exitCode)
        *exitCode = p.exitCode();
    return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
}

/// A PDF's text as one line of words (a phrase is found wherever the page wrapped it), with the ligatures the PDF
/// fonts use (ff, fi, fl) spelled out.
inline QString pdfText(const QString &pdf)
{
    return runProgram(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")})
        .replace(QChar(0xFB00), QStringLiteral("ff"))
        .replace(QChar(0xFB01), QStringLiteral("fi"))
        .replace(QChar(0xFB02), QStringLiteral("fl"))
        .simplified();
}

/// A PDF's number of pages (pdfinfo), -1 when it has none.
inline int pageCount(const QString &pdf)
{
    const QString info = runProgram(QStringLiteral("pdfinfo"), {pdf});
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// Settings and data go to a throw-away place (~/.qttest) of this process alone, so that the tests ctest runs side
/// by side do not clear or overwrite each other's settings; they start empty.
inline void isolateSettings()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("rehab-workbench-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("widget-tests-%1").arg(QCoreApplication::applicationPid()));
}

/// Replaces the text of a spin box by typing, as a user would.
inline void typeInto(QAbstractSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClick(box, Qt::Key_Backspace);
    QTest::keyClicks(box, text);
}

/// Replaces the text of a spin box at once, as a paste does: no value of a prefix ("500" of "5000") is taken on the way.
inline void pasteInto(QAbstractSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClick(box, Qt::Key_Backspace);
    box->findChild<QLineEdit *>()->insert(text);
}

/// Ends a wait for a dialog that did not come, or did not take the answer: whatever modal window is open is
/// rejected, so that the test goes on to fail on what it checks instead of waiting for ctest's timeout.
inline void closeModalGivingUp(const char *expected)
{
    qWarning("gave up waiting to answer a %s", expected);
    if (auto *d = qobject_cast<QDialog *>(QApplication::activeModalWidget()))
        d->reject();
}

/// Clicks `button` of the next modal message box (polls until it appears); `look` sees the box first.
inline void answerNextMessageBox(QMessageBox::StandardButton button, std::function<void(QMessageBox *)> look,
                                 int triesLeft = 1500)
{
    QTimer::singleShot(10, qApp, [=] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box) {
            if (triesLeft > 0)
                answerNextMessageBox(button, look, triesLeft - 1);
            else
                closeModalGivingUp("message box");
            return;
        }
        if (look)
            look(box);
        box->button(button)->click();
    });
}

/// Clicks `button` of the next modal message box (polls until it appears); stores its objectName.
inline void answerNextMessageBox(QMessageBox::StandardButton button, QString *seenName = nullptr)
{
    answerNextMessageBox(button, [seenName](QMessageBox *box) {
        if (seenName)
            *seenName = box->objectName();
    });
}

/// Accepts the next modal file dialog with `path` (polls until it appears). The name is typed into the dialog's
/// name field, as a user would: QFileDialog::selectFile leaves that field alone while it has the focus, and then the
/// dialog only opens the folder (seen in CI, where the dialog's window was active when the answer came).
inline void acceptNextFileDialog(const QString &path, int triesLeft = 1500)
{
    QTimer::singleShot(20, qApp, [=] {
        auto *d = qobject_cast<QFileDialog *>(QApplication::activeModalWidget());
        if (!d) {
            if (triesLeft > 0)
                acceptNextFileDialog(path, triesLeft - 1);
            else
                closeModalGivingUp("file dialog");
            return;
        }
        const QFileInfo file(path);
        d->setDirectory(file.absolutePath());
        auto *name = d->findChild<QLineEdit *>(QStringLiteral("fileNameEdit"));
        if (!name) {
            closeModalGivingUp("file dialog (it has no name field)");
            return;
        }
        name->setText(file.fileName());
        static_cast<QDialog *>(d)->accept(); // QFileDialog::accept, through the public QDialog slot
        if (d->isVisible())
            closeModalGivingUp("file dialog (it did not take the name)");
    });
}

} // namespace rehab::test
