# SPDX-License-Identifier: MIT
# MINCO trajectories (s = 3) and the planner's costs: the back end's problem, solved by optim/.
add_library(planner_minco STATIC
	BandedSystem.cpp
	MincoJerk.cpp
	SampledPenalties.cpp
	TrajectoryObjective.cpp
)
target_include_directories(planner_minco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planner_minco PUBLIC planner_optim Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_planner_minco SRCS test/test_banded_system.cpp test/test_minco.cpp test/test_costs.cpp
		LIBS planner_minco)
endif()
