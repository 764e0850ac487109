// SPDX-License-Identifier: GPL-3.0-or-later
// The editable port list of the device panels: the virtual device, running devsim links, serial ports, recent paths.
#pragma once

#include <QComboBox>
#include <QString>

namespace rehab::widgets {

/// Any path can be typed in (a pseudo-terminal of `rehabctl devsim`, /dev/ttyUSB0); the last ones used are kept in
/// QSettings under `settingsKey`.
class PortCombo : public QComboBox {
    Q_OBJECT
public:
    static constexpr int MaxRecent = 6;

    /// `devsimDevice`: which announced `rehabctl devsim` links to list ("pic18f4520", "wheelchair").
    PortCombo(const QString &settingsKey, const QString &devsimDevice, QWidget *parent = nullptr);

    /// Lists the entries again: the in-process virtual device, running devsim links, serial ports, recent paths.
    void refresh(const QString &virtualLabel, const QString &virtualId);
    /// The port meant: the data of the entry whose text is shown, else the text typed in (trimmed).
    QString selectedPort() const;
    /// Selects the entry whose data is `id`; false when it is not listed.
    bool selectPort(const QString &id);
    /// Puts `port` first among the recent ports (a virtual id is not kept).
    void remember(const QString &port);
    QStringList recentPorts() const;

private:
    QString m_key;
    QString m_devsim;
    QString m_virtualId;
};

} // namespace rehab::widgets
