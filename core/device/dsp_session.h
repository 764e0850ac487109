// SPDX-License-Identifier: GPL-3.0-or-later
// The host side of the wheelchair DSP protocol over a SerialLink: handshake, read, write with read-back, commit, telemetry.
#pragma once

#include "core/device/dsp_protocol.h"
#include "core/device/serial_link.h"

#include <QObject>
#include <QString>

#include <optional>
#include <vector>

namespace rehab::device {

/// One parameter of a push: what was sent, what the device now holds, and whether that is what was meant.
struct DspParamCheck {
    std::uint8_t id = 0;
    QString key;
    double sent = 0.0;
    double held = 0.0;
    std::uint8_t status = 0;
    bool ok = false;
};

struct DspPushResult {
    bool verified = false;          ///< every read-back matched, committed, re-read and hashes equal
    QString error;                  ///< what went wrong and what to do, when not verified
    std::vector<DspParamCheck> checks;
    bool committed = false;
    std::uint32_t expectedHash = 0; ///< computed on the host from the values sent
    std::uint32_t flashHash = 0;    ///< reported by the device after the commit
    int retries = 0;
};

class DspSession : public QObject {
    Q_OBJECT
public:
    explicit DspSession(QObject *parent = nullptr);

    /// Opens the port (115200 8N1) and exchanges HELLO/IDENTITY; the error when that fails.
    std::optional<QString> open(const QString &portName);
    void close();
    bool isOpen() const { return m_link.isOpen(); }
    const dsp::IdentityInfo &identity() const { return m_identity; }

    struct ValueResult {
        std::optional<dsp::ValueReply> value;
        QString error;
    };
    ValueResult readParam(std::uint8_t id);
    ValueResult writeParam(std::uint8_t id, double value);
    /// Every parameter in table order, or the error.
    std::optional<dsp::ParamValues> readAll(QString *error);
    /// Commits RAM to flash; the hash the device reports for the flash set.
    std::optional<std::uint32_t> commit(QString *error);
    struct HashInfo {
        std::uint32_t ram = 0;
        std::uint32_t flash = 0;
        bool dirty = false;
    };
    std::optional<HashInfo> hashes(QString *error);
    std::optional<QString> setTelemetry(bool enabled);
    /// Writes every value (table order), checks each read-back, commits, re-reads all and compares hashes.
    DspPushResult push(const dsp::ParamValues &values);
    /// Runs the event loop for ms, delivering telemetry.
    void pump(int ms);
    int retries() const { return m_retries; }

signals:
    void telemetryReceived(const rehab::device::dsp::TelemetrySample &sample);
    void exchanged(const QByteArray &bytes, bool outgoing);
    /// The link reported an error (cannot open, cable pulled, device gone); at most once per connection.
    void linkFailed(const QString &message);

private:
    struct Reply {
        std::optional<dsp::Frame> frame;
        QString error;
    };
    /// Sends one request and waits for its answer (same sequence number), retrying on silence or a line error.
    Reply transact(dsp::MsgType type, const QByteArray &payload, dsp::MsgType expected);
    void onBytes(const QByteArray &bytes);

    SerialLink m_link;
    dsp::FrameDecoder m_decoder;
    dsp::IdentityInfo m_identity;
    std::uint8_t m_seq = 0;
    std::vector<dsp::Frame> m_inbox;
    QString m_linkError;
    int m_retries = 0;
};

} // namespace rehab::device
