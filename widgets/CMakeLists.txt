# SPDX-License-Identifier: GPL-3.0-or-later
# rehab_widgets: the Qt Widgets parts (plots, EENM-PID tab, report, main window) and the compiled-in translations.
add_library(rehab_widgets STATIC
  plot/response_plot.cpp
  eenm/patient_panel.cpp
  eenm/spec_panel.cpp
  eenm/results_panel.cpp
  eenm/eenm_tab.cpp
  eenm/clinician_words.cpp
  eenm/study_plots.cpp
  plot/frequency_view.cpp
  device/pic18_panel.cpp
  eenm/output_limit_editor.cpp
  eenm/robustness_plots.cpp
  eenm/robustness_view.cpp
  eenm/timing_view.cpp
  eenm/stimulation_view.cpp
  eenm/identify_dialog.cpp
  report/eenm_report.cpp
  report/report_layout.cpp
  report/chair_report.cpp
  report/report_details_dialog.cpp
  wheelchair/chair_document.cpp
  wheelchair/wheelchair_tab.cpp
  wheelchair/chair_panel.cpp
  wheelchair/profile_panel.cpp
  wheelchair/motor_identify_dialog.cpp
  wheelchair/motion_view.cpp
  wheelchair/floor_plan_view.cpp
  wheelchair/sip_puff_view.cpp
  plot/region_plot.cpp
  wheelchair/speed_loop_view.cpp
  main_window.cpp
  session_recovery.cpp
  translations.cpp
  plot/strip_chart.cpp
  device/dsp_panel.cpp
  device/pressure_calibration.cpp
  device/frame_console.cpp
  spin_box.cpp
  live_run.cpp
  device/port_combo.cpp
)
target_link_libraries(rehab_widgets
  PUBLIC rehab_core rehab_virtual Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE rehab_build_flags)
rehab_precompile(rehab_widgets ${REHAB_PCH_WIDGETS})
# Unity groups: the Qt Widgets and QCustomPlot headers parsed once per group instead of once per file. Files that
# define the same helper names (e.g. pic18_panel and dsp_panel, or their own tr()) sit in different groups.
rehab_unity_group(rehab_widgets eenm eenm/patient_panel.cpp eenm/spec_panel.cpp eenm/results_panel.cpp eenm/eenm_tab.cpp
  eenm/clinician_words.cpp eenm/output_limit_editor.cpp)
rehab_unity_group(rehab_widgets plots eenm/robustness_plots.cpp eenm/robustness_view.cpp eenm/identify_dialog.cpp
  plot/response_plot.cpp plot/region_plot.cpp plot/strip_chart.cpp)
rehab_unity_group(rehab_widgets report report/eenm_report.cpp report/report_details_dialog.cpp wheelchair/wheelchair_tab.cpp)
rehab_unity_group(rehab_widgets chair wheelchair/chair_panel.cpp wheelchair/motion_view.cpp wheelchair/floor_plan_view.cpp
  wheelchair/motor_identify_dialog.cpp report/report_layout.cpp)
rehab_unity_group(rehab_widgets chair_b wheelchair/speed_loop_view.cpp wheelchair/chair_document.cpp device/dsp_panel.cpp
  eenm/study_plots.cpp)
rehab_unity_group(rehab_widgets device device/pic18_panel.cpp device/frame_console.cpp device/port_combo.cpp spin_box.cpp
  translations.cpp wheelchair/sip_puff_view.cpp report/chair_report.cpp)
rehab_unity_group(rehab_widgets main main_window.cpp session_recovery.cpp wheelchair/profile_panel.cpp)

qt_add_resources(rehab_widgets rehab_widgets_icons
  PREFIX /rehab
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/rehab-workbench.svg)

# Brazilian Portuguese, compiled and embedded under :/i18n/. `cmake --build build --target update_translations`
# refreshes the .ts from the sources of core, widgets and the apps.
file(GLOB_RECURSE REHAB_TR_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
  ${PROJECT_SOURCE_DIR}/virtual/*.cpp ${PROJECT_SOURCE_DIR}/virtual/*.h
  ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
  ${PROJECT_SOURCE_DIR}/app/*.cpp)
qt_add_translations(rehab_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rehab_pt_BR.ts
  SOURCES ${REHAB_TR_SOURCES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
