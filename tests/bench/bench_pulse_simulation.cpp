// SPDX-License-Identifier: GPL-3.0-or-later
// The pulse-level loop of 10 s at 40 Hz stimulation and 1 kHz control, against the linear loop and the 30 ms budget.
#include "core/eenm/eenm_study.h"
#include "core/eenm/pulse_simulation.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace rehab;

namespace {
/// The median of `repeats` timings of fn [ms].
template <typename Fn>
double medianMs(int repeats, Fn fn)
{
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer clock;
        clock.start();
        fn();
        ms.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}
constexpr double BudgetMs = 30.0; // edit -> redraw (bench_workbench)
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    eenm::StudySpec study; // the average patient, Ts = 1 ms, te = 4 s
    const eenm::StudyResult design = eenm::runStudy(study);
    if (!design.ok()) {
        std::printf("the design failed: %s\n", qPrintable(design.error));
        return 1;
    }
    eenm::PulseSimulationSpec spec;
    spec.patient = study.patient;
    spec.gains = design.design.design->gains;
    spec.samplingTimeS = study.design.samplingTimeS;
    spec.durationS = 10.0;
    spec.stimulator.frequencyHz = 40.0;
    const control::LoopConfig linear = eenm::linearLoopConfigFor(spec);
    const control::TransferFunction plant = eenm::plantTransferFunction(spec.patient);
    double sink = 0.0;
    const double linearMs = medianMs(21, [&] { sink += double(control::simulateLoop(plant, linear)->samples); });
    const double studyMs = medianMs(11, [&] { sink += eenm::runStudy(study).metrics.settlingTimeS; });
    for (const eenm::Modulation m : {eenm::Modulation::PulseWidth, eenm::Modulation::Amplitude, eenm::Modulation::Frequency}) {
        for (const bool linearize : {true, false}) {
            spec.stimulator.modulation = m;
            spec.linearize = linearize;
            eenm::PulseSimulationResult last;
            const double pulseMs = medianMs(21, [&] { last = eenm::simulatePulses(spec); });
            if (!last.ok()) {
                std::printf("the pulse simulation failed: %s\n", qPrintable(last.error));
                return 1;
            }
            std::printf("%-9s %-13s %zu samples, %zu pulses: median %.2f ms = %.1f x the linear loop (%.2f ms), %.2f x one "
                        "study (%.2f ms); %.1f %% of the %.0f ms budget %s\n",
                        qPrintable(eenm::modulationKey(m)), linearize ? "linearized" : "direct", last.loop.t.size(),
                        last.pulses.t.size(), pulseMs, pulseMs / linearMs, linearMs, pulseMs / studyMs, studyMs,
                        100.0 * pulseMs / BudgetMs, BudgetMs, pulseMs < BudgetMs ? "OK" : "OVER");
        }
    }
    std::printf("(checksum %g)\n", sink);
    return 0;
}
