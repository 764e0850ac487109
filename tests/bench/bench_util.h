// SPDX-License-Identifier: GPL-3.0-or-later
// What the device-link and telemetry benchmarks both print: a percentile of their timings and the machine's load.
#pragma once

#include <QByteArray>
#include <QFile>

#include <algorithm>
#include <vector>

namespace rehab::bench {

/// The sample at fraction p (0..1) of the sorted values, rounded to the nearest index; 0 when there are none.
inline double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

/// The one-minute load average, as /proc/loadavg has it ("?" where it cannot be read).
inline QByteArray loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    return f.open(QIODevice::ReadOnly) ? f.readAll().split(' ').first() : QByteArray("?");
}

} // namespace rehab::bench
