# SPDX-License-Identifier: MIT
# Sample freshness and clamped time steps: the checks every module makes at its boundary.
add_library(timing INTERFACE)
target_include_directories(timing INTERFACE ${RFA_LIB_INCLUDE})

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_timing SRCS test/test_sample_timing.cpp LIBS timing)
endif()
