# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_routh LABELS control TIMEOUT 300)
rehab_add_test(tst_jury LABELS control)
rehab_add_test(tst_stability_region LABELS control)
