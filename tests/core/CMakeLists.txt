# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(control)
add_subdirectory(eenm)
add_subdirectory(io)
add_subdirectory(wheelchair)
