# SPDX-License-Identifier: GPL-3.0-or-later
rehab_add_test(tst_reference)
