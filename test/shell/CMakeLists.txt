# SPDX-License-Identifier: MIT
add_test(NAME test_shell_e2e
	COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_shell_e2e.py $<TARGET_FILE_DIR:rfa>)
set_tests_properties(test_shell_e2e PROPERTIES LABELS shell TIMEOUT 300)
