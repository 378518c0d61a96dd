# SPDX-License-Identifier: MIT
add_test(NAME test_shell_e2e
	COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_shell_e2e.py $<TARGET_FILE_DIR:rfa>)
set_tests_properties(test_shell_e2e PROPERTIES LABELS shell TIMEOUT 300)
if(RFA_SANITIZER)
	# The daemon runs about 5 times slower: the test's deadlines (hang limits, latencies) scale with it.
	set_tests_properties(test_shell_e2e PROPERTIES ENVIRONMENT RFA_TEST_TIME_FACTOR=5 TIMEOUT 900)
endif()

# Shell load against the control loop, short: 20 clients for 5 s while the vehicle hovers lose no
# control-topic sample. The 30 s measurement with the NMPC timing is in `make bench`. Label load:
# a timing measurement, which the sanitizer trees leave out.
add_test(NAME test_shell_load
	COMMAND ${RFA_PYTHON} ${PROJECT_SOURCE_DIR}/Tools/bench/shell_load.py $<TARGET_FILE_DIR:rfa>
		--seconds 5 --clients 20 --instance 12 --check)
set_tests_properties(test_shell_load PROPERTIES LABELS load TIMEOUT 300)
