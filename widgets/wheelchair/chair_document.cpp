// SPDX-License-Identifier: GPL-3.0-or-later
// The chair the wheelchair tab edits: one ChairSetup, its file, the modified flag, and change signals for the views.
#include "widgets/wheelchair/chair_document.h"

#include "core/io/chair_file.h"

namespace rehab::widgets {

ChairDocument::ChairDocument(QObject *parent)
    : QObject(parent)
{
}

void ChairDocument::setSetup(const wheelchair::ChairSetup &s)
{
    m_setup = s;
    setModified(true);
    emit setupChanged();
}

void ChairDocument::setLoop(wheelchair::MotorSide side, const wheelchair::MotorLoopSetup &loop)
{
    m_setup.loop(side) = loop;
    setModified(true);
    emit loopChanged(side);
}

void ChairDocument::setMotor(wheelchair::MotorSide side, const wheelchair::MotorModel &motor)
{
    m_setup.motor(side) = motor;
    setModified(true);
    emit setupChanged();
}

void ChairDocument::setModified(bool modified)
{
    if (modified == m_modified)
        return;
    m_modified = modified;
    emit modifiedChanged(modified);
}

void ChairDocument::setPath(const QString &path)
{
    if (path == m_path)
        return;
    m_path = path;
    emit pathChanged(path);
}

void ChairDocument::newChair()
{
    m_setup = wheelchair::defaultChairSetup();
    setPath(QString());
    setModified(false);
    emit setupChanged();
}

std::optional<QString> ChairDocument::open(const QString &path)
{
    const io::ChairFileResult r = io::readChairFile(path);
    if (!r.config)
        return r.error;
    m_setup = io::chairSetupOf(*r.config);
    setPath(path);
    setModified(false);
    emit setupChanged();
    return std::nullopt;
}

std::optional<QString> ChairDocument::save(const QString &path)
{
    if (auto e = io::writeChairFile(path, io::chairConfigOf(m_setup)))
        return e;
    setPath(path);
    setModified(false);
    return std::nullopt;
}

void ChairDocument::setWrongEntries(const QObject *view, const QStringList &problems)
{
    const auto it = m_wrongEntries.find(view);
    const QStringList before = it == m_wrongEntries.end() ? QStringList() : it->second;
    if (before == problems)
        return;
    if (problems.isEmpty()) {
        m_wrongEntries.erase(view);
    } else {
        if (m_watchedViews.insert(view).second) // a view that goes away takes its entries with it
            connect(view, &QObject::destroyed, this, [this, view] {
                m_watchedViews.erase(view);
                if (m_wrongEntries.erase(view) > 0)
                    emit wrongEntriesChanged();
            });
        m_wrongEntries[view] = problems;
    }
    emit wrongEntriesChanged();
}

QStringList ChairDocument::wrongEntries() const
{
    QStringList all;
    for (const auto &[view, problems] : m_wrongEntries)
        all << problems;
    return all;
}

} // namespace rehab::widgets
