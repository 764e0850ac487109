// SPDX-License-Identifier: GPL-3.0-or-later
// Watching the wheelchair DSP: a telemetry ring with rate, gap and drop counters, parameter-set comparison, frame text.
#include "core/device/dsp_monitor.h"

#include <algorithm>

namespace rehab::device {

using namespace rehab::device::dsp;

void TelemetryColumns::clear()
{
    for (auto *c : {&tS, &wheelLeftRadS, &refLeftRadS, &wheelRightRadS, &refRightRadS, &dutyLeft, &dutyRight, &flow, &command})
        c->clear();
}

TelemetryRecorder::TelemetryRecorder(std::size_t capacity)
    : m_ring(std::max<std::size_t>(capacity, 2))
{
}

void TelemetryRecorder::reset()
{
    m_head = 0;
    m_size = 0;
    m_stats = {};
    m_lastCounter.reset();
}

void TelemetryRecorder::add(const TelemetrySample &sample, double hostTimeS)
{
    if (m_lastCounter) {
        if (sample.counter <= *m_lastCounter) {
            // The chair restarted (or repeated itself): its clock began again, so do the plots.
            ++m_stats.restarts;
            m_head = 0;
            m_size = 0;
        } else if (sample.counter != *m_lastCounter + 1) {
            ++m_stats.gaps;
            m_stats.dropped += (long long)(sample.counter - *m_lastCounter - 1);
        }
    }
    if (m_stats.received == 0)
        m_firstHostS = hostTimeS;
    m_lastCounter = sample.counter;
    m_lastHostS = hostTimeS;
    ++m_stats.received;
    m_stats.lastCommand = sample.command;
    m_stats.commandCount = sample.commandCount;
    m_ring[m_head] = TelemetryPoint{sample, hostTimeS};
    m_head = (m_head + 1) % m_ring.size();
    m_size = std::min(m_size + 1, m_ring.size());
}

const TelemetryPoint &TelemetryRecorder::at(std::size_t i) const
{
    return m_ring[(m_head + m_ring.size() - m_size + i) % m_ring.size()];
}

TelemetryStats TelemetryRecorder::stats(double nowHostS) const
{
    TelemetryStats s = m_stats;
    if (s.received == 0)
        return s;
    s.silentS = std::max(0.0, nowHostS - m_lastHostS);
    const double span = std::min(RateWindowS, nowHostS - m_firstHostS);
    if (span <= 0.0)
        return s;
    std::size_t n = 0;
    for (std::size_t k = m_size; k-- > 0;) {
        if (at(k).hostTimeS <= nowHostS - span)
            break;
        ++n;
    }
    s.rateHz = double(n) / span;
    return s;
}

void TelemetryRecorder::window(double windowS, TelemetryColumns &out) const
{
    out.clear();
    if (m_size == 0)
        return;
    const double newest = at(m_size - 1).sample.timeMs / 1000.0;
    std::size_t first = m_size - 1;
    while (first > 0 && at(first - 1).sample.timeMs / 1000.0 >= newest - windowS)
        --first;
    for (std::size_t k = first; k < m_size; ++k) {
        const TelemetrySample &s = at(k).sample;
        out.tS.push_back(s.timeMs / 1000.0);
        out.wheelLeftRadS.push_back(s.wheelLeftRadS);
        out.refLeftRadS.push_back(s.refLeftRadS);
        out.wheelRightRadS.push_back(s.wheelRightRadS);
        out.refRightRadS.push_back(s.refRightRadS);
        out.dutyLeft.push_back(s.dutyLeft);
        out.dutyRight.push_back(s.dutyRight);
        out.flow.push_back(s.flow);
        out.command.push_back(s.command);
    }
}

ParamComparison compareParamSets(const ParamValues &document, const ParamValues &device)
{
    ParamComparison c;
    const auto &table = paramTable();
    if (document.size() != table.size() || device.size() != table.size()) {
        c.error = QStringLiteral("%1 and %2 values for %3 parameters").arg(document.size()).arg(device.size()).arg(table.size());
        return c;
    }
    for (std::size_t i = 0; i < table.size(); ++i) {
        ParamComparisonRow r{&table[i], representable(table[i].type, document[i]), device[i], false};
        r.differs = r.document != r.device;
        c.differences += r.differs ? 1 : 0;
        c.rows.push_back(r);
    }
    return c;
}

QString msgTypeName(std::uint8_t type)
{
    switch (MsgType(type)) {
    case MsgType::Hello: return QStringLiteral("HELLO");
    case MsgType::Read: return QStringLiteral("READ");
    case MsgType::Write: return QStringLiteral("WRITE");
    case MsgType::Commit: return QStringLiteral("COMMIT");
    case MsgType::GetHash: return QStringLiteral("GET_HASH");
    case MsgType::Telemetry: return QStringLiteral("TELEMETRY");
    case MsgType::Ack: return QStringLiteral("ACK");
    case MsgType::Identity: return QStringLiteral("IDENTITY");
    case MsgType::Value: return QStringLiteral("VALUE");
    case MsgType::Committed: return QStringLiteral("COMMITTED");
    case MsgType::Hash: return QStringLiteral("HASH");
    case MsgType::TelemetryData: return QStringLiteral("TELEMETRY_DATA");
    case MsgType::Nack: return QStringLiteral("NACK");
    }
    return QStringLiteral("0x%1").arg(type, 2, 16, QLatin1Char('0'));
}

QString frameConsoleLine(const Frame &frame)
{
    return QStringLiteral("%1 #%2  %3")
        .arg(msgTypeName(frame.type), -14)
        .arg(frame.seq, 3)
        .arg(QString::fromLatin1(encodeFrame(frame).toHex(' ')));
}

} // namespace rehab::device
