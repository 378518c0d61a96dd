# SPDX-License-Identifier: MIT
# The shared library tier (PX4's src/lib): one folder per idea, each its own target and tests.
# Libraries include no bus or parameter header (test/structure checks it); a library's
# `params/` target is its module-side parameter reader, linked by modules only. Include as
# <folder/Header.hpp>.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(RFA_LIB_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(dshot)
add_subdirectory(filters)
add_subdirectory(timing)
add_subdirectory(trajectory)
add_subdirectory(vehicle_model)
