#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Flights of a campaign through Dask distributed, streamed into a CSV file as they finish.

    rows = run_campaign(jobs, run_one, 'runs.csv', FIELDS, scheduler=None, workers=2)

`jobs` is a list of (key, arguments); `run_one(*arguments)` flies one and returns its CSV row (a
dict over FIELDS without 'job'), on a worker: a module-level function, and every worker must see
the same build at the same path. Without `scheduler` a local cluster of `workers` processes is
started on loopback (one thread each: a flight is one process of its own); with it, the cluster at
that address does the work. A row is appended and flushed the moment its flight ends, so a campaign
that is stopped and started again skips the keys already in the CSV and flies only the rest.
`serial=True` flies them one after the other in this process (the reference the Dask rows must equal).
"""
import csv
import hashlib
import math
import os
import sys


def build_id(rfa):
    """The binary's SHA-256: rows flown by another build are not this build's."""
    digest = hashlib.sha256()
    with open(rfa, 'rb') as f:
        for chunk in iter(lambda: f.read(1 << 20), b''):
            digest.update(chunk)
    return digest.hexdigest()


def keep_rows_of_this_build(path, rfa, fresh=False):
    """Removes the campaign CSV at `path` when `fresh` or when its rows were flown by another `rfa`
    binary (recorded beside it in PATH.build), and records this one."""
    build_file = os.path.splitext(path)[0] + '.build'
    build = build_id(rfa)
    previous = open(build_file).read().strip() if os.path.exists(build_file) else None
    if os.path.exists(path) and (fresh or previous != build):
        print('starting again: ' + ('--fresh' if fresh else 'the runs in the CSV are of another build'), flush=True)
        os.remove(path)
    with open(build_file, 'w') as f:
        f.write(build + '\n')


def read_rows(path, fields):
    """The rows already in `path` (a campaign's earlier run), keyed by job; none if it does not exist
    or its header is not this campaign's."""
    if not os.path.exists(path):
        return {}
    with open(path, newline='') as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != ['job'] + list(fields):
            raise ValueError(f'{path}: its columns are not this campaign\'s; move it away to start again')
        return {row['job']: row for row in reader if row.get('job')}


def _progress(total, initial):
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=initial, unit='flight', file=sys.stderr, dynamic_ncols=True, smoothing=0.05)


def run_campaign(jobs, run_one, path, fields, scheduler=None, workers=None, serial=False):
    """Every job's row, those of earlier runs read from `path` and the rest flown and appended."""
    done = read_rows(path, fields)
    keys = [key for key, _ in jobs]
    if len(set(keys)) != len(keys):
        raise ValueError('two jobs share a key')
    todo = [(key, arguments) for key, arguments in jobs if key not in done]
    print(f'{len(jobs)} flights: {len(jobs) - len(todo)} already in {path}, {len(todo)} to fly', file=sys.stderr, flush=True)
    new_file = not os.path.exists(path)
    with open(path, 'a', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=['job'] + list(fields))
        if new_file:
            writer.writeheader()
            f.flush()
        bar = _progress(len(jobs), len(jobs) - len(todo))

        def record(key, row):
            row = {'job': key, **{k: row.get(k) for k in fields}}
            writer.writerow(row)
            f.flush()
            done[key] = {k: '' if v is None else str(v) for k, v in row.items()}
            if bar is not None:
                bar.update(1)

        try:
            if serial or not todo:
                for key, arguments in todo:
                    record(key, run_one(*arguments))
            else:
                _run_on_dask(todo, run_one, record, scheduler, workers)
        finally:
            if bar is not None:
                bar.close()
    return [done[key] for key in keys]


def _run_on_dask(todo, run_one, record, scheduler, workers):
    from distributed import Client, LocalCluster, as_completed
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               host='127.0.0.1', dashboard_address=None, silence_logs=40)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        futures = {client.submit(run_one, *arguments, key=f'flight-{key}', pure=False): key for key, arguments in todo}
        for future in as_completed(futures):
            record(futures[future], future.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def clopper_pearson(k, n, confidence=0.95):
    """The exact two-sided confidence interval of a rate of k in n (percent), by bisection on the
    binomial tail probabilities (no scipy here)."""
    if n == 0:
        return (0.0, 100.0)
    alpha = 1.0 - confidence

    def tail_at_least(p, k):  # P[X >= k], X ~ Binomial(n, p)
        if k <= 0:
            return 1.0
        if p <= 0.0:
            return 0.0
        if p >= 1.0:
            return 1.0
        log_p, log_q = math.log(p), math.log1p(-p)
        terms = [math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) + i * log_p + (n - i) * log_q
                 for i in range(k, n + 1)]
        top = max(terms)
        return min(1.0, math.exp(top) * sum(math.exp(t - top) for t in terms))

    def solve(target, k):  # the p at which P[X >= k] = target (increasing in p)
        low, high = 0.0, 1.0
        for _ in range(60):
            mid = 0.5 * (low + high)
            if tail_at_least(mid, k) < target:
                low = mid
            else:
                high = mid
        return 0.5 * (low + high)

    lower = 0.0 if k == 0 else solve(alpha / 2, k)
    upper = 1.0 if k == n else solve(1.0 - alpha / 2, k + 1)
    return (100.0 * lower, 100.0 * upper)
