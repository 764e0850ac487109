// SPDX-License-Identifier: GPL-3.0-or-later
// A raw, non-blocking pseudo-terminal whose slave is reachable through a symbolic link: the virtual devices' port.
#pragma once

#include <QString>

#include <termios.h>

namespace rehab::device {

struct PtyLink {
    enum class Failure { None, CreatePty, PathIsNotALink, CreateLink };
    Failure failure = Failure::None;
    QString systemError; ///< strerror of the failing call
    int masterFd = -1;
    QString slaveName;
};

/// Opens the pty raw at `baud`, closes the slave (the master sees POLLHUP until a client opens the link) and links
/// linkPath to the slave, replacing an old link but never another file. On failure nothing is left open.
PtyLink openPtyLink(const QString &linkPath, speed_t baud);
/// Removes linkPath when it still points at slaveName.
void removePtyLink(const QString &linkPath, const QString &slaveName);

} // namespace rehab::device
