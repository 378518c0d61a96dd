# SPDX-License-Identifier: MIT
# Digital filters (second-order Butterworth low-pass) for sensors, failure detection and control.
add_library(filters STATIC LowPassFilter2p.cpp)
target_include_directories(filters PUBLIC ${RFA_LIB_INCLUDE})
target_link_libraries(filters PUBLIC Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_filters SRCS test/test_low_pass_filter.cpp LIBS filters)
endif()
