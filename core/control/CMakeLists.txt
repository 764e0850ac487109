# SPDX-License-Identifier: GPL-3.0-or-later
# core/control: polynomials, transfer functions, discretization, loop simulation, metrics.
target_sources(rehab_core PRIVATE
  polynomial.cpp
  transfer_function.cpp
  state_space.cpp
  discretize.cpp
  loop_simulator.cpp
  loop_lanes.cpp
  parameter_family.cpp
  step_metrics.cpp
  routh.cpp
  jury.cpp
  stability_region.cpp
  margins.cpp
  digital_loop.cpp
  frequency_response.cpp
  margin_rules.cpp
  interrupt_budget.cpp
  eigenvalues.cpp
)
# Eigen's eigenvalue solver is instantiated once, in eigenvalues.cpp; routh.cpp's generalized solver beside it. (The rest of rehab_core is not in
# unity groups: nearly every file defines its own tr() helper for lupdate's contexts, and its compile time is Eigen's
# code generation, not header parsing.)
rehab_unity_group(rehab_core eigen polynomial.cpp state_space.cpp routh.cpp eigenvalues.cpp)
if(REHAB_SANITIZE)
  # The sanitizer build is -O0, where Eigen's eigenvalue solver is slow: tst_routh (roots of 68 000 polynomials) took
  # 132 s of CPU, 5.5 s with these files at -O1, still under both sanitizers; tst_stability_region 98 s -> 4.7 s.
  # eigenvalues.cpp is the one file that instantiates Eigen::EigenSolver<MatrixXd> (when several did, the linker kept
  # one copy of the template's code, and when it took an -O0 one both tests went back to 98 and 95 s). They compile
  # alone (own options, no PCH: GCC refuses a PCH built at another optimisation level).
  set_source_files_properties(polynomial.cpp routh.cpp jury.cpp stability_region.cpp state_space.cpp eigenvalues.cpp
    TARGET_DIRECTORY rehab_core PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
  # The batch's lane kernel and the metrics it calls: at -O0 every vector operation goes through memory, and the
  # Robustness view, which now recomputes a 1,000-patient family on every edit, ran past its test's 120 s.
  # The single loop (loop_simulator.cpp: its scalar lanes run every view's nominal step and the Fatigue view's runs) too:
  # at -O0 it was the largest share of the widget tests' time under the sanitizers (tst_language_switch, perf: 9 % in
  # its runLanes alone, most of the rest std::array's operator[] called from it).
  set_source_files_properties(loop_lanes.cpp step_metrics.cpp loop_simulator.cpp
    TARGET_DIRECTORY rehab_core PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()
