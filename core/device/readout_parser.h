// SPDX-License-Identifier: GPL-3.0-or-later
// The PIC18F4520's boot readout, parsed by the order of its headers (Latin-1 tolerant), and push verification.
#pragma once

#include "core/device/pic18_config.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace rehab::device {

struct ReadoutField {
    bool stored = false;  ///< "Iniciando leitura do parâmetro X"; false: "Configuração X ... não está gravada"
    QByteArray value;     ///< the bytes printed after "= " (as the EEPROM holds them; Latin-1)
    QString label;        ///< as printed before " = " (the real firmware prints "Y" for N and "T0CON")
    QString headerName;   ///< the X of the header or of the "not stored" line
};

struct Pic18Readout {
    std::array<ReadoutField, Pic18FieldCount> fields;

    const ReadoutField &operator[](Pic18Field f) const { return fields[static_cast<int>(f)]; }
    ReadoutField &operator[](Pic18Field f) { return fields[static_cast<int>(f)]; }
    /// The strings the firmware runs with: the stored value, or its built-in default where nothing is stored.
    Pic18Config effective() const;
    bool allStored() const;
};

struct ReadoutParseResult {
    enum class Status {
        Complete,   ///< seven parameters and "Final da leitura dos parâmetros da EEPROM"
        Incomplete, ///< what is there is consistent; more bytes are needed
        Malformed,  ///< the bytes cannot be a readout of this firmware (see error)
    };
    Status status = Status::Incomplete;
    std::optional<Pic18Readout> readout; ///< set when Complete
    int parsedFields = 0;                ///< parameters recognised so far
    qsizetype endOffset = 0;             ///< where the readout ends in the input (Complete)
    QString error;                       ///< Malformed: what is wrong

    bool complete() const { return status == Status::Complete; }
};

/// True when the bytes contain the start of a readout (a header or a "not stored" line).
bool containsReadoutStart(QByteArrayView bytes);

/// Parses the first readout in the bytes. Headers are matched on their ASCII parts ("Iniciando leitura do par",
/// "metro X da EEPROM", " do controlador n"), lines may end in \r or \n, and the k-th parameter is the k-th header:
/// labels are not trusted (the firmware prints "Y =" for N).
ReadoutParseResult parseBootReadout(QByteArrayView bytes);

struct FieldDifference {
    Pic18Field field = Pic18Field::Ts;
    QByteArray sent;
    bool stored = false;  ///< false: the board reports it not stored and runs with its default
    QByteArray reported;  ///< what the board printed (stored) or its default (not stored)
};

struct VerificationResult {
    bool verified = false;
    std::vector<FieldDifference> differences;
    QString message; ///< plain text for the user
};

/// The readout must show exactly what was sent, field by field.
VerificationResult verifyReadout(const Pic18Config &sent, const Pic18Readout &readout);

/// Text of a value as the user should see it: printable Latin-1 as is, other bytes as \xNN.
QString printableValue(const QByteArray &bytes);

} // namespace rehab::device
