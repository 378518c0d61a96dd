# SPDX-License-Identifier: MIT
# SITL plant: vehicle physics, ESCs, sensors, failures; owner of lockstep time. SITL board only.
rfa_add_params(simulator_params.yaml)

# The plant as a plain library: no bus, no threads (tests and rfa_plant_replay use it directly).
add_library(sim_plant STATIC
	plant/Battery.cpp
	plant/FailureInjection.cpp
	plant/Lidar.cpp
	plant/Motor.cpp
	plant/QuadrotorPlant.cpp
	plant/SensorModels.cpp
	plant/Simulation.cpp
	plant/VehicleDeviation.cpp
	plant/Wind.cpp
	world/Shapes.cpp
	world/World.cpp
	world/WorldFile.cpp
)
target_include_directories(sim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_plant PUBLIC vehicle_model dshot rfa_file rfa_text)

rfa_add_module(NAME simulator COMMAND sim REGISTER rfa_register_simulator
	SRCS SimulatorModule.cpp failure_command.cpp simulator_main.cpp simulator_params.cpp
	DEPENDS sim_plant vehicle_model_params timing)
set_property(GLOBAL APPEND PROPERTY RFA_SHELL_COMMANDS failure)

# The line parser of rfa_plant_replay, a library of its own for the tests and the fuzzer.
add_library(sim_replay_csv STATIC tools/ReplayCsv.cpp)
target_include_directories(sim_replay_csv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(sim_replay_csv PUBLIC sim_plant)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_plant SRCS test/test_plant.cpp test/test_simulation.cpp test/test_failure_injection.cpp
		test/test_vehicle_deviation.cpp
		test/test_world.cpp test/test_shapes.cpp test/test_lidar.cpp test/test_replay_csv.cpp test/test_aerodynamics.cpp
		test/test_battery.cpp LIBS sim_replay_csv)
	target_compile_definitions(test_plant PRIVATE RFA_ROMFS_DIR="${PROJECT_SOURCE_DIR}/ROMFS")
endif()

# System identification and model checks: the plant alone from a CSV of rpm setpoints.
add_executable(rfa_plant_replay tools/plant_replay.cpp tools/ReplayFiles.cpp simulator_params.cpp)
target_link_libraries(rfa_plant_replay PRIVATE sim_replay_csv vehicle_model_params rfa_file)
set_target_properties(rfa_plant_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	add_test(NAME test_plant_replay COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plant_replay.py
		$<TARGET_FILE:rfa_plant_replay> ${PROJECT_SOURCE_DIR}/ROMFS/airframes/4001_rfa250)
	set_tests_properties(test_plant_replay PROPERTIES LABELS unit TIMEOUT 120)
endif()

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING AND RFA_BENCHMARKS)
	find_package(benchmark REQUIRED)
	add_executable(bench_simulator bench/bench_simulator.cpp)
	target_link_libraries(bench_simulator PRIVATE sim_plant benchmark::benchmark)
	target_compile_definitions(bench_simulator PRIVATE RFA_ROMFS_DIR="${PROJECT_SOURCE_DIR}/ROMFS")
	set_target_properties(bench_simulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
