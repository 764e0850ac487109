// SPDX-License-Identifier: GPL-3.0-or-later
// Blocking helpers for the command line and tests: the DSP link worker run in the caller's thread until each answer.
#pragma once

#include "core/device/dsp_engine.h"
#include "core/device/link_worker.h"

#include <QObject>
#include <QString>

#include <optional>

namespace rehab::device {

/// Each call runs the same DspEngine as the window's link (DspLink), in a small local loop, and returns when the
/// operation ends. Not for the GUI thread: the window uses DspLink.
class DspSession : public QObject {
    Q_OBJECT
public:
    explicit DspSession(QObject *parent = nullptr);

    /// Opens the port (115200 8N1) and exchanges HELLO/IDENTITY; the error when that fails.
    std::optional<QString> open(const QString &portName);
    void close();
    bool isOpen() const { return m_worker.isOpen(); }
    const dsp::IdentityInfo &identity() const { return m_worker.identity(); }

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
    using HashInfo = DspHashInfo;
    std::optional<HashInfo> hashes(QString *error);
    std::optional<QString> setTelemetry(bool enabled);
    /// Writes every value (table order), checks each read-back, commits, re-reads all and compares hashes.
    DspPushResult push(const dsp::ParamValues &values);
    int retries() const { return m_worker.retries(); }

signals:
    void telemetryReceived(const rehab::device::dsp::TelemetrySample &sample);
    void exchanged(const QByteArray &bytes, bool outgoing);
    /// The link reported an error (cable pulled, device gone); at most once per connection.
    void linkFailed(const QString &message);

private:
    DspOpResult run(const DspRequest &request);
    DspOpResult waitForResult();

    DspLinkWorker m_worker;
    std::optional<DspOpResult> m_result;
};

} // namespace rehab::device
