#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The planner's logged map and paths, and the flight report's top view over them, from the room
mission (planner_room.rfa).

Usage: test_planner_report.py SOURCE_DIR BUILD_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = BUILD = None


class PlannerFlight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        sys.path.insert(0, os.path.join(ROOT, 'Tools', 'ulog'))
        from ulog import ULog
        cls.tmp = tempfile.mkdtemp()
        scenario = os.path.join(ROOT, 'test', 'sitl', 'scenarios', 'planner_room.rfa')
        result = subprocess.run([os.path.join(BUILD, 'bin', 'rfa'), 'scenario', scenario, '--seed', '1', '--log-dir', cls.tmp],
                                capture_output=True, text=True, timeout=600)
        cls.summary = json.loads([line for line in result.stdout.splitlines() if line.startswith('{')][-1])
        cls.log = ULog(cls.summary['log'])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_the_mission_was_flown(self):
        self.assertEqual(self.summary['result'], 'success', self.summary['unmet'])
        self.assertEqual(self.summary['waypoints_reached'], 6)

    def test_the_map_cells_show_the_room_walls_and_none_are_lost(self):
        cells = self.log.topic('planner_map_cells')
        self.assertIsNotNone(cells)
        sequence = cells['sequence']
        self.assertTrue(np.all(np.diff(sequence) == 1), 'no message lost between the planner and the log')
        occupied = set()
        for k in range(len(cells['timestamp'])):
            for i in range(int(cells['cell_count'][k])):
                key = (int(np.floor(cells[f'x_m[{i}]'][k] / 0.1)), int(np.floor(cells[f'y_m[{i}]'][k] / 0.1)))
                if cells[f'occupied[{i}]'][k]:
                    occupied.add(key)
        # The walls stand at x = -2 and x = 8 (0.2 m thick): their inner faces, all along y.
        for x in (-2.0, 7.9):
            column = [y for y in np.arange(-3.5, 3.5, 0.1) if (int(np.floor(x / 0.1)), int(np.floor(y / 0.1))) in occupied]
            self.assertGreater(len(column), 0.9 * 70, f'the wall at x = {x} m')
        self.assertGreater(len(occupied), 600)

    def test_guide_paths_run_from_the_vehicle_to_the_targets(self):
        guides = self.log.topic('planner_guide_path')
        self.assertIsNotNone(guides)
        status = self.log.topic('planner_status')
        self.assertGreaterEqual(len(guides['timestamp']), 6, 'one per published plan, at least one per waypoint')
        self.assertEqual(int(guides['sequence'][-1]), len(guides['timestamp']))
        self.assertTrue(np.all(guides['point_count'] >= 2))
        self.assertGreater(int(status['octomap_frames'].max()), 10)

    def test_the_report_draws_the_top_view_over_the_map(self):
        out = os.path.join(self.tmp, 'report')
        result = subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'Tools', 'plot', 'flight_report.py'), self.summary['log'],
                                 '-o', out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        for figure in ('planning_top_view.png', 'planner_times.png'):
            path = os.path.join(out, figure)
            self.assertGreater(os.path.getsize(path), 20000, figure)
            with open(path, 'rb') as f:
                self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n', figure)
        with open(os.path.join(out, 'index.html')) as f:
            self.assertIn('src="planning_top_view.png"', f.read())


if __name__ == '__main__':
    ROOT, BUILD = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1], verbosity=2)
