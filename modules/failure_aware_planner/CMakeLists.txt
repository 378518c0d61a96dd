# SPDX-License-Identifier: MIT
# The planning unit (paper IV-C): local occupancy grid and OctoMap (map/), kinodynamic and
# geometric A* (search/), MINCO trajectories with their costs (minco/), L-BFGS (optim/).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(map)
add_subdirectory(search)
add_subdirectory(minco)
add_subdirectory(optim)
add_subdirectory(planning)

rfa_add_params(planner_params.yaml)
rfa_add_module(NAME failure_aware_planner COMMAND planner REGISTER rfa_register_planner
	SRCS GlobalMapper.cpp PlannerModule.cpp DEPENDS planner_planning trajectory_message)
