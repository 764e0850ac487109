// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual wheelchair DSP: docs/dsp-protocol.md on a pseudo-terminal, with motors, encoders, sip-and-puff and a flash file.
#pragma once

#include "core/device/dsp_protocol.h"
#include "virtual/board_runner.h"
#include "virtual/flow_script.h"
#include "core/wheelchair/drive_command.h"

#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::device {

/// A fault injected at the N-th good frame the chair receives (0-based), once per power-up.
struct WheelchairDeviceFault {
    enum class Kind {
        None,
        DropByte,      ///< the frame's last byte is lost on the line: the frame is incomplete, never applied
        CorruptByte,   ///< one byte of the frame arrives with its lowest bit flipped: bad CRC, NACK, never applied
        StopAnswering, ///< the DSP hangs before handling the frame: no answer, no telemetry, from then on
        Disconnect,    ///< the link disappears before the frame is handled (cable pulled)
    };
    Kind kind = Kind::None;
    int atFrame = 0;
};

/// "drop:N", "corrupt:N", "stop:N", "disconnect:N".
std::optional<WheelchairDeviceFault> parseWheelchairDeviceFault(const QString &text, QString *error = nullptr);

struct WheelchairDeviceParams {
    QString linkPath;        ///< symlink to the pseudo-terminal's slave; an existing symlink is replaced
    QString flashPath;       ///< the parameter flash; only COMMIT writes it (empty: no flash, COMMIT fails)
    FlowScript flowScript;   ///< the flow sensor's signal over time since power-up (empty: 0)
    WheelchairDeviceFault fault;
    QByteArray serial = "VWC-0001";
    /// The protocol's major version the firmware speaks: dsp::ProtocolMajor, or 1 to act as the firmware before the
    /// driving profiles (`--protocol 1.0`: HELLO 1.x only, parameters 1-27 and their hash).
    int protocolMajor = dsp::ProtocolMajor;
    std::function<void(const QString &)> log; ///< any thread
};

struct WheelchairDeviceStatus {
    bool running = false;
    int framesReceived = 0;  ///< good frames
    int badFrames = 0;       ///< answered with NACK (CRC, length)
    int nacksSent = 0;
    int commits = 0;
    int telemetrySent = 0;
    int commandsDecoded = 0;
    std::uint32_t ramHash = 0;
    std::uint32_t flashHash = 0;
    double pulseFlow = 0.0;  ///< the height of a scripted pulse in raw units (a fraction of the sp_full_scale in RAM)
    std::uint32_t flashGeneration = 0;      ///< of the flash record in use (0: none)
    std::vector<std::uint8_t> bootRepaired; ///< ids the boot check replaced by their defaults (HASH flag bit 1)
};

class WheelchairVirtualDevice {
public:
    WheelchairVirtualDevice();
    ~WheelchairVirtualDevice();
    WheelchairVirtualDevice(const WheelchairVirtualDevice &) = delete;
    WheelchairVirtualDevice &operator=(const WheelchairVirtualDevice &) = delete;

    std::optional<QString> start(const WheelchairDeviceParams &params);
    void stop();
    WheelchairDeviceStatus status() const;

    /// Drives the flow sensor live (keys, a GUI button), from any thread: while set, this raw value replaces the
    /// script. nullopt gives the sensor back to the script.
    void setLiveFlow(std::optional<double> rawFlow);
    /// One pulse of exactly the command's window centre at the scripted pulse height (puff for stop, forward and
    /// backward; sip for left and right), starting at the sensor's next sample; it overrides the live flow and the
    /// script while it lasts. Any thread.
    void sendPulse(wheelchair::DriveCommand command);
    QString slaveName() const { return m_runner.slaveName(); }

    /// The set a flash file holds (virtual/chair_flash.h), or nullopt (and why) when it has no valid record.
    static std::optional<dsp::ParamValues> readFlashFile(const QString &path, QString *error = nullptr);

    struct Shared;

private:
    std::shared_ptr<Shared> m_shared;
    BoardRunner m_runner;
};

} // namespace rehab::device
