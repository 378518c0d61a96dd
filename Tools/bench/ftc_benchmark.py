#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The paper's FTC benchmark (Tests #1-#4) plus coasting motors and a no-failure campaign.

Every run is one `rfa scenario` in lockstep (deterministic for its seed); runs go through Dask
distributed (campaign.py): a local cluster on the cores available, or `--scheduler ADDRESS` for a
cluster whose workers have the same build at the same path. Each run's row is appended to
ftc_runs.csv as it finishes, so that a benchmark stopped and started again flies only what is
missing (for the same build: another binary starts it again; `--fresh` does too). The failure instant of each run is drawn uniformly from the row's window,
from a generator seeded by row and seed, so that a table is reproducible. Every row runs against
the exact plant (SIM_UNCERTAINTY 0: the plant is the controller's model) and against typical
airframes drawn per seed (SIM_UNCERTAINTY 1: parameter spreads and unmodelled effects), side by
side. Writes a Markdown table in the paper's layout and two CSV files (one line per run, one per
row, method and uncertainty).

Usage: ftc_benchmark.py BUILD_DIR [--seeds N] [--no-failure-runs N] [--jobs N] [--scheduler ADDRESS]
                        [--methods composite,fixeda,unifp] [--uncertainty 0,1] [--rotors 0,1,2,3]
                        [--rows 1,2,...] [--serial] [--fresh] [--out DIR]
"""
import argparse
import csv
import json
import os
import random
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from campaign import keep_rows_of_this_build, run_campaign  # noqa: E402

SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'test', 'sitl', 'scenarios')

# name, scenario, unit, mode, failure window [s], the goal on the FDD time of the composite method [s]
ROWS = [
    ('Test #1 hovering, propeller failure', 'fdd_hover.rfa', 'propeller', 'off', (9.5, 10.5), 0.12),
    ('Test #2 hovering, motor failure', 'fdd_hover.rfa', 'motor', 'off', (9.5, 10.5), 0.03),
    ('Test #1 tracking 2.0 m/s, propeller failure', 'fdd_tracking.rfa', 'propeller', 'off', (12.0, 16.0), 0.18),
    ('Test #2 tracking 2.0 m/s, motor failure', 'fdd_tracking.rfa', 'motor', 'off', (12.0, 16.0), 0.03),
    ('Test #3 takeoff, propeller failure', 'fdd_takeoff.rfa', 'propeller', 'off', (3.2, 3.8), 0.02),
    ('Test #4 takeoff, motor failure', 'fdd_takeoff.rfa', 'motor', 'off', (3.2, 3.8), 0.03),
    ('hovering, motor freewheel', 'fdd_hover.rfa', 'motor', 'freewheel', (9.5, 10.5), 0.2),
    ('tracking 2.0 m/s, motor freewheel', 'fdd_tracking.rfa', 'motor', 'freewheel', (12.0, 16.0), 0.2),
    ('takeoff, motor freewheel', 'fdd_takeoff.rfa', 'motor', 'freewheel', (3.2, 3.8), 0.2),
]

# method: (FDD_METHOD, controller started in place of nmpc)
METHODS = {'composite': (0, 'nmpc'), 'fixeda': (1, 'nmpc'), 'unifp': (0, 'passive_ftc')}
METHOD_TITLES = {'composite': 'Our method (composite)', 'fixeda': 'FixedA (reconstructed)',
                 'unifp': 'UnifP (reconstructed)'}
PASSIVE = {'unifp'}  # no failure information: FDD metrics do not apply


def run_scenario(rfa, scenario, seed, env_vars, method, uncertainty):
    env = dict(os.environ)
    env.update({f'RFA_{k}': str(v) for k, v in env_vars.items()})
    fdd_method, controller = METHODS[method]
    env['RFA_CONTROLLER'] = controller
    command = [rfa, 'scenario', os.path.join(SCENARIOS, scenario), '--seed', str(seed), '--set',
               f'FDD_METHOD={fdd_method}', '--set', f'SIM_UNCERTAINTY={uncertainty}']
    proc = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    lines = [line for line in proc.stdout.splitlines() if line.startswith('{')]
    if proc.returncode == 2 or not lines:
        raise RuntimeError(f'{scenario} seed {seed}: bad scenario or no summary (exit {proc.returncode})')
    return json.loads(lines[-1])


def failure_job(row, method, seed, rotor=0):
    name, scenario, unit, mode, (start, end), _ = row
    # Rotor 0's instants are the paper's campaign's; the other rotors draw their own.
    rng = random.Random(f'{name}/{seed}' if rotor == 0 else f'{name}/{seed}/rotor {rotor}')
    failure_time = round(rng.uniform(start, end), 3)
    env = {'UNIT': unit, 'MODE': mode, 'ROTOR': rotor, 'FAILURE_TIME_S': failure_time, 'FDD_MAX_S': 1e9,
           'STATE': 1 if unit == 'motor' else 2, 'SPEED': 2.0}
    return ('failure', name, method, seed, scenario, env)


def no_failure_job(method, seed):
    env = {'SPEED': 2.0 if seed % 2 else 2.5, 'WIND_M_S': 1.0 + seed % 4, 'GUST_M_S': 0.5 + 0.5 * (seed % 3)}
    return ('no_failure', 'no failure: 2.0-2.5 m/s figure-eight, takeoffs and landings, gusts', method, seed,
            'fdd_no_failure.rfa', env)


def yaw_manoeuvre_job(method, seed):
    env = {'WIND_M_S': 0.5 * (seed % 5), 'GUST_M_S': 0.5 * (seed % 3)}
    return ('no_failure', 'no failure: yaw steps of every size, gotos with heading changes, firm landing, gusts', method,
            seed, 'fdd_yaw_manoeuvres.rfa', env)


def evaluate(kind, result):
    detection = result.get('detection')
    fdd_time = result.get('fdd_time_s')
    after = result.get('windows', {}).get('after_failure', {})
    success = not result['crashed'] and result['max_error_after_failure_m'] <= 1.0
    return {
        'detected': fdd_time is not None,
        'fdd_time_s': fdd_time,
        'detected_type': detection['type'] if detection else '',
        'false_alarm': result['false_alarms'] > 0 or (kind == 'no_failure' and detection is not None),
        'success': success if kind == 'failure' else not result['crashed'],
        'crashed': result['crashed'],
        'min_altitude_m': result['min_altitude_m'],
        'altitude_drop_m': result['altitude_drop_m'],
        'max_spin_rad_s': result['max_spin_rad_s'],
        'rmse_after_m': after.get('rmse_m'),
        # Whether the flown airframe has a relaxed hover with that rotor lost (sim status): no
        # controller holds one that has none.
        'three_rotor_hover': result.get('three_rotor_hover', True),
        # Its cone: the gyroscopic gain across the spin nearly vanishes on some airframes, and the
        # cone they need grows with it.
        'three_rotor_cone_deg': result.get('three_rotor_cone_deg'),
    }


# The per-run CSV's columns and how each reads back.
def _optional_float(text):
    return None if text in ('', 'None') else float(text)


FIELDS = {
    'row': str, 'method': str, 'uncertainty': float, 'seed': int, 'rotor': str, 'failure_time_s': str,
    'detected': lambda t: t == 'True', 'fdd_time_s': _optional_float, 'detected_type': str,
    'false_alarm': lambda t: t == 'True', 'success': lambda t: t == 'True', 'crashed': lambda t: t == 'True',
    'min_altitude_m': float, 'altitude_drop_m': float, 'max_spin_rad_s': float, 'rmse_after_m': _optional_float,
    'three_rotor_hover': lambda t: t == 'True', 'three_rotor_cone_deg': _optional_float,
}


def fly(rfa, job):
    """One run of the benchmark and its row (on a Dask worker)."""
    kind, name, method, seed, scenario, env, uncertainty = job
    record = evaluate(kind, run_scenario(rfa, scenario, seed, env, method, uncertainty))
    record.update({'row': name, 'method': method, 'uncertainty': uncertainty, 'seed': seed,
                   'rotor': env.get('ROTOR', ''), 'failure_time_s': env.get('FAILURE_TIME_S', '')})
    return record


def job_key(job):
    kind, name, method, seed, _, env, uncertainty = job
    return f"{kind}|{name}|{method}|{seed}|{env.get('ROTOR', '')}|{uncertainty:g}"


def summarise(records, passive=False):
    times = [r['fdd_time_s'] for r in records if r['fdd_time_s'] is not None]
    rmses = [r['rmse_after_m'] for r in records if r['success'] and r['rmse_after_m'] is not None]
    n = len(records)
    return {
        'runs': n,
        'fdd_mean_s': statistics.mean(times) if times and not passive else None,
        'fdd_max_s': max(times) if times and not passive else None,
        'sucr': 100.0 * sum(r['success'] for r in records) / n,
        'holdable': sum(r['three_rotor_hover'] for r in records),
        'sucr_holdable': (100.0 * sum(r['success'] for r in records if r['three_rotor_hover'])
                          / max(sum(r['three_rotor_hover'] for r in records), 1)),
        'mdr': None if passive else 100.0 * sum(not r['detected'] for r in records) / n,
        'far': None if passive else 100.0 * sum(r['false_alarm'] for r in records) / n,
        'min_altitude_m': min(r['min_altitude_m'] for r in records),
        'altitude_drop_m': statistics.mean(r['altitude_drop_m'] for r in records),
        'max_spin_rad_s': max(r['max_spin_rad_s'] for r in records),
        'rmse_after_m': statistics.mean(rmses) if rmses else None,
        'failed_cones_deg': sorted(r['three_rotor_cone_deg'] for r in records
                                   if not r['success'] and r.get('three_rotor_cone_deg') is not None),
    }


def fmt(value, digits=3, suffix=''):
    return '/' if value is None else f'{value:.{digits}f}{suffix}'


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('build')
    parser.add_argument('--seeds', type=int, default=20)
    parser.add_argument('--no-failure-runs', type=int, default=50)
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    parser.add_argument('--methods', default='composite,fixeda,unifp')
    parser.add_argument('--uncertainty', default='0,1', help='SIM_UNCERTAINTY values, each a set of columns')
    parser.add_argument('--rotors', default='0', help='the rotors that fail, comma separated (the paper: 0)')
    parser.add_argument('--rows', default=None, help='the failure rows to fly, 1-based, comma separated (default all)')
    parser.add_argument('--scheduler', default=None, help='a Dask scheduler address (default: a local cluster)')
    parser.add_argument('--serial', action='store_true', help='one flight after the other, without Dask')
    parser.add_argument('--fresh', action='store_true', help='fly everything again, whatever the CSV holds')
    parser.add_argument('--out', default=None)
    args = parser.parse_args()
    try:
        uncertainties = [float(u) for u in args.uncertainty.split(',') if u]
    except ValueError:
        uncertainties = []
    if not uncertainties or any(not 0.0 <= u <= 2.0 for u in uncertainties):
        parser.error(f'--uncertainty takes values in [0, 2], comma separated (got {args.uncertainty})')

    try:
        rotors = sorted({int(r) for r in args.rotors.split(',') if r})
    except ValueError:
        rotors = []
    if not rotors or any(not 0 <= r <= 3 for r in rotors):
        parser.error(f'--rotors takes rotor numbers 0-3, comma separated (got {args.rotors})')

    try:
        row_numbers = sorted({int(r) for r in args.rows.split(',') if r}) if args.rows else list(range(1, len(ROWS) + 1))
    except ValueError:
        row_numbers = [0]
    if any(not 1 <= r <= len(ROWS) for r in row_numbers):
        parser.error(f'--rows takes row numbers 1-{len(ROWS)}, comma separated (got {args.rows})')
    rows = [ROWS[r - 1] for r in row_numbers]

    methods = [m for m in args.methods.split(',') if m]
    unknown = [m for m in methods if m not in METHODS]
    if unknown or not methods or args.seeds < 1 or args.no_failure_runs < 0 or args.jobs < 1:
        parser.error(f'methods are {", ".join(METHODS)}; seeds >= 1, jobs >= 1 (got {args.methods})')
    rfa = os.path.join(args.build, 'bin', 'rfa')
    if not os.access(rfa, os.X_OK):
        parser.error(f'{rfa} not found: build first')
    out = args.out or os.path.join(args.build, 'bench', 'ftc')
    os.makedirs(out, exist_ok=True)

    jobs = [failure_job(row, m, s, r) for row in rows for m in methods for s in range(1, args.seeds + 1) for r in rotors]
    jobs += [no_failure_job(m, s) for m in methods for s in range(1, args.no_failure_runs + 1)]
    yaw_runs = (args.no_failure_runs + 1) // 2
    jobs += [yaw_manoeuvre_job(m, s) for m in methods for s in range(1, yaw_runs + 1)]
    jobs = [job + (u,) for u in uncertainties for job in jobs]
    columns = [(m, u) for m in methods for u in uncertainties]
    where = 'serially' if args.serial else (f'on the Dask cluster at {args.scheduler}' if args.scheduler
                                              else f'on a local Dask cluster of {args.jobs} workers')
    print(f'FTC benchmark: {len(jobs)} scenario runs {where}', flush=True)
    started = time.monotonic()
    runs_csv = os.path.join(out, 'ftc_runs.csv')
    keep_rows_of_this_build(runs_csv, rfa, args.fresh)
    rows_read = run_campaign([(job_key(job), (rfa, job)) for job in jobs], fly, runs_csv, list(FIELDS),
                             scheduler=args.scheduler, workers=args.jobs, serial=args.serial)
    records = [{k: FIELDS[k](row[k]) for k in FIELDS} for row in rows_read]
    records.sort(key=lambda r: (r['row'], r['method'], r['uncertainty'], r['seed'], str(r['rotor'])))

    row_names = [row[0] for row in rows]
    if args.no_failure_runs:
        row_names += [no_failure_job(methods[0], 1)[1], yaw_manoeuvre_job(methods[0], 1)[1]]
    goals = {row[0]: row[5] for row in rows}
    summary = {(name, column): summarise([r for r in records if r['row'] == name and (r['method'], r['uncertainty']) == column],
                                         column[0] in PASSIVE)
               for name in row_names for column in columns}
    with open(os.path.join(out, 'ftc_summary.csv'), 'w', newline='') as f:
        writer = csv.writer(f)
        fields = list(next(iter(summary.values())).keys())
        writer.writerow(['row', 'method', 'uncertainty'] + fields)
        for (name, (m, u)), s in summary.items():
            writer.writerow([name, m, u] + [s[k] for k in fields])

    def column_title(column):
        m, u = column
        return f'{METHOD_TITLES[m]}, ' + ('exact model' if u == 0 else f'SIM_UNCERTAINTY {u:g}')

    lines = [f'| | metric | ' + ' | '.join(column_title(c) for c in columns) + ' |',
             '|---|---|' + '---|' * len(columns)]
    metrics = [('FDD time mean (s)', lambda s: fmt(s['fdd_mean_s'])), ('FDD time max (s)', lambda s: fmt(s['fdd_max_s'])),
               ('SucR (%)', lambda s: fmt(s['sucr'], 1)),
               ('airframes with a relaxed hover', lambda s: f"{s['holdable']} of {s['runs']}"),
               ('SucR of those (%)', lambda s: fmt(s['sucr_holdable'], 1)),
               ('relaxed-hover cone of the failed runs (deg)',
                lambda s: ', '.join(f'{c:.1f}' for c in s['failed_cones_deg']) or '-'), ('MDR (%)', lambda s: fmt(s['mdr'], 1)),
               ('FAR (%)', lambda s: fmt(s['far'], 1)), ('MiniA (m)', lambda s: fmt(s['min_altitude_m'])),
               ('altitude drop mean (m)', lambda s: fmt(s['altitude_drop_m'])),
               ('max spin (rad/s)', lambda s: fmt(s['max_spin_rad_s'], 1)),
               ('RMSE after failure (m)', lambda s: fmt(s['rmse_after_m']))]
    for name in row_names:
        no_failure = name not in goals
        title = f'**{name}** ({summary[(name, columns[0])]["runs"]} runs each)'
        if not no_failure:
            title += f', goal FDD <= {goals[name]:.2f} s'
        shown = [m for m in metrics if m[0] in ('FAR (%)', 'SucR (%)')][::-1] if no_failure else metrics
        for i, (label, value) in enumerate(shown):
            lines.append(f'| {title if i == 0 else ""} | {label} | ' + ' | '.join(value(summary[(name, c)]) for c in columns) + ' |')
    lines += ['', 'Paper, real flights (paper_results.md): altitude drop 0.55 m (1.0 m to 0.45 m) at a propeller strike while '
              'hovering; tracking RMSE 0.14 m on the 1.0 m/s figure-eight without a propeller (the headline scenario).']
    table = '\n'.join(lines)
    with open(os.path.join(out, 'ftc_table.md'), 'w') as f:
        f.write(table + '\n')
    print()
    print(table)
    print(f'\nper run: {os.path.join(out, "ftc_runs.csv")}\nper row: {os.path.join(out, "ftc_summary.csv")}\n'
          f'table: {os.path.join(out, "ftc_table.md")} ({time.monotonic() - started:.0f} s)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
