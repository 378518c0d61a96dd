# SPDX-License-Identifier: MIT
# NMPC: the solver library (RTI SQP, condensing, box QP) and, later, the 200 Hz module.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(nmpc_solver STATIC nmpc/NmpcSolver.cpp nmpc/QuadrotorModel.cpp nmpc/QuadrotorLinearisation.cpp
	nmpc/DisturbanceObserver.cpp nmpc/SpinGainEstimator.cpp)
target_include_directories(nmpc_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nmpc_solver PUBLIC vehicle_model Eigen3::Eigen)
target_compile_options(nmpc_solver PRIVATE -O3)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_nmpc SRCS nmpc/test/test_model.cpp nmpc/test/test_box_qp.cpp nmpc/test/test_closed_loop.cpp nmpc/test/test_solver_settings.cpp
		nmpc/test/test_disturbance_observer.cpp nmpc/test/test_relaxed_hover.cpp nmpc/test/test_spin_gain_estimator.cpp
		LIBS nmpc_solver rfa_test_plant ARGS --gtest_filter=-*HoversOnThreeRotors*)
	# The two three-rotor flights of the solver with the plant are most of the binary's time, and
	# forty times that under ASan, whose tree has their code paths from the SITL failure flights.
	add_test(NAME test_nmpc_three_rotor_flights COMMAND test_nmpc --gtest_filter=*HoversOnThreeRotors*)
	set_tests_properties(test_nmpc_three_rotor_flights PROPERTIES LABELS "unit;long" TIMEOUT 600)
endif()

rfa_add_params(nmpc_params.yaml)
target_sources(nmpc_solver PRIVATE nmpc/FlatReference.cpp)
target_link_libraries(nmpc_solver PUBLIC trajectory)
rfa_add_module(NAME nmpc_controller COMMAND nmpc REGISTER rfa_register_nmpc
	SRCS NmpcModule.cpp DEPENDS nmpc_solver vehicle_model_params trajectory_message timing)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING AND RFA_BENCHMARKS)
	add_executable(bench_nmpc bench/bench_nmpc.cpp)
	target_link_libraries(bench_nmpc PRIVATE nmpc_solver rfa_test_plant rfa_time)
	set_target_properties(bench_nmpc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
