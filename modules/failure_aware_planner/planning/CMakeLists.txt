# SPDX-License-Identifier: MIT
# One local plan: guide path, MINCO pieces and planes along it, L-BFGS, final check.
add_library(planner_planning STATIC
	GuidePath.cpp
	LocalPlanner.cpp
	MissionProgress.cpp
	ObstaclePlaneFinder.cpp
	PoseHistory.cpp
	StopPlanner.cpp
)
target_include_directories(planner_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planner_planning PUBLIC planner_map planner_search planner_minco planner_optim trajectory)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_planner_planning SRCS test/test_guide_path.cpp test/test_local_planner.cpp test/test_mission_and_poses.cpp LIBS planner_planning)
endif()

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING AND RFA_BENCHMARKS)
	add_executable(bench_planner bench/bench_planner.cpp)
	target_link_libraries(bench_planner PRIVATE planner_planning rfa_test_plant)
	set_target_properties(bench_planner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
