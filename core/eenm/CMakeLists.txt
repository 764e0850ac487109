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
