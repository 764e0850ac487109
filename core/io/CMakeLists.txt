# SPDX-License-Identifier: GPL-3.0-or-later
# core/io: patient and session files, CSV.
target_sources(rehab_core PRIVATE
  patient_file.cpp
  csv.cpp
  study_json.cpp
  chair_file.cpp
)
target_sources(rehab_core PRIVATE flow_recording.cpp motion_recording_csv.cpp motor_step_csv.cpp)
