// SPDX-License-Identifier: GPL-3.0-or-later
// A raw, non-blocking pseudo-terminal whose slave is reachable through a symbolic link: the virtual devices' port.
#include "virtual/pty_link.h"

#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

namespace rehab::device {

PtyLink openPtyLink(const QString &linkPath, speed_t baud)
{
    PtyLink r;
    // Raw from the start so that the line discipline neither echoes nor translates.
    termios raw{};
    cfmakeraw(&raw);
    cfsetispeed(&raw, baud);
    cfsetospeed(&raw, baud);
    int master = -1, slave = -1;
    char name[256] = {};
    if (::openpty(&master, &slave, name, &raw, nullptr) != 0) {
        r.failure = PtyLink::Failure::CreatePty;
        r.systemError = QString::fromLocal8Bit(std::strerror(errno));
        return r;
    }
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::close(slave);
    const QByteArray link = QFile::encodeName(linkPath);
    const QFileInfo existing(linkPath);
    if (existing.isSymLink()) {
        ::unlink(link.constData());
    } else if (existing.exists()) {
        ::close(master);
        r.failure = PtyLink::Failure::PathIsNotALink;
        return r;
    }
    if (::symlink(name, link.constData()) != 0) {
        r.systemError = QString::fromLocal8Bit(std::strerror(errno));
        ::close(master);
        r.failure = PtyLink::Failure::CreateLink;
        return r;
    }
    r.masterFd = master;
    r.slaveName = QString::fromLocal8Bit(name);
    return r;
}

void removePtyLink(const QString &linkPath, const QString &slaveName)
{
    const QFileInfo link(linkPath);
    if (link.isSymLink() && link.symLinkTarget() == slaveName)
        ::unlink(QFile::encodeName(linkPath).constData());
}

} // namespace rehab::device
