# SPDX-License-Identifier: MIT
# SITL plant: vehicle physics, ESCs, sensors, worlds, failures; owner of lockstep time.
rfa_add_params(simulator_params.yaml)

add_library(sim_plant STATIC
	plant/Motor.cpp
	plant/QuadrotorPlant.cpp
	plant/Wind.cpp
)
target_include_directories(sim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_plant PUBLIC vehicle_model)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_plant SRCS test/test_plant.cpp LIBS sim_plant)
endif()
