# SPDX-License-Identifier: MIT
# The scenario runner's libraries (modules/scenario, SITL board only).
if(NOT TARGET modules__scenario)
	return()
endif()

rfa_add_test(NAME test_scenario_metrics SRCS test_scenario_metrics.cpp test_metric_table.cpp LIBS scenario_metrics)
target_compile_definitions(test_scenario_metrics PRIVATE
	RFA_SCENARIO_README="${PROJECT_SOURCE_DIR}/test/sitl/scenarios/README.md")

rfa_add_test(NAME test_scenario_report SRCS test_json_writer.cpp test_scenario_summary.cpp LIBS scenario_report)
rfa_add_test(NAME test_scenario_program SRCS test_scenario_program.cpp test_command_syntax.cpp LIBS modules__scenario)

# A large summary read back by Python's json module, a second opinion on the validator of the tests.
add_executable(scenario_summary_example scenario_summary_example.cpp)
target_link_libraries(scenario_summary_example PRIVATE scenario_report)
add_test(NAME test_scenario_summary_json COMMAND ${RFA_PYTHON} -c
	"import json, subprocess, sys; s = json.loads(subprocess.run([sys.argv[1]], capture_output=True, check=True, text=True).stdout); assert len(s['windows']) == 300 and len(s['failures']) == 120 and s['fdd_time_s'] is None, s"
	$<TARGET_FILE:scenario_summary_example>)
set_tests_properties(test_scenario_summary_json PROPERTIES LABELS unit TIMEOUT 60)

# Small broken scenario files run by `rfa scenario`, each with the exit code the README promises.
add_test(NAME test_scenario_exit_codes COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario_exit_codes.py
	$<TARGET_FILE:rfa>)
set_tests_properties(test_scenario_exit_codes PROPERTIES LABELS sitl TIMEOUT 600)
