# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_polynomial)
rehab_add_test(tst_discretize)
rehab_add_test(tst_quantizer)
rehab_add_test(tst_loop_simulator)
rehab_add_test(tst_step_metrics)
rehab_add_test(tst_reference)
