#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""campaign_report.py RUNS.csv -o DIR: the FTC benchmark's or the validation campaign's tables as
pictures, like the paper's Tables III and IV: the FDD time per row and method as box plots (with
the row's goal), the success rate per row and method as bars (with its Clopper-Pearson 95 %
interval), and index.html. RUNS.csv is ftc_benchmark.py's ftc_runs.csv or validation_campaign.py's
campaign_runs.csv.
"""
import argparse
import csv
import html
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'bench'))
from campaign import clopper_pearson  # noqa: E402
from ftc_benchmark import FIELDS, METHOD_TITLES, PASSIVE, ROWS  # noqa: E402

GOALS = {row[0]: row[5] for row in ROWS}
COLOURS = {'composite': 'tab:blue', 'fixeda': 'tab:orange', 'unifp': 'tab:green'}


def read(path):
    with open(path, newline='') as f:
        return [{k: FIELDS[k](row[k]) for k in FIELDS} for row in csv.DictReader(f)]


def columns_of(records):
    """(method, uncertainty) pairs in a stable order."""
    order = list(METHOD_TITLES)
    return sorted({(r['method'], r['uncertainty']) for r in records}, key=lambda c: (order.index(c[0]), c[1]))


def title(column):
    method, uncertainty = column
    return f"{METHOD_TITLES[method].split(' (')[0]}, " + ('exact' if uncertainty == 0 else f'unc. {uncertainty:g}')


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + '.png'), dpi=110)
    fig.savefig(os.path.join(out, name + '.svg'))
    plt.close(fig)


def fdd_boxes(records, out):
    failure_rows = [row[0] for row in ROWS if any(r['row'] == row[0] for r in records)]
    columns = [c for c in columns_of(records) if c[0] not in PASSIVE]
    if not failure_rows or not columns:
        return None
    fig, ax = plt.subplots(figsize=(11, 0.9 * len(failure_rows) + 1.5))
    height = 0.8 / len(columns)
    for j, column in enumerate(columns):
        data, positions = [], []
        for i, row in enumerate(failure_rows):
            times = [1e3 * r['fdd_time_s'] for r in records
                     if r['row'] == row and (r['method'], r['uncertainty']) == column and r['fdd_time_s'] is not None]
            if times:
                data.append(times)
                positions.append(i - 0.4 + height * (j + 0.5))
        if not data:
            continue
        colour = COLOURS.get(column[0], 'tab:gray')
        box = ax.boxplot(data, positions=positions, widths=0.8 * height, vert=False, patch_artist=True,
                         medianprops=dict(color='k'), flierprops=dict(marker='.', markersize=3))
        for patch in box['boxes']:
            patch.set_facecolor(colour)
            patch.set_alpha(0.35 + 0.45 * (column[1] == 0))
        ax.plot([], [], 's', color=colour, alpha=0.35 + 0.45 * (column[1] == 0), label=title(column))
    for i, row in enumerate(failure_rows):
        ax.plot([1e3 * GOALS[row]] * 2, [i - 0.45, i + 0.45], color='tab:red', linewidth=1.5,
                label='goal' if i == 0 else None)
    ax.set_yticks(range(len(failure_rows)))
    ax.set_yticklabels(failure_rows, fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale('log')
    ax.set_xticks([5, 10, 20, 30, 50, 100, 200, 300, 500])
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel('FDD time, failure to detection [ms] (log scale)')
    ax.set_title('Detection time per row and method')
    ax.legend(loc='lower center', bbox_to_anchor=(0.5, 1.06), ncol=4, fontsize=8, frameon=False)
    save(fig, out, 'fdd_time')
    return 'fdd_time'


def success_bars(records, out):
    row_names = [row[0] for row in ROWS if any(r['row'] == row[0] for r in records)]
    row_names += sorted({r['row'] for r in records} - set(row_names))
    columns = columns_of(records)
    fig, ax = plt.subplots(figsize=(11, 0.9 * len(row_names) + 1.5))
    height = 0.8 / len(columns)
    for j, column in enumerate(columns):
        for i, row in enumerate(row_names):
            mine = [r for r in records if r['row'] == row and (r['method'], r['uncertainty']) == column]
            if not mine:
                continue
            k = sum(r['success'] for r in mine)
            low, high = clopper_pearson(k, len(mine))
            value = 100.0 * k / len(mine)
            y = i - 0.4 + height * (j + 0.5)
            colour = COLOURS.get(column[0], 'tab:gray')
            ax.barh(y, value, height=0.9 * height, color=colour, alpha=0.35 + 0.45 * (column[1] == 0),
                    label=title(column) if i == 0 else None)
            ax.errorbar(value, y, xerr=[[value - low], [high - value]], color='k', linewidth=0.8, capsize=2)
            ax.text(101, y, f'{value:.0f} % of {len(mine)}', va='center', fontsize=7)
    ax.set_yticks(range(len(row_names)))
    ax.set_yticklabels(row_names, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, 118)
    ax.set_xlabel('SucR [%] (bars: Clopper-Pearson 95 %)')
    ax.set_title('Success rate per row and method')
    ax.legend(loc='lower center', bbox_to_anchor=(0.5, 1.06), ncol=4, fontsize=8, frameon=False)
    save(fig, out, 'success_rate')
    return 'success_rate'


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('runs')
    parser.add_argument('-o', '--out', required=True)
    args = parser.parse_args()
    try:
        records = read(args.runs)
    except (OSError, KeyError, ValueError) as e:
        print(f'campaign_report: {args.runs}: {e}', file=sys.stderr)
        return 1
    if not records:
        print(f'campaign_report: {args.runs} holds no runs', file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    figures = [name for name in (fdd_boxes(records, args.out), success_bars(records, args.out)) if name]
    body = '\n'.join(f'<img src="{name}.png" alt="{name}">' for name in figures)
    with open(os.path.join(args.out, 'index.html'), 'w') as f:
        f.write(f'<!DOCTYPE html>\n<html><head><meta charset="utf-8"><title>rfa campaign</title></head><body>\n'
                f'<h1>{html.escape(os.path.basename(args.runs))}: {len(records)} flights</h1>\n{body}\n</body></html>\n')
    print(f'{len(figures)} figures and index.html in {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
