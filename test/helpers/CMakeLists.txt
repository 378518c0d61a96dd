# SPDX-License-Identifier: MIT
# Helpers shared by tests and benches: <test_helpers/...>.

# The simulated vehicle, LiDAR and worlds for algorithm tests and benches (SimulatedPlant.hpp,
# SimulatedLidar.hpp).
add_library(rfa_test_plant INTERFACE)
target_include_directories(rfa_test_plant INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rfa_test_plant INTERFACE sim_plant)
target_compile_definitions(rfa_test_plant INTERFACE RFA_TEST_WORLDS_DIR="${PROJECT_SOURCE_DIR}/ROMFS/worlds")
