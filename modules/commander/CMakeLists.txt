# SPDX-License-Identifier: MIT
# Commander: arming, flight phases, modes; publishes the `trajectory` reference. The decisions are
# the `commander_flight` library (flight/); the module maps the bus and the COM_* parameters to it.
add_library(commander_flight STATIC flight/CommanderSettings.cpp flight/FlightStateMachine.cpp flight/MissionFile.cpp)
target_include_directories(commander_flight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(commander_flight PUBLIC trajectory timing rfa_text)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_flight_state_machine
		SRCS flight/test/test_flight_state_machine.cpp flight/test/test_commander_settings.cpp flight/test/test_mission_file.cpp
		LIBS commander_flight)
endif()

rfa_add_params(commander_params.yaml)
rfa_add_module(NAME commander COMMAND commander REGISTER rfa_register_commander
	SRCS CommanderModule.cpp DEPENDS commander_flight trajectory_message)
