// SPDX-License-Identifier: GPL-3.0-or-later
// When a response counts as settled: its in-band tail must last a share of the record (stated in the UI).
#pragma once

namespace rehab::control {

/// A response inside the settling band around its own last sample for less than this share of the record's
/// duration is still on its way (a creep, a limit cycle at the band's edge): it has no settling time.
inline constexpr double MinSettledTailFraction = 0.10;

} // namespace rehab::control
