# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the executables' contracts (run build/bin/... with QProcess).
rehab_add_test(tst_rehabctl_eenm DEPENDS rehabctl)
rehab_add_test(tst_rehabctl_stimulation DEPENDS rehabctl)
rehab_add_test(tst_rehabctl_wheelchair LABELS app wheelchair DEPENDS rehabctl)
if(TARGET rehab-workbench) # the registry's commands include report and the GUI's own help and man page
  rehab_add_test(tst_rehabctl_registry LABELS app TIMEOUT 300 DEPENDS rehabctl rehab-workbench)
endif()
