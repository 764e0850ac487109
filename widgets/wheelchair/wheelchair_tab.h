// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair tab: the chair's parameters beside its views (speed loops, motion, sip-and-puff, device).
#pragma once

#include <QWidget>

class QTabWidget;
class QVBoxLayout;

namespace rehab::widgets {

class ChairDocument;

class WheelchairTab : public QWidget {
    Q_OBJECT
public:
    explicit WheelchairTab(QWidget *parent = nullptr);

    ChairDocument *document() const { return m_document; }
    /// The views, objectName "wheelchairViews".
    QTabWidget *views() const { return m_views; }

signals:
    void statusMessage(const QString &message);

private:
    ChairDocument *m_document = nullptr;
    QVBoxLayout *m_sideColumn = nullptr; ///< the chair's parameter panels, left of the views
    QTabWidget *m_views = nullptr;
};

} // namespace rehab::widgets
