# SPDX-License-Identifier: MIT
# IMU dead reckoning held to the odometry source: the state the controller and commander fly on
# when the odometry drops out.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(inertial_odometry_filter STATIC inertial/InertialOdometry.cpp)
target_include_directories(inertial_odometry_filter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(inertial_odometry_filter PUBLIC Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_inertial_odometry SRCS inertial/test/test_inertial_odometry.cpp LIBS inertial_odometry_filter)
endif()

rfa_add_params(inertial_odometry_params.yaml)
rfa_add_module(NAME inertial_odometry COMMAND inertial_odometry REGISTER rfa_register_inertial_odometry
	SRCS InertialOdometryModule.cpp DEPENDS inertial_odometry_filter)
