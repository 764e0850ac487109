// SPDX-License-Identifier: GPL-3.0-or-later
// A recorded motor voltage step as a CSV table (time, input voltage, speed) into the first-order identification.
#pragma once

#include "core/io/csv.h"
#include "core/wheelchair/motor_identification.h"

namespace rehab::io {

/// From a CSV table with the columns time [s], input voltage [V], wheel speed (in this order).
wheelchair::IdentificationResult identifyMotorStep(const CsvTable &table, const wheelchair::IdentificationParams &params = {});

} // namespace rehab::io
