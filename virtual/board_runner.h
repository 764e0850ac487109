// SPDX-License-Identifier: GPL-3.0-or-later
// One runner for the virtual boards: the pseudo-terminal and its link, the firmware thread, the status snapshot, the stop.
#pragma once

#include "virtual/pty_link.h"

#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace rehab::device {

/// What a firmware thread shares with its runner: the pty master (the board's end of the line) and the power switch.
struct BoardLine {
    int masterFd = -1;            ///< owned by the firmware thread while it runs; -1 once the line is cut
    std::atomic<bool> stop{false}; ///< the runner powers the board off
    /// The cable pulled: the client's reads fail from now on. Firmware thread only.
    void cut();
};

/// A status snapshot that the firmware thread updates and any thread reads.
template <class Status>
class BoardStatus {
public:
    template <class F> void update(F f)
    {
        std::lock_guard lock(m_mutex);
        f(m_status);
    }
    Status snapshot() const
    {
        std::lock_guard lock(m_mutex);
        return m_status;
    }

private:
    mutable std::mutex m_mutex;
    Status m_status;
};

/// Opens the pseudo-terminal raw at a baud rate, links it, runs the firmware on its own thread, and on stop() (or
/// destruction) powers the board off: stop flag, join, close the master, remove the link if it is still ours.
class BoardRunner {
public:
    BoardRunner() = default;
    ~BoardRunner();
    BoardRunner(const BoardRunner &) = delete;
    BoardRunner &operator=(const BoardRunner &) = delete;

    /// Stops what ran before. On success (failure None) the thread runs `firmware` with line->masterFd set; on
    /// failure nothing is left open and `firmware` never runs.
    PtyLink start(const QString &linkPath, speed_t baud, std::shared_ptr<BoardLine> line, std::function<void()> firmware);
    void stop();
    bool started() const { return bool(m_line); }
    /// The pseudo-terminal's slave (/dev/pts/N).
    QString slaveName() const { return m_slaveName; }

private:
    std::shared_ptr<BoardLine> m_line;
    std::thread m_thread;
    QString m_slaveName;
    QString m_linkPath;
};

} // namespace rehab::device
