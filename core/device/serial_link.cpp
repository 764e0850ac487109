// SPDX-License-Identifier: GPL-3.0-or-later
// A serial link on QSerialPort: settings captured at connect, a bounded receive buffer, one error per connection.
#include "core/device/serial_link.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <QTimer>

Q_LOGGING_CATEGORY(lcDevice, "rehab.device", QtWarningMsg)

namespace rehab::device {

SerialLink::SerialLink(QObject *parent)
    : QObject(parent)
{
}

SerialLink::~SerialLink()
{
    if (m_port)
        m_port->close();
}

bool SerialLink::open(const SerialSettings &settings)
{
    close();
    m_settings = settings;
    m_error.clear();
    m_errorReported = false;
    m_port = new QSerialPort(this);
    m_port->setPortName(settings.portName);
    m_port->setReadBufferSize(settings.maxPendingBytes);
    if (!m_port->open(QIODevice::ReadWrite)) {
        reportError(tr("Cannot open %1: %2. Check the port name and that no other program uses it.")
                        .arg(settings.portName, m_port->errorString()));
        return false;
    }
    if (!m_port->setBaudRate(settings.baudRate) || !m_port->setDataBits(settings.dataBits) || !m_port->setParity(settings.parity)
        || !m_port->setStopBits(settings.stopBits) || !m_port->setFlowControl(settings.flowControl)) {
        reportError(tr("Cannot configure %1 for %2 baud 8N1: %3.").arg(settings.portName).arg(settings.baudRate).arg(m_port->errorString()));
        return false;
    }
    connect(m_port, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
    connect(m_port, &QSerialPort::errorOccurred, this, &SerialLink::onPortError);
    qCDebug(lcDevice) << "connected" << settings.portName << settings.baudRate;
    emit connected();
    return true;
}

void SerialLink::close()
{
    if (!m_port)
        return;
    QSerialPort *port = m_port;
    m_port = nullptr;
    port->disconnect(this);
    const bool wasOpen = port->isOpen();
    port->close();
    port->deleteLater();
    if (wasOpen)
        emit disconnected();
}

bool SerialLink::isOpen() const
{
    return m_port && m_port->isOpen();
}

bool SerialLink::write(const QByteArray &bytes)
{
    if (!isOpen()) {
        reportError(tr("The port is not open."));
        return false;
    }
    if (m_port->write(bytes) != bytes.size()) {
        reportError(tr("Writing to %1 failed: %2.").arg(m_settings.portName, m_port->errorString()));
        return false;
    }
    return true;
}

void SerialLink::onReadyRead()
{
    if (!m_port)
        return;
    const QByteArray bytes = m_port->readAll();
    if (!bytes.isEmpty())
        emit bytesReceived(bytes);
}

void SerialLink::onPortError(QSerialPort::SerialPortError error)
{
    if (error == QSerialPort::NoError || !m_port)
        return;
    if (error == QSerialPort::TimeoutError)
        return; // only reported by the blocking waits, which this link does not use
    const QString what = error == QSerialPort::ResourceError
                             ? tr("%1 disappeared (unplugged, or the board's link was closed)").arg(m_settings.portName)
                             : tr("%1 stopped working (%2); if the adapter was unplugged, plug it in again")
                                   .arg(m_settings.portName, m_port->errorString());
    reportError(what);
    // Leave the event handler before deleting the port.
    QTimer::singleShot(0, this, &SerialLink::close);
}

void SerialLink::reportError(const QString &message)
{
    m_error = message;
    if (m_errorReported)
        return;
    m_errorReported = true;
    qCWarning(lcDevice) << message;
    emit errorOccurred(message);
}

} // namespace rehab::device
