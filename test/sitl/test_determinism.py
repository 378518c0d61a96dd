#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Lockstep determinism: the same scenario and seed give the same run; another seed another noise.
SIM_UNCERTAINTY 0 is the exact plant whatever the realism coefficients say; 1 draws a vehicle per seed."""
import json
import subprocess
import sys
import unittest

RFA = None
SCENARIO = None
HOST_FIELDS = ('wall_time_s', 'realtime_factor')  # host time, not part of the run


def run(seed, *settings):
    sets = [arg for name_value in settings for arg in ('--set', name_value)]
    result = subprocess.run([RFA, 'scenario', SCENARIO, '--seed', str(seed), *sets], capture_output=True, text=True,
                            timeout=600)
    summary = json.loads(result.stdout.strip().splitlines()[-1])
    return result.returncode, {k: v for k, v in summary.items() if k not in HOST_FIELDS}


class Determinism(unittest.TestCase):
    def test_same_seed_same_run_other_seed_other_noise(self):
        status_a, first = run(5)
        status_b, second = run(5)
        self.assertEqual(status_a, 0, first)
        self.assertEqual(first, second)
        _, other = run(6)
        self.assertNotEqual(first['rmse_m'], other['rmse_m'])

    def test_uncertainty_zero_is_the_exact_plant(self):
        _, default = run(5)
        # Every unmodelled effect turned far up, but SIM_UNCERTAINTY 0: nothing may change.
        _, exact = run(5, 'SIM_UNCERTAINTY=0', 'SIM_RDRAG=1e-3', 'SIM_INFLOW=1e-3', 'SIM_BAT_R=0.5',
                       'SIM_VIB_ROTOR=1e-5', 'SIM_GND_EFF=1')
        self.assertEqual(default, exact)

    def test_uncertainty_draws_a_vehicle_per_seed(self):
        status_a, first = run(5, 'SIM_UNCERTAINTY=1')
        _, second = run(5, 'SIM_UNCERTAINTY=1')
        _, exact = run(5)
        self.assertEqual(first, second)
        self.assertNotEqual(first['rmse_m'], exact['rmse_m'])

    def test_bad_arguments(self):
        for args in (['--seed', 'x', SCENARIO], ['--set', 'NOPE=1', SCENARIO], ['/nonexistent.rfa'], []):
            result = subprocess.run([RFA, 'scenario', *args], capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 2, args)


if __name__ == '__main__':
    RFA, SCENARIO = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main(verbosity=2)
