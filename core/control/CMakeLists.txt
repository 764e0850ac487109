# SPDX-License-Identifier: GPL-3.0-or-later
# core/control: polynomials, transfer functions, discretization, loop simulation, metrics.
target_sources(rehab_core PRIVATE
  polynomial.cpp
  transfer_function.cpp
  state_space.cpp
  discretize.cpp
  loop_simulator.cpp
  step_metrics.cpp
  routh.cpp
  jury.cpp
  stability_region.cpp
  margins.cpp
)
