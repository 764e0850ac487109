# SPDX-License-Identifier: GPL-3.0-or-later
# Tests: QtTest executables found by name (tst_<what>.cpp), mirroring the source tree.
set(REHAB_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# rehab_add_test(<name> [LIBS lib...] [LABELS label...] [TIMEOUT s]): builds <name>.cpp of the calling folder.
function(rehab_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rehab_core Qt6::Test rehab_build_flags ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    REHAB_TEST_DATA_DIR="${REHAB_TEST_DATA_DIR}"
    REHAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8"
    TIMEOUT ${T_TIMEOUT}
    LABELS "${T_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(device)
add_subdirectory(fuzz)
if(TARGET rehab_widgets)
  add_subdirectory(widgets)
endif()
