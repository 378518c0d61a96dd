#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checks the house drawn from the #include lines (DESIGN.md section 2).

Floors, top to bottom: modules (one folder each under modules/), the shared libraries
(modules/lib/<idea>/), the platform (platforms/). Headers made by the build (uORB/topics, param tables)
belong to the platform floor. Rules:
  - no arrow up: a platform file includes nothing from modules/; a library nothing from a module;
  - no arrow across: a module includes no other module's files;
  - pure libraries: library code (modules/lib/<idea>/ and a module's own library folders) includes no
    bus, parameter, scheduling, shell or clock header; message types (uORB/topics/*) are data and
    allowed. A library's params/ folder is its module-side parameter reader and may read parameters;
  - tests and benches sit above everything but include another module's code only through the test
    helpers (test/helpers/).
Prints the house (components and their arrows) with --draw. Exit 1 on any violation.
"""
import os
import re
import sys
from collections import defaultdict

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
IMPURE = ('uORB/Publication', 'uORB/Subscription', 'uORB/Bus', 'uORB/DeviceNode', 'param/', 'module/',
          'work_queue/', 'shell/', 'time/hrt', 'time/TimePump')
SOURCE_EXT = ('.hpp', '.cpp', '.h')
TEST_DIRS = ('test', 'bench', 'tools')


def component(path):
    """(floor, name) of a repository path."""
    parts = path.split('/')
    if parts[0] == 'platforms':
        return 'platform', 'platforms/' + parts[1]
    if parts[0] == 'modules' and len(parts) > 2 and parts[1] == 'lib':
        return 'lib', 'modules/lib/' + parts[2]
    if parts[0] == 'modules' and len(parts) > 2:
        return 'module', 'modules/' + parts[1]
    if parts[0] == 'test' and len(parts) > 1 and parts[1] == 'helpers':
        return 'helpers', 'test/helpers'
    return 'test', parts[0]


def is_test_file(path):
    return any(p in TEST_DIRS for p in path.split('/')[2:-1]) or path.startswith('test/')


def is_library_code(path):
    """Library code: the shared tier (but its params/ readers) and a module's own sub-folders."""
    parts = path.split('/')
    if is_test_file(path) or parts[0] != 'modules':
        return False
    if parts[1] == 'lib':
        return 'params' not in parts[3:-1]
    return len(parts) > 3


def main():
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
    draw = '--draw' in sys.argv
    files = []
    for top in ('modules', 'platforms', 'test'):
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.relpath(os.path.join(dirpath, n), root) for n in names if n.endswith(SOURCE_EXT)]
    by_suffix = defaultdict(list)
    for f in files:
        parts = f.split('/')
        for k in range(1, len(parts)):
            by_suffix['/'.join(parts[k:])].append(f)

    violations = []
    arrows = defaultdict(set)
    for f in sorted(files):
        floor, name = component(f)
        with open(os.path.join(root, f), encoding='utf-8', errors='replace') as text:
            for number, line in enumerate(text, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                header = m.group(1)
                where = f'{f}:{number}: {header}'
                if is_library_code(f) and header.startswith(IMPURE):
                    violations.append(f'{where}: library code includes a bus/parameter/scheduling header')
                local = os.path.normpath(os.path.join(os.path.dirname(f), header))
                targets = [local] if local in files else by_suffix.get(header, [])
                if not targets:
                    continue  # system, third-party or generated header
                t_floor, t_name = component(targets[0])
                if t_name == name:
                    continue
                arrows[name].add(t_name)
                if floor == 'platform' and t_floor in ('lib', 'module'):
                    violations.append(f'{where}: platform includes {t_name} (arrow up)')
                elif floor == 'lib' and t_floor == 'module':
                    violations.append(f'{where}: library includes module {t_name} (arrow up)')
                elif floor == 'module' and t_floor == 'module' and not is_test_file(f):
                    violations.append(f'{where}: module includes module {t_name} (arrow across)')
                elif floor in ('module', 'lib') and is_test_file(f) and t_floor == 'module':
                    violations.append(f'{where}: test uses module {t_name} directly, not through test/helpers')
                elif floor in ('module', 'lib', 'platform') and t_floor in ('test', 'helpers') and not is_test_file(f):
                    violations.append(f'{where}: code includes test code')

    if draw:
        for name in sorted(arrows):
            print(f'{name} -> {", ".join(sorted(arrows[name]))}')
    for v in violations:
        print(v)
    print(f'{len(files)} files, {sum(len(a) for a in arrows.values())} arrows, {len(violations)} violations')
    return 1 if violations else 0


if __name__ == '__main__':
    sys.exit(main())
