#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""`rfa scenario` exit codes (0 pass, 1 a flight expectation failed, 2 a broken scenario or command
line): small broken scenario files, each with the code and message the README promises.

Usage: test_scenario_exit_codes.py RFA_BINARY
"""
import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

RFA = None

DOUBLING = 'set A x\n' + 'set A $A$A\n' * 64

# name, scenario text (None: see args), extra arguments, exit code, part of stderr. {tmp} is the
# test's directory, {file} the scenario file.
CASES = [
    ('expansion_without_bound', DOUBLING, [], 2, 'makes the line longer than 65536 bytes'),
    ('must_fail_before_boot', 'must_fail commander arm\n', [], 2, "'must_fail' before 'boot'"),
    ('sleep_before_boot', 'sleep 1\nboot\n', [], 2, "'sleep' before 'boot': boot must come first"),
    ('sleep_before_boot_line', 'echo hi\nsleep 1\nboot\n', [], 2, "case.rfa:2: 'sleep' failed"),
    ('wait_until_before_boot', 'wait_until time > 1\nboot\n', [], 2, "'wait_until' before 'boot'"),
    ('measure_before_boot', 'measure start\nboot\n', [], 2, "'measure' before 'boot'"),
    ('scenario_dev_zero', None, ['/dev/zero'], 2, '/dev/zero: not a regular file'),
    ('scenario_fifo', None, ['{fifo}'], 2, 'not a regular file'),
    ('source_dev_zero', 'source /dev/zero\nboot\n', [], 2, '/dev/zero: not a regular file'),
    ('source_fifo', 'source {fifo}\nboot\n', [], 2, 'not a regular file'),
    ('nul_byte', 'echo a\nparam set COM_TKO_ALT\0 5\nboot\n', [], 2, 'case.rfa:2: contains a NUL byte'),
    ('source_of_a_directory', 'source {tmp}\nboot\n', [], 2, "not a regular file"),
    ('source_missing', 'source {tmp}/missing.rfa\nboot\n', [], 2, 'cannot open script'),
    ('source_itself', 'source {file}\n', [], 2, 'nested deeper than 8'),
    ('expect_empty_number', 'expect rmse_m <= ""\n', [], 2, 'expect METRIC OP NUMBER'),
    ('expect_nan', 'expect rmse_m <= nan\n', [], 2, 'expect METRIC OP NUMBER'),
    ('unknown_parameter', 'param set NO_SUCH_PARAM 1\nboot\n', [], 2, "unknown parameter 'NO_SUCH_PARAM'"),
    ('bad_parameter_value', 'param set VEH_RPM_MAX fast\nboot\n', [], 2, 'VEH_RPM_MAX'),
    ('parameter_out_of_range', 'param set VEH_RPM_MAX 1e9\nboot\n', [], 2, 'VEH_RPM_MAX'),
    ('timeout_huge', 'wait_until time > 1 --timeout 1e308\n', [], 2, '--timeout needs seconds in (0, 1000000]'),
    ('timeout_inf', 'wait_until time > 1 --timeout inf\n', [], 2, '--timeout needs seconds in (0, 1000000]'),
    ('empty_file', '', [], 2, 'has no commands'),
    ('only_comments', '# nothing\n\n   \n', [], 2, 'has no commands'),
    ('never_boots', 'echo hello\n', [], 2, "ended without 'boot'"),
    ('directory_as_scenario', None, ['{tmp}'], 2, 'is a directory, not a scenario file'),
    ('unwritable_json', 'boot\n', ['--json', '{file}/summary.json'], 2, 'cannot write --json'),
]


class ExitCodes(unittest.TestCase):
    def run_case(self, text, args):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, 'case.rfa')
            fifo = os.path.join(tmp, 'fifo')
            os.mkfifo(fifo)  # nobody writes it: reading it would block forever
            if text is not None:
                with open(path, 'w') as f:
                    f.write(text.replace('{tmp}', tmp).replace('{file}', path).replace('{fifo}', fifo))
            args = [a.replace('{tmp}', tmp).replace('{file}', path).replace('{fifo}', fifo) for a in args]
            command = [RFA, 'scenario'] + ([path] if text is not None else []) + args
            return subprocess.run(command, capture_output=True, text=True, timeout=120)

    def test_broken_scenarios_exit_2_with_a_message(self):
        for name, text, args, code, message in CASES:
            with self.subTest(name):
                start = time.monotonic()
                result = self.run_case(text, args)
                # A broken scenario is found at once, not after a stalled clock or a blocked read.
                self.assertLess(time.monotonic() - start, 4.0, name)
                self.assertEqual(result.returncode, code, f'{name}: {result.stderr}')
                self.assertIn(message, result.stderr, name)
                self.assertNotIn('terminate called', result.stderr, name)

    def test_long_timeout_waits_and_failed_expectation_exits_1(self):
        # 1e6 s is the largest timeout: it must wait, not overflow into an instant timeout.
        result = self.run_case('boot\nwait_until time > 2 --timeout 1000000\nexpect crashed == 1\n', [])
        self.assertEqual(result.returncode, 1, result.stderr)
        summary = json.loads(result.stdout.splitlines()[-1])
        self.assertEqual(summary['result'], 'failure')
        self.assertGreater(summary['sim_time_s'], 2.0)
        self.assertEqual(summary['unmet'], 'crashed == 1 (is 0)')


if __name__ == '__main__':
    RFA = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
