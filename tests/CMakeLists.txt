# SPDX-License-Identifier: GPL-3.0-or-later
# Tests: QtTest executables found by name (tst_<what>.cpp), mirroring the source tree.
set(REHAB_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(REHAB_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The runner's main and the registry every test file joins (tests/support/test_runner.h).
add_library(rehab_test_runner STATIC support/test_runner.cpp)
target_include_directories(rehab_test_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rehab_test_runner PRIVATE rehab_core Qt6::Test rehab_build_flags)

# rehab_test_flags(<target>): what every runner's files are compiled with. Qt6::Test defines QT_TESTCASE_BUILDDIR and
# QT_TESTCASE_SOURCEDIR as the target's own folders, which would make each runner's precompiled header its own (GCC
# refuses a PCH when a macro defined at its making is defined differently): no test uses QFINDTESTDATA (the data
# folder is REHAB_TEST_DATA_DIR), so they are undefined (FLAGS come after DEFINES on the compiler's command line).
function(rehab_test_flags target)
  target_compile_definitions(${target} PRIVATE
    REHAB_TEST_DATA_DIR="${REHAB_TEST_DATA_DIR}"
    REHAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    REHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -UQT_TESTCASE_BUILDDIR -UQT_TESTCASE_SOURCEDIR)
endfunction()
# One precompiled header (test_main.h and REHAB_PCH_CORE) made with the runner library and reused by every runner
# that sets no headers of its own: one 17 s CPU compile per build instead of one per runner.
rehab_test_flags(rehab_test_runner)
rehab_precompile(rehab_test_runner support/test_main.h ${REHAB_PCH_CORE})

# Seconds each long test took (ASan build, -j2, the slowest of the two builds): ctest -j starts the costliest first
# when it has no timings of its own yet (a clean clone), so a long test does not start last and run alone.
set(REHAB_TEST_COSTS
  tst_robustness_view=80 tst_language_switch=56 tst_session_recovery=42 tst_chair_report=32 tst_main_window=26
  tst_value_fields=21 tst_rehabctl_eenm=21 tst_pic18_panel=19 tst_pic18_device=15 tst_device_cli=15 tst_dsp_panel=15
  tst_chair_files=13 tst_speed_loop_view=12 tst_wheelchair_device=11 tst_layout_screenshots=10 tst_routh=16
  tst_stability_region=14)

# rehab_add_test(<name> [LIBS lib...] [LABELS label...] [TIMEOUT s] [DEPENDS target...]): <name>.cpp of the calling
# folder joins that folder's runner, tst_<folder> (tests/core/control -> tst_core_control): one executable and one
# link per folder instead of one per file. ctest runs `tst_<folder> <name>`, which runs that file's QTEST_MAIN.
# DEPENDS: targets the test runs (rehabctl, rehab-workbench), built before the runner.
function(rehab_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;LABELS;DEPENDS" ${ARGN})
  file(RELATIVE_PATH folder ${REHAB_TESTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE "/" "_" folder "${folder}")
  set(runner tst_${folder})
  if(NOT TARGET ${runner})
    add_executable(${runner})
    target_link_libraries(${runner} PRIVATE rehab_test_runner rehab_core Qt6::Test rehab_build_flags)
    # With REHAB_UNITY_BUILD, four files per translation unit: the precompiled header's load and the instantiations
    # every test makes (QTest's comparisons, Qt's containers) once per four files (four widget test files: 23.6 s of
    # CPU alone, 10.3 s together). A file's helpers in an anonymous namespace must not repeat another file's names
    # (shared ones go to a header: tests/widgets/widget_test_util.h); -Wsubobject-linkage, meant for headers included
    # by many files, would flag each test class that keeps an anonymous-namespace type, as every file is included once.
    if(REHAB_UNITY_BUILD)
      set_target_properties(${runner} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
      target_compile_options(${runner} PRIVATE -Wno-subobject-linkage)
    endif()
    rehab_test_flags(${runner})
    # Every file of the runner starts with test_main.h (its QTEST_MAIN registers the file's test instead of defining
    # main). A folder whose files all parse more (tests/widgets: Qt Widgets, QCustomPlot) sets REHAB_RUNNER_PCH_HEADERS
    # and gets a precompiled header of its own with them; the others reuse the runner library's.
    if(NOT REHAB_PCH)
      target_compile_options(${runner} PRIVATE -include ${REHAB_TESTS_DIR}/support/test_main.h)
    elseif(REHAB_RUNNER_PCH_HEADERS)
      target_precompile_headers(${runner} PRIVATE ${REHAB_TESTS_DIR}/support/test_main.h ${REHAB_PCH_CORE}
                                ${REHAB_RUNNER_PCH_HEADERS})
    else()
      target_precompile_headers(${runner} REUSE_FROM rehab_test_runner)
    endif()
  endif()
  target_sources(${runner} PRIVATE ${name}.cpp)
  if(T_LIBS)
    target_link_libraries(${runner} PRIVATE ${T_LIBS})
  endif()
  if(T_DEPENDS)
    add_dependencies(${runner} ${T_DEPENDS})
  endif()
  add_test(NAME ${name} COMMAND ${runner} ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set(cost 1)
  foreach(entry IN LISTS REHAB_TEST_COSTS)
    if(entry MATCHES "^${name}=([0-9]+)$")
      set(cost ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8"
    TIMEOUT ${T_TIMEOUT}
    COST ${cost}
    LABELS "${T_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(device)
add_subdirectory(fuzz)
add_subdirectory(package)
if(TARGET rehab_widgets)
  add_subdirectory(widgets)
endif()
