# SPDX-License-Identifier: GPL-3.0-or-later
# rehab_virtual: the virtual devices (PIC18F4520 board, wheelchair DSP) on POSIX pseudo-terminals, kept out of the UI-free core.
add_library(rehab_virtual STATIC
  pty_link.cpp
  board_runner.cpp
  pic18_device.cpp
  chair_flash.cpp
  flow_script.cpp
  chair_drive.cpp
  wheelchair_device.cpp
)
target_link_libraries(rehab_virtual PUBLIC rehab_core PRIVATE rehab_build_flags)
