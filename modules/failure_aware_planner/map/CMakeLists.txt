# SPDX-License-Identifier: MIT
# The planner's maps: the local ring-buffer occupancy grid the planning loop queries, the
# persistent global OctoMap, and the tracker of what moves among the obstacles.
find_package(octomap REQUIRED)

add_library(planner_map STATIC
	GlobalOctoMap.cpp
	LocalOccupancyGrid.cpp
	MovingObstacleTracker.cpp
)
target_include_directories(planner_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planner_map PUBLIC Eigen3::Eigen octomap)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_planner_map
		SRCS test/test_voxel_traversal.cpp test/test_local_occupancy_grid.cpp test/test_global_octomap.cpp
		test/test_moving_obstacle_tracker.cpp
		LIBS planner_map rfa_test_plant)
endif()

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING AND RFA_BENCHMARKS)
	add_executable(bench_planner_map bench/bench_planner_map.cpp)
	target_link_libraries(bench_planner_map PRIVATE planner_map planner_search rfa_test_plant)
	set_target_properties(bench_planner_map PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
