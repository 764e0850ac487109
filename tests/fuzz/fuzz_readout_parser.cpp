// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the PIC18F4520 boot readout parser and the push engine on arbitrary bytes from the board.
#include "core/device/pic18_protocol.h"
#include "core/device/readout_parser.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

using namespace rehab::device;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArrayView bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    const ReadoutParseResult r = parseBootReadout(bytes);
    if (r.complete()) {
        if (!r.readout || r.endOffset <= 0 || r.endOffset > bytes.size() || r.parsedFields != Pic18FieldCount)
            std::abort();
        // The readout ends where it says: the same bytes up to there parse to the same result.
        const ReadoutParseResult again = parseBootReadout(bytes.first(r.endOffset));
        if (!again.complete() || !(again.readout->effective() == r.readout->effective()))
            std::abort();
        // What the board runs verifies against itself exactly when every parameter was stored.
        if (verifyReadout(r.readout->effective(), *r.readout).verified != r.readout->allStored())
            std::abort();
    } else if (r.readout) {
        std::abort();
    }
    if (r.status == ReadoutParseResult::Status::Malformed && r.error.isEmpty())
        std::abort();

    // The same bytes as the board's answers during a push, in two chunks.
    Pic18PushEngine engine;
    engine.start(firmwareDefaults(), 0);
    const qsizetype half = bytes.size() / 2;
    engine.onBytes(bytes.first(half), 10);
    engine.takeOutgoing();
    engine.onBytes(bytes.sliced(half), 20);
    engine.onTick(100000);
    if (engine.takeOutgoing().size() > Pic18TotalChars + 2)
        std::abort();
    return 0;
}
