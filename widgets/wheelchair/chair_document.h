// SPDX-License-Identifier: GPL-3.0-or-later
// The chair the wheelchair tab edits: one ChairSetup, its file, the modified flag, and change signals for the views.
#pragma once

#include "core/wheelchair/chair_setup.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <optional>
#include <set>

namespace rehab::widgets {

/// Views hold a pointer to the tab's document, edit it through the setters and redraw on the signals.
/// loopChanged is the cheap path (a drag of the gains marker): only that loop's region marker, step
/// response and metrics need recomputing; setupChanged means anything may have changed.
class ChairDocument : public QObject {
    Q_OBJECT
public:
    explicit ChairDocument(QObject *parent = nullptr);

    const wheelchair::ChairSetup &setup() const { return m_setup; }
    void setSetup(const wheelchair::ChairSetup &s);                                ///< emits setupChanged
    void setLoop(wheelchair::MotorSide side, const wheelchair::MotorLoopSetup &loop); ///< emits loopChanged
    void setMotor(wheelchair::MotorSide side, const wheelchair::MotorModel &motor);   ///< emits setupChanged

    bool isModified() const { return m_modified; }
    void setModified(bool modified);
    QString path() const { return m_path; }
    void setPath(const QString &path);

    /// The wrong entries a view holds (one line each, naming the field and the accepted range): the document keeps
    /// the last valid values meanwhile, and nothing is sent to the chair while any view holds one. Replaces what
    /// `view` reported before; an empty list clears it.
    void setWrongEntries(const QObject *view, const QStringList &problems);
    QStringList wrongEntries() const;

    void newChair(); ///< the default chair, no file, not modified
    std::optional<QString> open(const QString &path); ///< the error, or nullopt (then not modified)
    std::optional<QString> save(const QString &path); ///< the error, or nullopt (then not modified)

signals:
    void setupChanged();
    void loopChanged(rehab::wheelchair::MotorSide side);
    void modifiedChanged(bool modified);
    void pathChanged(const QString &path);
    void wrongEntriesChanged();

private:
    wheelchair::ChairSetup m_setup = wheelchair::defaultChairSetup();
    QString m_path;
    bool m_modified = false;
    std::map<const QObject *, QStringList> m_wrongEntries;
    std::set<const QObject *> m_watchedViews;
};

} // namespace rehab::widgets
