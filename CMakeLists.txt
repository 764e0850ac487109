# SPDX-License-Identifier: GPL-3.0-or-later
# Rehab Control Workbench: top-level build.
cmake_minimum_required(VERSION 3.22)
project(RehabControlWorkbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)          # -std=c++20: no FMA contraction, float stays float
set(CMAKE_AUTOMOC ON)
# moc of a target does not wait for the libraries it links to be built (none of them generates a header moc reads):
# with Ninja, rehab_widgets and the test runners start compiling while rehab_core's Eigen files are still compiling.
set(CMAKE_AUTOGEN_ORIGIN_DEPENDS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Compile through ccache when it is installed (scripts/bootstrap.sh installs it): another build directory or clone
# reuses what an earlier build compiled. Paths relative to the checkout, so any folder hits the same entries; the
# sloppiness lets it cache the files compiled with a precompiled header.
find_program(REHAB_CCACHE ccache)
if(REHAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${REHAB_CCACHE})
endif()

option(REHAB_WERROR "Treat warnings as errors" ON)
option(REHAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REHAB_BUILD_GUI "Build the widgets library and rehab-workbench" ON)
option(REHAB_UNITY_BUILD "Compile the libraries' sources in unity groups and the test runners' files four to a translation unit" ON)

# rehab_unity_group(<target> <group> <source>...): with REHAB_UNITY_BUILD, these sources of <target> (relative to the
# calling folder) compile as one translation unit. Sources in no group compile alone, as do sources with their own
# compile options. Files of one group must not define the same helper names (anonymous namespaces, statics).
option(REHAB_PCH "Precompile the headers every file of a target parses (Eigen, Qt); OFF to check that each file includes what it uses" ON)
# rehab_precompile(<target> header...): the headers (system ones as <...>) parsed once per target instead of once per
# file. A source with its own optimisation level must say SKIP_PRECOMPILE_HEADERS (GCC refuses a PCH built at another).
# A wide module header (<QtCore>) costs more to precompile and load (230 MB) than its files save; these are what
# nearly every file includes, directly or through core/control/loop_simulator.h.
set(REHAB_PCH_CORE <Eigen/Dense> <QString> <QStringList> <QJsonObject> <QJsonArray> <QJsonDocument>)
set(REHAB_PCH_WIDGETS ${REHAB_PCH_CORE} <QtWidgets> <qcustomplot.h>)
function(rehab_precompile target)
  if(REHAB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

function(rehab_unity_group target group)
  if(REHAB_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    set_source_files_properties(${ARGN} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${target}_${group})
  endif()
endfunction()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort Test)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(REHAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets PrintSupport Svg LinguistTools)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

# Project-wide warning and sanitizer flags, applied through an interface target
add_library(rehab_build_flags INTERFACE)
target_compile_options(rehab_build_flags INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(REHAB_WERROR)
  target_compile_options(rehab_build_flags INTERFACE -Werror)
endif()
if(REHAB_SANITIZE)
  target_compile_options(rehab_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rehab_build_flags INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(rehab_build_flags INTERFACE
  REHAB_VERSION="${PROJECT_VERSION}")
# RelWithDebInfo with line tables only (-g1): enough for backtraces and perf, and Eigen's templates no longer cost a
# third of a file's compile time and most of its object size (state_space.cpp: 33 s and 24 MB with -g, 20 s and 3 MB).
set(REHAB_DEBUG_INFO -g1 CACHE STRING "Debug-info option added to RelWithDebInfo builds (-g for full debug info)")
target_compile_options(rehab_build_flags INTERFACE $<$<CONFIG:RelWithDebInfo>:${REHAB_DEBUG_INFO}>)

# Link with lld when the compiler can: a test runner links in a third of ld.bfd's CPU time (0.5 s against 1.4 s).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld REHAB_HAVE_LLD)
if(REHAB_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# Install layout (/usr/bin, /usr/share/...): `cmake --install build --prefix /usr`, or the .deb of cmake/packaging.cmake.
# (Qt's packages include GNUInstallDirs first and leave DOCDIR empty in the cache: fill it with the package's name.)
if(NOT CMAKE_INSTALL_DOCDIR)
  set(CMAKE_INSTALL_DOCDIR share/doc/rehab-control-workbench CACHE PATH "Documentation (share/doc/<package>)" FORCE)
endif()
include(GNUInstallDirs)

add_subdirectory(core)
add_subdirectory(virtual)
if(REHAB_BUILD_GUI AND EXISTS ${PROJECT_SOURCE_DIR}/widgets/CMakeLists.txt)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)
include(cmake/packaging.cmake)

enable_testing()
add_subdirectory(tests)
