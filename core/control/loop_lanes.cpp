// SPDX-License-Identifier: GPL-3.0-or-later
// The batch's loop kernel: eight plants of one order in SIMD lanes, each lane bit for bit the single simulation.
//
// Every lane performs the IEEE operations of runLanes() in loop_simulator.cpp, in the same order, in the same
// precision (the plant in double, the controller in float or double): GCC's vector extensions map them one to one
// onto packed instructions, no operation is fused (the project builds with -ffp-contract=off, and the AVX2 clone
// does not enable FMA), and a branch of the scalar loop becomes a select under a mask. The kernel is compiled
// twice: for AVX2, and for the baseline x86-64 (SSE2), chosen at run time.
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
/// Codes computed in 32-bit lanes: converters up to this many bits and offsets below 2^FastBits in magnitude.
/// Anything else (a converter of more bits, a wrapping converter fed a lane running away) takes the scalar
/// functions of quantizer.h.
constexpr int FastBits = 29;

/// Four lanes a register set: 4 doubles fill an AVX2 register (a wider vector type has no machine mode there and
/// would live in memory); the kernel runs two such halves of the block side by side, two independent chains.
constexpr int Half = 4;
static_assert(LaneCount == 2 * Half);
using D4 = double __attribute__((vector_size(32)));
using L4 = std::int64_t __attribute__((vector_size(32))); // masks of double comparisons
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16))); // masks of float comparisons, and codes

template <typename Real>
struct Lanes;
template <>
struct Lanes<float> {
    using V = F4;
    using M = I4;
};
template <>
struct Lanes<double> {
    using V = D4;
    using M = L4;
};

template <typename V, typename S>
[[gnu::always_inline]] inline V splat(S s)
{
    V v;
    for (int l = 0; l < Half; ++l)
        v[l] = s;
    return v;
}

/// Whether any lane of a mask is set: two shuffles and two ORs, then one lane read.
template <typename M>
[[gnu::always_inline]] inline bool anySet(const M &m)
{
    M r = m | __builtin_shufflevector(m, m, 2, 3, 0, 1);
    r |= __builtin_shufflevector(r, r, 1, 0, 3, 2);
    return r[0] != 0;
}

// Widening conversions written lane by lane: GCC 12 turns these into one vcvtps2pd / vcvtdq2pd / vpmovsxdq, while
// __builtin_convertvector to a wider vector goes through two halves and the stack.
[[gnu::always_inline]] inline D4 widen(const F4 &v)
{
    return D4{double(v[0]), double(v[1]), double(v[2]), double(v[3])};
}
[[gnu::always_inline]] inline D4 widen(const D4 &v)
{
    return v;
}
[[gnu::always_inline]] inline D4 widen(const I4 &v)
{
    return D4{double(v[0]), double(v[1]), double(v[2]), double(v[3])};
}
[[gnu::always_inline]] inline L4 widenMask(const I4 &m)
{
    return L4{m[0], m[1], m[2], m[3]};
}
/// A code (int32 lanes) in the controller's arithmetic: exact conversions, rounded as static_cast<Real>(int64).
template <typename R4>
[[gnu::always_inline]] inline R4 toReal(const I4 &v)
{
    if constexpr (sizeof(R4) == sizeof(F4))
        return __builtin_convertvector(v, F4);
    else
        return widen(v);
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

/// fitCode(roundToCode(scaled, rounding) + offset, ...) in every lane, in 32-bit lanes; false, with nothing written,
/// when a wrapping converter meets a value of 2^30 codes or more in magnitude (its low bits need the whole code).
/// A clamping converter needs no such check: beyond +/-2^30 every code is out of range on the same side (the
/// offset and the code count are below 2^29), so the value is clamped there first. A NaN gives code 0, as in
/// roundToCode.
[[gnu::always_inline]] inline bool codesInLanes(const D4 &scaled, const Codes &c, std::int32_t offset, I4 &code,
                                                I4 &overflowed)
{
    constexpr double Bound = double(1 << (FastBits + 1));
    const D4 finite = scaled == scaled ? scaled : splat<D4>(0.0);
    if (c.overflow == Overflow::Wrap && anySet((finite >= Bound) | (finite <= -Bound))) [[unlikely]]
        return false;
    const D4 s = clampLanes(finite, splat<D4>(-Bound), splat<D4>(Bound));
    const I4 truncated = __builtin_convertvector(s, I4); // toward zero, exact: |s| <= 2^30
    I4 raw = truncated;
    // roundToCode's adjustments of the truncated code, made on its (exact) double and converted back
    if (c.rounding == Rounding::Floor) {
        const D4 t = widen(truncated);
        raw = __builtin_convertvector(s < t ? t - 1.0 : t, I4);
    } else if (c.rounding == Rounding::Nearest) {
        const D4 t = widen(truncated);
        const D4 fraction = s - t; // exact; halves go away from zero
        raw = __builtin_convertvector(fraction >= 0.5 ? t + 1.0 : (fraction <= -0.5 ? t - 1.0 : t), I4);
    }
    raw = raw + offset; // |raw| < 2^30 + 2^29
    const std::int32_t count = static_cast<std::int32_t>(c.codeCount);
    overflowed = (raw < 0) | (raw >= count);
    if (c.overflow == Overflow::Clamp)
        code = raw < 0 ? splat<I4>(0) : (raw >= count ? splat<I4>(count - 1) : raw);
    else
        code = raw & (count - 1);
    return true;
}

/// The constants of the loop, exactly as runLanes() computes them.
template <typename Real>
struct Constants {
    Real ts, kp, ki, kd, kdOverTs, setpoint;
    bool onMeasurement;
    Codes adc, dac;
    Real adcScale, dacCodes, dacRange;
    bool limited;
    Real limitMin, limitMax;
    AntiWindup antiWindup;
    Real trackingGain;
    const double *profile;
    std::size_t profileLast;
    bool hasProfile;
    const double *inputGain;
    std::size_t inputGainLast;
    bool hasInputGain;
    bool saturates;
    double uMin, uMax;
    bool dacWraps;
    bool mapped;

    explicit Constants(const LoopConfig &cfg)
        : ts(static_cast<Real>(cfg.samplingTimeS)), kp(static_cast<Real>(cfg.gains.kp)),
          ki(static_cast<Real>(cfg.gains.ki)), kd(static_cast<Real>(cfg.gains.kd)), kdOverTs(kd / ts),
          setpoint(static_cast<Real>(cfg.setpoint)), onMeasurement(cfg.derivative == DerivativeOn::Measurement),
          adc(cfg.adc), dac(cfg.dac),
          adcScale(static_cast<Real>(cfg.adc.rangeV()) / static_cast<Real>(cfg.adc.codeCount())),
          dacCodes(static_cast<Real>(cfg.dac.codeCount())), dacRange(static_cast<Real>(cfg.dac.rangeV())),
          limited(cfg.outputLimitMinV || cfg.outputLimitMaxV),
          limitMin(static_cast<Real>(cfg.outputLimitMinV.value_or(-HUGE_VAL))),
          limitMax(static_cast<Real>(cfg.outputLimitMaxV.value_or(HUGE_VAL))), antiWindup(cfg.antiWindup),
          trackingGain(static_cast<Real>(cfg.samplingTimeS / effectiveTrackingTime(cfg))),
          profile(cfg.setpointProfile.data()),
          profileLast(cfg.setpointProfile.empty() ? 0 : cfg.setpointProfile.size() - 1),
          hasProfile(!cfg.setpointProfile.empty()), inputGain(cfg.plantInputGain.data()),
          inputGainLast(cfg.plantInputGain.empty() ? 0 : cfg.plantInputGain.size() - 1),
          hasInputGain(!cfg.plantInputGain.empty()), saturates(cfg.actuatorMinV || cfg.actuatorMaxV),
          uMin(cfg.actuatorMinV.value_or(-HUGE_VAL)), uMax(cfg.actuatorMaxV.value_or(HUGE_VAL)),
          dacWraps(cfg.dac.overflow == Overflow::Wrap), mapped(cfg.plantInputMap.has_value())
    {
    }
};

/// Four lanes of the block: their plants and their state.
template <typename Real, int Order>
struct Quad {
    static constexpr int Width = Order > 0 ? Order : LaneMaxOrder;
    using R4 = typename Lanes<Real>::V;
    D4 a[Width * Width], b[Width], c[Width], d;
    D4 x[Width];
    D4 applied;
    R4 sensor, error, integral;
    L4 alive, dacWrapCount, saturationCount;
    bool anyAlive;
    int first; ///< the block's lane of this quad's lane 0
    PlantInputMap map[Half]; ///< each lane's plant input map (used when the block or the config has maps)
};

template <typename Real, int Order>
[[gnu::always_inline]] inline void loadQuad(Quad<Real, Order> &q, const LaneBlock &p, const LoopConfig &cfg, int n,
                                            int first)
{
    using R4 = typename Quad<Real, Order>::R4;
    q.first = first;
    for (int l = 0; l < Half; ++l)
        q.map[l] = p.mapped ? p.map[first + l] : cfg.plantInputMap.value_or(PlantInputMap{});
    for (int i = 0; i < n; ++i) {
        std::memcpy(&q.b[i], &p.b[i][first], sizeof(D4));
        std::memcpy(&q.c[i], &p.c[i][first], sizeof(D4));
        for (int j = 0; j < n; ++j)
            std::memcpy(&q.a[i * n + j], &p.a[i * n + j][first], sizeof(D4));
        q.x[i] = splat<D4>(0.0);
    }
    std::memcpy(&q.d, &p.d[first], sizeof(D4));
    q.applied = splat<D4>(0.0);
    q.sensor = q.error = q.integral = splat<R4>(Real(0));
    q.alive = splat<L4>(std::int64_t{-1});
    q.anyAlive = true;
    q.dacWrapCount = q.saturationCount = splat<L4>(std::int64_t{0});
}

/// Sample k of four lanes: runLanes()'s loop body, operation for operation. False when every lane has diverged.
template <typename Real, int Order>
[[gnu::always_inline]] inline bool stepQuad(Quad<Real, Order> &q, const Constants<Real> &K, int n, std::size_t k,
                                            LaneOutput &out)
{
    using R4 = typename Lanes<Real>::V;
    using RM = typename Lanes<Real>::M;
    constexpr int Width = Quad<Real, Order>::Width;

    D4 y = q.d * q.applied;
    for (int i = 0; i < n; ++i)
        y += q.c[i] * q.x[i];
    const D4 magnitude = y < 0.0 ? -y : y;
    const L4 diverging = q.alive & ~(magnitude < DivergenceLimit); // NaN diverges
    if (anySet(diverging)) [[unlikely]] {
        for (int l = 0; l < Half; ++l) {
            if (!diverging[l])
                continue;
            out.end[static_cast<std::size_t>(q.first + l)] = k;
            for (int i = 0; i < n; ++i)
                q.x[i][l] = 0.0; // what the lane computes from here on is thrown away; keep it finite
            q.applied[l] = 0.0;
            q.integral[l] = 0;
            y[l] = 0.0;
        }
        q.alive &= ~diverging;
        q.anyAlive = anySet(q.alive);
    }

    // A/D: the hardware converts, the firmware rescales the code.
    const R4 sensorPrev = q.sensor;
    if (K.adc.enabled) {
        const D4 scaled = (y - K.adc.lowV) / K.adc.lsbV;
        I4 code = splat<I4>(0), overflowed = splat<I4>(0);
        if (K.adc.fast && codesInLanes(scaled, K.adc, 0, code, overflowed)) [[likely]] {
            q.sensor = toReal<R4>(code - static_cast<std::int32_t>(K.adc.codeOffset)) * K.adcScale;
        } else {
            for (int l = 0; l < Half; ++l) {
                const CodeResult r = fitCode(roundToCode(scaled[l], K.adc.rounding), K.adc.codeCount, K.adc.overflow);
                q.sensor[l] = static_cast<Real>(r.code - K.adc.codeOffset) * K.adcScale;
            }
        }
    } else {
        q.sensor = __builtin_convertvector(y, R4);
    }

    // The PID law (thesis eqs. 2.9-2.14), operand order as in the firmware listing.
    const Real reference = K.hasProfile ? static_cast<Real>(K.profile[std::min(k, K.profileLast)]) : K.setpoint;
    const R4 errorPrev = q.error;
    q.error = reference - q.sensor;
    const R4 derivative =
        K.onMeasurement ? K.kdOverTs * (sensorPrev - q.sensor) : K.kdOverTs * (q.error - errorPrev);
    const R4 integralBefore = q.integral;
    q.integral = q.integral + K.ki * q.error * K.ts;
    const R4 proportional = K.kp * q.error;
    R4 u = proportional + q.integral + derivative;
    if (K.limited) {
        const R4 held = clampLanes(u, splat<R4>(K.limitMin), splat<R4>(K.limitMax));
        const RM differs = held != u;
        if (K.antiWindup == AntiWindup::ConditionalIntegration)
            q.integral = (differs & ((u > held) == (q.error > Real(0)))) ? integralBefore : q.integral;
        else if (K.antiWindup == AntiWindup::BackCalculation)
            q.integral = differs ? q.integral + (held - u) * K.trackingGain : q.integral;
        u = held;
    }

    // D/A: the firmware scales and truncates; codes out of range wrap (or are clamped).
    D4 output;
    if (K.dac.enabled) {
        const R4 scaledR = u * K.dacCodes / K.dacRange;
        const D4 scaled = widen(scaledR);
        I4 code = splat<I4>(0), overflowed = splat<I4>(0);
        L4 over = splat<L4>(std::int64_t{0});
        if (K.dac.fast && codesInLanes(scaled, K.dac, static_cast<std::int32_t>(K.dac.codeOffset), code, overflowed))
            [[likely]] {
            output = K.dac.lowV + widen(code) * K.dac.lsbV;
            over = widenMask(overflowed);
        } else {
            for (int l = 0; l < Half; ++l) {
                const CodeResult r = fitCode(roundToCode(scaled[l], K.dac.rounding) + K.dac.codeOffset,
                                             K.dac.codeCount, K.dac.overflow);
                over[l] = r.overflowed ? -1 : 0;
                output[l] = K.dac.lowV + static_cast<double>(r.code) * K.dac.lsbV;
            }
        }
        if (K.dacWraps)
            q.dacWrapCount -= over & q.alive;
        else
            q.saturationCount -= over & q.alive;
    } else {
        output = widen(u);
    }
    if (K.saturates) {
        const D4 clamped = clampLanes(output, splat<D4>(K.uMin), splat<D4>(K.uMax));
        q.saturationCount -= (clamped != output) & q.alive;
        output = clamped;
    }
    if (K.mapped) // the muscle receives the map of the applied voltage: the scalar function, lane by lane
        for (int l = 0; l < Half; ++l)
            output[l] = q.map[l].apply(output[l]);
    q.applied = output;
    const D4 uOut = widen(u);
    for (int l = 0; l < Half; ++l) { // each lane's samples in a row of their own, as the metrics read them
        out.y[static_cast<std::size_t>(q.first + l) * out.count + k] = y[l];
        out.u[static_cast<std::size_t>(q.first + l) * out.count + k] = uOut[l];
    }

    const D4 input = K.hasInputGain ? output * K.inputGain[std::min(k, K.inputGainLast)] : output;
    D4 next[Width];
    for (int i = 0; i < n; ++i) {
        D4 acc = q.b[i] * input;
        for (int j = 0; j < n; ++j)
            acc += q.a[i * n + j] * q.x[j];
        next[i] = acc;
    }
    for (int i = 0; i < n; ++i)
        q.x[i] = next[i];
    return q.anyAlive;
}

template <typename Real, int Order>
[[gnu::always_inline]] inline void kernel(const LaneBlock &p, const LoopConfig &cfg, LaneOutput &out)
{
    const int n = Order > 0 ? Order : p.n;
    const std::size_t count = cfg.sampleCount();
    Constants<Real> K(cfg);
    K.mapped = K.mapped || p.mapped;
    out.count = count;
    out.y.resize(count * LaneCount);
    out.u.resize(count * LaneCount);
    out.end.fill(count);
    // Two quads side by side: their chains of dependent operations (divisions, conversions) overlap.
    Quad<Real, Order> lo, hi;
    loadQuad(lo, p, cfg, n, 0);
    loadQuad(hi, p, cfg, n, Half);
    for (std::size_t k = 0; k < count; ++k) {
        const bool loAlive = stepQuad(lo, K, n, k, out);
        const bool hiAlive = stepQuad(hi, K, n, k, out);
        if (!loAlive && !hiAlive) [[unlikely]]
            break;
    }
    for (int l = 0; l < Half; ++l) {
        out.dacWrap[static_cast<std::size_t>(l)] = static_cast<std::size_t>(lo.dacWrapCount[l]);
        out.saturation[static_cast<std::size_t>(l)] = static_cast<std::size_t>(lo.saturationCount[l]);
        out.dacWrap[static_cast<std::size_t>(Half + l)] = static_cast<std::size_t>(hi.dacWrapCount[l]);
        out.saturation[static_cast<std::size_t>(Half + l)] = static_cast<std::size_t>(hi.saturationCount[l]);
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

// The kernel for AVX2 and for the baseline x86-64; runLaneBlock picks one at run time (both are tested). Elsewhere
// (not x86) the baseline build is the only one, with the target's own vector width.
#if defined(__x86_64__) || defined(__i386__)
#define REHAB_LANES_HAVE_AVX2 1
__attribute__((target("avx2"))) void runAvx2(const LaneBlock &block, const LoopConfig &config, LaneOutput &out)
{
    if (config.arithmetic == Arithmetic::Float32)
        byOrder<float>(block, config, out);
    else
        byOrder<double>(block, config, out);
}
#endif

void runBaseline(const LaneBlock &block, const LoopConfig &config, LaneOutput &out)
{
    if (config.arithmetic == Arithmetic::Float32)
        byOrder<float>(block, config, out);
    else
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

bool laneKernelHasAvx2()
{
#ifdef REHAB_LANES_HAVE_AVX2
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

const char *laneKernelTarget()
{
#ifdef REHAB_LANES_HAVE_AVX2
    return laneKernelHasAvx2() ? "avx2" : "baseline x86-64";
#else
    return "baseline";
#endif
}

void runLaneBlock(const LaneBlock &block, const LoopConfig &config, LaneOutput &out, LaneKernel kernel)
{
#ifdef REHAB_LANES_HAVE_AVX2
    if (kernel == LaneKernel::Avx2 || (kernel == LaneKernel::Best && laneKernelHasAvx2())) {
        runAvx2(block, config, out);
        return;
    }
#endif
    runBaseline(block, config, out);
}

} // namespace rehab::control::detail
