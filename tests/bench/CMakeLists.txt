# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks: built by `cmake --build build --target benchmarks`, never part of ctest.
add_custom_target(benchmarks)

# rehab_add_benchmark(<name> [LIBS lib...]): builds <name>.cpp of this folder, excluded from `all`.
function(rehab_add_benchmark name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(${name} PRIVATE rehab_core rehab_build_flags ${B_LIBS})
  target_compile_definitions(${name} PRIVATE REHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(benchmarks ${name})
endfunction()

rehab_add_benchmark(bench_loop_simulator)

if(TARGET rehab_widgets)
  rehab_add_benchmark(bench_workbench LIBS rehab_widgets Qt6::Test) # edit -> redraw, start -> shown window, report
endif()
rehab_add_benchmark(bench_stability_region) # 400 x 400 PID region map
rehab_add_benchmark(bench_margins) # one margin computation of the digital loop
rehab_add_benchmark(bench_timing_study) # the timing study of the average patient, against one plain study
rehab_add_benchmark(bench_frequency_response) # the Frequency view's Bode and Nyquist data, against the margins
rehab_add_benchmark(bench_pulse_simulation) # the pulse-level loop of 10 s at 40 Hz / 1 kHz, against the linear loop
rehab_add_benchmark(bench_long_csv) # eenm simulate --csv of 3.6 M samples: streamed vs stored, peak RSS, throughput
if(TARGET rehab_widgets)
  rehab_add_benchmark(bench_telemetry LIBS rehab_widgets Qt6::Test) # 50 Hz telemetry in the Device view for 10 minutes
  rehab_add_benchmark(bench_wheelchair_tab LIBS rehab_widgets Qt6::Test) # speed-loop marker drag -> marker, step, metrics
endif()
if(TARGET rehab_widgets)
  rehab_add_benchmark(bench_device_link LIBS rehab_widgets Qt6::Test) # event-loop lag while pushing and with telemetry
endif()
