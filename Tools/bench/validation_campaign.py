#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""`make campaign`: the long validation campaign, with confidence bounds.

At least 1000 flights without a failure (the FAR: figure-eights at 2.0-2.5 m/s with takeoffs and
landings, and yaw steps of every size with gotos and firm landings) and at least 500 with one
(MDR, SucR): every rotor, every kind (propeller, motor stopped, motor freewheeling), every phase
(hovering, tracking at 2 m/s, taking off), the failure instant drawn in the phase's window and the
wind (0-4 m/s mean, 0-2 m/s gusts) drawn per flight, all against typical airframes
(SIM_UNCERTAINTY 1) drawn per seed. Flights go through Dask (campaign.py, `--scheduler` for a
cluster) and are streamed into campaign_runs.csv, so a stopped campaign resumes. Prints, and writes
to campaign_summary.md, each rate with its Clopper-Pearson 95 % interval.

Usage: validation_campaign.py BUILD_DIR [--no-failure-flights N] [--failure-seeds N] [--jobs N]
                              [--scheduler ADDRESS] [--uncertainty U] [--fresh] [--out DIR]
"""
import argparse
import os
import random
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ftc_benchmark as ftc  # noqa: E402
from campaign import clopper_pearson, keep_rows_of_this_build, run_campaign  # noqa: E402


def jobs_of(no_failure_flights, failure_seeds, uncertainty):
    jobs = []
    for row in ftc.ROWS:
        for rotor in range(4):
            for seed in range(1, failure_seeds + 1):
                job = list(ftc.failure_job(row, 'composite', seed, rotor))
                rng = random.Random(f'campaign wind/{row[0]}/{rotor}/{seed}')
                job[5] = dict(job[5], WIND_M_S=round(rng.uniform(0.0, 4.0), 2), GUST_M_S=round(rng.uniform(0.0, 2.0), 2))
                jobs.append(tuple(job) + (uncertainty,))
    eights = (no_failure_flights + 1) // 2
    jobs += [ftc.no_failure_job('composite', seed) + (uncertainty,) for seed in range(1, eights + 1)]
    jobs += [ftc.yaw_manoeuvre_job('composite', seed) + (uncertainty,) for seed in range(1, no_failure_flights - eights + 1)]
    return jobs


def rate_line(name, k, n):
    low, high = clopper_pearson(k, n)
    value = 100.0 * k / n if n else float('nan')
    return f'| {name} | {k} of {n} | {value:.2f} % | {low:.2f} - {high:.2f} % |'


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('build')
    parser.add_argument('--no-failure-flights', type=int, default=1000)
    parser.add_argument('--failure-seeds', type=int, default=14, help='per row and rotor (9 rows x 4 rotors each)')
    parser.add_argument('--uncertainty', type=float, default=1.0)
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    parser.add_argument('--scheduler', default=None)
    parser.add_argument('--fresh', action='store_true')
    parser.add_argument('--out', default=None)
    args = parser.parse_args()
    if args.no_failure_flights < 0 or args.failure_seeds < 0 or args.jobs < 1 or not 0.0 <= args.uncertainty <= 2.0:
        parser.error('flights and seeds >= 0, jobs >= 1, uncertainty in [0, 2]')
    rfa = os.path.join(args.build, 'bin', 'rfa')
    if not os.access(rfa, os.X_OK):
        parser.error(f'{rfa} not found: build first')
    out = args.out or os.path.join(args.build, 'bench', 'campaign')
    os.makedirs(out, exist_ok=True)
    runs_csv = os.path.join(out, 'campaign_runs.csv')
    keep_rows_of_this_build(runs_csv, rfa, args.fresh)

    jobs = jobs_of(args.no_failure_flights, args.failure_seeds, args.uncertainty)
    started = time.monotonic()
    rows = run_campaign([(ftc.job_key(job), (rfa, job)) for job in jobs], ftc.fly, runs_csv, list(ftc.FIELDS),
                        scheduler=args.scheduler, workers=args.jobs)
    records = [{k: ftc.FIELDS[k](row[k]) for k in ftc.FIELDS} for row in rows]
    kinds = [job[0] for job in jobs]
    failures = [r for r, kind in zip(records, kinds) if kind == 'failure']
    quiet = [r for r, kind in zip(records, kinds) if kind == 'no_failure']

    lines = [f'Validation campaign: {len(records)} flights, SIM_UNCERTAINTY {args.uncertainty:g}, '
             f'{time.monotonic() - started:.0f} s on this run', '',
             '| rate | flights | value | Clopper-Pearson 95 % |', '|---|---|---|---|',
             rate_line('FAR (no-failure flights with a detection)', sum(r['false_alarm'] for r in quiet), len(quiet)),
             rate_line('MDR (failures not detected)', sum(not r['detected'] for r in failures), len(failures)),
             rate_line('SucR (failures flown on without a crash, error <= 1 m)', sum(r['success'] for r in failures), len(failures)),
             rate_line('false alarms in failure flights (before it, or of another rotor)',
                       sum(r['false_alarm'] for r in failures), len(failures))]
    holdable = [r for r in failures if r['three_rotor_hover']]
    lines.append(rate_line('SucR of the airframes with a relaxed hover without the rotor',
                           sum(r['success'] for r in holdable), len(holdable)))
    lines += ['', '| failure row | flights | SucR | MDR | FDD time mean / max (s) |', '|---|---|---|---|---|']
    for row in ftc.ROWS:
        mine = [r for r in failures if r['row'] == row[0]]
        times = [r['fdd_time_s'] for r in mine if r['fdd_time_s'] is not None]
        lines.append(f'| {row[0]} | {len(mine)} | {100.0 * sum(r["success"] for r in mine) / max(len(mine), 1):.1f} % | '
                     f'{100.0 * sum(not r["detected"] for r in mine) / max(len(mine), 1):.1f} % | '
                     + (f'{statistics.mean(times):.3f} / {max(times):.3f}' if times else '/') + ' |')
    lines += ['', '| rotor | flights | SucR |', '|---|---|---|']
    for rotor in range(4):
        mine = [r for r in failures if r['rotor'] == str(rotor)]
        lines.append(f'| {rotor} | {len(mine)} | {100.0 * sum(r["success"] for r in mine) / max(len(mine), 1):.1f} % |')
    text = '\n'.join(lines)
    with open(os.path.join(out, 'campaign_summary.md'), 'w') as f:
        f.write(text + '\n')
    print(text)
    print(f'\nper flight: {runs_csv}\nsummary: {os.path.join(out, "campaign_summary.md")}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
