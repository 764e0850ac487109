# SPDX-License-Identifier: GPL-3.0-or-later
# core/eenm: the stimulator: patient model, PID design, sizing, Timer 0, the study that ties them together.
target_sources(rehab_core PRIVATE
  patient.cpp
  pid_design.cpp
  pic_timer.cpp
  sizing.cpp
  firmware_format.cpp
  eenm_study.cpp
  robustness.cpp
  patient_identification.cpp
)
rehab_unity_group(rehab_core eenm_a patient.cpp pid_design.cpp pic_timer.cpp sizing.cpp)
rehab_unity_group(rehab_core eenm_b firmware_format.cpp eenm_study.cpp robustness.cpp patient_identification.cpp)
