#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""rfa_plant_replay: hover, a scheduled failure, and refused inputs."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = None
AIRFRAME = None


def replay(text, *options):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, 'in.csv')
        with open(path, 'w') as f:
            f.write(text)
        result = subprocess.run([TOOL, *options, path], capture_output=True, text=True, timeout=60)
    rows = []
    if result.returncode == 0:
        lines = result.stdout.splitlines()
        header = lines[0].split(',')
        rows = [dict(zip(header, map(float, line.split(',')))) for line in lines[1:]]
    return result, rows


class PlantReplay(unittest.TestCase):
    def test_takeoff_and_failure(self):
        # Climb for 1 s, then stop motor 0 at t = 1.5 s with no ground: the yaw rate builds up.
        result, rows = replay('t,rpm0,rpm1,rpm2,rpm3\n0,15500,15500,15500,15500\n'
                              'failure motor off -i 0 -t 1.5\n2.0,15500,15500,15500,15500\n',
                              '--airframe', AIRFRAME, '--no-noise', '--seed', '3')
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(len(rows), 2001, '1 kHz from 0 to 2 s')
        self.assertEqual(rows[0]['z'], 0.0)
        self.assertGreater(rows[1400]['z'], 0.2, 'climbed')
        self.assertGreater(rows[1400]['w0'], 15000)
        self.assertLess(rows[1600]['w0'], 100, 'motor 0 stopped within 100 ms')
        self.assertGreater(abs(rows[2000]['r']), 1.0, 'spinning after the failure')

    def test_no_ground_free_fall(self):
        result, rows = replay('0,0,0,0,0\n1,0,0,0,0\n', '--no-ground', '--no-noise')
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertLess(rows[-1]['z'], -4.0, 'falls without the ground')

    def test_bad_input_names_the_line(self):
        for text, message in (('0,1,2,3\n', 'in.csv:1: expected 5 columns'),
                              ('0,1,2,3,x\n', 'in.csv:1: expected t,rpm0'),
                              ('1,0,0,0,0\n0.5,0,0,0,0\n', 'in.csv:2: times must increase'),
                              ('0,0,0,0,0\nfailure motor off -i 9\n', 'in.csv:2: rotor index'),
                              ('# nothing\n', 'no setpoint lines')):
            result, _ = replay(text)
            self.assertEqual(result.returncode, 2, text)
            self.assertIn(message, result.stderr, text)
        result, _ = replay('0,0,0,0,0\n', '--bogus')
        self.assertEqual(result.returncode, 2)

    def test_out_of_range_and_malformed_numbers_are_refused_before_any_output(self):
        for text, message in (('0,0,0,0,0\n1,-100,0,0,0\n', 'in.csv:2: rpm0 = -100 is outside [0, 25000] rpm'),
                              ('0,0,0,1e9,0\n', 'in.csv:1: rpm2 = 1e+09 is outside [0, 25000] rpm'),
                              ('-1,0,0,0,0\n0,0,0,0,0\n', 'in.csv:1: time -1 s is negative'),
                              ('0,0,0,0,0\n0,0,0,0,0\n', 'in.csv:2: times must increase'),
                              ('0,0,0,0,0,\n', 'in.csv:1: expected 5 columns'),
                              ('0,0,0,0,1\x002\n', 'in.csv:1: expected t,rpm0'),
                              ('0,0x10,0,0,0\n', 'in.csv:1: expected t,rpm0'),
                              ('0,0,0,0,0\n1000000,0,0,0,0\n', 'in.csv:2: time 1e+06 s is beyond --max-time 600 s')):
            result, _ = replay(text)
            self.assertEqual(result.returncode, 2, repr(text))
            self.assertIn(message, result.stderr, repr(text))
            self.assertEqual(result.stdout, '', repr(text))

    def test_max_time(self):
        result, rows = replay('0,0,0,0,0\n0.5,0,0,0,0\n', '--no-noise', '--max-time', '0.5')
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(len(rows), 501, 'up to the bound itself')
        result, _ = replay('0,0,0,0,0\n0.6,0,0,0,0\n', '--max-time', '0.5')
        self.assertEqual(result.returncode, 2)
        self.assertIn('in.csv:2: time 0.6 s is beyond --max-time 0.5 s', result.stderr)
        self.assertEqual(result.stdout, '')
        for bad in ('0', '-1', 'inf', 'nan', '1e308', '0x10', '', '10s'):
            result, _ = replay('0,0,0,0,0\n', '--max-time', bad)
            self.assertEqual(result.returncode, 2, bad)
            self.assertIn('--max-time needs seconds in (0, 86400]', result.stderr, bad)


if __name__ == '__main__':
    TOOL, AIRFRAME = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main(verbosity=2)
