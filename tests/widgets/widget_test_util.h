// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the widget tests: isolated settings, typing into spin boxes, answering message boxes.
#pragma once

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include <functional>

namespace rehab::test {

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

/// Clicks `button` of the next modal message box (polls until it appears); stores its objectName.
inline void answerNextMessageBox(QMessageBox::StandardButton button, QString *seenName = nullptr, int triesLeft = 1500)
{
    QTimer::singleShot(10, qApp, [=] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box) {
            if (triesLeft > 0)
                answerNextMessageBox(button, seenName, triesLeft - 1);
            return;
        }
        if (seenName)
            *seenName = box->objectName();
        box->button(button)->click();
    });
}

} // namespace rehab::test
