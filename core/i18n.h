// SPDX-License-Identifier: GPL-3.0-or-later
// Translation lookup for core files whose tr() calls lupdate files under the enclosing class or namespace.
#pragma once

#include <QCoreApplication>
#include <QString>

#include <initializer_list>

namespace rehab {

/// The first translation found in the given contexts (lupdate names the context after the class or namespace
/// around each call of a file-local tr()), or the English source.
inline QString translateIn(std::initializer_list<const char *> contexts, const char *source)
{
    const QString english = QString::fromUtf8(source);
    for (const char *context : contexts) {
        const QString t = QCoreApplication::translate(context, source);
        if (t != english)
            return t;
    }
    return english;
}

} // namespace rehab
