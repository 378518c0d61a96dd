# SPDX-License-Identifier: MIT
# The DShot codec (used by the simulated ESC and the sensors module now, the H7 driver later).
add_library(dshot STATIC dshot/DShot.cpp)
target_include_directories(dshot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_dshot SRCS dshot/test/test_dshot.cpp LIBS dshot)
endif()
