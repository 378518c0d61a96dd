# SPDX-License-Identifier: MIT
# DShot600 frames and bidirectional telemetry (GCR, eRPM): the simulated ESC, sensors, dshot_output.
add_library(dshot STATIC DShot.cpp)
target_include_directories(dshot PUBLIC ${RFA_LIB_INCLUDE})

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_dshot SRCS test/test_dshot.cpp LIBS dshot)
endif()
