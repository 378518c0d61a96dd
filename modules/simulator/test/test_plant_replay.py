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


GOOD = '0,0,0,0,0\n0.01,0,0,0,0\n'


def run_tool(*args, stdout=subprocess.PIPE):
    # A short timeout: a refused input or output is found at once, never by blocking or growing.
    return subprocess.run([TOOL, *args], stdout=stdout, stderr=subprocess.PIPE, text=True, timeout=20)


class FilesAndStreams(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.good = os.path.join(self.dir, 'good.csv')
        with open(self.good, 'w') as f:
            f.write(GOOD)
        self.fifo = os.path.join(self.dir, 'fifo')
        os.mkfifo(self.fifo)  # nobody opens the other end

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, 'wb') as f:
            f.write(data)
        return path

    def test_inputs_must_be_regular_files(self):
        # /dev/zero once grew without end (one endless line) and a FIFO blocked forever.
        for args in (['/dev/zero'], [self.fifo], [self.dir], ['--airframe', '/dev/zero', self.good],
                     ['--airframe', self.fifo, self.good]):
            result = run_tool(*args)
            self.assertEqual(result.returncode, 2, args)
            self.assertIn('not a regular file', result.stderr, args)
            self.assertEqual(result.stdout, '', args)

    def test_input_size_and_line_caps(self):
        # The cap follows --max-time (96 bytes per millisecond, at least 1 MiB).
        big = self.write('big.csv', b'0,0,0,0,0\n' + b'#' * (1 << 20) + b'\n')
        result = run_tool('--max-time', '1', big)
        self.assertEqual(result.returncode, 2)
        self.assertIn('larger than 1048576 bytes', result.stderr)
        self.assertEqual(run_tool('--max-time', '20', big, stdout=subprocess.DEVNULL).returncode, 2,
                         'fits the cap, but a 1 MiB comment is no line')
        long = self.write('long.csv', b'0,0,0,0,0\n#' + b'x' * 5000 + b'\n')
        result = run_tool(long)
        self.assertEqual(result.returncode, 2)
        self.assertIn('long.csv:2: line longer than 4096 bytes', result.stderr)

    def test_nul_byte_in_airframe(self):
        airframe = self.write('air', b'param set-default VEH_RPM_MAX 20000\nparam set-default VEH_MASS\x00 1\n')
        result = run_tool('--airframe', airframe, self.good)
        self.assertEqual(result.returncode, 2)
        self.assertIn('air:2: contains a NUL byte', result.stderr)

    def test_output_must_be_a_regular_or_new_file(self):
        # -o /dev/full once exited 0 with every row lost.
        for target in ('/dev/full', '/dev/null', self.dir, self.fifo):
            result = run_tool('-o', target, self.good)
            self.assertEqual(result.returncode, 2, target)
            self.assertIn('not a regular file', result.stderr, target)
        new = os.path.join(self.dir, 'new.csv')
        self.assertEqual(run_tool('-o', new, self.good).returncode, 0)
        old = self.write('old.csv', b'x' * 100000)
        self.assertEqual(run_tool('-o', old, self.good).returncode, 0)
        stdout = run_tool('-o', '-', self.good)
        self.assertEqual(stdout.returncode, 0, stdout.stderr)
        with open(new) as f:
            self.assertEqual(f.read(), stdout.stdout)
        with open(old) as f:
            self.assertEqual(f.read(), stdout.stdout, 'an existing file is replaced whole')
        self.assertEqual(len(stdout.stdout.splitlines()), 12)

    def test_a_failed_write_is_an_error(self):
        with open('/dev/full', 'w') as full:
            result = run_tool(self.good, stdout=full)
        self.assertEqual(result.returncode, 1)
        self.assertIn('writing stdout: No space left on device', result.stderr)

    def test_a_long_replay_streams(self):
        # 200 s of setpoints at 1 kHz (~4.6 MB): two passes over the file, the rows never held whole.
        lines = ''.join(f'{i / 1000:.3f},100,100,100,100\n' for i in range(200001))
        path = self.write('long_replay.csv', lines.encode())
        out = os.path.join(self.dir, 'out.csv')
        result = run_tool('--no-noise', '-o', out, path)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(out) as f:
            rows = f.read().splitlines()
        self.assertEqual(len(rows), 200002)
        self.assertTrue(rows[-1].startswith('200.000,'), rows[-1])


if __name__ == '__main__':
    TOOL, AIRFRAME = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main(verbosity=2)
