# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, built only with clang and -DREHAB_FUZZ=ON (e.g. CXX=clang++ cmake -S . -B build-fuzz -DREHAB_FUZZ=ON).
option(REHAB_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT REHAB_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "REHAB_FUZZ needs clang (CXX=clang++); the fuzz targets are not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()
# Coverage instrumentation for the library under test, and the fuzzer's own main for the target.
target_compile_options(rehab_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
add_executable(fuzz_readout_parser fuzz_readout_parser.cpp)
target_link_libraries(fuzz_readout_parser PRIVATE rehab_core rehab_build_flags)
target_compile_options(fuzz_readout_parser PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_readout_parser PRIVATE -fsanitize=fuzzer,address,undefined)
