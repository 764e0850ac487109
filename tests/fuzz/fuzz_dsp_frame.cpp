// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the wheelchair DSP frame decoder and payload decoders on arbitrary bytes, whole and split.
#include "core/device/dsp_protocol.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

using namespace rehab::device::dsp;

namespace {
std::vector<Frame> framesOf(const std::vector<FrameDecoder::Event> &events)
{
    std::vector<Frame> out;
    for (const auto &e : events) {
        if (bool(e.frame) == bool(e.error))
            std::abort(); // an event is exactly one of the two
        if (e.frame)
            out.push_back(*e.frame);
    }
    return out;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArrayView bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    FrameDecoder whole;
    const std::vector<Frame> a = framesOf(whole.feed(bytes));
    if (whole.buffered() > MaxFrameBytes)
        std::abort();
    // The same bytes in chunks of a size taken from the input give the same frames.
    const qsizetype chunk = size ? 1 + data[0] % 17 : 1;
    FrameDecoder split;
    std::vector<Frame> b;
    for (qsizetype at = 0; at < bytes.size(); at += chunk) {
        for (const Frame &f : framesOf(split.feed(bytes.sliced(at, std::min(chunk, bytes.size() - at)))))
            b.push_back(f);
        if (split.buffered() > MaxFrameBytes)
            std::abort();
    }
    if (a.size() != b.size())
        std::abort();
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].type != b[i].type || a[i].seq != b[i].seq || a[i].payload != b[i].payload || a[i].payload.size() > MaxPayload)
            std::abort();
        // Every frame found re-encodes to bytes that decode to itself.
        FrameDecoder again;
        const std::vector<Frame> c = framesOf(again.feed(encodeFrame(a[i])));
        if (c.size() != 1 || c[0].payload != a[i].payload || c[0].type != a[i].type)
            std::abort();
        (void)decodeIdentity(a[i].payload);
        (void)decodeValueReply(a[i].payload);
        (void)decodeTelemetry(a[i].payload);
    }
    return 0;
}
