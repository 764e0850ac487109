// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual PIC18F4520 stimulator: the appendix-F firmware on a pseudo-terminal, with UART, EEPROM file and plant.
#pragma once

#include "core/device/pic18_config.h"
#include "core/eenm/patient.h"
#include "virtual/board_runner.h"

#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

namespace rehab::device {

/// A fault the virtual board injects at one of the configuration characters it receives after `C`.
struct Pic18DeviceFault {
    enum class Kind {
        None,
        DropChar,      ///< the character is lost on the line: never stored, never echoed
        CorruptChar,   ///< the character is stored (and echoed) with its lowest bit flipped
        StopAnswering, ///< the board hangs before storing the character: no echo, nothing more
        Disconnect,    ///< the character is stored, then the link disappears (cable pulled)
    };
    Kind kind = Kind::None;
    int atChar = 0; ///< 0-based index among the configuration characters (0 .. 61)
};

/// "drop:N", "corrupt:N", "stop:N", "disconnect:N"; null (and the error) when the text is not one of them.
std::optional<Pic18DeviceFault> parsePic18DeviceFault(const QString &text, QString *error = nullptr);

struct Pic18DeviceParams {
    QString linkPath;   ///< where the pseudo-terminal's slave is linked (a symlink); an existing symlink is replaced
    QString eepromPath; ///< the EEPROM's 256 bytes, kept across runs (created erased, 0xFF, when missing)
    enum class Mode { Config, Normal } mode = Mode::Normal; ///< switch SW1 on RE0 at power-up: 0 = config
    double timeScale = 1.0;        ///< 1: real time; 0.1: every delay and the baud rate 10 times faster
    int powerUpDelayMs = 1000;     ///< wall-clock delay before the firmware starts (not scaled)
    bool powerUpWhenOpened = false; ///< count the delay from the moment a client opens the link
    /// Every new open of the link after the power-up is a press of the reset button: the firmware restarts from
    /// the power-up (delay, prompt or readout), with the EEPROM as it is. Implies powerUpWhenOpened.
    bool resetOnOpen = false;
    Pic18DeviceFault fault;
    eenm::Patient patient;          ///< the plant in normal mode
    double clockMHz = 40.0;
    double simulateS = 10.0;        ///< response computed when the control loop starts
    QString tracePath;              ///< CSV of the response (t, r, y, u, e) when set
    std::function<void(const QString &)> log; ///< the board's side of things (never sent on the line); any thread
};

/// A snapshot of the board, safe to read from any thread.
struct Pic18DeviceStatus {
    bool running = false;      ///< the firmware thread is alive
    bool booted = false;       ///< past the power-up delay
    bool readoutDone = false;  ///< the boot readout was printed
    bool controlRunning = false;
    bool overrun = false;      ///< OERR: the receiver stopped until the next power-up
    int bytesLost = 0;         ///< received bytes that did not fit the 2-deep FIFO (or came after an overrun)
    int configCharsStored = 0; ///< configuration characters written to EEPROM in this power-up
    int powerUps = 0;          ///< the power-up and every reset since start()
};

class Pic18VirtualDevice {
public:
    Pic18VirtualDevice();
    ~Pic18VirtualDevice();
    Pic18VirtualDevice(const Pic18VirtualDevice &) = delete;
    Pic18VirtualDevice &operator=(const Pic18VirtualDevice &) = delete;

    /// Creates the pseudo-terminal, links it and powers the board up; the error when that is impossible.
    std::optional<QString> start(const Pic18DeviceParams &params);
    /// Powers the board off: stops the firmware, closes the pseudo-terminal, removes the link.
    void stop();
    Pic18DeviceStatus status() const;
    /// Presses the board's reset button (any thread): the firmware restarts from its power-up, the UART's overrun
    /// clears, the EEPROM keeps what it holds. `rehabctl devsim pic18f4520` does this on SIGUSR1.
    void reset();
    /// The pseudo-terminal's slave (/dev/pts/N).
    QString slaveName() const { return m_runner.slaveName(); }

    /// The firmware's EEPROM image (256 bytes) as stored in the file; erased (0xFF) when there is none.
    static QByteArray readEepromFile(const QString &path);

    struct Shared;

private:
    std::shared_ptr<Shared> m_shared;
    BoardRunner m_runner;
};

} // namespace rehab::device
