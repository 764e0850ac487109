// SPDX-License-Identifier: GPL-3.0-or-later
// How a running `rehabctl devsim` announces its link: one small JSON file per link, read by the window's port lists.
#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace rehab::device {

/// One virtual device link that a `rehabctl devsim` process serves.
struct DevsimLink {
    QString device;   ///< "pic18f4520" or "wheelchair"
    QString linkPath; ///< what to give as the port (absolute)
    QString slave;    ///< the pseudo-terminal behind it, e.g. /dev/pts/7
    qint64 pid = 0;   ///< the process serving it
};

/// $REHAB_DEVSIM_DIR, else <QStandardPaths::RuntimeLocation>/rehab-devsim (per user, gone at logout).
QString devsimRegistryDir();

/// Writes the announce file (devsim-<pid>-<device>.json); its path, or nullopt and why.
std::optional<QString> announceDevsimLink(const DevsimLink &link, QString *error = nullptr);
/// Removes an announce file written by announceDevsimLink.
void withdrawDevsimLink(const QString &announceFile);

/// The links announced by processes that still run and whose link still exists; stale files are removed.
/// `device` empty: every device.
std::vector<DevsimLink> runningDevsimLinks(const QString &device = {});

} // namespace rehab::device
