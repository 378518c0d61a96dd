# SPDX-License-Identifier: MIT
if(RFA_SANITIZER)
	# The daemon runs about 5 times slower: the test's deadlines (hang limits, latencies) scale with it.
	set(shell_time_factor 5)
	set(shell_timeout_s 900)
else()
	set(shell_time_factor 1)
	set(shell_timeout_s 300)
endif()

# The daemon end to end in two entries that ctest runs side by side, each on its own instance.
function(rfa_shell_e2e_test name instance)
	add_test(NAME test_shell_e2e_${name}
		COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_shell_e2e.py $<TARGET_FILE_DIR:rfa> ${ARGN})
	set_tests_properties(test_shell_e2e_${name} PROPERTIES LABELS shell TIMEOUT ${shell_timeout_s}
		ENVIRONMENT "RFA_TEST_INSTANCE=${instance};RFA_TEST_TIME_FACTOR=${shell_time_factor}")
endfunction()

# The commands of one daemon; the channel (stalled, crowded and gone clients, no daemon at all).
rfa_shell_e2e_test(daemon 5 DaemonTest)
rfa_shell_e2e_test(channels 10 ChannelTest WithoutDaemonTest)

# Shell load against the control loop, short: 20 clients for 5 s while the vehicle hovers lose no
# control-topic sample. The 30 s measurement with the NMPC timing is in `make bench`. Label load:
# a timing measurement, which the sanitizer trees leave out.
add_test(NAME test_shell_load
	COMMAND ${RFA_PYTHON} ${PROJECT_SOURCE_DIR}/Tools/bench/shell_load.py $<TARGET_FILE_DIR:rfa>
		--seconds 5 --clients 20 --instance 12 --check)
set_tests_properties(test_shell_load PROPERTIES LABELS load TIMEOUT 300)
