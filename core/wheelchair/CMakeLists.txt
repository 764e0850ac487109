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
