// SPDX-License-Identifier: GPL-3.0-or-later
// `rehabctl eenm identify`: beta, xi and wn of the muscle model from a recorded stimulation step.
#include "cli_common.h"
#include "commands.h"
#include "registry.h"

#include "core/eenm/patient_identification.h"
#include "core/io/csv.h"
#include "core/io/patient_file.h"

namespace rehab::cli {

using namespace rehab::eenm;

Options identifyOptions()
{
    return {
        opt("csv", "The recording: columns time [s], stimulus [V], force.", "file").unit("path").def("required").range("a CSV of 3 columns"),
        opt("save-patient", "Write the fitted patient to this patient file.", "file").unit("path").def("none").range("a writable file"),
        opt("name", "Name for the saved patient.", "name").unit("text").def("the fit's name").range("any text"),
        opt("residuals", "Write t, force, model, residual to this CSV.", "file").unit("path").def("none").range("a writable file"),
        flag("json", "Print JSON instead of text."),
    };
}

int runIdentifyCommand(const QCommandLineParser &p)
{
    if (!p.isSet(QStringLiteral("csv")))
        throw UsageError(QStringLiteral("--csv FILE is required (columns: time, stimulus, force)"));
    const io::CsvReadResult csv = io::readCsvFile(p.value(QStringLiteral("csv")), 3);
    if (!csv.table)
        throw UsageError(QStringLiteral("--csv: %1").arg(csv.error));
    ForceRecording rec{csv.table->columns[0], csv.table->columns[1], csv.table->columns[2]};
    IdentificationResult r = identifyPatient(rec);
    if (!r.patient)
        throw UsageError(QStringLiteral("--csv: %1").arg(r.error));
    if (p.isSet(QStringLiteral("name")))
        r.patient->name = p.value(QStringLiteral("name"));
    if (p.isSet(QStringLiteral("save-patient")))
        if (auto e = io::writePatientFile(p.value(QStringLiteral("save-patient")), *r.patient))
            throw UsageError(QStringLiteral("--save-patient: %1").arg(*e));
    if (p.isSet(QStringLiteral("residuals")))
        if (auto e = io::writeCsvFile(p.value(QStringLiteral("residuals")), {"t", "force", "model", "residual"},
                                      {&rec.timeS, &rec.force, &r.model, &r.residuals}))
            throw UsageError(QStringLiteral("--residuals: %1").arg(*e));
    const Patient &f = *r.patient;
    if (p.isSet(QStringLiteral("json"))) {
        printJson({{QStringLiteral("beta"), f.beta},
                   {QStringLiteral("xi"), f.xi},
                   {QStringLiteral("wn"), f.wnRadS},
                   {QStringLiteral("nrmse"), r.nrmsePct},
                   {QStringLiteral("fitPct"), r.fitPct},
                   {QStringLiteral("iterations"), r.iterations},
                   {QStringLiteral("samples"), static_cast<qint64>(rec.timeS.size())},
                   {QStringLiteral("initialGuess"), QJsonObject{{QStringLiteral("beta"), r.initialGuess.beta},
                                                               {QStringLiteral("xi"), r.initialGuess.xi},
                                                               {QStringLiteral("wn"), r.initialGuess.wnRadS}}}});
    } else {
        printLine(QStringLiteral("beta = %1 N.s, xi = %2, wn = %3 rad/s").arg(f.beta, 0, 'g', 5).arg(f.xi, 0, 'g', 4).arg(f.wnRadS, 0, 'g', 5));
        printLine(QStringLiteral("NRMSE = %1 % (fit %2 %), %3 samples, %4 iterations")
                      .arg(r.nrmsePct, 0, 'f', 2)
                      .arg(r.fitPct, 0, 'f', 2)
                      .arg(rec.timeS.size())
                      .arg(r.iterations));
    }
    return ExitOk;
}

} // namespace rehab::cli
