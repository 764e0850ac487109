// SPDX-License-Identifier: GPL-3.0-or-later
// Watching the wheelchair DSP: a telemetry ring with rate, gap and drop counters, parameter-set comparison, frame text.
#pragma once

#include "core/device/dsp_protocol.h"

#include <QString>

#include <cstddef>
#include <optional>
#include <vector>

namespace rehab::device {

/// A telemetry sample and when the host received it (seconds on the host's monotonic clock).
struct TelemetryPoint {
    dsp::TelemetrySample sample;
    double hostTimeS = 0.0;
};

struct TelemetryStats {
    long long received = 0;  ///< samples since the last reset
    long long dropped = 0;   ///< samples missing by the counter field
    long long gaps = 0;      ///< places where the counter skipped (each may drop several samples)
    long long restarts = 0;  ///< the counter went back: the chair restarted (the plots start again)
    double rateHz = 0.0;     ///< arrivals over the last RateWindowS (0 when nothing arrives)
    double silentS = 0.0;    ///< since the last arrival (0 before the first)
    std::optional<std::uint8_t> lastCommand;
    std::uint16_t commandCount = 0;
};

/// The plot columns of the samples in a time window; device time in seconds since the chair's power-up.
struct TelemetryColumns {
    std::vector<double> tS, wheelLeftRadS, refLeftRadS, wheelRightRadS, refRightRadS, dutyLeft, dutyRight, flow, command;
    void clear();
    std::size_t size() const { return tS.size(); }
};

/// A fixed-size ring: adding a sample is O(1) and never allocates; the oldest samples are overwritten.
class TelemetryRecorder {
public:
    static constexpr double RateWindowS = 2.0;
    explicit TelemetryRecorder(std::size_t capacity = 4096);

    void reset();
    void add(const dsp::TelemetrySample &sample, double hostTimeS);
    std::size_t size() const { return m_size; }
    std::size_t capacity() const { return m_ring.size(); }
    /// 0 is the oldest kept sample.
    const TelemetryPoint &at(std::size_t i) const;
    TelemetryStats stats(double nowHostS) const;
    /// The samples whose device time is within windowS of the newest one; reuses the columns' storage.
    void window(double windowS, TelemetryColumns &out) const;

private:
    std::vector<TelemetryPoint> m_ring;
    std::size_t m_head = 0; ///< where the next sample goes
    std::size_t m_size = 0;
    TelemetryStats m_stats;
    std::optional<std::uint32_t> m_lastCounter;
    double m_firstHostS = 0.0;
    double m_lastHostS = 0.0;
};

/// One parameter of the workbench's set next to the chair's.
struct ParamComparisonRow {
    const dsp::ParamSpec *spec = nullptr;
    double document = 0.0; ///< as the chair would hold it (float32 for F32)
    double device = 0.0;
    bool differs = false;
};
struct ParamComparison {
    std::vector<ParamComparisonRow> rows;
    int differences = 0;
    QString error; ///< the sets are not of the table's size
};
ParamComparison compareParamSets(const dsp::ParamValues &document, const dsp::ParamValues &device);

/// "HELLO", "WRITE", "TELEMETRY_DATA", ... or "0x42".
QString msgTypeName(std::uint8_t type);
/// One console line for a frame: its type, sequence and bytes in hex.
QString frameConsoleLine(const dsp::Frame &frame);

} // namespace rehab::device
