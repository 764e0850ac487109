# SPDX-License-Identifier: GPL-3.0-or-later
# rehabctl: the headless command line. One table of commands (registry.cpp), one file per command group, one per
# wheelchair command; the man pages and the bash completion are made from the table after the build.
add_executable(rehabctl
  main.cpp
  registry.cpp
  cli_common.cpp
  study_options.cpp
  eenm_command.cpp
  robustness_command.cpp
  timing_command.cpp
  identify_command.cpp
  stimulation_command.cpp
  device_command.cpp
  devsim_command.cpp
  wheelchair_common.cpp
  wheelchair_stability.cpp
  wheelchair_region.cpp
  wheelchair_identify.cpp
  wheelchair_decode.cpp
  wheelchair_simulate.cpp
  wheelchair_margins.cpp
  wheelchair_budget.cpp
  margins_output.cpp
  wheelchair_device_command.cpp
)
target_link_libraries(rehabctl PRIVATE rehab_core rehab_virtual rehab_build_flags)
# The library's precompiled header, not one of its own (9 s of CPU): the same headers, made with a subset of these
# defines (GCC refuses it, and -Werror fails the build, if a define it was made with differs here).
if(REHAB_PCH)
  target_precompile_headers(rehabctl REUSE_FROM rehab_core)
endif()
string(TIMESTAMP REHAB_MAN_DATE "%Y-%m-%d" UTC) # honours SOURCE_DATE_EPOCH
target_compile_definitions(rehabctl PRIVATE REHAB_MAN_DATE="${REHAB_MAN_DATE}")
if(TARGET rehab_widgets)
  target_sources(rehabctl PRIVATE report_command.cpp)
  target_link_libraries(rehabctl PRIVATE rehab_widgets)
  target_compile_definitions(rehabctl PRIVATE REHAB_CLI_WITH_GUI)
endif()

# Generated from the command table, so that they cannot drift from it.
set(REHAB_CLI_DOCS_DIR ${CMAKE_BINARY_DIR}/share CACHE INTERNAL "man pages and completion made by rehabctl")
add_custom_command(TARGET rehabctl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${REHAB_CLI_DOCS_DIR}/man/man1 ${REHAB_CLI_DOCS_DIR}/bash-completion/completions
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:rehabctl> --man rehabctl > ${REHAB_CLI_DOCS_DIR}/man/man1/rehabctl.1
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:rehabctl> --man rehab-workbench > ${REHAB_CLI_DOCS_DIR}/man/man1/rehab-workbench.1
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:rehabctl> --completion bash > ${REHAB_CLI_DOCS_DIR}/bash-completion/completions/rehabctl
  COMMENT "rehabctl: man pages and bash completion from the command table"
  VERBATIM)

# Translations need no files: qt_add_translations embeds the .qm in rehab_widgets (:/i18n/), so the installed
# programs find them wherever they are. Qt's own (dialog buttons) come from Qt's folder (qt6-translations-l10n).
install(TARGETS rehabctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${REHAB_CLI_DOCS_DIR}/man/man1/rehabctl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
if(TARGET rehab_widgets)
  install(FILES ${REHAB_CLI_DOCS_DIR}/man/man1/rehab-workbench.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${REHAB_CLI_DOCS_DIR}/bash-completion/completions/rehabctl
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
