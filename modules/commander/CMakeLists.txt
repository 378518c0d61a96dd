# SPDX-License-Identifier: MIT
# Commander: arming, flight phases, modes; publishes the `trajectory` reference.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Reference curves and the piecewise polynomials of the trajectory topic (plain library).
add_library(trajectory STATIC trajectory/PolynomialTrajectory.cpp trajectory/ReferenceCurves.cpp)
target_include_directories(trajectory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajectory PUBLIC Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_trajectory SRCS trajectory/test/test_trajectory.cpp LIBS trajectory)
endif()

add_library(trajectory_message INTERFACE)
target_include_directories(trajectory_message INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajectory_message INTERFACE trajectory uorb_msgs)

rfa_add_params(commander_params.yaml)
rfa_add_module(NAME commander COMMAND commander REGISTER rfa_register_commander
	SRCS CommanderModule.cpp DEPENDS trajectory_message)
