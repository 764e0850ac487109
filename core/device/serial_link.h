// SPDX-License-Identifier: GPL-3.0-or-later
// A serial link on QSerialPort: settings captured at connect, a bounded receive buffer, one error per connection.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QSerialPort>
#include <QString>

namespace rehab::device {

/// Captured when the link opens; changing a copy afterwards does not touch the open port.
struct SerialSettings {
    QString portName; ///< "/dev/ttyUSB0", "COM3", or the path of a virtual board's link
    qint32 baudRate = 9600;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
    int maxPendingBytes = 64 * 1024; ///< receive bytes kept unread at most; beyond it the link reports an error
};

class SerialLink : public QObject {
    Q_OBJECT
public:
    explicit SerialLink(QObject *parent = nullptr);
    ~SerialLink() override;

    /// Opens and configures the port; emits connected() only once the settings are applied.
    bool open(const SerialSettings &settings);
    void close();
    bool isOpen() const;
    const SerialSettings &settings() const { return m_settings; }
    QString lastError() const { return m_error; }
    bool write(const QByteArray &bytes);

signals:
    void connected();
    void bytesReceived(const QByteArray &bytes);
    /// At most once per connection; the link closes itself after it.
    void errorOccurred(const QString &message);
    void disconnected();

private:
    void onReadyRead();
    void onPortError(QSerialPort::SerialPortError error);
    void reportError(const QString &message);

    QSerialPort *m_port = nullptr;
    SerialSettings m_settings;
    QString m_error;
    bool m_errorReported = false;
};

} // namespace rehab::device
