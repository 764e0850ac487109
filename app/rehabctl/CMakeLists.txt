# SPDX-License-Identifier: GPL-3.0-or-later
# rehabctl: the headless command line. One file per command group.
add_executable(rehabctl
  main.cpp
  cli_common.cpp
  study_options.cpp
  eenm_command.cpp
  robustness_command.cpp
  identify_command.cpp
  device_command.cpp
  devsim_command.cpp
  wheelchair_command.cpp
  wheelchair_device_command.cpp
)
target_link_libraries(rehabctl PRIVATE rehab_core rehab_virtual rehab_build_flags)
if(TARGET rehab_widgets)
  target_sources(rehabctl PRIVATE report_command.cpp)
  target_link_libraries(rehabctl PRIVATE rehab_widgets)
  target_compile_definitions(rehabctl PRIVATE REHAB_CLI_WITH_GUI)
endif()
