// SPDX-License-Identifier: GPL-3.0-or-later
// Blocking helpers for the command line and tests: the DSP link worker run in the caller's thread until each answer.
#include "core/device/dsp_session.h"

#include <QEventLoop>

namespace rehab::device {

using namespace rehab::device::dsp;

DspSession::DspSession(QObject *parent)
    : QObject(parent)
{
    connect(&m_worker, &DspLinkWorker::opFinished, this, [this](const DspOpResult &r) { m_result = r; });
    connect(&m_worker, &DspLinkWorker::telemetryReceived, this, &DspSession::telemetryReceived);
    connect(&m_worker, &DspLinkWorker::exchanged, this, &DspSession::exchanged);
    connect(&m_worker, &DspLinkWorker::linkFailed, this, &DspSession::linkFailed);
}

DspOpResult DspSession::waitForResult()
{
    if (!m_result) {
        QEventLoop loop;
        const auto c = connect(&m_worker, &DspLinkWorker::opFinished, &loop, &QEventLoop::quit, Qt::QueuedConnection);
        while (!m_result)
            loop.exec();
        disconnect(c);
    }
    DspOpResult r = *m_result;
    m_result.reset();
    return r;
}

std::optional<QString> DspSession::open(const QString &portName)
{
    m_result.reset();
    SerialSettings s;
    s.portName = portName;
    s.baudRate = BaudRate;
    m_worker.open(s);
    const DspOpResult r = waitForResult();
    if (!r.ok)
        return r.error;
    return std::nullopt;
}

void DspSession::close()
{
    m_worker.close();
    m_result.reset();
}

DspOpResult DspSession::run(const DspRequest &request)
{
    m_result.reset();
    m_worker.start(request);
    return waitForResult();
}

DspSession::ValueResult DspSession::readParam(std::uint8_t id)
{
    DspRequest q;
    q.op = DspRequest::Op::ReadParam;
    q.id = id;
    const DspOpResult r = run(q);
    return {r.value, r.error};
}

DspSession::ValueResult DspSession::writeParam(std::uint8_t id, double value)
{
    DspRequest q;
    q.op = DspRequest::Op::WriteParam;
    q.id = id;
    q.value = value;
    const DspOpResult r = run(q);
    return {r.value, r.error};
}

std::optional<ParamValues> DspSession::readAll(QString *error)
{
    DspRequest q;
    q.op = DspRequest::Op::ReadAll;
    q.withHashes = false;
    const DspOpResult r = run(q);
    if (!r.values && error)
        *error = r.error;
    return r.values;
}

std::optional<std::uint32_t> DspSession::commit(QString *error)
{
    DspRequest q;
    q.op = DspRequest::Op::Commit;
    const DspOpResult r = run(q);
    if (!r.flashHash && error)
        *error = r.error;
    return r.flashHash;
}

std::optional<DspSession::HashInfo> DspSession::hashes(QString *error)
{
    DspRequest q;
    q.op = DspRequest::Op::Hashes;
    const DspOpResult r = run(q);
    if (!r.hashes && error)
        *error = r.error;
    return r.hashes;
}

std::optional<QString> DspSession::setTelemetry(bool enabled)
{
    DspRequest q;
    q.op = DspRequest::Op::Telemetry;
    q.enable = enabled;
    const DspOpResult r = run(q);
    if (!r.ok)
        return r.error;
    return std::nullopt;
}

DspPushResult DspSession::push(const ParamValues &values)
{
    DspRequest q;
    q.op = DspRequest::Op::Push;
    q.values = values;
    return run(q).push;
}

} // namespace rehab::device
