// SPDX-License-Identifier: GPL-3.0-or-later
// Device links off the GUI thread: a worker that owns the port and the protocol engine, and the front objects the UI uses.
#include "core/device/link_worker.h"

#include <QFileInfo>
#include <QTimer>

namespace rehab::device {

using namespace rehab::device::dsp;

namespace {
void registerLinkTypes()
{
    qRegisterMetaType<rehab::device::DspOpResult>();
    qRegisterMetaType<rehab::device::dsp::TelemetrySample>();
    qRegisterMetaType<rehab::device::Pic18PushResult>();
    qRegisterMetaType<rehab::device::Pic18ReadResult>();
}

QString opKey(DspRequest::Op op)
{
    switch (op) {
    case DspRequest::Op::Hello: return QStringLiteral("connect");
    case DspRequest::Op::ReadParam: return QStringLiteral("read-parameter");
    case DspRequest::Op::WriteParam: return QStringLiteral("write-parameter");
    case DspRequest::Op::ReadAll: return QStringLiteral("read");
    case DspRequest::Op::Commit: return QStringLiteral("commit");
    case DspRequest::Op::Hashes: return QStringLiteral("hashes");
    case DspRequest::Op::Telemetry: return QStringLiteral("telemetry");
    case DspRequest::Op::Push: return QStringLiteral("push");
    }
    return QString();
}
} // namespace

// --- DspLinkWorker ------------------------------------------------------------------------------------------

DspLinkWorker::DspLinkWorker(QObject *parent)
    : QObject(parent)
    , m_link(new SerialLink(this))
    , m_tick(new QTimer(this))
{
    m_tick->setInterval(TickMs);
    m_tick->setTimerType(Qt::PreciseTimer);
    connect(m_tick, &QTimer::timeout, this, &DspLinkWorker::onTick);
    connect(m_link, &SerialLink::bytesReceived, this, &DspLinkWorker::onBytes);
    connect(m_link, &SerialLink::errorOccurred, this, &DspLinkWorker::onLinkError);
    m_clock.start();
}

DspLinkWorker::~DspLinkWorker()
{
    m_tick->stop();
    m_link->disconnect(this);
    m_link->close();
}

bool DspLinkWorker::isOpen() const
{
    return m_link->isOpen();
}

void DspLinkWorker::open(const SerialSettings &settings)
{
    close();
    m_linkError.clear();
    m_connected = false;
    m_failReported = false;
    m_identity = IdentityInfo{};
    SerialSettings s = settings;
    // QSerialPort reads a bare name as /dev/NAME; a relative path that exists here (a virtual chair's link) is meant.
    const QFileInfo local(settings.portName);
    if (local.isRelative() && local.exists())
        s.portName = local.absoluteFilePath();
    if (!m_link->open(s)) {
        DspOpResult r;
        r.op = DspRequest::Op::Hello;
        r.error = m_link->lastError();
        emit opFinished(r);
        return;
    }
    m_tick->start();
    DspRequest hello;
    hello.op = DspRequest::Op::Hello;
    hello.portLabel = settings.portName;
    m_engine.start(hello, m_clock.elapsed());
    afterEngine();
}

void DspLinkWorker::close()
{
    m_tick->stop();
    if (m_engine.busy())
        m_engine.onLinkLost(tr("the port was closed"), m_clock.elapsed());
    (void)m_engine.takeResult();
    (void)m_engine.takeOutgoing();
    m_connected = false;
    m_link->close();
}

void DspLinkWorker::start(const DspRequest &request)
{
    if (!m_link->isOpen() || m_engine.busy()) {
        DspOpResult r;
        r.op = request.op;
        r.error = m_engine.busy() ? tr("the link is busy with another request")
                                  : (m_linkError.isEmpty() ? tr("the port is not open") : m_linkError);
        r.push.error = r.error;
        emit opFinished(r);
        return;
    }
    m_lastProgress = -1;
    m_engine.start(request, m_clock.elapsed());
    afterEngine();
}

QString DspLinkWorker::shutdown()
{
    m_engine.cancel(m_clock.elapsed());
    const QString state = m_engine.deviceStateText();
    afterEngine();
    close();
    return state;
}

void DspLinkWorker::onBytes(const QByteArray &bytes)
{
    emit exchanged(bytes, false);
    m_engine.onBytes(bytes, m_clock.elapsed());
    afterEngine();
}

void DspLinkWorker::onLinkError(const QString &message)
{
    m_linkError = message;
    m_engine.onLinkLost(message, m_clock.elapsed());
    afterEngine();
    const bool report = m_connected && !m_failReported;
    m_connected = false;
    m_tick->stop();
    if (report) {
        m_failReported = true;
        emit linkFailed(message);
    }
}

void DspLinkWorker::onTick()
{
    m_engine.onTick(m_clock.elapsed());
    afterEngine();
}

void DspLinkWorker::afterEngine()
{
    if (m_inAfterEngine)
        return; // the outer call finishes the job
    m_inAfterEngine = true;
    const QByteArray out = m_engine.takeOutgoing();
    if (!out.isEmpty()) {
        emit exchanged(out, true);
        if (!m_link->write(out))
            m_engine.onLinkLost(m_link->lastError(), m_clock.elapsed());
    }
    if (m_engine.busy() && m_engine.op() == DspRequest::Op::Push && m_engine.pushDone() != m_lastProgress) {
        m_lastProgress = m_engine.pushDone();
        emit progress(m_lastProgress, DspEngine::pushTotal());
    }
    std::optional<DspOpResult> r = m_engine.takeResult();
    if (r && r->op == DspRequest::Op::Hello) {
        if (r->identity && r->ok) {
            m_identity = *r->identity;
            m_connected = true;
        } else {
            m_tick->stop();
            m_link->close();
        }
    }
    m_inAfterEngine = false;
    // The answer first: telemetry that came after TELEMETRY's ACK belongs to the recording it starts.
    if (r)
        emit opFinished(*r);
    for (const TelemetrySample &s : m_engine.takeTelemetry())
        emit telemetryReceived(s);
}

// --- DspLink ------------------------------------------------------------------------------------------------

DspLink::DspLink(QObject *parent)
    : QObject(parent)
{
    registerLinkTypes();
    m_thread.setObjectName(QStringLiteral("dsp-link"));
    m_worker = new DspLinkWorker;
    m_worker->moveToThread(&m_thread);
    connect(m_worker, &DspLinkWorker::opFinished, this, &DspLink::onOpFinished);
    connect(m_worker, &DspLinkWorker::progress, this, &DspLink::progress);
    connect(m_worker, &DspLinkWorker::telemetryReceived, this, &DspLink::telemetryReceived);
    connect(m_worker, &DspLinkWorker::exchanged, this, &DspLink::exchanged);
    connect(m_worker, &DspLinkWorker::linkFailed, this, [this](const QString &m) {
        m_open = false;
        emit linkFailed(m);
    });
    m_thread.start();
}

DspLink::~DspLink()
{
    shutdown();
}

void DspLink::connectTo(const SerialSettings &settings)
{
    if (!m_worker || m_busy)
        return;
    m_busy = true;
    m_op = DspRequest::Op::Hello;
    m_open = false;
    QMetaObject::invokeMethod(m_worker, [w = m_worker, settings] { w->open(settings); }, Qt::QueuedConnection);
}

void DspLink::disconnectFrom()
{
    m_open = false;
    m_busy = false;
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, [w = m_worker] { w->close(); }, Qt::QueuedConnection);
}

bool DspLink::start(const DspRequest &request)
{
    if (!m_worker || m_busy || !m_open)
        return false;
    m_busy = true;
    m_op = request.op;
    QMetaObject::invokeMethod(m_worker, [w = m_worker, request] { w->start(request); }, Qt::QueuedConnection);
    return true;
}

LinkShutdown DspLink::shutdown()
{
    LinkShutdown s;
    if (!m_worker)
        return s;
    s.wasBusy = m_busy;
    s.operation = m_busy ? opKey(m_op) : QString();
    m_worker->disconnect(this);
    QString stage;
    QString state;
    QMetaObject::invokeMethod(
        m_worker,
        [w = m_worker, &stage, &state] {
            stage = w->stageKey();
            state = w->shutdown();
        },
        Qt::BlockingQueuedConnection);
    s.stage = stage;
    s.deviceState = state;
    m_thread.quit();
    m_thread.wait();
    delete m_worker;
    m_worker = nullptr;
    m_open = false;
    m_busy = false;
    return s;
}

void DspLink::onOpFinished(const DspOpResult &r)
{
    m_busy = false;
    if (r.op == DspRequest::Op::Hello) {
        m_open = r.ok;
        if (r.identity)
            m_identity = *r.identity;
    }
    emit opFinished(r);
}

// --- Pic18Link ----------------------------------------------------------------------------------------------

Pic18Link::Pic18Link(QObject *parent)
    : QObject(parent)
{
    registerLinkTypes();
    m_thread.setObjectName(QStringLiteral("pic18-link"));
    m_session = new Pic18Session;
    m_session->moveToThread(&m_thread);
    connect(m_session, &Pic18Session::progress, this, &Pic18Link::progress);
    connect(m_session, &Pic18Session::exchanged, this, &Pic18Link::exchanged);
    connect(m_session, &Pic18Session::pushFinished, this, [this](const Pic18PushResult &r) {
        m_busy = false;
        m_pushing = false;
        emit pushFinished(r);
    });
    connect(m_session, &Pic18Session::readFinished, this, [this](const Pic18ReadResult &r) {
        m_busy = false;
        emit readFinished(r);
    });
    m_thread.start();
}

Pic18Link::~Pic18Link()
{
    shutdown();
}

void Pic18Link::startPush(const SerialSettings &settings, const Pic18Config &config, const Pic18ProtocolOptions &options)
{
    if (!m_session || m_busy)
        return;
    m_busy = true;
    m_pushing = true;
    QMetaObject::invokeMethod(m_session, [s = m_session, settings, config, options] { s->startPush(settings, config, options); },
                              Qt::QueuedConnection);
}

void Pic18Link::startRead(const SerialSettings &settings, int timeoutMs)
{
    if (!m_session || m_busy)
        return;
    m_busy = true;
    m_pushing = false;
    QMetaObject::invokeMethod(m_session, [s = m_session, settings, timeoutMs] { s->startRead(settings, timeoutMs); },
                              Qt::QueuedConnection);
}

void Pic18Link::cancel()
{
    if (m_session && m_busy)
        QMetaObject::invokeMethod(m_session, [s = m_session] { s->cancel(); }, Qt::QueuedConnection);
}

LinkShutdown Pic18Link::shutdown()
{
    LinkShutdown out;
    if (!m_session)
        return out;
    out.wasBusy = m_busy;
    out.operation = m_busy ? (m_pushing ? QStringLiteral("push") : QStringLiteral("read")) : QString();
    m_session->disconnect(this);
    std::optional<Pic18PushResult> push;
    QMetaObject::invokeMethod(
        m_session,
        [s = m_session, &push] {
            if (!s->busy())
                return;
            const auto c = QObject::connect(s, &Pic18Session::pushFinished, s, [&push](const Pic18PushResult &r) { push = r; },
                                            Qt::DirectConnection);
            s->cancel();
            QObject::disconnect(c);
        },
        Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
    delete m_session;
    m_session = nullptr;
    m_busy = false;
    if (push) {
        out.picPush = push;
        out.stage = push->outcome == Pic18PushResult::Outcome::Cancelled ? QStringLiteral("cancelled") : outcomeKey(push->outcome);
        out.deviceState = push->boardState.isEmpty() ? push->message : push->boardState;
    }
    return out;
}

} // namespace rehab::device
