# SPDX-License-Identifier: MIT
# L-BFGS behind one interface: Lewis-Overton (written here) and NLopt's LD_LBFGS.
find_package(NLopt REQUIRED)

add_library(planner_optim STATIC
	LewisOvertonLbfgs.cpp
	Minimizer.cpp
	NloptLbfgs.cpp
)
target_include_directories(planner_optim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planner_optim PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_planner_optim SRCS test/test_lbfgs.cpp LIBS planner_optim)
endif()
