# SPDX-License-Identifier: MIT
# `rfa scenario FILE`: the SITL scenario runner (SITL board only). Plain libraries for the metrics,
# the command line and the JSON summary; the program glue drives the lockstep run from the shell.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(scenario_metrics STATIC
	metrics/Comparison.cpp
	metrics/Expectation.cpp
	metrics/MetricTable.cpp
	metrics/ScenarioMetrics.cpp
)
target_include_directories(scenario_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scenario_metrics PUBLIC Eigen3::Eigen)

add_library(scenario_report STATIC report/JsonWriter.cpp report/ScenarioSummary.cpp)
target_link_libraries(scenario_report PUBLIC scenario_metrics)

add_library(scenario_options STATIC options/ScenarioOptions.cpp)
target_include_directories(scenario_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The arguments of the builtins, apart from the run they act on.
add_library(scenario_syntax STATIC script/CommandSyntax.cpp)
target_link_libraries(scenario_syntax PUBLIC scenario_metrics)

# A program of the `rfa` binary, no shell command.
rfa_add_module(NAME scenario REGISTER rfa_register_scenario
	SRCS Observer.cpp ScenarioBuiltins.cpp scenario_main.cpp
	DEPENDS scenario_report scenario_options scenario_syntax trajectory_message)
