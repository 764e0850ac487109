# SPDX-License-Identifier: GPL-3.0-or-later
# The two executables: rehabctl (headless) and rehab-workbench (GUI).
add_subdirectory(rehabctl)
if(TARGET rehab_widgets)
  add_subdirectory(rehab-workbench)
endif()
