// SPDX-License-Identifier: GPL-3.0-or-later
// The batch's loop kernel: eight plants of one order in SIMD lanes, each lane bit for bit the single simulation.
//
// Every lane performs the IEEE operations of runLanes() in loop_simulator.cpp, in the same order, in the same
// precision (the plant in double, the controller in float or double): GCC's vector extensions map them one to one
// onto packed instructions, no operation is fused (the project builds with -ffp-contract=off, and the AVX2 clone
// does not enable FMA), and a branch of the scalar loop becomes a select under a mask. The kernel is compiled
// twice (target_clones): AVX2, and the baseline x86-64 (SSE2) chosen at run time.
#include "core/control/loop_lanes.h"

#include "core/control/quantizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

// The helpers below take and return vectors by value; all of them are inlined into the kernel (always_inline, in an
// anonymous namespace), so no call ever passes a vector across a function boundary whose ABI the warning is about.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rehab::control::detail {

namespace {
constexpr double DivergenceLimit = 1e12; // as loop_simulator.cpp
/// Codes computed in 32-bit lanes: converters up to this many bits, scaled values below 2^FastBits in magnitude.
/// Anything else (a lane running away, a converter of more bits) takes the scalar functions of quantizer.h.
constexpr int FastBits = 29;

using D8 = double __attribute__((vector_size(64)));
using L8 = std::int64_t __attribute__((vector_size(64))); // masks of double comparisons
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32))); // masks of float comparisons, and codes

template <typename Real>
struct Lanes;
template <>
struct Lanes<float> {
    using V = F8;
    using M = I8;
};
template <>
struct Lanes<double> {
    using V = D8;
    using M = L8;
};

template <typename V, typename S>
[[gnu::always_inline]] inline V splat(S s)
{
    V v;
    for (int l = 0; l < LaneCount; ++l)
        v[l] = s;
    return v;
}

template <typename M>
[[gnu::always_inline]] inline bool anySet(const M &m)
{
    auto r = m[0];
    for (int l = 1; l < LaneCount; ++l)
        r |= m[l];
    return r != 0;
}

template <typename M>
[[gnu::always_inline]] inline bool allSet(const M &m)
{
    auto r = m[0];
    for (int l = 1; l < LaneCount; ++l)
        r &= m[l];
    return r != 0;
}

/// std::clamp(v, lo, hi) lane by lane: v < lo ? lo : (hi < v ? hi : v) (a NaN stays).
template <typename V>
[[gnu::always_inline]] inline V clampLanes(const V &v, const V &lo, const V &hi)
{
    return v < lo ? lo : (hi < v ? hi : v);
}

/// A converter's constants, as loop_simulator.cpp's Converter holds them.
struct Codes {
    bool enabled;
    double lowV;
    double lsbV;
    std::int64_t codeCount;
    std::int64_t codeOffset;
    Rounding rounding;
    Overflow overflow;
    bool fast; ///< codes and offset fit the 32-bit lanes

    explicit Codes(const ConverterSpec &s)
        : enabled(s.enabled), lowV(s.lowV), lsbV(s.lsbV()), codeCount(s.codeCount()), codeOffset(s.codeOffset),
          rounding(s.rounding), overflow(s.overflow),
          fast(s.bits <= FastBits && s.codeOffset > -(1 << FastBits) && s.codeOffset < (1 << FastBits))
    {
    }
};

/// fitCode(roundToCode(scaled, rounding) + offset, ...) in every lane, when every scaled value is below 2^FastBits
/// in magnitude (or NaN, whose code roundToCode makes 0); false, with nothing written, otherwise.
[[gnu::always_inline]] inline bool codesInLanes(const D8 &scaled, const Codes &c, std::int32_t offset, I8 &code, I8 &overflowed)
{
    const D8 s = scaled == scaled ? scaled : splat<D8>(0.0);
    constexpr double Bound = double(1 << FastBits);
    if (!allSet((s < Bound) & (s > -Bound)))
        return false;
    const I8 truncated = __builtin_convertvector(s, I8); // toward zero, exact: |s| < 2^29
    I8 raw = truncated;
    if (c.rounding == Rounding::Floor) {
        raw = truncated + __builtin_convertvector(s < __builtin_convertvector(truncated, D8), I8); // -1 where below
    } else if (c.rounding == Rounding::Nearest) {
        const D8 fraction = s - __builtin_convertvector(truncated, D8); // exact
        raw = truncated - __builtin_convertvector(fraction >= 0.5, I8) + __builtin_convertvector(fraction <= -0.5, I8);
    }
    raw = raw + offset;
    const std::int32_t count = static_cast<std::int32_t>(c.codeCount);
    overflowed = (raw < 0) | (raw >= count);
    if (c.overflow == Overflow::Clamp)
        code = raw < 0 ? splat<I8>(0) : (raw >= count ? splat<I8>(count - 1) : raw);
    else
        code = raw & (count - 1);
    return true;
}

template <typename Real, int Order>
[[gnu::always_inline]] inline void kernel(const LaneBlock &p, const LoopConfig &cfg, LaneOutput &out)
{
    using R8 = typename Lanes<Real>::V;
    using RM = typename Lanes<Real>::M;
    constexpr int Width = Order > 0 ? Order : LaneMaxOrder;
    const int n = Order > 0 ? Order : p.n;
    const std::size_t count = cfg.sampleCount();

    // The constants exactly as runLanes() computes them.
    const Real ts = static_cast<Real>(cfg.samplingTimeS);
    const Real kp = static_cast<Real>(cfg.gains.kp);
    const Real ki = static_cast<Real>(cfg.gains.ki);
    const Real kd = static_cast<Real>(cfg.gains.kd);
    const Real kdOverTs = kd / ts;
    const Real setpoint = static_cast<Real>(cfg.setpoint);
    const bool onMeasurement = cfg.derivative == DerivativeOn::Measurement;
    const Codes adc(cfg.adc);
    const Codes dac(cfg.dac);
    const Real adcScale = static_cast<Real>(cfg.adc.rangeV()) / static_cast<Real>(cfg.adc.codeCount());
    const Real dacCodes = static_cast<Real>(cfg.dac.codeCount());
    const Real dacRange = static_cast<Real>(cfg.dac.rangeV());
    const bool limited = cfg.outputLimitMinV || cfg.outputLimitMaxV;
    const Real limitMin = static_cast<Real>(cfg.outputLimitMinV.value_or(-HUGE_VAL));
    const Real limitMax = static_cast<Real>(cfg.outputLimitMaxV.value_or(HUGE_VAL));
    const AntiWindup antiWindup = cfg.antiWindup;
    const Real trackingGain = static_cast<Real>(cfg.samplingTimeS / effectiveTrackingTime(cfg));
    const double *const profile = cfg.setpointProfile.data();
    const std::size_t profileLast = cfg.setpointProfile.empty() ? 0 : cfg.setpointProfile.size() - 1;
    const bool hasProfile = !cfg.setpointProfile.empty();
    const double *const inputGain = cfg.plantInputGain.data();
    const std::size_t inputGainLast = cfg.plantInputGain.empty() ? 0 : cfg.plantInputGain.size() - 1;
    const bool hasInputGain = !cfg.plantInputGain.empty();
    const bool saturates = cfg.actuatorMinV || cfg.actuatorMaxV;
    const D8 uMin = splat<D8>(cfg.actuatorMinV.value_or(-HUGE_VAL));
    const D8 uMax = splat<D8>(cfg.actuatorMaxV.value_or(HUGE_VAL));
    const bool dacWraps = cfg.dac.overflow == Overflow::Wrap;

    const D8 adcLow = splat<D8>(adc.lowV), adcLsb = splat<D8>(adc.lsbV);
    const D8 dacLow = splat<D8>(dac.lowV), dacLsb = splat<D8>(dac.lsbV);
    const std::int32_t adcOffset = static_cast<std::int32_t>(adc.codeOffset);
    const std::int32_t dacOffset = static_cast<std::int32_t>(dac.codeOffset);

    // The plants in registers (or the stack, for the larger orders).
    D8 a[Width * Width], b[Width], c[Width];
    for (int i = 0; i < n; ++i) {
        std::memcpy(&b[i], p.b[i], sizeof(D8));
        std::memcpy(&c[i], p.c[i], sizeof(D8));
        for (int j = 0; j < n; ++j)
            std::memcpy(&a[i * n + j], p.a[i * n + j], sizeof(D8));
    }
    D8 d;
    std::memcpy(&d, p.d, sizeof(D8));

    out.y.resize(count * LaneCount);
    out.u.resize(count * LaneCount);
    out.end.fill(count);
    L8 dacWrapCount = splat<L8>(std::int64_t{0});
    L8 saturationCount = splat<L8>(std::int64_t{0});

    D8 x[Width];
    for (int i = 0; i < Width; ++i)
        x[i] = splat<D8>(0.0);
    D8 applied = splat<D8>(0.0);
    R8 sensor = splat<R8>(Real(0)), error = splat<R8>(Real(0)), integral = splat<R8>(Real(0));
    L8 alive = splat<L8>(std::int64_t{-1});

    for (std::size_t k = 0; k < count; ++k) {
        D8 y = d * applied;
        for (int i = 0; i < n; ++i)
            y += c[i] * x[i];
        const D8 magnitude = y < 0.0 ? -y : y;
        const L8 diverging = alive & ~(magnitude < DivergenceLimit); // NaN diverges
        if (anySet(diverging)) [[unlikely]] {
            for (int l = 0; l < LaneCount; ++l) {
                if (!diverging[l])
                    continue;
                out.end[static_cast<std::size_t>(l)] = k;
                for (int i = 0; i < n; ++i)
                    x[i][l] = 0.0; // what the lane computes from here on is thrown away; keep it finite
                applied[l] = 0.0;
                integral[l] = 0;
                y[l] = 0.0;
            }
            alive &= ~diverging;
            if (!anySet(alive))
                break;
        }

        // A/D: the hardware converts, the firmware rescales the code.
        const R8 sensorPrev = sensor;
        if (adc.enabled) {
            const D8 scaled = (y - adcLow) / adcLsb;
            I8 code = splat<I8>(0), overflowed = splat<I8>(0);
            if (adc.fast && codesInLanes(scaled, adc, 0, code, overflowed)) [[likely]] {
                sensor = __builtin_convertvector(code - adcOffset, R8) * adcScale;
            } else {
                for (int l = 0; l < LaneCount; ++l) {
                    const CodeResult r = fitCode(roundToCode(scaled[l], adc.rounding), adc.codeCount, adc.overflow);
                    sensor[l] = static_cast<Real>(r.code - adc.codeOffset) * adcScale;
                }
            }
        } else {
            sensor = __builtin_convertvector(y, R8);
        }

        // The PID law (thesis eqs. 2.9-2.14), operand order as in the firmware listing.
        const R8 reference = splat<R8>(hasProfile ? static_cast<Real>(profile[std::min(k, profileLast)]) : setpoint);
        const R8 errorPrev = error;
        error = reference - sensor;
        const R8 derivative = onMeasurement ? kdOverTs * (sensorPrev - sensor) : kdOverTs * (error - errorPrev);
        const R8 integralBefore = integral;
        integral = integral + ki * error * ts;
        const R8 proportional = kp * error;
        R8 u = proportional + integral + derivative;
        if (limited) {
            const R8 held = clampLanes(u, splat<R8>(limitMin), splat<R8>(limitMax));
            const RM differs = held != u;
            if (antiWindup == AntiWindup::ConditionalIntegration)
                integral = (differs & ((u > held) == (error > Real(0)))) ? integralBefore : integral;
            else if (antiWindup == AntiWindup::BackCalculation)
                integral = differs ? integral + (held - u) * trackingGain : integral;
            u = held;
        }

        // D/A: the firmware scales and truncates; codes out of range wrap (or are clamped).
        D8 output;
        if (dac.enabled) {
            const R8 scaledR = u * dacCodes / dacRange;
            const D8 scaled = __builtin_convertvector(scaledR, D8);
            I8 code = splat<I8>(0), overflowed = splat<I8>(0);
            L8 over = splat<L8>(std::int64_t{0});
            if (dac.fast && codesInLanes(scaled, dac, dacOffset, code, overflowed)) [[likely]] {
                output = dacLow + __builtin_convertvector(code, D8) * dacLsb;
                over = __builtin_convertvector(overflowed, L8);
            } else {
                for (int l = 0; l < LaneCount; ++l) {
                    const CodeResult r = fitCode(roundToCode(scaled[l], dac.rounding) + dac.codeOffset, dac.codeCount,
                                                 dac.overflow);
                    over[l] = r.overflowed ? -1 : 0;
                    output[l] = dac.lowV + static_cast<double>(r.code) * dac.lsbV;
                }
            }
            if (dacWraps)
                dacWrapCount -= over & alive;
            else
                saturationCount -= over & alive;
        } else {
            output = __builtin_convertvector(u, D8);
        }
        if (saturates) {
            const D8 clamped = clampLanes(output, uMin, uMax);
            saturationCount -= (clamped != output) & alive;
            output = clamped;
        }
        applied = output;
        const D8 uOut = __builtin_convertvector(u, D8);
        std::memcpy(&out.y[k * LaneCount], &y, sizeof(D8));
        std::memcpy(&out.u[k * LaneCount], &uOut, sizeof(D8));

        const D8 input = hasInputGain ? output * inputGain[std::min(k, inputGainLast)] : output;
        D8 next[Width];
        for (int i = 0; i < n; ++i) {
            D8 acc = b[i] * input;
            for (int j = 0; j < n; ++j)
                acc += a[i * n + j] * x[j];
            next[i] = acc;
        }
        for (int i = 0; i < n; ++i)
            x[i] = next[i];
    }
    for (int l = 0; l < LaneCount; ++l) {
        out.dacWrap[static_cast<std::size_t>(l)] = static_cast<std::size_t>(dacWrapCount[l]);
        out.saturation[static_cast<std::size_t>(l)] = static_cast<std::size_t>(saturationCount[l]);
    }
}

template <typename Real>
[[gnu::always_inline]] inline void byOrder(const LaneBlock &block, const LoopConfig &config, LaneOutput &out)
{
    switch (block.n) {
    case 1: return kernel<Real, 1>(block, config, out);
    case 2: return kernel<Real, 2>(block, config, out);
    case 3: return kernel<Real, 3>(block, config, out);
    case 4: return kernel<Real, 4>(block, config, out);
    default: return kernel<Real, 0>(block, config, out);
    }
}

__attribute__((target_clones("avx2", "default"))) void runFloat(const LaneBlock &block, const LoopConfig &config,
                                                                 LaneOutput &out)
{
    byOrder<float>(block, config, out);
}

__attribute__((target_clones("avx2", "default"))) void runDouble(const LaneBlock &block, const LoopConfig &config,
                                                                  LaneOutput &out)
{
    byOrder<double>(block, config, out);
}
} // namespace

void LaneBlock::set(int lane, const StateSpace &plant)
{
    const std::size_t l = static_cast<std::size_t>(lane);
    n = plant.order();
    for (int i = 0; i < n; ++i) {
        b[i][l] = plant.b(i);
        c[i][l] = plant.c(i);
        for (int j = 0; j < n; ++j)
            a[i * n + j][l] = plant.a(i, j);
    }
    d[l] = plant.d;
}

const char *laneKernelTarget()
{
    return __builtin_cpu_supports("avx2") ? "avx2" : "default";
}

void runLaneBlock(const LaneBlock &block, const LoopConfig &config, LaneOutput &out)
{
    if (config.arithmetic == Arithmetic::Float32)
        runFloat(block, config, out);
    else
        runDouble(block, config, out);
}

} // namespace rehab::control::detail
