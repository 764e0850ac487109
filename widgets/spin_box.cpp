// SPDX-License-Identifier: GPL-3.0-or-later
// The panels' value fields: a numeric field that keeps and flags wrong input, and the wheel guard of every field.
#include "widgets/spin_box.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QScrollBar>
#include <QWheelEvent>

namespace rehab::widgets {

namespace {
constexpr const char *GuardProperty = "rehabWheelGuard";

/// Installed on one field: a wheel turn over it while it has no focus goes to the scroll area around it.
class WheelGuard : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() != QEvent::Wheel)
            return false;
        auto *field = qobject_cast<QWidget *>(watched);
        if (!field || field->hasFocus())
            return false;
        for (QWidget *p = field->parentWidget(); p; p = p->parentWidget()) {
            if (auto *area = qobject_cast<QAbstractScrollArea *>(p)) {
                // sent, not propagated: Qt does not propagate synthesized wheel events, and a spontaneous one must
                // not reach the area twice
                QCoreApplication::sendEvent(area->viewport(), event);
                event->accept();
                return true;
            }
            if (p->isWindow())
                break;
        }
        event->ignore(); // a spontaneous event goes on to the parents
        return true;
    }
};

bool isField(const QWidget *w)
{
    if (qobject_cast<const QAbstractSpinBox *>(w) || qobject_cast<const QComboBox *>(w))
        return true;
    return qobject_cast<const QAbstractSlider *>(w) && !qobject_cast<const QScrollBar *>(w);
}
} // namespace

void takeWheelOnlyWhenFocused(QWidget *field)
{
    if (!field || wheelGuarded(field))
        return;
    field->setFocusPolicy(Qt::StrongFocus);
    field->installEventFilter(new WheelGuard(field));
    field->setProperty(GuardProperty, true);
}

void guardWheelIn(QWidget *root)
{
    for (QWidget *w : root->findChildren<QWidget *>())
        if (isField(w))
            takeWheelOnlyWhenFocused(w);
}

bool wheelGuarded(const QWidget *field)
{
    return field && field->property(GuardProperty).toBool();
}

CheckedSpinBox::CheckedSpinBox(QWidget *parent)
    : QDoubleSpinBox(parent)
{
    setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
    // after QAbstractSpinBox's own connection, so value() already follows an acceptable text
    connect(lineEdit(), &QLineEdit::textChanged, this, &CheckedSpinBox::textEdited);
    connect(this, &QDoubleSpinBox::valueChanged, this, &CheckedSpinBox::refreshState);
    takeWheelOnlyWhenFocused(this);
}

QValidator::State CheckedSpinBox::validate(QString &text, int &pos) const
{
    const QValidator::State s = QDoubleSpinBox::validate(text, pos);
    // nothing typed is refused: what the base would drop is kept, and shown as wrong
    return s == QValidator::Invalid ? QValidator::Intermediate : s;
}

void CheckedSpinBox::fixup(QString &) const
{
    // no silent correction: the text stays as typed until the user changes it
}

QString CheckedSpinBox::textFromValue(double value) const
{
    // Qt rewrites the text from value() on focus out, Enter and show; a wrong entry is kept instead
    if (m_held && value == m_heldValue && this->value() == m_heldValue &&
        lineEdit()->displayText() == prefix() + *m_held + suffix())
        return *m_held;
    return QDoubleSpinBox::textFromValue(value);
}

void CheckedSpinBox::setValue(double value)
{
    m_held.reset();
    QDoubleSpinBox::setValue(value);
    if (lineEdit()->displayText() != prefix() + QDoubleSpinBox::textFromValue(this->value()) + suffix()) {
        const QSignalBlocker block(lineEdit());
        lineEdit()->setText(prefix() + QDoubleSpinBox::textFromValue(this->value()) + suffix());
    }
    refreshState();
}

bool CheckedSpinBox::showValue(double value)
{
    setValue(value);
    if (this->value() == value)
        return true;
    QLocale loc = locale();
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    lineEdit()->setText(prefix() + loc.toString(value, 'g', 15) + suffix()); // held and flagged by textEdited
    return false;
}

void CheckedSpinBox::setLimits(double min, double max, const QString &minName, const QString &maxName)
{
    m_minName = minName;
    m_maxName = maxName;
    if (min == minimum() && max == maximum())
        return;
    const QSignalBlocker block(this);
    const QString text = lineEdit()->displayText();
    const bool held = m_held.has_value();
    const double v = value();
    setRange(min, max); // clamps value() and may rewrite the text: both put back below
    if (held) { // the wrong entry as typed, judged against the new range
        QString copy = text;
        int pos = 0;
        bool ok = false;
        const double typed = locale().toDouble(stripped(text), &ok);
        if (validate(copy, pos) == QValidator::Acceptable && ok) {
            setValue(typed); // acceptable now: its value, not the one before it was typed
        } else {
            if (lineEdit()->displayText() != text)
                lineEdit()->setText(text);
            m_held = stripped(text);
            m_heldValue = value();
        }
    } else {
        showValue(v); // outside the new range: shown as it was, flagged
    }
    refreshState();
}

QString CheckedSpinBox::stripped(const QString &text) const
{
    QString s = text;
    if (!prefix().isEmpty() && s.startsWith(prefix()))
        s.remove(0, prefix().size());
    if (!suffix().isEmpty() && s.endsWith(suffix()))
        s.chop(suffix().size());
    return s;
}

QString CheckedSpinBox::entry() const
{
    return stripped(lineEdit()->displayText());
}

void CheckedSpinBox::textEdited(const QString &text)
{
    QString copy = text;
    int pos = 0;
    if (validate(copy, pos) == QValidator::Acceptable) {
        m_held.reset();
    } else {
        m_held = stripped(text);
        m_heldValue = value();
    }
    refreshState();
    emit entryEdited();
}

bool CheckedSpinBox::isAcceptable() const
{
    QString text = lineEdit()->displayText();
    int pos = 0;
    return validate(text, pos) == QValidator::Acceptable;
}

void CheckedSpinBox::refreshState()
{
    const bool ok = isAcceptable();
    if (ok == m_acceptable)
        return;
    m_acceptable = ok;
    setProperty("invalid", !ok);
    setStyleSheet(ok ? QString() : QStringLiteral("QAbstractSpinBox { background-color: #ffd6d6; color: #8b0000; }"));
    emit acceptableChanged(ok);
}

QString CheckedSpinBox::fieldName() const
{
    if (!accessibleName().isEmpty())
        return accessibleName();
    if (parentWidget()) {
        if (auto *form = qobject_cast<QFormLayout *>(parentWidget()->layout())) {
            if (auto *label = qobject_cast<QLabel *>(form->labelForField(const_cast<CheckedSpinBox *>(this)))) {
                QString t = label->text();
                t.replace(QLatin1String("&&"), QLatin1String("\x01"));
                t.remove(QLatin1Char('&'));
                t.replace(QLatin1Char('\x01'), QLatin1Char('&'));
                t = t.trimmed();
                if (t.endsWith(QLatin1Char(':')))
                    t.chop(1);
                return t.trimmed();
            }
        }
    }
    return objectName();
}

std::optional<QString> CheckedSpinBox::problem() const
{
    if (isAcceptable())
        return std::nullopt;
    QLocale loc = locale();
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    auto number = [&](double v) {
        QString s = loc.toString(v, 'f', decimals());
        if (decimals() > 0) {
            while (s.endsWith(QLatin1Char('0')))
                s.chop(1);
            if (s.endsWith(loc.decimalPoint()))
                s.chop(loc.decimalPoint().size());
        }
        return s;
    };
    const QString range = tr("%1 to %2%3").arg(number(minimum()), number(maximum()), suffix());
    const QString typed = entry().trimmed();
    if (typed.isEmpty())
        return tr("%1 is empty; enter %2.").arg(fieldName(), range);
    bool ok = false;
    const double x = loc.toDouble(typed, &ok);
    if (!ok || typed.contains(QLatin1Char('e'), Qt::CaseInsensitive))
        return tr("%1: \"%2\" is not a number; enter %3.").arg(fieldName(), typed, range);
    if (x < minimum() && !m_minName.isEmpty())
        return tr("%1: %2 is below %3, %4%5.").arg(fieldName(), typed, m_minName, number(minimum()), suffix());
    if (x > maximum() && !m_maxName.isEmpty())
        return tr("%1: %2 is above %3, %4%5.").arg(fieldName(), typed, m_maxName, number(maximum()), suffix());
    if (x < minimum() || x > maximum())
        return tr("%1: %2 is outside the accepted range, %3.").arg(fieldName(), typed, range);
    if (decimals() == 0)
        return tr("%1: %2 is not a whole number; enter %3.").arg(fieldName(), typed, range);
    return tr("%1: %2 has more than %3 decimals.").arg(fieldName(), typed).arg(decimals());
}

CheckedSpinBox *makeSpinBox(QWidget *parent, const char *name, double min, double max, int decimals, double step,
                            const QString &suffix)
{
    auto *s = new CheckedSpinBox(parent);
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
