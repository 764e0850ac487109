// SPDX-License-Identifier: GPL-3.0-or-later
// One runner for the virtual boards: the pseudo-terminal and its link, the firmware thread, the status snapshot, the stop.
#include "virtual/board_runner.h"

#include <unistd.h>

namespace rehab::device {

void BoardLine::cut()
{
    if (masterFd >= 0)
        ::close(masterFd);
    masterFd = -1;
}

BoardRunner::~BoardRunner()
{
    stop();
}

PtyLink BoardRunner::start(const QString &linkPath, speed_t baud, std::shared_ptr<BoardLine> line, std::function<void()> firmware)
{
    stop();
    PtyLink pty = openPtyLink(linkPath, baud);
    if (pty.failure != PtyLink::Failure::None)
        return pty;
    line->masterFd = pty.masterFd;
    line->stop = false;
    m_line = std::move(line);
    m_slaveName = pty.slaveName;
    m_linkPath = linkPath;
    m_thread = std::thread(std::move(firmware));
    return pty;
}

void BoardRunner::stop()
{
    if (!m_line)
        return;
    m_line->stop = true;
    if (m_thread.joinable())
        m_thread.join();
    m_line->cut();
    removePtyLink(m_linkPath, m_slaveName);
    m_line.reset();
}

} // namespace rehab::device
