# SPDX-License-Identifier: MIT
# LiDAR-inertial odometry: the estimator library (iterated error-state Kalman filter, de-skew,
# point-to-plane update, incremental voxel map).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(lio STATIC
	lio/ErrorStateKalmanFilter.cpp
	lio/ImuPoseTrack.cpp
	lio/LidarInertialOdometry.cpp
	lio/LioState.cpp
	lio/PointDownsampler.cpp
	lio/VoxelMap.cpp
)
target_include_directories(lio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lio PUBLIC Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_lio SRCS lio/test/test_error_state_filter.cpp lio/test/test_lidar_inertial_odometry.cpp lio/test/test_voxel_map.cpp
		LIBS lio rfa_test_plant)
endif()

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING AND RFA_BENCHMARKS)
	add_executable(bench_lio bench/bench_lio.cpp)
	target_link_libraries(bench_lio PRIVATE lio rfa_test_plant rfa_time)
	set_target_properties(bench_lio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()

rfa_add_params(lio_params.yaml)
rfa_add_module(NAME lio_estimator COMMAND lio REGISTER rfa_register_lio SRCS LioModule.cpp DEPENDS lio)
