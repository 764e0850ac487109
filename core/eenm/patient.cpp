// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's muscle force model (thesis eq. 1.1) and the Law & Shields presets (thesis table 4.1).
#include "core/eenm/patient.h"

#include <QCoreApplication>
#include <QLocale>

#include <array>
#include <cmath>

namespace rehab::eenm {

namespace {
constexpr std::array<PatientPreset, 5> Presets{{
    {"avg", QT_TRANSLATE_NOOP("rehab::eenm", "Average patient (EENM-PID program)"), 30.5, 0.69, 14.4},
    {"p1", QT_TRANSLATE_NOOP("rehab::eenm", "Patient 1 (Law & Shields 2006)"), 30.0, 0.68, 14.7},
    {"p2", QT_TRANSLATE_NOOP("rehab::eenm", "Patient 2 (Law & Shields 2006)"), 32.8, 0.80, 12.7},
    {"p3", QT_TRANSLATE_NOOP("rehab::eenm", "Patient 3 (Law & Shields 2006)"), 27.0, 0.63, 15.8},
    {"p4", QT_TRANSLATE_NOOP("rehab::eenm", "Patient 4 (Law & Shields 2006)"), 32.1, 0.65, 14.5},
}};

QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

std::optional<QString> checkRange(const char *field, double v, double max, const char *unit)
{
    if (std::isfinite(v) && v > 0.0 && v <= max)
        return std::nullopt;
    return tr("%1 must be a number above 0 and at most %2%3 (got %4).")
        .arg(QLatin1String(field))
        .arg(max)
        .arg(QLatin1String(unit))
        .arg(v);
}
} // namespace

std::span<const PatientPreset> patientPresets()
{
    return Presets;
}

std::optional<Patient> presetPatient(const QString &key)
{
    for (const PatientPreset &p : Presets) {
        if (key == QLatin1String(p.key)) {
            Patient patient;
            patient.id = key;
            patient.name = tr(p.label);
            patient.beta = p.beta;
            patient.xi = p.xi;
            patient.wnRadS = p.wnRadS;
            return patient;
        }
    }
    return std::nullopt;
}

std::optional<QString> validatePatient(const Patient &p)
{
    if (auto e = checkRange("beta", p.beta, PatientLimits::BetaMax, " N.s"))
        return e;
    if (auto e = checkRange("xi", p.xi, PatientLimits::XiMax, ""))
        return e;
    return checkRange("wn", p.wnRadS, PatientLimits::WnMaxRadS, " rad/s");
}

QStringList patientPlausibilityWarnings(const Patient &p)
{
    using P = PatientPlausibility;
    QStringList out;
    const QLocale loc;
    auto check = [&](double v, double lo, double hi, const char *text) {
        if (std::isfinite(v) && (v < lo || v > hi))
            out << tr(text).arg(loc.toString(v), loc.toString(lo), loc.toString(hi));
    };
    check(p.beta, P::BetaLow, P::BetaHigh,
          QT_TRANSLATE_NOOP("rehab::eenm", "β = %1 N·s is outside the range of measured patients (%2 to %3 N·s, "
                                           "Law & Shields 2006); check the value and its unit."));
    check(p.xi, P::XiLow, P::XiHigh,
          QT_TRANSLATE_NOOP("rehab::eenm", "ξ = %1 is outside the range of measured patients (%2 to %3, "
                                           "Law & Shields 2006); check the value."));
    check(p.wnRadS, P::WnLowRadS, P::WnHighRadS,
          QT_TRANSLATE_NOOP("rehab::eenm", "ωn = %1 rad/s is outside the range of measured patients (%2 to %3 rad/s, "
                                           "Law & Shields 2006); check the value and its unit (rad/s, not Hz)."));
    return out;
}

control::TransferFunction plantTransferFunction(const Patient &p)
{
    using control::Polynomial;
    const double wn2 = p.wnRadS * p.wnRadS;
    return control::TransferFunction::continuous(Polynomial::constant(p.beta * wn2),
                                                 Polynomial::fromDescending({1.0, 2.0 * p.xi * p.wnRadS, wn2}));
}

} // namespace rehab::eenm
