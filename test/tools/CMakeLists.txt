# SPDX-License-Identifier: MIT
add_test(NAME test_generators COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_generators.py ${PROJECT_SOURCE_DIR})
set_tests_properties(test_generators PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME test_ulog COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_ulog.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(test_ulog PROPERTIES LABELS sitl TIMEOUT 600)
add_test(NAME test_planner_report COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_planner_report.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(test_planner_report PROPERTIES LABELS "sitl;long" TIMEOUT 600)
add_test(NAME test_campaign COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(test_campaign PROPERTIES LABELS "sitl;long" TIMEOUT 600)
