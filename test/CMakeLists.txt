# SPDX-License-Identifier: MIT
add_subdirectory(helpers)
add_subdirectory(structure)
add_subdirectory(platform)
add_subdirectory(shell)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(sitl)
add_subdirectory(scenario)
