// SPDX-License-Identifier: GPL-3.0-or-later
// After a failed push: read the PIC18F4520's boot readout back and say, field by field, what the board now holds.
#pragma once

#include "core/device/pic18_protocol.h"
#include "core/device/serial_link.h"

#include <QStringList>

#include <vector>

namespace rehab::device {

/// One field of the configuration: what was sent against what the board runs after its next reset.
struct Pic18FieldHeld {
    Pic18Field field = Pic18Field::Ts;
    QByteArray sent;
    bool stored = false; ///< false: "not stored in EEPROM", the firmware runs its built-in default
    QByteArray held;     ///< the stored characters, or the default the firmware uses
    bool asSent = false; ///< stored and identical to what was sent
};

/// All seven fields, in the firmware's order.
std::vector<Pic18FieldHeld> compareHeldWithSent(const Pic18Config &sent, const Pic18Readout &readout);

/// "Kp     sent 4.7605e-003  holds 4.7\xFF\xFF...  DIFFERENT" for each field (aligned, for a terminal or a log).
QStringList describeHeld(const std::vector<Pic18FieldHeld> &fields);

struct Pic18ReadBackOptions {
    int waitMs = Pic18Timeouts::PromptWaitMs; ///< for the user to reset the board (SW1 at normal)
    int retryMs = 250;                        ///< between attempts to open a port that is missing or went away
};

/// Blocking (local event loops): opens the port, waits for a boot readout; when the port is missing or goes away
/// (a cable pulled and plugged back, a USB adapter re-enumerating) it tries again until waitMs has passed.
Pic18ReadResult readBackBoard(const SerialSettings &settings, const Pic18ReadBackOptions &options = {});

} // namespace rehab::device
