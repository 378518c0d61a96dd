# SPDX-License-Identifier: MIT
# Helpers shared by tests and benches: <test_helpers/...>.

# The simulated vehicle for algorithm tests and benches (see SimulatedPlant.hpp).
add_library(rfa_test_plant INTERFACE)
target_include_directories(rfa_test_plant INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rfa_test_plant INTERFACE sim_plant)
