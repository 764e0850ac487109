# SPDX-License-Identifier: GPL-3.0-or-later
# tests/device: the PIC18F4520 formatter, readout parser, protocol engine, and the virtual board over pseudo-terminals.
rehab_add_test(tst_firmware_fields LABELS device TIMEOUT 30)
rehab_add_test(tst_readout_parser LABELS device TIMEOUT 30)
rehab_add_test(tst_pic18_protocol LABELS device TIMEOUT 30)
rehab_add_test(tst_audit_log LABELS device TIMEOUT 30)
rehab_add_test(tst_pic18_device LIBS rehab_virtual Qt6::SerialPort LABELS device TIMEOUT 90)
rehab_add_test(tst_device_cli LABELS device TIMEOUT 90)
add_dependencies(tst_device_cli rehabctl)
rehab_add_test(tst_dsp_protocol LABELS device TIMEOUT 30)
rehab_add_test(tst_wheelchair_device LIBS rehab_virtual Qt6::SerialPort LABELS device TIMEOUT 60)
rehab_add_test(tst_wheelchair_cli LABELS device TIMEOUT 60)
add_dependencies(tst_wheelchair_cli rehabctl)
rehab_add_test(tst_dsp_monitor LABELS device TIMEOUT 30)
