# SPDX-License-Identifier: MIT
# Failure detection: the composite detector library (motor index, propeller observer, takeoff
# index, motor response) and the fdd module that runs it on the bus.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(fdd STATIC fdd/FailureDetector.cpp fdd/FixedTimeDetector.cpp fdd/ThrustLossObserver.cpp)
target_include_directories(fdd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdd PUBLIC vehicle_model filters Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_fdd SRCS fdd/test/test_failure_detector.cpp LIBS fdd rfa_test_plant)
endif()

rfa_add_params(fdd_params.yaml)
rfa_add_module(NAME fdd_monitor COMMAND fdd REGISTER rfa_register_fdd
	SRCS FddModule.cpp DEPENDS fdd vehicle_model_params timing)
