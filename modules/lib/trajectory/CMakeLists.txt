# SPDX-License-Identifier: MIT
# Piecewise-polynomial trajectories and reference curves (commander, planner, nmpc, scenario
# metrics); `trajectory_message` converts them to and from the `trajectory` message (data only).
add_library(trajectory STATIC PolynomialTrajectory.cpp ReferenceCurves.cpp)
target_include_directories(trajectory PUBLIC ${RFA_LIB_INCLUDE})
target_link_libraries(trajectory PUBLIC Eigen3::Eigen)

add_library(trajectory_message INTERFACE)
target_link_libraries(trajectory_message INTERFACE trajectory uorb_msgs)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_trajectory SRCS test/test_trajectory.cpp LIBS trajectory_message)
endif()
