// SPDX-License-Identifier: GPL-3.0-or-later
// After a failed push: read the PIC18F4520's boot readout back and say, field by field, what the board now holds.
#include "core/device/pic18_readback.h"

#include "core/device/pic18_session.h"
#include "core/i18n.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

namespace rehab::device {

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::device::Pic18ReadBack", "rehab::device"}, s);
}
} // namespace

std::vector<Pic18FieldHeld> compareHeldWithSent(const Pic18Config &sent, const Pic18Readout &readout)
{
    const Pic18Config effective = readout.effective();
    std::vector<Pic18FieldHeld> out;
    for (Pic18Field f : Pic18Fields) {
        Pic18FieldHeld h;
        h.field = f;
        h.sent = sent[f];
        h.stored = readout[f].stored;
        h.held = effective[f];
        h.asSent = h.stored && h.held == h.sent;
        out.push_back(h);
    }
    return out;
}

QStringList describeHeld(const std::vector<Pic18FieldHeld> &fields)
{
    QStringList lines;
    for (const Pic18FieldHeld &h : fields) {
        const QString status = h.asSent ? tr("as sent")
                               : h.stored ? tr("DIFFERENT")
                                          : tr("NOT STORED: the firmware runs its default");
        lines << QStringLiteral("  %1 %2 %3  %4")
                     .arg(fieldName(h.field), -6)
                     .arg(tr("sent %1").arg(QString::fromLatin1(h.sent)), -20)
                     .arg(tr("holds %1").arg(printableValue(h.held)), -24)
                     .arg(status);
    }
    return lines;
}

Pic18ReadResult readBackBoard(const SerialSettings &settings, const Pic18ReadBackOptions &options)
{
    QElapsedTimer clock;
    clock.start();
    Pic18ReadResult r;
    for (;;) {
        const qint64 left = options.waitMs - clock.elapsed();
        if (left <= 0)
            break;
        r = Pic18Session::read(settings, int(left));
        if (r.ok())
            return r;
        if (!r.linkFailed)
            break;
        if (options.waitMs - clock.elapsed() <= options.retryMs)
            break;
        QEventLoop pause; // the port is missing or went away: try again shortly
        QTimer::singleShot(options.retryMs, &pause, &QEventLoop::quit);
        pause.exec();
    }
    if (r.linkFailed || r.error.isEmpty()) // the port was missing or went away until the end
        r.error = tr("No boot readout within %1 s: what the board holds is not known. %2")
                      .arg(options.waitMs / 1000.0)
                      .arg(r.error)
                      .trimmed();
    else // the board stayed silent (e.g. SW1 left at config: it waits at its prompt)
        r.error += QLatin1Char(' ') + tr("What the board holds is not known; if SW1 was at config, set it to normal and "
                                         "read it with rehabctl device read.");
    return r;
}

} // namespace rehab::device
