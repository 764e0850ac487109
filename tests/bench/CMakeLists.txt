# SPDX-License-Identifier: GPL-3.0-or-later
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
add_executable(bench_stability_region EXCLUDE_FROM_ALL bench_stability_region.cpp)
target_link_libraries(bench_stability_region PRIVATE rehab_core rehab_build_flags)
add_dependencies(benchmarks bench_stability_region)
