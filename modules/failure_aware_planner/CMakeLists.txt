# SPDX-License-Identifier: MIT
# The planning unit (paper IV-C): local occupancy grid and OctoMap (map/), kinodynamic and
# geometric A* (search/), MINCO trajectories with their costs (minco/), L-BFGS (optim/).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(minco)
add_subdirectory(optim)
