# SPDX-License-Identifier: GPL-3.0-or-later
# Widget tests (offscreen): the EENM-PID tab, the main window, the plot, the report, the translations.
rehab_add_test(tst_response_plot LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_eenm_tab LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_main_window LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_eenm_report LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_translations LIBS rehab_widgets LABELS widgets)
target_compile_definitions(tst_translations PRIVATE
  REHAB_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  REHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(tst_eenm_report PRIVATE REHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_eenm_report rehabctl rehab-workbench)
rehab_add_test(tst_pic18_panel LIBS rehab_widgets LABELS widgets device TIMEOUT 120)
rehab_add_test(tst_robustness_view LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_chair_panel LIBS rehab_widgets LABELS widgets)
target_compile_definitions(tst_chair_panel PRIVATE REHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rehab_add_test(tst_chair_files LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_motion_view LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_sip_puff_view LIBS rehab_widgets LABELS widgets)
rehab_add_test(tst_dsp_panel LIBS rehab_widgets LABELS widgets device TIMEOUT 120)
rehab_add_test(tst_chair_report LIBS rehab_widgets LABELS widgets)
add_dependencies(tst_chair_report rehabctl)
rehab_add_test(tst_speed_loop_view LIBS rehab_widgets LABELS widgets)
