# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_rehabctl_wheelchair LABELS app wheelchair)
add_dependencies(tst_rehabctl_wheelchair rehabctl)
