#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Campaigns through Dask: a two-worker local cluster on loopback flies the same rows as the serial
run, a resumed campaign flies only what its CSV is missing, the confidence bounds are exact, and
the campaign report draws its figures.

Usage: test_campaign.py SOURCE_DIR BUILD_DIR
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = BUILD = None
SMALL = ['--rows', '1,2', '--seeds', '2', '--methods', 'composite', '--uncertainty', '0', '--no-failure-runs', '0']


def benchmark(out, *extra):
    result = subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'Tools', 'bench', 'ftc_benchmark.py'), BUILD,
                             *SMALL, '--out', out, *extra], capture_output=True, text=True, timeout=600)
    return result


def rows(out):
    with open(os.path.join(out, 'ftc_runs.csv')) as f:
        lines = f.read().splitlines()
    return lines[0], sorted(lines[1:])


class Campaign(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.serial = os.path.join(cls.tmp, 'serial')
        cls.dask = os.path.join(cls.tmp, 'dask')
        cls.serial_run = benchmark(cls.serial, '--serial')
        cls.dask_run = benchmark(cls.dask, '--jobs', '2')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_dask_rows_equal_the_serial_rows(self):
        self.assertEqual(self.serial_run.returncode, 0, self.serial_run.stderr)
        self.assertEqual(self.dask_run.returncode, 0, self.dask_run.stderr)
        self.assertIn('on a local Dask cluster of 2 workers', self.dask_run.stdout)
        header, serial = rows(self.serial)
        self.assertEqual(len(serial), 4)
        self.assertEqual(rows(self.dask), (header, serial))
        self.assertTrue(header.startswith('job,row,method,uncertainty,seed,rotor'))

    def test_a_resumed_campaign_flies_only_what_is_missing(self):
        again = benchmark(self.dask, '--jobs', '2')
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn('4 flights: 4 already in', again.stderr)
        self.assertIn('0 to fly', again.stderr)
        path = os.path.join(self.dask, 'ftc_runs.csv')
        with open(path) as f:
            lines = f.read().splitlines()
        with open(path, 'w') as f:
            f.write('\n'.join(lines[:2] + lines[3:]) + '\n')  # one flight lost, as if stopped before it ended
        resumed = benchmark(self.dask, '--jobs', '2')
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertIn('3 already in', resumed.stderr)
        self.assertIn('1 to fly', resumed.stderr)
        self.assertEqual(rows(self.dask), rows(self.serial))
        fresh = benchmark(self.dask, '--serial', '--fresh')
        self.assertIn('starting again: --fresh', fresh.stdout)
        self.assertIn('4 to fly', fresh.stderr)

    def test_campaign_report_draws_its_figures(self):
        out = os.path.join(self.tmp, 'report')
        result = subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'Tools', 'plot', 'campaign_report.py'),
                                 os.path.join(self.serial, 'ftc_runs.csv'), '-o', out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ('fdd_time', 'success_rate'):
            self.assertGreater(os.path.getsize(os.path.join(out, name + '.png')), 10000)
            self.assertTrue(os.path.exists(os.path.join(out, name + '.svg')))


class Bounds(unittest.TestCase):
    def test_clopper_pearson_against_its_closed_forms(self):
        sys.path.insert(0, os.path.join(ROOT, 'Tools', 'bench'))
        from campaign import clopper_pearson
        # k = 0 and k = n have closed forms: 1 - (alpha/2)^(1/n) and (alpha/2)^(1/n).
        for n in (1, 10, 1000):
            low, high = clopper_pearson(0, n)
            self.assertEqual(low, 0.0)
            self.assertAlmostEqual(high, 100.0 * (1 - 0.025 ** (1 / n)), places=6)
            low, high = clopper_pearson(n, n)
            self.assertAlmostEqual(low, 100.0 * 0.025 ** (1 / n), places=6)
            self.assertEqual(high, 100.0)
        low, high = clopper_pearson(5, 100)  # the tabulated interval
        self.assertAlmostEqual(low, 1.643, places=2)
        self.assertAlmostEqual(high, 11.284, places=2)


if __name__ == '__main__':
    ROOT, BUILD = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1], verbosity=2)
