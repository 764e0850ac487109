// SPDX-License-Identifier: GPL-3.0-or-later
// SISO transfer functions, continuous (s) or discrete (z), with poles, zeros, DC gain and interconnections.
#include "core/control/transfer_function.h"

#include <limits>

namespace rehab::control {

double TransferFunction::dcGain() const
{
    const double at = isDiscrete() ? 1.0 : 0.0;
    const double n = num.evaluate(at);
    const double d = den.evaluate(at);
    if (d == 0.0)
        return n == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                        : (n > 0 ? 1.0 : -1.0) * std::numeric_limits<double>::infinity();
    return n / d;
}

TransferFunction TransferFunction::normalized() const
{
    const double lead = den.leading();
    if (lead == 0.0)
        return *this;
    return {num * (1.0 / lead), den * (1.0 / lead), samplingTimeS};
}

TransferFunction TransferFunction::series(const TransferFunction &other) const
{
    return {num * other.num, den * other.den, samplingTimeS};
}

TransferFunction TransferFunction::unityFeedback() const
{
    return {num, den + num, samplingTimeS};
}

} // namespace rehab::control
