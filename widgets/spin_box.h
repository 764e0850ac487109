// SPDX-License-Identifier: GPL-3.0-or-later
// The panels' numeric field: a named QDoubleSpinBox with range, decimals, step and unit suffix.
#pragma once

#include <QDoubleSpinBox>

namespace rehab::widgets {

inline QDoubleSpinBox *makeSpinBox(QWidget *parent, const char *name, double min, double max, int decimals, double step,
                                   const QString &suffix)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setObjectName(QLatin1String(name));
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setSuffix(suffix);
    s->setKeyboardTracking(true);
    s->setAccelerated(true);
    return s;
}

} // namespace rehab::widgets
