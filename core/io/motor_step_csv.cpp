// SPDX-License-Identifier: GPL-3.0-or-later
// A recorded motor voltage step as a CSV table (time, input voltage, speed) into the first-order identification.
#include "core/io/motor_step_csv.h"

#include <QCoreApplication>

namespace rehab::io {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}
} // namespace

wheelchair::IdentificationResult identifyMotorStep(const CsvTable &table, const wheelchair::IdentificationParams &params)
{
    if (table.columns.size() < 3) {
        wheelchair::IdentificationResult r;
        r.error = tr("The CSV needs three columns: time [s], input voltage [V], wheel speed.");
        return r;
    }
    return wheelchair::identifyFirstOrder(table.columns[0], table.columns[1], table.columns[2], params);
}

} // namespace rehab::io
