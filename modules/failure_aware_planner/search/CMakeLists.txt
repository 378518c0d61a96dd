# SPDX-License-Identifier: MIT
# The planner's searches: geometric A* on a grid and kinodynamic A* (the front end), both over
# any occupancy query. GridAstar walks segments with map/VoxelTraversal.hpp (header only: no link
# to planner_map, so the searches do not pull OctoMap in).
add_library(planner_search STATIC
	DoubleIntegratorCost.cpp
	GridAstar.cpp
	KinodynamicAstar.cpp
)
target_include_directories(planner_search PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planner_search PUBLIC Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_planner_search
		SRCS test/test_double_integrator_cost.cpp test/test_grid_astar.cpp test/test_kinodynamic_astar.cpp
		LIBS planner_search)
endif()
