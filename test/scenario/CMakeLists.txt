# SPDX-License-Identifier: MIT
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
rfa_add_test(NAME test_scenario_metrics SRCS test_scenario_metrics.cpp
	${PROJECT_SOURCE_DIR}/platforms/posix/scenario/ScenarioMetrics.cpp LIBS Eigen3::Eigen)
target_include_directories(test_scenario_metrics PRIVATE ${PROJECT_SOURCE_DIR}/platforms/posix)
