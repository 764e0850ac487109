# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_patient_file)
rehab_add_test(tst_csv)
rehab_add_test(tst_flow_recording)
rehab_add_test(tst_chair_file)
