# SPDX-License-Identifier: GPL-3.0-or-later
# rehabctl: the headless command line. One file per command group.
add_executable(rehabctl
  main.cpp
  cli_common.cpp
  study_options.cpp
  eenm_command.cpp
  wheelchair_command.cpp
)
target_link_libraries(rehabctl PRIVATE rehab_core rehab_build_flags)
