// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual PIC18F4520 stimulator: the appendix-F firmware on a pseudo-terminal, with UART, EEPROM file and plant.
#include "virtual/pic18_device.h"


#include "core/control/step_metrics.h"
#include "core/eenm/eenm_study.h"
#include "core/io/csv.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace rehab::device {

namespace {
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::duration<double, std::milli>;

QString tr(const char *s)
{
    return QCoreApplication::translate("rehab::device::Pic18VirtualDevice", s);
}

constexpr int EepromBytes = 256;           ///< PIC18F4520 data EEPROM
constexpr double BitsPerByte = 10.0;       ///< 8N1: start + 8 data + stop
constexpr double BaudRate = 9600.0;
constexpr int RxFifoDepth = 2;             ///< RCREG is a 2-deep FIFO
constexpr double WaitSliceMs = 10.0;       ///< the longest sleep between checks of the stop flag

/// Thrown inside the firmware thread only, to unwind when the board is powered off.
struct PowerOff {};
/// Thrown inside the firmware thread only: the reset button (Pic18VirtualDevice::reset, or a new open of the link).
struct ResetPressed {};

/// The firmware's texts, as its ANSI editor saved them: Latin-1.
QByteArray latin1(const char *utf8)
{
    return QString::fromUtf8(utf8).toLatin1();
}
} // namespace

struct Pic18VirtualDevice::Shared : BoardLine {
    Pic18DeviceParams params;
    int eepromFd = -1;
    std::atomic<bool> resetPressed{false};
    BoardStatus<Pic18DeviceStatus> status;

    template <class F> void update(F f) { status.update(f); }
    void log(const QString &s) const
    {
        if (params.log)
            params.log(s);
    }
};

namespace {

/// The EUSART at 9600 baud: paced transmission, reception with a 2-deep FIFO that stops on an overrun.
class Uart {
public:
    Uart(Pic18VirtualDevice::Shared &s)
        : m_s(s)
        , m_byteMs(BitsPerByte / BaudRate * 1000.0 * s.params.timeScale)
    {
        m_wasConnected = clientConnected();
    }

    /// From now on a new open of the link resets the board (Pic18DeviceParams::resetOnOpen).
    void armResetOnOpen()
    {
        m_resetOnOpen = m_s.params.resetOnOpen;
        m_wasConnected = clientConnected();
    }

    double scaledMs(double ms) const { return ms * m_s.params.timeScale; }

    bool clientConnected()
    {
        if (m_s.masterFd < 0)
            return false;
        pollfd p{m_s.masterFd, POLLIN, 0};
        ::poll(&p, 1, 0);
        return !(p.revents & POLLHUP);
    }

    /// Services the line until the deadline (the firmware's delay_ms and its waits).
    void waitUntil(Clock::time_point deadline)
    {
        for (;;) {
            if (m_s.stop.load())
                throw PowerOff{};
            if (m_s.resetPressed.exchange(false))
                throw ResetPressed{};
            if (m_resetOnOpen) {
                const bool connected = clientConnected();
                if (connected && !m_wasConnected) {
                    m_s.log(QStringLiteral("a client opened the link: reset"));
                    throw ResetPressed{};
                }
                m_wasConnected = connected;
            }
            const auto now = Clock::now();
            pump(now);
            if (now >= deadline || (m_readerPolling && !m_fifo.empty()))
                return;
            auto wake = std::min(deadline, now + std::chrono::duration_cast<Clock::duration>(Ms(WaitSliceMs)));
            if (!m_wire.empty())
                wake = std::min(wake, m_wire.front().first);
            sleepOnLine(wake);
        }
    }

    void delayMs(double ms) { waitUntil(Clock::now() + std::chrono::duration_cast<Clock::duration>(Ms(scaledMs(ms)))); }

    /// Usart_Data_Ready() in the firmware's busy loop: it sees a byte the moment its stop bit arrives.
    bool dataReady()
    {
        pump(Clock::now());
        return !m_fifo.empty();
    }

    /// while(!Usart_Data_Ready()) {} then Usart_Read().
    char readBlocking()
    {
        m_readerPolling = true;
        while (!dataReady()) {
            auto wake = Clock::now() + std::chrono::duration_cast<Clock::duration>(Ms(WaitSliceMs));
            if (!m_wire.empty())
                wake = std::min(wake, m_wire.front().first);
            waitUntil(wake);
        }
        m_readerPolling = false;
        const char c = m_fifo.front();
        m_fifo.pop_front();
        return c;
    }

    /// Usart_Write: the byte takes one byte time on the line and reaches the host at its stop bit. Bytes follow
    /// each other on a schedule that does not drift with the host's sleeping accuracy.
    void write(char c)
    {
        const auto byteTime = std::chrono::duration_cast<Clock::duration>(Ms(m_byteMs));
        waitUntil(m_txFreeAt);
        const auto now = Clock::now();
        const auto start = now - m_txFreeAt < byteTime ? m_txFreeAt : now;
        m_txFreeAt = start + byteTime;
        waitUntil(m_txFreeAt);
        if (clientConnected()) {
            const ssize_t n = ::write(m_s.masterFd, &c, 1);
            Q_UNUSED(n) // a full buffer loses the byte, as a board talking to a host that does not read
        }
    }

    void hangForever()
    {
        for (;;)
            waitUntil(Clock::now() + std::chrono::milliseconds(50));
    }

private:
    void sleepOnLine(Clock::time_point wake)
    {
        const auto now = Clock::now();
        if (wake <= now)
            return;
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wake - now).count();
        timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
        if (m_s.masterFd >= 0 && clientConnected()) {
            pollfd p{m_s.masterFd, POLLIN, 0};
            ::ppoll(&p, 1, &ts, nullptr);
        } else {
            ::nanosleep(&ts, nullptr); // nobody on the line: POLLHUP would wake us at once
        }
    }

    /// Bytes the host wrote start on the wire back to back; each enters the FIFO at its stop bit. A reader polling
    /// for data takes the first byte before later ones complete, however late this thread woke up.
    void pump(Clock::time_point now)
    {
        if (m_s.masterFd >= 0) {
            char buf[256];
            for (;;) {
                const ssize_t n = ::read(m_s.masterFd, buf, sizeof buf);
                if (n <= 0)
                    break;
                for (ssize_t i = 0; i < n; ++i) {
                    const auto startAt = std::max(now, m_rxLineFreeAt);
                    m_rxLineFreeAt = startAt + std::chrono::duration_cast<Clock::duration>(Ms(m_byteMs));
                    m_wire.emplace_back(m_rxLineFreeAt, buf[i]);
                }
            }
        }
        while (!m_wire.empty() && m_wire.front().first <= now) {
            const char c = m_wire.front().second;
            m_wire.pop_front();
            if (m_overrun || int(m_fifo.size()) >= RxFifoDepth) {
                if (!m_overrun)
                    m_s.log(QStringLiteral("UART overrun (OERR): the receiver stops until the next power-up"));
                m_overrun = true;
                m_s.update([](Pic18DeviceStatus &st) {
                    st.overrun = true;
                    ++st.bytesLost;
                });
                continue;
            }
            m_fifo.push_back(c);
            if (m_readerPolling)
                return;
        }
    }

    Pic18VirtualDevice::Shared &m_s;
    double m_byteMs;
    std::deque<std::pair<Clock::time_point, char>> m_wire;
    std::deque<char> m_fifo;
    bool m_overrun = false;
    bool m_readerPolling = false; ///< the firmware sits in while(!Usart_Data_Ready())
    Clock::time_point m_rxLineFreeAt{};
    Clock::time_point m_txFreeAt{};
    bool m_resetOnOpen = false;
    bool m_wasConnected = false;
};

/// The program of appendix F, statement by statement.
class Firmware {
public:
    explicit Firmware(Pic18VirtualDevice::Shared &s)
        : m_s(s)
        , m_uart(s)
    {
    }

    void main()
    {
        powerUp();
        m_uart.armResetOnOpen();
        m_s.update([](Pic18DeviceStatus &st) { st.booted = true; });
        m_s.log(QStringLiteral("powered up in %1 mode").arg(m_s.params.mode == Pic18DeviceParams::Mode::Config ? "config" : "normal"));
        if (m_s.params.mode == Pic18DeviceParams::Mode::Config) // if (PORTE.F0 == 0) configuracao_PID();
            configuracaoPid();
        configuraParametros();
        m_s.update([](Pic18DeviceStatus &st) { st.readoutDone = true; });
        m_uart.delayMs(3000);
        runControl();
        m_uart.hangForever(); // while(1); the timer interrupt runs the PID
    }

private:
    void powerUp()
    {
        const auto &p = m_s.params;
        if (p.powerUpWhenOpened || p.resetOnOpen)
            while (!m_uart.clientConnected())
                m_uart.waitUntil(Clock::now() + std::chrono::milliseconds(5));
        m_uart.waitUntil(Clock::now() + std::chrono::milliseconds(p.powerUpDelayMs));
    }

    void escreveSerial(const QByteArray &s) // escreve_serial: strlen() bytes, whatever the size argument says
    {
        for (char c : s) {
            if (c == 0)
                break;
            m_uart.write(c);
        }
    }
    void out(const char *utf8) { escreveSerial(latin1(utf8)); }

    void eepromWrite(int addr, char c)
    {
        if (addr < 0 || addr >= EepromBytes)
            return;
        m_eeprom[addr] = c;
        if (m_s.eepromFd >= 0) {
            const ssize_t n = ::pwrite(m_s.eepromFd, &c, 1, addr);
            if (n != 1)
                m_s.log(QStringLiteral("cannot write the EEPROM file: %1").arg(QString::fromLocal8Bit(std::strerror(errno))));
        }
    }
    char eepromRead(int addr) const { return addr >= 0 && addr < EepromBytes ? m_eeprom[addr] : char(0xFF); }

    void readField(int &addr, int width)
    {
        for (int i = 0; i < width;) {
            char c = m_uart.readBlocking();
            const int index = m_configChars++;
            const Pic18DeviceFault &f = m_s.params.fault;
            if (f.kind != Pic18DeviceFault::Kind::None && f.atChar == index) {
                switch (f.kind) {
                case Pic18DeviceFault::Kind::DropChar:
                    m_s.log(QStringLiteral("fault: configuration character %1 lost on the line").arg(index));
                    continue;
                case Pic18DeviceFault::Kind::CorruptChar:
                    m_s.log(QStringLiteral("fault: configuration character %1 corrupted").arg(index));
                    c = char(c ^ 0x01);
                    break;
                case Pic18DeviceFault::Kind::StopAnswering:
                    m_s.log(QStringLiteral("fault: the board stops answering at configuration character %1").arg(index));
                    m_uart.hangForever();
                    break;
                case Pic18DeviceFault::Kind::Disconnect:
                    eepromWrite(addr, c);
                    m_s.update([](Pic18DeviceStatus &st) { ++st.configCharsStored; });
                    m_s.log(QStringLiteral("fault: the link disappears after configuration character %1").arg(index));
                    m_s.cut();
                    m_uart.hangForever();
                    break;
                case Pic18DeviceFault::Kind::None:
                    break;
                }
            }
            eepromWrite(addr, c);
            m_s.update([](Pic18DeviceStatus &st) { ++st.configCharsStored; });
            m_uart.delayMs(20);
            m_uart.write(eepromRead(addr));
            m_uart.delayMs(20);
            ++addr;
            ++i;
        }
    }

    void configuracaoPid()
    {
        int addr = 0;
        out("Configuração do controlador PID.\r");
        out("\r\rDigite 'C' caso realmente queira realizar a configuração do Controlador. ");
        const char temp = m_uart.readBlocking();
        if (temp != 'C') {
            out("\r\rConfiguração cancelada.\r\r");
            out("Tentando obter a configuração a partir dos dados da EEPROM.");
            return;
        }
        out("\rIniciando configuração do Controlador PID.\r");
        eepromWrite(addr++, 'T');
        m_uart.delayMs(20);
        out("\rDigite o tempo de amostragem (TS): ");
        readField(addr, 11);
        out("\rDigite o ganho proporcional (Kp): ");
        eepromWrite(addr++, 'P');
        m_uart.delayMs(20);
        readField(addr, 11);
        out("\rDigite o ganho integral (Ki): ");
        eepromWrite(addr++, 'I');
        m_uart.delayMs(20);
        readField(addr, 11);
        out("\rDigite o ganho derivativo (Kd): ");
        eepromWrite(addr++, 'D');
        m_uart.delayMs(20);
        readField(addr, 11);
        eepromWrite(addr++, 'Y');
        m_uart.delayMs(20);
        out("\rDigite o saída desejada (Y): ");
        readField(addr, 11);
        eepromWrite(addr++, 'N');
        m_uart.delayMs(20);
        out("\rDigite o número de incrementos (N): ");
        readField(addr, 5);
        eepromWrite(addr++, '0');
        m_uart.delayMs(20);
        out("\rDigite a configuração do registrador T0CON:");
        out("\r(08) --> 16 bits sem divisor de frequência");
        out("\r(00) --> 16 bits com divisor de frequência igual a 2");
        out("\r(01) --> 16 bits com divisor de frequência igual a 4");
        out("\r(02) --> 16 bits com divisor de frequência igual a 8");
        out("\r(03) --> 16 bits com divisor de frequência igual a 16");
        out("\r(04) --> 16 bits com divisor de frequência igual a 32");
        out("\r(05) --> 16 bits com divisor de frequência igual a 64");
        out("\r(06) --> 16 bits com divisor de frequência igual a 128");
        out("\r(07) --> 16 bits com divisor de frequência igual a 256\r\r");
        readField(addr, 2);
        eepromWrite(addr, 0);
        m_uart.delayMs(20);
    }

    /// One block of configura_parametros(); note that end_eeprom only moves past a value that was found.
    void readParameter(int &addr, char marker, const char *name, const char *label, int width, QByteArray &value,
                       const QByteArray &fallback)
    {
        const char temp = eepromRead(addr);
        m_uart.delayMs(20);
        if (temp == marker) {
            escreveSerial(latin1("\rIniciando leitura do parâmetro ") + name + " da EEPROM\r");
            QByteArray s(width, '\0');
            for (int i = 0; i < width; ++i) {
                ++addr;
                s[i] = eepromRead(addr);
                m_uart.delayMs(20);
            }
            value = s;
            escreveSerial(QByteArray(label) + " = ");
            escreveSerial(value);
        } else {
            escreveSerial(latin1("\rConfiguração ") + name + latin1(" do controlador não está gravada na EEPROM\r"));
            value = fallback;
        }
        ++addr;
    }

    void configuraParametros()
    {
        const Pic18Config d = firmwareDefaults();
        int addr = 0;
        readParameter(addr, 'T', "TS", "TS", 11, m_strings[Pic18Field::Ts], d[Pic18Field::Ts]);
        readParameter(addr, 'P', "Kp", "Kp", 11, m_strings[Pic18Field::Kp], d[Pic18Field::Kp]);
        readParameter(addr, 'I', "Ki", "Ki", 11, m_strings[Pic18Field::Ki], d[Pic18Field::Ki]);
        readParameter(addr, 'D', "Kd", "Kd", 11, m_strings[Pic18Field::Kd], d[Pic18Field::Kd]);
        readParameter(addr, 'Y', "Y", "Y", 11, m_strings[Pic18Field::Y], d[Pic18Field::Y]);
        readParameter(addr, 'N', "N", "Y", 5, m_strings[Pic18Field::N], d[Pic18Field::N]);     // sic: "Y = "
        readParameter(addr, '0', "0", "T0CON", 2, m_strings[Pic18Field::T0con], d[Pic18Field::T0con]);
        out("\rFinal da leitura dos parâmetros da EEPROM\r");
        // The C strings end at their first 0, as atof() and friends will see them.
        for (QByteArray &s : m_strings.fields) {
            const qsizetype z = s.indexOf('\0');
            if (z >= 0)
                s.truncate(z);
        }
    }

    void runControl()
    {
        const Pic18DeviceParams &p = m_s.params;
        const Pic18Parsed v = parsePic18Config(m_strings);
        eenm::StudySpec spec;
        spec.patient = p.patient;
        spec.clockMHz = p.clockMHz;
        spec.design.samplingTimeS = v.tsS;
        spec.simulation = eenm::firmwareSimulation();
        spec.simulation.gainsAsFirmwareReadsThem = false; // already what atof() gave
        spec.simulation.durationS = p.simulateS;
        spec.simulation.setpoint = v.setpoint;
        const double period = v.timerPeriodS(p.clockMHz);
        const control::LoopConfig cfg = eenm::loopConfigFor(spec, control::PidGains{v.kp, v.ki, v.kd}, period);
        m_s.update([](Pic18DeviceStatus &st) { st.controlRunning = true; });
        m_s.log(QStringLiteral("control running: %1; Timer 0 period %2 s").arg(describeConfig(m_strings)).arg(period, 0, 'g', 8));
        if (auto e = control::validateLoopConfig(cfg)) {
            m_s.log(QStringLiteral("the loop cannot run with these values: %1").arg(*e));
            return;
        }
        const auto loop = control::simulateLoop(eenm::plantTransferFunction(p.patient), cfg);
        if (!loop) {
            m_s.log(QStringLiteral("the plant could not be simulated"));
            return;
        }
        const auto &t = loop->trace;
        const control::StepMetrics m = control::computeStepMetrics(t.t, t.y, cfg.setpoint, spec.simulation.metrics);
        m_s.log(QStringLiteral("patient %1: settling time %2 s, overshoot %3 %, %4 D/A wrap-around event(s)%5")
                    .arg(p.patient.name.isEmpty() ? p.patient.id : p.patient.name)
                    .arg(m.settlingTimeS, 0, 'g', 5)
                    .arg(m.overshootPct, 0, 'g', 4)
                    .arg(std::count_if(loop->events.begin(), loop->events.end(),
                                       [](const control::LoopEvent &e) { return e.kind == control::LoopEvent::Kind::DacWrap; }))
                    .arg(loop->diverged ? QStringLiteral(", diverged") : QString()));
        if (!p.tracePath.isEmpty()) {
            if (auto e = io::writeCsvFile(p.tracePath, {QStringLiteral("t"), QStringLiteral("r"), QStringLiteral("y"), QStringLiteral("u"), QStringLiteral("e")},
                                          {&t.t, &t.r, &t.y, &t.u, &t.e}))
                m_s.log(QStringLiteral("cannot write the trace: %1").arg(*e));
        }
    }

public:
    void loadEeprom()
    {
        const QByteArray image = Pic18VirtualDevice::readEepromFile(m_s.params.eepromPath);
        std::memcpy(m_eeprom, image.constData(), EepromBytes);
    }

private:
    Pic18VirtualDevice::Shared &m_s;
    Uart m_uart;
    char m_eeprom[EepromBytes];
    int m_configChars = 0;
    Pic18Config m_strings;
};

} // namespace

std::optional<Pic18DeviceFault> parsePic18DeviceFault(const QString &text, QString *error)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    static const struct {
        const char *key;
        Pic18DeviceFault::Kind kind;
    } kinds[] = {{"drop", Pic18DeviceFault::Kind::DropChar},
                 {"corrupt", Pic18DeviceFault::Kind::CorruptChar},
                 {"stop", Pic18DeviceFault::Kind::StopAnswering},
                 {"disconnect", Pic18DeviceFault::Kind::Disconnect}};
    bool ok = false;
    const int at = parts.size() == 2 ? parts[1].toInt(&ok) : -1;
    if (ok && at >= 0 && at < Pic18TotalChars) {
        for (const auto &k : kinds)
            if (parts[0] == QLatin1String(k.key))
                return Pic18DeviceFault{k.kind, at};
    }
    if (error)
        *error = tr("fault \"%1\" is not drop:N, corrupt:N, stop:N or disconnect:N with N the configuration character "
                    "(0 .. 61)")
                     .arg(text);
    return std::nullopt;
}

Pic18VirtualDevice::Pic18VirtualDevice() = default;

Pic18VirtualDevice::~Pic18VirtualDevice()
{
    stop();
}

QByteArray Pic18VirtualDevice::readEepromFile(const QString &path)
{
    QByteArray image(EepromBytes, char(0xFF));
    QFile f(path);
    if (!path.isEmpty() && f.open(QIODevice::ReadOnly)) {
        const QByteArray data = f.read(EepromBytes);
        std::memcpy(image.data(), data.constData(), size_t(data.size()));
    }
    return image;
}

std::optional<QString> Pic18VirtualDevice::start(const Pic18DeviceParams &params)
{
    stop();
    if (params.linkPath.isEmpty())
        return tr("Give the path where the virtual board's link is created.");
    if (!(params.timeScale > 0.0) || params.timeScale > 100.0)
        return tr("The time scale must be above 0 and at most 100 (1 is real time).");
    auto shared = std::make_shared<Shared>();
    shared->params = params;

    // The EEPROM file: created erased when missing, always 256 bytes.
    if (!params.eepromPath.isEmpty()) {
        const QByteArray image = readEepromFile(params.eepromPath);
        QFile f(params.eepromPath);
        if (!f.open(QIODevice::ReadWrite) || (f.size() < EepromBytes && (!f.seek(0) || f.write(image) != EepromBytes)))
            return tr("Cannot use %1 as the EEPROM file: %2.").arg(params.eepromPath, f.errorString());
        f.close();
        shared->eepromFd = ::open(QFile::encodeName(params.eepromPath).constData(), O_RDWR | O_CLOEXEC);
        if (shared->eepromFd < 0)
            return tr("Cannot open the EEPROM file %1.").arg(params.eepromPath);
    }

    shared->update([](Pic18DeviceStatus &st) { st.running = true; });
    const PtyLink pty = m_runner.start(params.linkPath, B9600, shared, [shared] {
        for (;;) {
            shared->update([](Pic18DeviceStatus &st) {
                const int powerUps = st.powerUps + 1;
                st = Pic18DeviceStatus{};
                st.running = true;
                st.powerUps = powerUps;
            });
            try {
                Firmware fw(*shared);
                fw.loadEeprom();
                fw.main();
                break;
            } catch (const ResetPressed &) {
                shared->log(QStringLiteral("reset"));
                continue;
            } catch (const PowerOff &) {
                break;
            }
        }
        shared->update([](Pic18DeviceStatus &st) {
            st.running = false;
            st.controlRunning = false;
        });
    });
    if (pty.failure != PtyLink::Failure::None) {
        if (shared->eepromFd >= 0)
            ::close(shared->eepromFd);
        switch (pty.failure) {
        case PtyLink::Failure::PathIsNotALink:
            return tr("%1 exists and is not a link; choose another path for the virtual board.").arg(params.linkPath);
        case PtyLink::Failure::CreateLink:
            return tr("Cannot create the link %1: %2.").arg(params.linkPath, pty.systemError);
        default:
            return tr("Cannot create a pseudo-terminal: %1.").arg(pty.systemError);
        }
    }
    m_shared = shared;
    return std::nullopt;
}

void Pic18VirtualDevice::stop()
{
    if (!m_shared)
        return;
    m_runner.stop();
    if (m_shared->eepromFd >= 0)
        ::close(m_shared->eepromFd);
    m_shared->eepromFd = -1;
    m_shared.reset();
}

void Pic18VirtualDevice::reset()
{
    if (m_shared)
        m_shared->resetPressed = true;
}

Pic18DeviceStatus Pic18VirtualDevice::status() const
{
    if (!m_shared)
        return {};
    return m_shared->status.snapshot();
}

} // namespace rehab::device
