# SPDX-License-Identifier: MIT
# The house drawn from the includes: modules over modules/lib over platforms, no arrow up or across.
add_test(NAME test_layers COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
set_tests_properties(test_layers PROPERTIES LABELS unit TIMEOUT 60)
