# SPDX-License-Identifier: GPL-3.0-or-later
# core/eenm: the stimulator: patient model, PID design, sizing, Timer 0, the study that ties them together.
target_sources(rehab_core PRIVATE
  patient.cpp
  pid_design.cpp
  pic_timer.cpp
  sizing.cpp
  firmware_format.cpp
  eenm_study.cpp
  isr_budget.cpp
  robustness.cpp
  timing_study.cpp
  patient_identification.cpp
  stimulation.cpp
  recruitment_identification.cpp
  pulse_simulation.cpp
)
if(REHAB_SANITIZE)
  # Instantiates Eigen::EigenSolver<MatrixXd> as core/control's -O1 files do: the same level, so that whichever copy
  # the linker keeps is the fast one (see core/control/CMakeLists.txt).
  set_source_files_properties(pid_design.cpp TARGET_DIRECTORY rehab_core
    PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()
