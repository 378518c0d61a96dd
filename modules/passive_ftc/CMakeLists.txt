# SPDX-License-Identifier: MIT
# The UnifP baseline of the FTC benchmark: a passive fault-tolerant controller (library) and the
# passive_ftc module that replaces nmpc when the scenario asks for it (CONTROLLER=passive_ftc).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(passive_ftc_control STATIC ftc/PassiveController.cpp)
target_include_directories(passive_ftc_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(passive_ftc_control PUBLIC filters Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_passive_ftc SRCS ftc/test/test_passive_controller.cpp LIBS passive_ftc_control rfa_test_plant)
endif()

rfa_add_module(NAME passive_ftc COMMAND passive_ftc REGISTER rfa_register_passive_ftc
	SRCS PassiveFtcModule.cpp DEPENDS passive_ftc_control vehicle_model_params trajectory_message)
