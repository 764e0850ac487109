// SPDX-License-Identifier: GPL-3.0-or-later
// The editable port list of the device panels: the virtual device, running devsim links, serial ports, recent paths.
#include "widgets/device/port_combo.h"

#include "core/device/devsim_registry.h"

#include <QFileInfo>
#include <QLineEdit>
#include <QSerialPortInfo>
#include <QSettings>

namespace rehab::widgets {

PortCombo::PortCombo(const QString &settingsKey, const QString &devsimDevice, QWidget *parent)
    : QComboBox(parent)
    , m_key(settingsKey)
    , m_devsim(devsimDevice)
{
    setEditable(true);
    setInsertPolicy(QComboBox::NoInsert);
    setMinimumContentsLength(20);
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    lineEdit()->setPlaceholderText(tr("a port, e.g. /dev/ttyUSB0, or a devsim link"));
}

void PortCombo::refresh(const QString &virtualLabel, const QString &virtualId)
{
    m_virtualId = virtualId;
    const QString current = selectedPort();
    const QSignalBlocker block(this);
    clear();
    addItem(virtualLabel, virtualId);
    QStringList listed{virtualId};
    for (const device::DevsimLink &l : device::runningDevsimLinks(m_devsim)) {
        addItem(tr("%1 (rehabctl devsim, %2)").arg(l.linkPath, l.slave), l.linkPath);
        listed << l.linkPath;
    }
    const QList<QSerialPortInfo> infos = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo &info : infos) {
        if (listed.contains(info.systemLocation()))
            continue;
        const QString what = info.description().isEmpty() ? info.manufacturer() : info.description();
        addItem(what.isEmpty() ? info.systemLocation() : tr("%1 (%2)").arg(info.systemLocation(), what), info.systemLocation());
        listed << info.systemLocation();
    }
    for (const QString &p : recentPorts())
        if (!listed.contains(p)) {
            addItem(tr("%1 (used recently)").arg(p), p);
            listed << p;
        }
    int keep = findData(current);
    if (keep < 0 && !current.isEmpty()) { // typed in before: keep it
        setEditText(current);
        return;
    }
    // A real port is the likely choice when there is one; otherwise the virtual device.
    if (keep < 0)
        keep = infos.isEmpty() || count() < 2 ? 0 : 1;
    setCurrentIndex(keep);
}

QString PortCombo::selectedPort() const
{
    const QString text = currentText();
    const int i = findText(text);
    if (i >= 0)
        return itemData(i).toString();
    // QSerialPort reads a bare name as /dev/NAME; a relative path that exists here (a devsim link) is meant.
    const QFileInfo local(text.trimmed());
    if (!text.trimmed().isEmpty() && local.isRelative() && local.exists())
        return local.absoluteFilePath();
    return text.trimmed();
}

bool PortCombo::selectPort(const QString &id)
{
    const int i = findData(id);
    if (i < 0)
        return false;
    setCurrentIndex(i);
    return true;
}

QStringList PortCombo::recentPorts() const
{
    return QSettings().value(m_key).toStringList();
}

void PortCombo::remember(const QString &port)
{
    if (port.isEmpty() || port == m_virtualId)
        return;
    QStringList recent = recentPorts();
    recent.removeAll(port);
    recent.prepend(port);
    while (recent.size() > MaxRecent)
        recent.removeLast();
    QSettings().setValue(m_key, recent);
}

} // namespace rehab::widgets
