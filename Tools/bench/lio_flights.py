#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The LiDAR-inertial odometry's SITL flights (LIO_EN 1), longer and more of them than `make test`
flies: the room (hover and figure-eight; a propeller loss of each rotor), and 25 m along the
forest with a propeller lost half way. Prints a table of the estimate's figures.

Usage: lio_flights.py BUILD_DIR [--jobs N]
"""
import argparse
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'test', 'sitl', 'scenarios')

# name, scenario file, environment, seed
FLIGHTS = [('room: hover and 1 m/s figure-eight', 'lio_room.rfa', {}, 1)]
FLIGHTS += [(f'room: propeller {r} lost hovering, 25 s spinning', 'lio_room_failure.rfa', {'ROTOR': r}, 10 + r) for r in range(4)]
FLIGHTS += [(f'room: propeller {r} lost in the figure-eight, 25 s spinning', 'lio_room_failure_eight.rfa', {'ROTOR': r}, 30 + r)
            for r in range(4)]
FLIGHTS += [(f'forest edge: 25 m at 1 m/s, propeller {r} lost half way', 'lio_forest.rfa', {'ROTOR': r}, 20 + r)
            for r in (0, 3)]


def fly(flight, rfa):
    name, scenario, variables, seed = flight
    env = dict(os.environ)
    env.update({f'RFA_{k}': str(v) for k, v in variables.items()})
    proc = subprocess.run([rfa, 'scenario', os.path.join(SCENARIOS, scenario), '--seed', str(seed)], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    lines = [line for line in proc.stdout.splitlines() if line.startswith('{')]
    return name, proc.returncode, json.loads(lines[-1]) if lines else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('build')
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    rfa = os.path.join(args.build, 'bin', 'rfa')
    if not os.access(rfa, os.X_OK):
        sys.exit(f'lio_flights: no {rfa} (build the SITL board first)')

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda f: fly(f, rfa), FLIGHTS))

    print('| flight | result | estimate RMSE (m) | yaw RMSE (deg) | invalid | drift (%) | tracking RMSE (m) | max spin (rad/s) |')
    print('|---|---|---|---|---|---|---|---|')
    failed = False
    for name, code, r in results:
        if r is None:
            print(f'| {name} | no summary (exit {code}) | | | | | | |')
            failed = True
            continue
        failed = failed or code != 0
        print(f"| {name} | {r['result']} | {r['estimate_rmse_m']:.4f} | {r['estimate_yaw_rmse_deg']:.2f} | "
              f"{r['estimate_invalid']} | {r['drift_percent']:.3f} | {r['rmse_m']:.4f} | {r['max_spin_rad_s']:.1f} |")
    print('\nGoals (issue): estimate RMSE <= 0.03 m (no failure), <= 0.05 m spinning (paper, real flight: 0.07 m); '
          'drift <= 0.5 %; never invalid.')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
