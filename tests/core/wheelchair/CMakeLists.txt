# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_kinematics LABELS wheelchair)
rehab_add_test(tst_motor_identification LABELS wheelchair)
rehab_add_test(tst_sip_puff_decoder LABELS wheelchair)
rehab_add_test(tst_drive_simulator LABELS wheelchair)
rehab_add_test(tst_chair_setup LABELS wheelchair)
rehab_add_test(tst_flow_synthesis LABELS wheelchair)
