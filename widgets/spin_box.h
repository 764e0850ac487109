// SPDX-License-Identifier: GPL-3.0-or-later
// The panels' value fields: a numeric field that keeps and flags wrong input, and the wheel guard of every field.
#pragma once

#include <QDoubleSpinBox>

#include <optional>

namespace rehab::widgets {

/// The field takes the mouse wheel only when it has the keyboard focus (Qt::StrongFocus, so the wheel does not
/// give it focus either); without focus a wheel turn over it scrolls the nearest scroll area around it, as when
/// the pointer is over a label. For spin boxes, combo boxes and sliders; calling it twice is harmless.
void takeWheelOnlyWhenFocused(QWidget *field);
/// takeWheelOnlyWhenFocused for every spin box, combo box and slider under `root` (not the scroll bars).
void guardWheelIn(QWidget *root);
/// True when takeWheelOnlyWhenFocused was applied to `field`.
bool wheelGuarded(const QWidget *field);

/// A QDoubleSpinBox that never rewrites or drops what is typed: a keystroke the range or the number format would
/// refuse is kept, the field turns red (property "invalid" and a style) and value() stays at the last acceptable
/// number, which is what valueChanged reported. The text is replaced only by setValue() or by stepping.
class CheckedSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    explicit CheckedSpinBox(QWidget *parent = nullptr);

    /// The text is a number within the range, with no more decimals than the field keeps.
    bool isAcceptable() const;
    /// Null when acceptable; otherwise one line naming the field (its accessible name, else its form label), what
    /// was typed and the accepted range with its unit.
    std::optional<QString> problem() const;
    /// The field's name in messages: accessibleName(), else the text of its QFormLayout label without & and ':'.
    QString fieldName() const;
    /// The text as typed, without prefix and suffix.
    QString entry() const;

    /// Shows `value` (a held wrong entry is discarded). Hides QDoubleSpinBox::setValue.
    void setValue(double value);
    /// Shows `value` from a file as it is: as setValue when the field can hold it exactly; outside the range or
    /// finer than the decimals it is kept in full and flagged (never clamped or rounded). True when acceptable.
    bool showValue(double value);
    /// Moves the accepted range to min .. max, named in problem() ("below the stimulator's shortest pulse width").
    /// Never clamps: a value or entry outside the new range stays as it is, kept and flagged; one inside it again
    /// becomes acceptable. No valueChanged or entryEdited is emitted.
    void setLimits(double min, double max, const QString &minName = {}, const QString &maxName = {});

    QValidator::State validate(QString &text, int &pos) const override;
    void fixup(QString &text) const override;

signals:
    /// The user changed the text (acceptable or not).
    void entryEdited();
    void acceptableChanged(bool acceptable);

protected:
    QString textFromValue(double value) const override;

private:
    void textEdited(const QString &text);
    void refreshState();
    QString stripped(const QString &text) const;

    std::optional<QString> m_held; ///< the wrong entry (without prefix and suffix) while the field shows it
    double m_heldValue = 0.0;      ///< value() when it was typed
    bool m_acceptable = true;
    QString m_minName, m_maxName; ///< what the range's ends are, for problem()
};

/// A named CheckedSpinBox with range, decimals, step and unit suffix; the wheel only when focused.
CheckedSpinBox *makeSpinBox(QWidget *parent, const char *name, double min, double max, int decimals, double step,
                            const QString &suffix);

} // namespace rehab::widgets
