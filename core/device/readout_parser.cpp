// SPDX-License-Identifier: GPL-3.0-or-later
// The PIC18F4520's boot readout, parsed by the order of its headers (Latin-1 tolerant), and push verification.
#include "core/device/readout_parser.h"

#include "core/i18n.h"
#include <QCoreApplication>

namespace rehab::device {

namespace {
QString tr(const char *s)
{
    return rehab::translateIn({"rehab::device::Pic18Readout", "rehab::device"}, s);
}

constexpr QByteArrayView HeaderAnchor{"Iniciando leitura do par"};
constexpr QByteArrayView MissingAnchor{" do controlador n"};
constexpr QByteArrayView MissingLineStart{"Configura"};
constexpr QByteArrayView FinalAnchor{"Final da leitura"};
constexpr QByteArrayView HeaderNameStart{"metro "};
constexpr QByteArrayView HeaderNameEnd{" da EEPROM"};

bool isEol(char c)
{
    return c == '\r' || c == '\n';
}

qsizetype lineEnd(QByteArrayView b, qsizetype from)
{
    for (qsizetype i = from; i < b.size(); ++i)
        if (isEol(b[i]))
            return i;
    return -1;
}

/// Start of the next "not stored" line at or after from: the "Configura" before " do controlador n" on its line.
struct Token {
    enum Kind { None, Header, Missing, Final } kind = None;
    qsizetype pos = -1;    ///< start of the anchor (Missing: start of "Configura")
    qsizetype anchor = -1; ///< start of the distinctive anchor
};

Token nextToken(QByteArrayView b, qsizetype from)
{
    Token best;
    const auto consider = [&best](Token::Kind kind, qsizetype pos, qsizetype anchor) {
        if (pos >= 0 && (best.pos < 0 || pos < best.pos))
            best = Token{kind, pos, anchor};
    };
    consider(Token::Header, b.indexOf(HeaderAnchor, from), b.indexOf(HeaderAnchor, from));
    const qsizetype m = b.indexOf(MissingAnchor, from);
    if (m >= 0) {
        qsizetype lineStart = m;
        while (lineStart > from && !isEol(b[lineStart - 1]))
            --lineStart;
        const qsizetype c = b.sliced(lineStart, m - lineStart).indexOf(MissingLineStart);
        consider(Token::Missing, c >= 0 ? lineStart + c : lineStart, m);
    }
    const qsizetype f = b.indexOf(FinalAnchor, from);
    consider(Token::Final, f, f);
    return best;
}

bool nameMatches(Pic18Field f, const QString &name)
{
    if (f == Pic18Field::T0con) // the firmware prints "0" (its marker), the thesis's figure "O"
        return name == QLatin1String("0") || name == QLatin1String("O") || name.compare(QLatin1String("T0CON"), Qt::CaseInsensitive) == 0;
    return name == fieldName(f);
}

/// Value bytes end at an end of line followed by a header, a "not stored" line or the final line (or more EOLs).
qsizetype valueEnd(QByteArrayView b, qsizetype from)
{
    for (qsizetype i = from; i < b.size(); ++i) {
        if (!isEol(b[i]))
            continue;
        qsizetype j = i;
        while (j < b.size() && isEol(b[j]))
            ++j;
        const QByteArrayView rest = b.sliced(j);
        const auto startsWithPrefixOf = [&rest](QByteArrayView anchor) {
            const qsizetype n = std::min(rest.size(), anchor.size());
            return rest.first(n) == anchor.first(n);
        };
        if (rest.isEmpty())
            return -1; // cannot tell yet
        if (startsWithPrefixOf(HeaderAnchor) || startsWithPrefixOf(MissingLineStart) || startsWithPrefixOf(FinalAnchor))
            return rest.size() >= 9 ? i : -1;
    }
    return -1;
}
} // namespace

Pic18Config Pic18Readout::effective() const
{
    Pic18Config c = firmwareDefaults();
    for (Pic18Field f : Pic18Fields)
        if ((*this)[f].stored)
            c[f] = (*this)[f].value;
    return c;
}

bool Pic18Readout::allStored() const
{
    for (const ReadoutField &f : fields)
        if (!f.stored)
            return false;
    return true;
}

bool containsReadoutStart(QByteArrayView bytes)
{
    const Token t = nextToken(bytes, 0);
    return t.kind == Token::Header || t.kind == Token::Missing;
}

ReadoutParseResult parseBootReadout(QByteArrayView b)
{
    ReadoutParseResult r;
    Pic18Readout readout;
    qsizetype pos = 0;
    const auto malformed = [&r](const QString &why) {
        r.status = ReadoutParseResult::Status::Malformed;
        r.error = why;
        return r;
    };
    for (Pic18Field f : Pic18Fields) {
        const Token t = nextToken(b, pos);
        if (t.kind == Token::None)
            return r; // Incomplete
        if (t.kind == Token::Final)
            return malformed(tr("The readout ended after %1 of 7 parameters; the board's firmware may differ from "
                                "the thesis's appendix F.")
                                 .arg(r.parsedFields));
        ReadoutField &out = readout[f];
        if (t.kind == Token::Header) {
            const qsizetype eol = lineEnd(b, t.anchor);
            if (eol < 0)
                return r;
            const QByteArrayView header = b.sliced(t.anchor, eol - t.anchor);
            const qsizetype ns = header.indexOf(HeaderNameStart);
            const qsizetype ne = header.lastIndexOf(HeaderNameEnd);
            if (ns < 0 || ne < 0 || ne < ns + HeaderNameStart.size())
                return malformed(tr("Header %1 of the readout is damaged: \"%2\".").arg(r.parsedFields + 1).arg(printableValue(header.toByteArray())));
            out.headerName = QString::fromLatin1(header.sliced(ns + HeaderNameStart.size(), ne - ns - HeaderNameStart.size()));
            if (!nameMatches(f, out.headerName))
                return malformed(tr("Parameter %1 of the readout is \"%2\" where the firmware prints %3 there; the readout "
                                    "is damaged or began in the middle. Reset the board and read again.")
                                     .arg(r.parsedFields + 1)
                                     .arg(printableValue(out.headerName.toLatin1()), fieldName(f)));
            qsizetype v = eol;
            while (v < b.size() && isEol(b[v]))
                ++v;
            const qsizetype end = valueEnd(b, v);
            if (end < 0)
                return r;
            const QByteArrayView line = b.sliced(v, end - v);
            const qsizetype eq = line.indexOf("= ");
            if (eq < 0)
                return malformed(tr("The value line of %1 has no \"=\": \"%2\".").arg(fieldName(f), printableValue(line.toByteArray())));
            out.label = QString::fromLatin1(line.first(eq)).trimmed();
            out.value = line.sliced(eq + 2).toByteArray();
            out.stored = true;
            pos = end;
        } else {
            const qsizetype eol = lineEnd(b, t.anchor);
            if (eol < 0)
                return r;
            const QByteArrayView head = b.sliced(t.pos, t.anchor - t.pos);
            const qsizetype space = head.lastIndexOf(' ');
            out.headerName = QString::fromLatin1(space >= 0 ? head.sliced(space + 1) : head);
            if (!nameMatches(f, out.headerName))
                return malformed(tr("Parameter %1 of the readout is \"%2\" where the firmware prints %3 there; the readout "
                                    "is damaged or began in the middle. Reset the board and read again.")
                                     .arg(r.parsedFields + 1)
                                     .arg(printableValue(out.headerName.toLatin1()), fieldName(f)));
            out.stored = false;
            pos = eol;
        }
        ++r.parsedFields;
    }
    const Token t = nextToken(b, pos);
    if (t.kind == Token::None)
        return r;
    if (t.kind != Token::Final)
        return malformed(tr("The readout has more than 7 parameters; the board's firmware may differ from the thesis's "
                            "appendix F."));
    const qsizetype eol = lineEnd(b, t.anchor);
    if (eol < 0)
        return r;
    r.endOffset = eol + 1;
    r.status = ReadoutParseResult::Status::Complete;
    r.readout = readout;
    return r;
}

QString printableValue(const QByteArray &bytes)
{
    QString s;
    for (char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7F && c != '\\')
            s += QLatin1Char(c);
        else
            s += QStringLiteral("\\x%1").arg(u, 2, 16, QLatin1Char('0'));
    }
    return s;
}

VerificationResult verifyReadout(const Pic18Config &sent, const Pic18Readout &readout)
{
    VerificationResult v;
    const Pic18Config defaults = firmwareDefaults();
    QStringList parts;
    for (Pic18Field f : Pic18Fields) {
        const ReadoutField &rf = readout[f];
        if (rf.stored && rf.value == sent[f])
            continue;
        FieldDifference d;
        d.field = f;
        d.sent = sent[f];
        d.stored = rf.stored;
        d.reported = rf.stored ? rf.value : defaults[f];
        v.differences.push_back(d);
        parts << (rf.stored ? tr("%1 (sent %2, the board holds %3)").arg(fieldName(f), QString::fromLatin1(sent[f]), printableValue(rf.value))
                            : tr("%1 (sent %2, not stored: the firmware uses its default %3)")
                                  .arg(fieldName(f), QString::fromLatin1(sent[f]), QString::fromLatin1(defaults[f])));
    }
    v.verified = v.differences.empty();
    if (v.verified)
        v.message = tr("Verified: the board's readout shows exactly the configuration sent (%1).").arg(describeConfig(sent));
    else
        v.message = tr("NOT verified: the board does not hold what was sent: %1. The board now holds a partial or "
                       "different configuration, which the firmware completes with its built-in defaults. Do not use "
                       "it on a patient: set SW1 to config, reset the board and push again.")
                        .arg(parts.join(QStringLiteral("; ")));
    return v;
}

} // namespace rehab::device
