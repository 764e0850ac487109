# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_pid_design)
rehab_add_test(tst_pic_timer)
rehab_add_test(tst_sizing)
rehab_add_test(tst_firmware_format)
rehab_add_test(tst_eenm_study)
rehab_add_test(tst_robustness)
rehab_add_test(tst_patient_identification)
rehab_add_test(tst_patient_plausibility)
