// SPDX-License-Identifier: GPL-3.0-or-later
// The Device view's sip-and-puff calibration: the chair's pressure in hPa, the thresholds dragged on it, a recording decoded.
#pragma once

#include "core/io/flow_recording.h"
#include "core/wheelchair/sip_puff_hpa.h"

#include <QWidget>

#include <array>

class QCustomPlot;
class QCPItemStraightLine;
class QLabel;
class QMouseEvent;
class QPlainTextEdit;
class QPushButton;

namespace rehab::widgets {

class CheckedSpinBox;

/// Shows what the DSP panel hands it (the telemetry's flow sensor in raw units) in hPa, with the soft, release
/// (soft - deadband) and hard levels of puff and sip as lines the mouse drags; the fields say each level in hPa and
/// as the fraction of the full scale the DSP gets. It computes nothing itself: the conversions and the decoder are
/// core/wheelchair/sip_puff_hpa. "Use in the chair setup" hands the thresholds on (thresholdsChosen); nothing is
/// pushed from here.
class PressureCalibration : public QWidget {
    Q_OBJECT
public:
    /// The lines, in the order of lines(): puff soft, sip soft, puff release, sip release, puff hard, sip hard.
    enum class Level { Soft, Release, Hard };
    static constexpr int DragPixels = 6; ///< a press this close to a line grabs it

    explicit PressureCalibration(QWidget *parent = nullptr);

    wheelchair::SipPuffPressure pressure() const;
    void setPressure(const wheelchair::SipPuffPressure &p);
    /// The DSP's sp_full_scale: the raw value that reads as the sensor's full scale.
    void setRawFullScale(double rawFullScale);
    double rawFullScale() const { return m_rawFullScale; }
    /// The decoder's windows (shortS ... baselineTimeConstantS) for Decode.
    void setWindows(const wheelchair::SipPuffParams &windows) { m_windows = windows; }

    /// The live trace: the telemetry window (device time, raw flow), redrawn by the panel's timer.
    void showTrace(const std::vector<double> &tS, const std::vector<double> &raw, double windowS);
    /// One telemetry sample (device time, raw flow): kept while Record is on.
    void addSample(double tS, double raw);
    bool isRecording() const;
    /// What was recorded, t_s and pressure in hPa.
    const io::FlowRecording &recording() const { return m_recording; }
    /// The recording decoded with the fields' thresholds and the windows (what Decode lists).
    wheelchair::DecodeResult decodeRecording() const;

    QCustomPlot *plot() const { return m_plot; }
    /// The value in hPa of a level's puff line (the sip line is its negative).
    double levelHpa(Level level) const;
    /// Saves the recording to `path` (t_s,pressure_hpa); an error in words, or nothing.
    std::optional<QString> saveRecording(const QString &path) const;

signals:
    void thresholdsChosen(const rehab::wheelchair::SipPuffPressure &pressure);

private:
    void fieldsChanged();
    void updateLines();
    void onPress(QMouseEvent *e);
    void onMove(QMouseEvent *e);
    void onRelease(QMouseEvent *e);
    void setRecording(bool on);
    void saveClicked();
    void decodeClicked();
    void showDecode(const wheelchair::DecodeResult &r);

    double m_rawFullScale = 1.0;
    wheelchair::SipPuffParams m_windows;
    io::FlowRecording m_recording{{}, {}, io::FlowUnit::Hpa};
    std::array<QCPItemStraightLine *, 6> m_lines{};
    int m_dragging = -1; ///< index into m_lines, -1: none

    QCustomPlot *m_plot = nullptr;
    CheckedSpinBox *m_fullScale = nullptr;
    CheckedSpinBox *m_soft = nullptr;
    CheckedSpinBox *m_deadband = nullptr;
    CheckedSpinBox *m_hard = nullptr;
    QLabel *m_fractions = nullptr;
    QPushButton *m_record = nullptr;
    QPushButton *m_save = nullptr;
    QPushButton *m_decode = nullptr;
    QPushButton *m_apply = nullptr;
    QLabel *m_recordLabel = nullptr;
    QPlainTextEdit *m_decoded = nullptr;
};

} // namespace rehab::widgets
