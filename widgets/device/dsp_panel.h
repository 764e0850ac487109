// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair's Device view: connect to the DSP (or the virtual chair), push with read-back, read, live telemetry.
#pragma once

#include "core/device/dsp_monitor.h"
#include "core/device/link_worker.h"
#include "virtual/wheelchair_device.h"

#include "core/io/chair_file.h"
#include "core/wheelchair/sip_puff_pressure.h"

#include <QElapsedTimer>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableWidget;
class QToolButton;
class QGroupBox;

namespace rehab::widgets {

class ChairDocument;
class FrameConsole;
class PortCombo;
class PressureCalibration;
class StripChart;

/// Everything here only drives device::DspLink (the link on its own thread) and device::WheelchairVirtualDevice and shows what they report;
/// the parameter set it pushes is io::chairConfigOf(the document's setup).
class DspPanel : public QWidget {
    Q_OBJECT
public:
    /// The data of the "Virtual wheelchair" entry of the port list.
    static QString virtualPortId() { return QStringLiteral("virtual:wheelchair"); }
    static constexpr double PlotWindowS = 20.0;
    static constexpr int RedrawIntervalMs = 40;       ///< 25 frames per second, whatever the sample rate
    static constexpr double TelemetrySilenceS = 1.0;  ///< no sample for this long while on: shown in red

    /// How the in-process virtual chair runs (tests give it their own flash file and faults).
    struct VirtualOptions {
        QString flashPath; ///< empty: virtual-wheelchair.flash in the user's data folder
        device::WheelchairDeviceFault fault;
        device::FlowScript flowScript;
        QByteArray serial = "VWC-0001";
    };
    /// Shows the values and returns true to send them; the default asks with a QMessageBox "dspConfirmDialog".
    using Confirmation = std::function<bool(const QString &title, const QString &text)>;

    explicit DspPanel(ChairDocument *document, QWidget *parent = nullptr);
    ~DspPanel() override;

    void setVirtualOptions(const VirtualOptions &options) { m_virtual = options; }
    QString virtualFlashPath() const;
    void setConfirmation(Confirmation confirm) { m_confirm = std::move(confirm); }
    /// Selects the port whose data (system location, or virtualPortId()) is `id`; false when it is not listed.
    bool selectPort(const QString &id);

    bool isConnected() const { return m_link->isOpen(); }
    /// An operation (connect, push, read, telemetry on/off) is under way on the link.
    bool busy() const { return m_busy; }
    bool telemetryOn() const { return m_telemetryOn; }
    const device::TelemetryRecorder &recorder() const { return m_recorder; }
    /// The in-process chair while it runs (the virtual entry is connected), else null.
    device::WheelchairVirtualDevice *virtualChair() const { return m_chair.get(); }
    std::optional<device::DspPushResult> lastPush() const { return m_lastPush; }
    PressureCalibration *calibration() const { return m_calibration; }

    /// The open link with its virtual chair and telemetry, handed from one panel to its successor (the window rebuilds
    /// its widgets on a language switch); empty while an operation runs or nothing is connected.
    struct Connection;
    struct ConnectionDeleter {
        void operator()(Connection *c) const;
    };
    using ConnectionHandle = std::unique_ptr<Connection, ConnectionDeleter>;
    ConnectionHandle takeConnection();
    void adoptConnection(ConnectionHandle connection);

public slots:
    void refreshPorts();
    void connectChair();
    void disconnectChair();
    void push();
    void readFromChair();
    void useChairValues();
    void setTelemetry(bool on);
    /// The calibration's thresholds in hPa into the chair setup's sip-and-puff thresholds, as fractions of the full
    /// scale (wheelchair::withPressureThresholds); the one way they reach the setup. Nothing is pushed.
    void usePressureThresholds(const rehab::wheelchair::SipPuffPressure &pressure);
    /// What arrives from the chair: into the ring buffer, nothing else (the plots are redrawn by a timer).
    void addTelemetrySample(const rehab::device::dsp::TelemetrySample &sample);
    /// Redraws the plots and counters from the ring buffer (the timer calls it RedrawIntervalMs apart).
    void redrawTelemetry();

signals:
    void statusMessage(const QString &message);
    /// During a push: answers received of all (writes, commit, re-reads, hash).
    void pushProgress(int done, int total);
    /// After each redraw of the telemetry: how long it took.
    void telemetryRedrawn(double costMs);

private:
    bool virtualSelected() const;
    QString startVirtualChair();
    void stopVirtualChair();
    void setBusy(bool busy);
    void updateState();
    void showIdentity();
    void rememberPort();
    QString connectedText() const;
    void showResult(bool good, const QString &headline, const QString &detail);
    void showPushResult(const device::DspPushResult &r);
    void showComparison();
    void onLinkLost();
    void attachLink(std::unique_ptr<device::DspLink> link);
    void onOpFinished(const device::DspOpResult &r);
    void onConnected(const device::DspOpResult &r);
    void onPushFinished(const device::DspPushResult &r);
    void onReadFinished(const device::DspOpResult &r);
    void onTelemetrySwitched(const device::DspOpResult &r);
    void finishDisconnect();
    void auditPush(const QString &result, const QString &message, const QJsonObject &details);
    void onExchanged(const QByteArray &bytes, bool outgoing);
    void consoleLine(const QString &text, bool outgoing);
    void flushTelemetryCount();
    void holdFlow(int sign);
    void releaseFlow();
    QString confirmationText(const device::dsp::ParamValues &values) const;

    ChairDocument *m_document = nullptr;
    std::unique_ptr<device::DspLink> m_link;
    std::unique_ptr<device::WheelchairVirtualDevice> m_chair;
    std::unique_ptr<QTemporaryDir> m_linkDir;
    VirtualOptions m_virtual;
    Confirmation m_confirm;
    bool m_busy = false;
    bool m_connected = false;  ///< connected and not yet told of a lost link
    bool m_linkFailed = false; ///< the link reported an error since connecting
    bool m_connectedVirtual = false;
    QString m_portLabel;
    QString m_portPath; ///< what was opened (for the audit log and the recent ports)
    bool m_telemetryOn = false;
    bool m_disconnectAfterTelemetry = false; ///< Disconnect pressed while the telemetry ran: stopping it first
    std::optional<io::ChairConfig> m_pushing; ///< the set being pushed
    device::TelemetryRecorder m_recorder;
    device::TelemetryColumns m_columns;
    QElapsedTimer m_hostClock;
    QTimer m_redrawTimer;
    device::dsp::FrameDecoder m_consoleDecoder;
    int m_unshownTelemetryFrames = 0;
    std::optional<device::dsp::ParamValues> m_deviceValues; ///< as last read from the chair
    std::optional<device::DspPushResult> m_lastPush;
    int m_heldFlow = 0; ///< +1 puff, -1 sip held on the virtual chair
    QElapsedTimer m_flowClock;

    PortCombo *m_ports = nullptr;
    QPushButton *m_refresh = nullptr;
    QPushButton *m_connect = nullptr;
    QPushButton *m_disconnect = nullptr;
    QLabel *m_identity = nullptr;
    QPushButton *m_push = nullptr;
    QPushButton *m_read = nullptr;
    QPushButton *m_useChair = nullptr;
    QLabel *m_result = nullptr;
    QProgressBar *m_progress = nullptr;
    QElapsedTimer m_progressShown; ///< since the bar was last redrawn
    QLabel *m_hashes = nullptr;
    QStackedWidget *m_tables = nullptr;
    QTableWidget *m_pushTable = nullptr;
    QTableWidget *m_compareTable = nullptr;
    QPushButton *m_telemetry = nullptr;
    QLabel *m_rate = nullptr;
    QLabel *m_counters = nullptr;
    QLabel *m_lastCommand = nullptr;
    QLabel *m_telemetryStatus = nullptr;
    StripChart *m_leftPlot = nullptr;
    StripChart *m_rightPlot = nullptr;
    StripChart *m_dutyPlot = nullptr;
    StripChart *m_flowPlot = nullptr;
    PressureCalibration *m_calibration = nullptr;
    /// The active profile's hPa the calibration tab last took: when the profile's change elsewhere (its panel, another
    /// profile, another file), the tab takes them again, so that 'Use' never writes back a stale hard level or scale.
    std::optional<wheelchair::SipPuffPressure> m_calibrationFrom;
    void followProfilePressure();
    QGroupBox *m_flowBox = nullptr;
    QPushButton *m_puff = nullptr;
    QPushButton *m_sip = nullptr;
    QLabel *m_flowHeld = nullptr;
    QToolButton *m_consoleToggle = nullptr;
    FrameConsole *m_console = nullptr;
};

} // namespace rehab::widgets
