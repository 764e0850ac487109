# SPDX-License-Identifier: GPL-3.0-or-later
# core/wheelchair: the sip-and-puff wheelchair: kinematics, motors, identification, the decoder, the drive simulation.
target_sources(rehab_core PRIVATE
  kinematics.cpp
  motor_model.cpp
  drive_command.cpp
  motor_identification.cpp
  sip_puff_decoder.cpp
  sip_puff_hpa.cpp
  drive_simulator.cpp
  motor_loop.cpp
  motor_family.cpp
  speed_loop_margins.cpp
  dsp_budget.cpp
  driving_profile.cpp
  chair_setup.cpp
  motion_response.cpp
  motion_recording.cpp
)
target_sources(rehab_core PRIVATE flow_synthesis.cpp chair_study.cpp)
if(REHAB_SANITIZE)
  # A speed loop's motor family (1,000 motor steps on every marker move of the Speed loops view, whichever widget test
  # shows it) runs these files' loops (SpeedLoop::update, MotorStepper::step, the traces' push_back: perf on
  # tst_speed_loop_view under the sanitizers, at -O0 26.6 s of CPU). Own options, no PCH (GCC refuses a PCH built at
  # another optimisation level).
  set_source_files_properties(motor_family.cpp motor_loop.cpp motor_model.cpp
    TARGET_DIRECTORY rehab_core PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()
