#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""ULog: what the logger writes read back field by field, PX4's own logs, cut and corrupt files,
a SITL flight's log, and the flight report's figures.

Usage: test_ulog.py SOURCE_DIR BUILD_DIR
"""
import bisect
import json
import math
import os
import re
import random
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import unittest

ROOT = BUILD = None
ULog = ULogError = None


def load_reader():
    global ULog, ULogError
    sys.path.insert(0, os.path.join(ROOT, 'Tools', 'ulog'))
    from ulog import ULog as reader, ULogError as error
    ULog, ULogError = reader, error


def read(path, mode='rb'):
    with open(path, mode) as f:
        return f.read()


def message_offsets(data):
    """Offsets of every message after the 16-byte header."""
    offsets, offset = [], 16
    while offset + 3 <= len(data):
        offsets.append(offset)
        offset += 3 + struct.unpack_from('<H', data, offset)[0]
    return offsets


class RoundTrip(unittest.TestCase):
    """Known values published on the bus, logged through the logger's collector, read back."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.path = os.path.join(cls.tmp, 'roundtrip.ulg')
        expected = os.path.join(cls.tmp, 'expected.json')
        writer = os.path.join(BUILD, 'modules', 'logger', 'ulog_roundtrip_writer')
        subprocess.run([writer, cls.path, expected], check=True)
        with open(expected) as f:
            cls.expected = json.load(f)
        cls.log = ULog(cls.path)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_every_field_of_both_instances(self):
        for instance in (0, 1):
            got = self.log.topic('orb_test', instance)
            rows = self.expected[f'orb_test{instance}']
            self.assertEqual(len(got['timestamp']), len(rows))
            for k, row in enumerate(rows):
                values = [got['timestamp'][k], got['sequence'][k], got['checksum'][k]] + [got[f'payload[{j}]'][k] for j in range(5)]
                self.assertEqual([int(v) for v in values], row, f'instance {instance}, sample {k}')

    def test_large_and_small_messages(self):
        large = self.log.topic('orb_test_large')
        self.assertEqual([[int(large['timestamp'][k]), int(large['sequence'][k]), int(large['payload[0]'][k]),
                           int(large['payload[124]'][k])] for k in range(len(large['timestamp']))], self.expected['large'])
        status = self.log.topic('vehicle_status')
        # PX4's vehicle_status: our states under rfa_*, PX4's enumerations under PX4's names.
        self.assertEqual([[int(status['timestamp'][k]), int(status['rfa_arming_state'][k]), int(status['rfa_nav_state'][k]),
                           int(status['flight_phase'][k]), int(status['failsafe'][k])] for k in range(len(status['timestamp']))],
                         self.expected['status'])
        px4_arming = {0: 1, 1: 2}
        px4_nav = {0: 4, 1: 17, 2: 4, 3: 4, 4: 14, 5: 18, 6: 3}
        self.assertEqual([[int(a), int(n)] for a, n in zip(status['arming_state'], status['nav_state'])],
                         [[px4_arming[row[1]], px4_nav[row[2]]] for row in self.expected['status']])
        self.assertTrue(all(status['armed_time_us'] == 500))

    def test_timestamps_monotonic_and_no_padding_columns(self):
        for name, instance in self.log.topic_names():
            columns = self.log.topic(name, instance)
            self.assertTrue((columns['timestamp'][1:] >= columns['timestamp'][:-1]).all(), name)
            self.assertFalse(any(c.startswith('_padding') for c in columns), name)

    def test_info_parameters_strings(self):
        self.assertEqual(self.log.info['sys_name'], 'rfa')
        self.assertEqual(self.log.info['ver_hw'], 'roundtrip')
        self.assertGreater(len(self.log.params), 50)
        self.assertAlmostEqual(self.log.params['MPC_Q_XY'], 100.0)
        self.assertEqual([(name, value) for _, name, value in self.log.param_changes], [('MPC_Q_XY', 123.5)])
        self.assertEqual([text for _, _, text in self.log.logged_messages], self.expected['strings'])
        self.assertTrue(all(level == 4 for level, _, _ in self.log.logged_messages))
        self.assertEqual(self.log.errors, [])

    def test_format_rules_other_readers_need(self):
        data = read(self.path)
        offsets = message_offsets(data)
        self.assertEqual(chr(data[offsets[0] + 2]), 'B', "'B' first")
        for offset in offsets:
            if chr(data[offset + 2]) == 'F':
                size = struct.unpack_from('<H', data, offset)[0]
                text = data[offset + 3:offset + 3 + size].decode()
                fields = text.split(':', 1)[1].rstrip(';').split(';')
                self.assertEqual(fields[0], 'uint64_t timestamp', text)
                for field in fields:
                    self.assertRegex(field, r'^(u?int(8|16|32|64)_t|float|double|bool|char)(\[\d+\])? \w+$')


class LogBuilder:
    """A ULog written message by message, as a test needs it (the format of ../shared/reference/ulog.md)."""

    def __init__(self, version=1, flags=True):
        self.data = bytearray(b'ULog\x01\x12\x35' + bytes([version]) + struct.pack('<Q', 1000))
        if flags:
            self.message('B', bytes(40))

    def message(self, kind, payload):
        self.data += struct.pack('<HB', len(payload), ord(kind)) + payload
        return len(self.data) - len(payload) - 3  # its offset

    def format(self, text):
        return self.message('F', text.encode())

    def info(self, key, value):
        key = key.encode()
        return self.message('I', bytes([len(key)]) + key + value)

    def subscribe(self, multi_id, msg_id, name):
        return self.message('A', struct.pack('<BH', multi_id, msg_id) + name.encode())

    def sample(self, msg_id, payload):
        return self.message('D', struct.pack('<H', msg_id) + payload)

    def text(self, level, timestamp_us, text, tag=None):
        if tag is None:
            return self.message('L', struct.pack('<BQ', level, timestamp_us) + text.encode())
        return self.message('C', struct.pack('<BHQ', level, tag, timestamp_us) + text.encode())

    def write(self, directory, name='built.ulg'):
        path = os.path.join(directory, name)
        with open(path, 'wb') as f:
            f.write(self.data)
        return path


def two_topics(builder, samples=20):
    """'a' (uint64 timestamp, float x) as msg_id 1 and 'b' (timestamp, int32 n) as 2, interleaved."""
    builder.format('a:uint64_t timestamp;float x;')
    builder.format('b:uint64_t timestamp;int32_t n;')
    builder.info('char[6] sys_name', b'tested')
    builder.message('P', bytes([9]) + b'float P_A' + struct.pack('<f', 1.5))
    builder.subscribe(0, 1, 'a')
    builder.subscribe(0, 2, 'b')
    for k in range(samples):
        builder.sample(1, struct.pack('<Qf', 2000 + k, 0.5 * k))
        builder.sample(2, struct.pack('<Qi', 2000 + k, -k))
    return builder


class ReaderCases(unittest.TestCase):
    """Small logs written here, each with one thing PX4's readers must cope with."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_version_0_without_flag_bits(self):
        log = ULog(two_topics(LogBuilder(version=0, flags=False)).write(self.tmp))
        self.assertEqual(log.errors, [])
        self.assertEqual(log.version, 0)
        self.assertEqual(log.info['sys_name'], 'tested')
        self.assertEqual(log.params['P_A'], 1.5)
        self.assertEqual(log.topic('a')['x'].tolist(), [0.5 * k for k in range(20)])
        self.assertEqual(log.topic('b')['n'].tolist(), [-k for k in range(20)])

    def test_a_corrupt_format_loses_only_itself(self):
        builder = LogBuilder()
        builder.format('c:uint64_t timestamp;uint8_t y;')
        victim = len(builder.data)
        two_topics(builder)
        builder.subscribe(0, 3, 'c')
        for k in range(5):
            builder.sample(3, struct.pack('<QB', 3000 + k, k))
        damaged = bytearray(builder.data)
        damaged[victim + 3 + 4] = 0xFF  # inside 'a:uint64_t ...': no longer ASCII
        log = ULog(self.write(damaged))
        self.assertEqual([offset for offset, _ in log.errors][0], victim, log.errors)
        self.assertNotIn('a', log.formats)
        self.assertIsNone(log.topic('a'), 'its data is skipped')
        self.assertEqual(log.skipped_data, 20)
        self.assertEqual(log.topic('b')['n'].tolist(), [-k for k in range(20)], 'the other definitions stay')
        self.assertEqual(log.topic('c')['y'].tolist(), list(range(5)))
        self.assertEqual(log.info['sys_name'], 'tested')
        self.assertEqual(log.params['P_A'], 1.5)
        self.assertEqual(len(log.errors), 2, 'the format and its subscription, not each sample')

    def test_a_corrupt_size_loses_the_messages_until_the_stream_looks_right_again(self):
        builder = two_topics(LogBuilder(), samples=40)
        offsets = message_offsets(bytes(builder.data))
        victim = offsets[-30]
        damaged = bytearray(builder.data)
        damaged[victim] ^= 0x40  # its size
        log = ULog(self.write(damaged))
        self.assertEqual(log.errors[0][0], victim)
        read = len(log.topic('a')['timestamp']) + len(log.topic('b')['timestamp'])
        self.assertGreaterEqual(read, 80 - 2, 'no sync message in this log: found again by its headers')

    def test_tagged_messages_keep_their_tag(self):
        builder = two_topics(LogBuilder(), samples=2)
        builder.text(ord('6'), 2500, 'plain')
        builder.text(ord('4'), 2600, 'from 7', tag=7)
        builder.text(ord('3'), 2700, 'from 9', tag=9)
        builder.text(ord('6'), 2800, 'again 7', tag=7)
        log = ULog(builder.write(self.tmp))
        self.assertEqual(log.errors, [])
        self.assertEqual(log.logged_messages, [(6, 2500, 'plain')])
        self.assertEqual(log.logged_messages_tagged, {7: [(4, 2600, 'from 7'), (6, 2800, 'again 7')], 9: [(3, 2700, 'from 9')]})

    def test_nested_columns_and_padding_named_as_pyulog_names_them(self):
        builder = LogBuilder()
        builder.format('report:uint32_t rpm;uint8_t state;uint8_t[3] _padding0;')
        builder.format('status:uint64_t timestamp;uint8_t count;uint8_t[3] _padding0;report[2] esc;'
                       'report one;float[1] single;uint8_t[4] _padding1;')
        builder.subscribe(0, 5, 'status')
        esc = b''.join(struct.pack('<IB3x', 1000 * (k + 1), k) for k in range(3))
        builder.sample(5, struct.pack('<QB3x', 2000, 3) + esc + struct.pack('<f4x', 2.5))
        builder.sample(5, struct.pack('<QB3x', 2010, 3) + esc + struct.pack('<f', 3.5))  # the tail padding left out
        log = ULog(builder.write(self.tmp))
        self.assertEqual(log.errors, [])
        columns = log.topic('status')
        self.assertEqual(list(columns), ['timestamp', 'count', '_padding0[0]', '_padding0[1]', '_padding0[2]',
                                         'esc[0].rpm', 'esc[0].state', 'esc[0]._padding0[0]', 'esc[0]._padding0[1]',
                                         'esc[0]._padding0[2]', 'esc[1].rpm', 'esc[1].state', 'esc[1]._padding0[0]',
                                         'esc[1]._padding0[1]', 'esc[1]._padding0[2]', 'one.rpm', 'one.state',
                                         'one._padding0[0]', 'one._padding0[1]', 'one._padding0[2]', 'single'])
        self.assertEqual(columns['esc[1].rpm'].tolist(), [2000, 2000])
        self.assertEqual(columns['one.state'].tolist(), [2, 2])
        self.assertEqual(columns['single'].tolist(), [2.5, 3.5])

    def test_default_parameters_by_type(self):
        builder = two_topics(LogBuilder(), samples=1)
        key = b'float P_A'
        builder.message('Q', bytes([1, len(key)]) + key + struct.pack('<f', 1.0))
        builder.message('Q', bytes([2, len(key)]) + key + struct.pack('<f', 2.0))
        log = ULog(builder.write(self.tmp))
        self.assertEqual(log.errors, [])
        self.assertEqual(log.param_defaults, {0: {'P_A': 1.0}, 1: {'P_A': 2.0}}, 'bit 0: system, bit 1: airframe')

    def test_a_format_that_nests_itself(self):
        builder = LogBuilder()
        builder.format('loop:uint64_t timestamp;loop inner;')
        builder.subscribe(0, 1, 'loop')
        builder.sample(1, bytes(16))
        log = ULog(builder.write(self.tmp))
        self.assertIn('nests itself', log.errors[0][1])
        self.assertEqual(log.topic_names(), [])

    def write(self, data):
        path = os.path.join(self.tmp, 'damaged.ulg')
        with open(path, 'wb') as f:
            f.write(bytes(data))
        return path


class DamagedFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        path = os.path.join(cls.tmp, 'whole.ulg')
        subprocess.run([os.path.join(BUILD, 'modules', 'logger', 'ulog_roundtrip_writer'), path,
                        os.path.join(cls.tmp, 'expected.json')], check=True)
        cls.data = read(path)
        cls.whole = ULog(path)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def write(self, data):
        path = os.path.join(self.tmp, 'damaged.ulg')
        with open(path, 'wb') as f:
            f.write(data)
        return path

    def test_cut_anywhere_reads_up_to_the_last_complete_message(self):
        offsets = message_offsets(self.data)
        rng = random.Random(7)
        for cut in sorted(rng.sample(range(offsets[1], len(self.data)), 40)) + [len(self.data) - 1]:
            log = ULog(self.write(self.data[:cut]))
            complete = [o for o in offsets if o + 3 + struct.unpack_from('<H', self.data, o)[0] <= cut]
            data_messages = sum(1 for o in complete if chr(self.data[o + 2]) == 'D')
            read = sum(len(log.topic(n, i)['timestamp']) for n, i in log.topic_names())
            self.assertEqual(read, data_messages, f'cut at {cut}')
            self.assertEqual(log.errors, [], f'cut at {cut}')
            self.assertEqual(log.truncated, cut not in offsets, f'cut at {cut}')

    def test_corrupt_message_is_reported_with_its_offset(self):
        offsets = message_offsets(self.data)
        data_offsets = [o for o in offsets if chr(self.data[o + 2]) == 'D']
        victim = data_offsets[len(data_offsets) // 2]
        damaged = bytearray(self.data)
        damaged[victim + 2] = 0x7E  # no such message type
        log = ULog(self.write(bytes(damaged)))
        self.assertEqual(log.errors[0][0], victim)
        self.assertIn('unknown message type', log.errors[0][1])
        read = sum(len(log.topic(n, i)['timestamp']) for n, i in log.topic_names())
        total = sum(len(self.whole.topic(n, i)['timestamp']) for n, i in self.whole.topic_names())
        self.assertLess(read, total)
        self.assertGreater(read, total // 3, 'resumes at the next sync message')

    def test_randomly_corrupted_copies_read_without_an_exception(self):
        # 200 copies, each with 1 to 8 bytes changed anywhere after the file header: the reader
        # never raises, and what it recovers is counted. A definition or subscription changed loses
        # its topic; a change in data messages loses at most the few messages round it.
        total = sum(len(self.whole.topic(n, i)['timestamp']) for n, i in self.whole.topic_names())
        offsets = message_offsets(self.data)
        kind_at = [chr(self.data[offsets[bisect.bisect_right(offsets, b) - 1] + 2]) for b in range(offsets[0], len(self.data))]
        kind_at = ['H'] * offsets[0] + kind_at
        rng = random.Random(11)
        recovered, clean = [], 0
        for copy in range(200):
            damaged = bytearray(self.data)
            changed = [rng.randrange(16, len(damaged)) for _ in range(rng.randint(1, 8))]
            for offset in changed:
                damaged[offset] = rng.randrange(256)
            try:
                log = ULog(self.write(bytes(damaged)))
                rows = sum(len(log.topic(n, i)['timestamp']) for n, i in log.topic_names())
            except Exception as e:  # noqa: BLE001 - any exception is the failure this test looks for
                self.fail(f'copy {copy}: {type(e).__name__}: {e}')
            recovered.append(rows / total)
            clean += not log.errors
            if all(kind_at[b] == 'D' for b in changed):
                self.assertGreaterEqual(rows, total - 3 * len(changed), f'copy {copy}: bytes {sorted(changed)}, {log.errors}')
        recovered.sort()
        print(f'\n200 corrupted copies: median {100 * recovered[100]:.1f} %, 10th percentile {100 * recovered[20]:.1f} %, '
              f'worst {100 * recovered[0]:.1f} % of {total} samples recovered, {clean} read without an error', file=sys.stderr)
        self.assertGreater(recovered[100], 0.98)

    def test_not_a_ulog(self):
        with self.assertRaises(ULogError):
            ULog(self.write(b'not a log at all'))


class Px4Logs(unittest.TestCase):
    """Files PX4 wrote: nested formats, multi info, appended data, tail padding left out."""

    def test_reads_every_message(self):
        candidates = [os.environ.get('RFA_PX4_ULOG_DIR', ''), os.path.join(ROOT, '..', 'shared', 'data', 'ulog'),
                      '/work/shared/data/ulog']
        data = next((c for c in candidates if c and os.path.isdir(c)), None)
        if data is None:
            self.skipTest('PX4 sample logs not found (set RFA_PX4_ULOG_DIR)')
        for name, topics in (('sample_log_small.ulg', 60), ('sample_appended_multiple.ulg', 15)):
            log = ULog(os.path.join(data, name))
            self.assertEqual(log.errors, [], name)
            self.assertGreater(len(log.topic_names()), topics, name)
            self.assertGreater(len(log.params), 500, name)
            for topic, instance in log.topic_names():
                stamps = log.topic(topic, instance)['timestamp']
                self.assertTrue((stamps[1:] >= stamps[:-1]).all(), f'{name}: {topic}')


class SitlFlight(unittest.TestCase):
    """The logger module in a SITL flight with a detected propeller loss, and its report."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        scenario = os.path.join(ROOT, 'test', 'sitl', 'scenarios', 'fdd_hover.rfa')
        result = subprocess.run([os.path.join(BUILD, 'bin', 'rfa'), 'scenario', scenario, '--log-dir', cls.tmp],
                                capture_output=True, text=True)
        cls.summary = json.loads([line for line in result.stdout.splitlines() if line.startswith('{')][-1])
        cls.log = ULog(cls.summary['log'])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_log_path_layout(self):
        path = os.path.relpath(self.summary['log'], self.tmp)
        self.assertRegex(path, r'^log/\d{4}-\d{2}-\d{2}/\d{2}_\d{2}_\d{2}(_\d+)?\.ulg$')

    def test_profile_topics_parameters_info_strings(self):
        names = {name for name, _ in self.log.topic_names()}
        with open(os.path.join(ROOT, 'ROMFS', 'logging', 'default.txt')) as f:
            profile = {line.split()[0] for line in f if line.strip() and not line.startswith('#')}
        # lio_status comes only from a flight on the LiDAR-inertial odometry (LIO_EN 1), the planner's
        # mission and paths only from a mission, its map cells only from a LiDAR; this flight has none.
        idle = {'lio_status', 'planner_mission', 'planner_guide_path', 'planner_global_path', 'planner_map_cells'}
        self.assertLessEqual(profile - idle, names, 'every topic of the profile this flight publishes is in the log')
        for key in ('sys_name', 'ver_sw', 'ver_hw', 'sys_os_name'):
            self.assertIn(key, self.log.info)
        self.assertEqual(self.log.info['ver_hw'], 'rfa_sitl_default')
        # As PX4 writes them: the commit's full hash, and the version as a uint32 0xMMmmpptt
        # (type 0 for a development build, 255 for a release's tag).
        self.assertRegex(self.log.info['ver_sw'], r'^([0-9a-f]{40}|unknown)$')
        with open(os.path.join(ROOT, 'CMakeLists.txt')) as f:
            major, minor, patch = (int(v) for v in re.search(r'project\(rfa VERSION (\d+)\.(\d+)\.(\d+)', f.read()).groups())
        release = self.log.info['ver_sw_release']
        self.assertIsInstance(release, int)
        self.assertEqual(release >> 8, major << 16 | minor << 8 | patch)
        self.assertIn(release & 0xFF, (0, 255))
        self.assertIn('FDD_GAMMA_P', self.log.params)
        self.assertRegex(self.log.info['sys_uuid'], r'^[0-9a-f]{32}$')
        self.assertEqual(self.log.info['time_ref_utc'], 0, 'SDLOG_UTC_OFFSET 0, in seconds')
        # Defaults only of the parameters that differ from them, as PX4 writes them (bit 0 the
        # system's, bit 1 the airframe's): the scenario turns failure injection on.
        self.assertEqual(self.log.param_defaults[0]['SYS_FAILURE_EN'], 0)
        self.assertEqual(self.log.param_defaults[1]['SYS_FAILURE_EN'], 0)
        self.assertEqual(self.log.params['SYS_FAILURE_EN'], 1)
        for defaults in self.log.param_defaults.values():
            for name in defaults:
                self.assertTrue(any(self.log.params[name] != d[name] for d in self.log.param_defaults.values() if name in d), name)
        self.assertTrue(any('rotor 0 propeller failed' in text for _, _, text in self.log.logged_messages),
                        self.log.logged_messages)
        self.assertEqual(self.log.errors, [])
        self.assertEqual(self.log.dropouts, [])

    def test_px4_topics_in_px4_frames_and_names(self):
        odometry = self.log.topic('vehicle_odometry')
        position = self.log.topic('vehicle_local_position')
        attitude = self.log.topic('vehicle_attitude')
        rates = self.log.topic('vehicle_angular_velocity')
        for px4 in (position, attitude, rates):
            self.assertEqual(px4['timestamp'].tolist(), odometry['timestamp'].tolist(), 'one sample per odometry sample')
        # NED from ENU, FRD from FLU.
        self.assertEqual(position['x'].tolist(), odometry['position_m[1]'].tolist())
        self.assertEqual(position['y'].tolist(), odometry['position_m[0]'].tolist())
        self.assertEqual(position['z'].tolist(), (-odometry['position_m[2]']).tolist())
        self.assertEqual(position['vz'].tolist(), (-odometry['velocity_m_s[2]']).tolist())
        self.assertEqual(rates['xyz[2]'].tolist(), (-odometry['angular_velocity_rad_s[2]']).tolist())
        hover = len(odometry['timestamp']) // 3  # before the failure, hovering facing east
        self.assertAlmostEqual(float(position['heading'][hover]), math.pi / 2, delta=0.05)
        w, x, y, z = (float(attitude[f'q[{i}]'][hover]) for i in range(4))
        self.assertAlmostEqual(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)), math.pi / 2, delta=0.05)
        # The setpoint at the control rate: one per NMPC tick, where the vehicle hovers (1 m up: z -1).
        setpoint = self.log.topic('trajectory_setpoint')
        self.assertEqual(setpoint['timestamp'].tolist(), self.log.topic('nmpc_status')['timestamp'].tolist())
        self.assertAlmostEqual(float(setpoint['position[2]'][len(setpoint['timestamp']) // 3]), -1.0, delta=1e-3)
        # Normalised thrust (PX4's control) beside ours, NaN for the motors the airframe has not.
        motors = self.log.topic('actuator_motors')
        k = len(motors['timestamp']) // 3
        self.assertTrue(0.2 < float(motors['control[0]'][k]) < 0.6, 'a hovering rotor: about 0.35 of its thrust')
        self.assertTrue(math.isnan(float(motors['control[4]'][k])))
        self.assertIn('rpm_setpoint[0]', motors)
        esc = self.log.topic('esc_status')
        for i in range(4):
            self.assertTrue((abs(esc[f'esc[{i}].esc_rpm'] - esc[f'rpm[{i}]']) <= 0.5).all())
            self.assertTrue((esc[f'esc[{i}].actuator_function'] == 101 + i).all())
        self.assertTrue((esc['esc_count'] == 4).all())
        status = self.log.topic('vehicle_status')
        self.assertEqual(set(status['arming_state'].tolist()), {1, 2}, 'PX4: 1 disarmed, 2 armed')
        self.assertIn(17, status['nav_state'].tolist(), 'PX4 AUTO_TAKEOFF')

    def test_pyulog_tools_run_clean(self):
        tools = {name: shutil.which(name) for name in ('ulog_info', 'ulog_params', 'ulog_messages', 'ulog2csv')}
        if not all(tools.values()):
            self.skipTest('pyulog is not installed here (its ulog_info, ulog_params, ulog_messages, ulog2csv)')
        csv_dir = os.path.join(self.tmp, 'csv')
        os.makedirs(csv_dir, exist_ok=True)
        for name, path in tools.items():
            command = [path, self.summary['log']] + (['-o', csv_dir] if name == 'ulog2csv' else [])
            result = subprocess.run(command, capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, f'{name}: {result.stderr}')
            self.assertNotIn('Traceback', result.stderr, name)
            self.assertNotIn('corrupt', (result.stdout + result.stderr).lower(), name)
        self.assertTrue(any(f.endswith('vehicle_local_position_0.csv') for f in os.listdir(csv_dir)))

    def test_every_topic_logged_at_every_message_is_complete(self):
        # esc_status comes at 1 kHz and the logger runs at 200 Hz: a queue shorter than 5 lost 1 in 5.
        esc = self.log.topic('esc_status')
        stamps = esc['timestamp']
        rate_hz = (len(stamps) - 1) / ((stamps[-1] - stamps[0]) * 1e-6)
        self.assertAlmostEqual(rate_hz, 1000.0, delta=5.0)
        gaps_us = stamps[1:] - stamps[:-1]
        self.assertLessEqual(int(gaps_us.max()), 1000, 'no sample missing')
        lost = [text for _, _, text in self.log.logged_messages if 'lost' in text and text.startswith('logger:')]
        self.assertEqual(lost, [], 'no topic of the profile lost samples on the bus')
        status = self.log.topic('logger_status')
        self.assertEqual(int(status['lost_samples'].max()), 0)
        self.assertEqual(int(status['dropouts'].max()), 0)

    def test_truth_and_odometry_are_separate_topics(self):
        truth = self.log.topic('vehicle_odometry_groundtruth')
        odometry = self.log.topic('vehicle_odometry')
        self.assertIsNotNone(truth)
        self.assertIsNotNone(odometry)
        self.assertAlmostEqual(float(truth['position_m[2]'][len(truth['timestamp']) // 2]), 1.0, delta=0.1)

    def test_flight_report_renders_every_figure(self):
        out = os.path.join(self.tmp, 'report')
        result = subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'Tools', 'plot', 'flight_report.py'),
                                 self.summary['log'], '-o', out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        figures = ['top_view.png', 'trajectory_3d.png', 'position_error.png', 'rotor_rpm.png', 'rotor_thrust.png',
                   'fdd_indices.png', 'failure_window.png', 'thrust_loss.png', 'attitude_rates.png', 'altitude.png',
                   'nmpc_solve_time.png', 'nmpc_disturbance.png']
        index = read(os.path.join(out, 'index.html'), 'r')
        for figure in figures:
            path = os.path.join(out, figure)
            self.assertGreater(os.path.getsize(path), 10000, figure)
            with open(path, 'rb') as f:
                self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n', figure)
            self.assertIn(f'src="{figure}"', index)
            svg = read(os.path.splitext(path)[0] + '.svg', 'r')
            self.assertIn('<svg', svg[:1000], figure)
        self.assertIn('detected rotor 0', index)
        # The headline figures, as the summary measured them (same log, same definitions where shared).
        latency_ms = round(self.summary['fdd_time_s'] * 1e3)
        self.assertRegex(index, rf'detection latency</td><td><b>({latency_ms - 1}|{latency_ms}|{latency_ms + 1}) ms')
        self.assertIn(f'{self.summary["max_spin_rad_s"]:.1f} rad/s', index)


def run_scenario(text, log_dir, preexec_fn=None):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, 'logger.rfa')
        with open(path, 'w') as f:
            f.write(text)
        result = subprocess.run([os.path.join(BUILD, 'bin', 'rfa'), 'scenario', path, '--log-dir', log_dir],
                                capture_output=True, text=True, timeout=600, preexec_fn=preexec_fn)
    summary = json.loads([line for line in result.stdout.splitlines() if line.startswith('{')][-1])
    return result, summary


class LoggerFailures(unittest.TestCase):
    """A log that cannot be created or written is said, never lost silently."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_log_directory_that_cannot_be_created(self):
        # Under a regular file: no directory can be made there, whoever runs the test (even root).
        blocker = os.path.join(self.tmp, 'not_a_directory')
        with open(blocker, 'w') as f:
            f.write('x')
        result, summary = run_scenario('boot\nsleep 0.5\nmust_fail logger on\nlogger status\n',
                                       os.path.join(blocker, 'logs'))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIsNone(summary['log'])
        self.assertIn('logger: cannot create ' + blocker, summary['log_error'])
        self.assertIn('Not a directory', summary['log_error'])
        self.assertIn('[logger] cannot create ' + blocker, result.stderr, '`logger on` says why it failed')
        self.assertIn('rfa scenario: logger: cannot create', result.stderr)
        self.assertIn('\nlogger: cannot create ' + blocker, result.stderr, 'logger status shows it too')

    def test_logger_on_holds_while_disarmed_in_the_while_armed_mode(self):
        result, summary = run_scenario('param set SDLOG_MODE 0\nboot\nsleep 0.5\nlogger on\nsleep 1\nlogger status\n',
                                       self.tmp)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn('logging to ' + summary['log'], result.stderr, 'still open a second later')
        self.assertIsNone(summary['log_error'])
        stamps = ULog(summary['log']).topic('esc_status')['timestamp']
        self.assertAlmostEqual(len(stamps), 1000, delta=20)

    def test_full_disk_ends_the_file_and_is_reported(self):
        # RLIMIT_FSIZE makes write(2) fail (EFBIG) past 256 KiB, as a full disk does (ENOSPC).
        limit = 256 * 1024

        def limit_file_size():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

        # Closed before the status is read: the writer drains on its own thread, the file's end is certain.
        result, summary = run_scenario('boot\nsleep 5\nlogger off\nsleep 0.5\nlogger status\n', self.tmp,
                                       limit_file_size)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIsNotNone(summary['log'])
        self.assertIn('logger: writing ' + summary['log'] + ' failed: File too large', summary['log_error'])
        self.assertIn('\nlogger: writing ' + summary['log'] + ' failed: File too large\nlast file', result.stderr,
                      'logger status says why the file ended')
        self.assertLessEqual(os.path.getsize(summary['log']), limit)
        log = ULog(summary['log'])
        self.assertEqual(log.errors, [], 'what reached the disk reads back')
        self.assertGreater(len(log.topic('esc_status')['timestamp']), 100)


if __name__ == '__main__':
    ROOT, BUILD = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    load_reader()
    unittest.main(argv=sys.argv[:1], verbosity=2)
