#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""End to end: an `rfa -d` daemon in the background, driven by rfa-<command> clients."""
import collections
import os
import resource
import selectors
import signal
import socket
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest

BIN = None
# Two ctest entries run the test classes side by side, each on its own instance (test/shell/CMakeLists.txt).
INSTANCE = os.environ.get('RFA_TEST_INSTANCE', '5')
HANG_LIMIT_S = 120  # only catches a hang; nothing waits for a fixed time
# How much slower than a plain build the daemon runs: the sanitizer trees set it (test/shell/CMakeLists.txt).
TIME_FACTOR = float(os.environ.get('RFA_TEST_TIME_FACTOR', '1'))
REQUEST_TIMEOUT_S = 2  # CommandServer::kRequestTimeout


def start_daemon(workdir, *extra):
    """Starts the daemon and returns once it printed its ready line (or exited)."""
    # Four times real time, not as fast as possible: a free-running simulator can outrun the
    # controller threads on a loaded machine, and the flight in these tests must stay a flight.
    env = dict(os.environ, RFA_SIM_SPEED='4')
    proc = subprocess.Popen([os.path.join(BIN, 'rfa'), '-d', '-i', INSTANCE, '-w', workdir, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, bufsize=0, env=env)
    selector = selectors.DefaultSelector()
    selector.register(proc.stdout, selectors.EVENT_READ)
    output = b''
    while b'ready, commands on' not in output:
        if not selector.select(timeout=HANG_LIMIT_S):
            proc.kill()
            raise AssertionError('daemon printed nothing for a long time:\n' + output.decode())
        chunk = os.read(proc.stdout.fileno(), 65536)
        if not chunk:
            break
        output += chunk
    return proc, output.decode()


def client(command, *args, instance=INSTANCE, binary=None):
    exe = binary or os.path.join(BIN, f'rfa-{command}')
    result = subprocess.run([exe, '--instance', instance, *args], capture_output=True, text=True,
                            timeout=HANG_LIMIT_S)
    return result.returncode, result.stdout + result.stderr


def socket_path(instance=INSTANCE):
    return os.path.join(os.environ.get('TMPDIR') or '/tmp', f'rfa-{os.getuid()}', f'instance-{instance}.sock')


def raw_request(*args, instance=INSTANCE):
    """A connected socket that sent `args` as a request (platforms/posix/Protocol.hpp) and reads nothing yet."""
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.connect(socket_path(instance))
    payload = struct.pack('=II', 0x31414652, len(args))
    for arg in args:
        data = arg if isinstance(arg, bytes) else arg.encode()
        payload += struct.pack('=I', len(data)) + data
    sock.sendall(payload)
    return sock


def read_reply(sock):
    """(status, output) of a reply; status None if the daemon closed the connection first."""
    data = b''
    output = b''
    while True:
        chunk = sock.recv(65536)
        if not chunk:
            return None, output.decode(errors='replace')
        data += chunk
        while len(data) >= 5:
            kind, length = struct.unpack('=cI', data[:5])
            if len(data) < 5 + length:
                break
            body, data = data[5:5 + length], data[5 + length:]
            if kind == b'x':
                return struct.unpack('=i', body)[0], output.decode(errors='replace')
            if kind == b'o':
                output += body


def timed_client(command, *args):
    start = time.monotonic()
    status, out = client(command, *args)
    return status, out, time.monotonic() - start


def poll_until(condition, deadline_s, what):
    """Polls `condition` until it holds; fails after `deadline_s` (a hang limit, not a wait)."""
    end = time.monotonic() + deadline_s
    while time.monotonic() < end:
        if condition():
            return
        time.sleep(0.2)
    raise AssertionError(f'{what} within {deadline_s} s')


def arm():
    """Arms once the pre-arm checks pass: a daemon just up on a loaded machine may not have fresh
    odometry yet (COM_ARM_MAXAGE), and the commander rightly refuses until it has. Fails with the
    last refusal after a hang limit."""
    end = time.monotonic() + 30 * TIME_FACTOR
    while True:
        status, out = client('commander', 'arm')
        if status == 0:
            return
        if time.monotonic() > end:
            raise AssertionError('the vehicle does not arm: ' + out + client('commander', 'status')[1])
        time.sleep(0.2)


def request_reply(*args):
    with raw_request(*args) as sock:
        return read_reply(sock)


class Crowd:
    """Connections that never complete a request, held open by a thread: `silent` ones send nothing,
    `slow` ones one byte of a request every `byte_every_s`. Each one the daemon closes (at its request
    timeout, or to make room) is replaced at once; `replies` counts the status it was sent."""
    REQUEST = struct.pack('=IIII', 0x31414652, 1, 3, 0) + b'ver'

    def __init__(self, silent, slow, byte_every_s=3.0):
        self.byte_every_s = byte_every_s
        self.selector = selectors.DefaultSelector()
        self.replies = collections.Counter()
        self.stop = threading.Event()
        for _ in range(silent):
            self._open(slow=False)
        for _ in range(slow):
            self._open(slow=True)
        self.thread = threading.Thread(target=self._run)
        self.thread.start()

    def _open(self, slow):
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.connect(socket_path())
        # data: bytes sent so far, or None for a silent one; the time of the next byte.
        self.selector.register(sock, selectors.EVENT_READ, [0 if slow else None, time.monotonic()])

    def _run(self):
        while not self.stop.is_set():
            for key, _ in self.selector.select(timeout=0.1):
                self.selector.unregister(key.fileobj)
                key.fileobj.settimeout(HANG_LIMIT_S)
                self.replies[read_reply(key.fileobj)[0]] += 1
                key.fileobj.close()
                self._open(slow=key.data[0] is not None)
            now = time.monotonic()
            for key in list(self.selector.get_map().values()):
                sent, due = key.data
                if sent is not None and now >= due and sent < len(self.REQUEST) - 1:  # never the last byte
                    key.fileobj.send(self.REQUEST[sent:sent + 1])
                    key.data[:] = [sent + 1, now + self.byte_every_s]

    def close(self):
        self.stop.set()
        self.thread.join()
        for key in list(self.selector.get_map().values()):
            key.fileobj.close()
        self.selector.close()


class DaemonFixture(unittest.TestCase):
    """A daemon of instance INSTANCE for each test."""
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.workdir = os.path.join(self.tmp.name, 'work')
        self.proc, self.boot_output = start_daemon(self.workdir)
        self.assertIsNone(self.proc.poll(), self.boot_output)

    def tearDown(self):
        died = self.proc.poll() is not None
        if not died:
            client('shutdown')
            self.proc.wait(timeout=HANG_LIMIT_S)
        if died or self.proc.returncode != 0:
            # What the daemon printed says why it ended (a sanitizer's report, an assertion).
            sys.stderr.write(f'\ndaemon exited with {self.proc.returncode}:\n'
                             + self.proc.stdout.read().decode(errors='replace')[-20000:] + '\n')
        self.proc.stdout.close()
        self.tmp.cleanup()


class DaemonTest(DaemonFixture):
    def test_uorb_status_lists_topics(self):
        status, out = client('uorb', 'status')
        self.assertEqual(status, 0, out)
        self.assertIn('parameter_update', out)
        self.assertIn('#LOST', out)

    def test_param_show_has_airframe_values(self):
        status, out = client('param', 'show', 'VEH_*')
        self.assertEqual(status, 0, out)
        rows = {line.split()[0]: line.split() for line in out.splitlines() if line.startswith('  VEH_')}
        self.assertEqual(rows['VEH_MASS'][2], '1.15')
        self.assertEqual(rows['VEH_KN'][2], '1.41e-08')
        self.assertEqual(rows['VEH_RPM_MAX'][2], '25000')
        self.assertEqual(rows['VEH_MOT_POLES'][2], '14')
        self.assertIn('15/', out)

    def test_bad_value_is_refused_and_changes_nothing(self):
        status, out = client('param', 'set', 'VEH_MASS', 'abc')
        self.assertNotEqual(status, 0)
        self.assertIn('not a finite number', out)
        for bad in (['VEH_MASS', '1e9'], ['VEH_MOT_POLES', '3.5'], ['NO_SUCH_PARAM', '1'], ['VEH_MASS']):
            status, out = client('param', 'set', *bad)
            self.assertNotEqual(status, 0, bad)
        status, out = client('param', 'get', 'VEH_MASS')
        self.assertEqual((status, out.strip()), (0, '1.15'))

    def test_unknown_command(self):
        link = os.path.join(self.tmp.name, 'rfa-nosuchcmd')
        os.symlink(os.path.join(BIN, 'rfa'), link)
        status, out = client('nosuchcmd', binary=link)
        self.assertNotEqual(status, 0)
        self.assertIn("unknown command 'nosuchcmd'", out)

    def test_set_save_listener_and_restart(self):
        status, out = client('param', 'set', 'VEH_MASS', '1.2')
        self.assertEqual(status, 0, out)
        self.assertIn('1.15 -> 1.2', out)
        status, out = client('listener', 'parameter_update')
        self.assertEqual(status, 0, out)
        self.assertIn('custom_count: 1', out)
        status, out = client('param', 'save')
        self.assertEqual(status, 0, out)
        with open(os.path.join(self.workdir, 'parameters.txt')) as f:
            self.assertIn('VEH_MASS 1.2\n', f.read())
        self.assertEqual(client('shutdown')[0], 0)
        self.assertEqual(self.proc.wait(timeout=HANG_LIMIT_S), 0)
        self.proc.stdout.close()
        self.proc, self.boot_output = start_daemon(self.workdir)
        self.assertEqual(client('param', 'get', 'VEH_MASS'), (0, '1.2\n'), 'saved values survive a restart')

    def test_module_status_while_flying(self):
        # Status commands read from other threads than the modules run on (ThreadSanitizer watches).
        arm()
        self.assertEqual(client('commander', 'takeoff', '1.0')[0], 0)
        self.assertEqual(client('sleep', '6')[0], 0)  # a 1 m climb at 0.5 m/s peak takes 4.4 s
        for command in (['sensors', 'status'], ['nmpc', 'status'], ['commander', 'status'], ['sim', 'status'],
                        ['fdd', 'status'], ['logger', 'status'], ['uorb', 'top'], ['listener', 'vehicle_status']):
            status, out = client(*command)
            self.assertEqual(status, 0, (command, out))
        self.assertIn('phase flying', client('commander', 'status')[1])
        self.assertIn('solve time', client('nmpc', 'status')[1])
        status, out = client('fdd', 'status')
        self.assertIn('method: composite', out)
        self.assertEqual(len([line for line in out.splitlines() if line[:1].isdigit()]), 4, out)
        self.assertRegex(client('logger', 'status')[1], r'logging to .*/log/\d{4}-\d{2}-\d{2}/\d{2}_\d{2}_\d{2}(_\d+)?\.ulg')
        self.assertNotEqual(client('logger', 'bogus')[0], 0)
        self.assertNotEqual(client('fdd', 'bogus')[0], 0)
        self.assertEqual(client('fdd', 'reset')[0], 0)
        status, out = client('commander', 'goto', 'x', '1', '1')
        self.assertNotEqual(status, 0)

    def test_commander_arguments_outside_their_range_are_refused_with_the_range(self):
        for args, text in ((['takeoff', '-1'], 'outside [0.2, 20] m'), (['takeoff', '0'], 'outside [0.2, 20] m'),
                           (['takeoff', '1e39'], 'outside [0.2, 20] m'),
                           (['goto', '0', '0', '500'], 'altitude 500 m outside [0.1, 30] m (COM_GOTO_ALT_MIN, COM_MAX_ALT)'),
                           (['goto', '100000', '0', '1'], 'beyond the geofence of 100 m (COM_MAX_DIST)'),
                           (['goto', '1e308', '0', '1'], 'beyond the geofence'),
                           (['goto', '0', '0', '1', '1e308'], 'outside [-360, 360] deg'),
                           (['lemniscate', '--laps', '-3'], '--laps -3 outside [0, 1e6]'),
                           (['lemniscate', '--ax', '1e-40'], 'outside [0.1, 50] m (COM_LEM_AXY_MAX)')):
            status, out = client('commander', *args)
            self.assertEqual(status, 2, (args, out))
            self.assertIn(text, out, args)
        self.assertNotEqual(client('param', 'set', 'COM_MAX_ALT', '600')[0], 0, 'outside the parameter range itself')
        self.assertEqual(client('param', 'set', 'COM_MAX_ALT', '400')[0], 0)
        status, out = client('commander', 'goto', '0', '0', '500')
        self.assertIn('outside [0.1, 400] m', out, 'the range follows the parameter')

    def test_flight_critical_modules_do_not_stop_while_armed(self):
        arm()
        self.assertEqual(client('commander', 'takeoff', '1.0')[0], 0)
        self.assertEqual(client('sleep', '5')[0], 0)
        for module in ('nmpc', 'fdd', 'sensors', 'commander', 'sim'):
            status, out = client(module, 'stop')
            self.assertEqual(status, 1, (module, out))
            self.assertIn('refused while armed', out, module)
            self.assertEqual(client(module, 'status')[0], 0, f'{module} still runs')
        self.assertEqual(client('logger', 'stop')[0], 0, 'the logger is not flight-critical')
        self.assertEqual(client('sleep', '1')[0], 0)
        self.assertIn('phase flying', client('commander', 'status')[1])
        self.assertEqual(client('commander', 'land')[0], 0)
        self.assertEqual(client('sleep', '8')[0], 0)
        self.assertIn('disarmed', client('commander', 'status')[1])
        self.assertEqual(client('nmpc', 'stop')[0], 0, 'disarmed: stopping is fine')

    def test_parameter_changes_in_flight(self):
        # Accepted changes take effect on the module's next tick; a set the module's checks refuse is
        # reported with the failed check, and the module keeps flying its previous settings.
        arm()
        self.assertEqual(client('commander', 'takeoff', '1.0')[0], 0)
        self.assertEqual(client('sleep', '6')[0], 0)
        self.assertEqual(client('param', 'set', 'FDD_GAMMA_M', '0.3')[0], 0)
        self.assertEqual(client('sleep', '0.1')[0], 0)
        self.assertNotIn('rejected', client('fdd', 'status')[1])
        self.assertEqual(client('param', 'set', 'FDD_DEGR_GAMMA', '0.9')[0], 0)  # in range, above FDD_GAMMA_P
        self.assertEqual(client('sleep', '0.1')[0], 0)
        status, out = client('fdd', 'status')
        self.assertIn('last parameter change rejected: the degraded threshold must stay below gamma_P', out)
        self.assertNotIn('failed', out)
        status, out = client('param', 'set', 'FDD_OBS_CUTOFF', '20')
        self.assertEqual(status, 0, out)
        self.assertIn('after a restart', out)
        self.assertIn('phase flying', client('commander', 'status')[1])
        for name, value in (('FDD_GAMMA_M', '0.2'), ('FDD_DEGR_GAMMA', '0.25'), ('FDD_OBS_CUTOFF', '15')):
            self.assertEqual(client('param', 'set', name, value)[0], 0)
        self.assertEqual(client('commander', 'land')[0], 0)

    def test_other_commands(self):
        status, out = client('ver')
        self.assertEqual(status, 0, out)
        self.assertIn('board: rfa_sitl_default', out)
        self.assertEqual(client('help')[0], 0)
        self.assertNotEqual(client('listener', 'no_such_topic')[0], 0)
        self.assertNotEqual(client('uorb', 'bogus')[0], 0)
        status, out = client('uorb', 'top')
        self.assertEqual(status, 0, out)

    def test_failure_injection(self):
        status, out = client('failure', 'motor', 'off', '-i', '0')
        self.assertNotEqual(status, 0)
        self.assertIn('failure injection is disabled', out)
        self.assertEqual(client('param', 'set', 'SYS_FAILURE_EN', '1')[0], 0)
        for bad in (['motor', 'explode', '-i', '0'], ['motor', 'off', '-i', '7'], ['gps', 'off', '-i', '0'],
                    ['propeller', 'partial', '-i', '1', '-p', '2'], ['motor', 'jam', '-i', '1']):
            status, out = client('failure', *bad)
            self.assertNotEqual(status, 0, bad)
            self.assertIn('ERROR', out, bad)
        self.assertIn('failures injected: 0', client('sim', 'status')[1], 'nothing injected so far')

        status, out = client('failure', 'propeller', 'off', '-i', '2')
        self.assertEqual(status, 0, out)
        status, out = client('failure', 'motor', 'jam', '-i', '1', '-d', '0.3', '-t', '3600')
        self.assertEqual(status, 0, out)
        self.assertEqual(client('sleep', '0.2')[0], 0)
        status, out = client('sim', 'status')
        self.assertIn('failures injected: 1', out, 'the scheduled jam is still pending')
        self.assertIn('pending: 1', out)
        # Switching injection off cancels the scheduled jam, and nothing new is accepted.
        self.assertEqual(client('param', 'set', 'SYS_FAILURE_EN', '0')[0], 0)
        self.assertEqual(client('sleep', '0.1')[0], 0)
        self.assertIn('failures injected: 1, pending: 0', client('sim', 'status')[1])
        self.assertNotEqual(client('failure', 'motor', 'off', '-i', '3')[0], 0)
        self.assertEqual(client('param', 'set', 'SYS_FAILURE_EN', '1')[0], 0)
        self.assertRegex(out, r'\n +2 .* lost')
        # The loss fraction and the jam duration travel in their own command fields.
        status, out = client('failure', 'propeller', 'partial', '-i', '1', '-p', '0.4')
        self.assertEqual(status, 0, out)
        self.assertEqual(client('sleep', '0.2')[0], 0)
        self.assertRegex(client('sim', 'status')[1], r'\n +1 .* damaged \(-40 %\)')

    def test_sleep_waits_in_sim_time(self):
        status, out = client('sleep', '1.5')
        self.assertEqual(status, 0, out)
        status, out = client('sim', 'status')
        sim_time = float(out.split('sim time ')[1].split(' s')[0])
        self.assertGreaterEqual(sim_time, 1.5)
        self.assertNotEqual(client('sleep', 'x')[0], 0)

        # A simulator started again continues the system's time.
        self.assertEqual(client('sim', 'stop')[0], 0)
        status, out = client('sleep', '0.1')
        self.assertNotEqual(status, 0, 'nothing moves time without the simulator')
        self.assertIn('time does not advance', out)
        self.assertEqual(client('sim', 'start')[0], 0)
        self.assertEqual(client('sleep', '0.5')[0], 0)
        later = float(client('sim', 'status')[1].split('sim time ')[1].split(' s')[0])
        self.assertGreaterEqual(later, sim_time + 0.5)

    def test_second_daemon_on_the_same_instance_is_refused(self):
        proc, out = start_daemon(os.path.join(self.tmp.name, 'other'))
        self.assertEqual(proc.wait(timeout=HANG_LIMIT_S), 1)
        proc.stdout.close()
        self.assertIn('already serves instance 5', out)


class ChannelTest(DaemonFixture):
    """The command channel under a hostile client: nothing delays land/disarm, nothing runs on for no one."""
    # A priority command answers in well under this however the other clients behave; before
    # concurrent clients, each of the blockers below delayed it by seconds or forever.
    PRIORITY_LATENCY_S = 3.0

    def test_long_and_stalled_commands_do_not_delay_arm_and_disarm(self):
        fifo = os.path.join(self.tmp.name, 'fifo')
        os.mkfifo(fifo)
        sleeper = subprocess.Popen([os.path.join(BIN, 'rfa-sleep'), '--instance', INSTANCE, '40'],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        trickle = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        trickle.connect(socket_path())
        trickle.sendall(b'R')  # then nothing: a request stalled mid-way
        unread = raw_request('listener', 'sensor_imu', '-n', '20000')  # output never read
        script = raw_request('source', fifo)
        try:
            status, out, took = timed_client('param', 'load', fifo)
            self.assertNotEqual(status, 0, out)
            self.assertIn('not a regular file', out)
            self.assertLess(took, self.PRIORITY_LATENCY_S)
            self.assertEqual(read_reply(script)[0], 2, 'a FIFO is no script (a broken script)')
            for command in (['commander', 'arm'], ['commander', 'disarm'], ['commander', 'status'],
                            ['param', 'get', 'VEH_MASS']):
                status, out, took = timed_client(*command)
                self.assertEqual(status, 0, (command, out))
                self.assertLess(took, self.PRIORITY_LATENCY_S, command)
            self.assertIsNone(sleeper.poll(), 'sleep 40 still runs beside them')
        finally:
            sleeper.kill()
            sleeper.wait()
            for sock in (trickle, unread, script):
                sock.close()

    def test_clients_that_hang_up_or_stop_reading_free_their_thread(self):
        # As many ordinary commands as the daemon runs at once (CommandServer: 16 threads, 4 kept for
        # priority commands), half from killed clients, half from clients that never read.
        # Each one known to run before the check: the unread ones hold their thread only until
        # their output times out (5 s), so polling for `busy` could miss it on a stalled machine.
        outputs = [os.path.join(self.tmp.name, f'listener-{i}') for i in range(6)]
        killed = []
        for path in outputs:
            with open(path, 'wb') as output:
                killed.append(subprocess.Popen([os.path.join(BIN, 'rfa-listener'), '--instance', INSTANCE, 'sensor_imu',
                                                '-n', '1000000'], stdout=output))
        poll_until(lambda: all(os.path.getsize(path) > 0 for path in outputs), 30 * TIME_FACTOR,
                   'the listeners of the clients to kill print')
        unread = [raw_request('listener', 'sensor_imu', '-n', '1000000') for _ in range(6)]
        for sock in unread:
            sock.settimeout(HANG_LIMIT_S)
            self.assertEqual(sock.recv(5, socket.MSG_WAITALL)[:1], b'a', 'the daemon took the command')
        self.assertIn('busy', client('param', 'get', 'VEH_MASS')[1], 'the ordinary threads are full')
        status, out, took = timed_client('commander', 'status')
        self.assertEqual(status, 0, 'priority commands still run: ' + out)
        for proc in killed:
            proc.send_signal(signal.SIGKILL)
            proc.wait()
        # Cancelled at once for the killed ones; after the 5 s output timeout for the others. Then
        # a full set of ordinary commands runs again, none refused as busy.
        poll_until(lambda: client('param', 'get', 'VEH_MASS')[0] == 0, 30 * TIME_FACTOR, 'a thread comes free')

        # Long enough (about 1.5 s at 4x) to run all at once: the set fits only beside no gone client.
        def full_set_runs():
            procs = [subprocess.Popen([os.path.join(BIN, 'rfa-listener'), '--instance', INSTANCE, 'sensor_imu', '-n',
                                       '2000'], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for _ in range(12)]
            return all([proc.wait(timeout=HANG_LIMIT_S) == 0 for proc in procs])
        poll_until(full_set_runs, 30 * TIME_FACTOR, 'the commands of gone clients stop')
        for sock in unread:
            sock.settimeout(2)
            drained = 0
            while drained < (8 << 20):  # what the daemon buffered before it gave up, then the end
                chunk = sock.recv(1 << 20)
                if not chunk:
                    break
                drained += len(chunk)
            self.assertLess(drained, 8 << 20, 'the daemon dropped the client that did not read')
            sock.close()

    def test_silent_and_slow_connections_delay_no_command(self):
        # Before a reception thread read all requests, each connection took a command thread from
        # accept() on: 30 silent ones delayed `commander status` by 9.5 s, 160 made land and disarm
        # unreachable. 400 is beyond the daemon's 256 pending connections: the oldest go.
        latency_s = 1.0 * TIME_FACTOR
        for silent, slow in ((200, 0), (0, 20), (400, 20)):
            crowd = Crowd(silent, slow)
            try:
                # Past one request timeout: the crowd is dropped and reconnects meanwhile.
                end = time.monotonic() + 1.5 * REQUEST_TIMEOUT_S
                while time.monotonic() < end:
                    for command, expected in ((['commander', 'status'], 'disarmed'),
                                              (['commander', 'land'], 'land refused: not armed'),
                                              (['commander', 'disarm'], 'disarm refused: not armed'),
                                              (['param', 'get', 'VEH_MASS'], '1.15')):
                        status, out, took = timed_client(*command)
                        self.assertIn(expected, out, (silent, slow, command))
                        self.assertLess(took, latency_s, (silent, slow, command))
            finally:
                crowd.close()
            self.assertTrue(set(crowd.replies) <= {1, 2}, crowd.replies)
            if silent > 256:  # each one dropped before its timeout, and replaced at once
                self.assertGreater(crowd.replies[1], 0, 'the oldest pending connections make room')
            else:
                self.assertEqual(crowd.replies[1], 0, 'nobody dropped below the bound')
                self.assertGreater(crowd.replies[2], 0, 'incomplete requests are refused at their timeout')

    def test_socket_is_private_and_errors_escape_what_they_echo(self):
        self.assertEqual(stat.S_IMODE(os.stat(socket_path()).st_mode), 0o600)
        status, out = request_reply('param', 'get', b'\x1b[2J\x1b]0;x\x07')
        self.assertNotEqual(status, 0)
        self.assertNotIn('\x1b', out)
        self.assertIn("'\\x1b[2J\\x1b]0;x\\x07'", out)
        for path in (self.tmp.name, '/dev/zero', '/proc/self/mem'):
            status, out = client('param', 'load', path)
            self.assertEqual(status, 1, (path, out))
            self.assertIn(path, out)
        status, out = request_reply('source', self.tmp.name)
        self.assertEqual(status, 2, 'a directory is no script (a broken script, as a missing one): ' + out)
        self.assertIn('not a regular file', out)
        self.assertEqual(client('param', 'get', 'VEH_MASS'), (0, '1.15\n'), 'nothing changed')


class WithoutDaemonTest(unittest.TestCase):
    def test_daemons_started_at_the_same_instant_one_wins(self):
        # Both came up in 2 of 32 tries when the check was a connect() probe; the loser then
        # deleted the winner's socket on exit.
        with tempfile.TemporaryDirectory() as tmp:
            for attempt in range(4):
                procs = [subprocess.Popen([os.path.join(BIN, 'rfa'), '-d', '-i', '8', '-w', os.path.join(tmp, str(i))],
                                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                         for i in range(2)]
                outputs = []
                try:
                    poll_until(lambda: any(p.poll() is not None for p in procs), HANG_LIMIT_S, 'one daemon gives up')
                    loser = next(p for p in procs if p.poll() is not None)
                    winner = next(p for p in procs if p is not loser)
                    self.assertEqual(loser.wait(), 1, attempt)
                    self.assertIn('already serves instance 8', loser.stdout.read())
                    poll_until(lambda: client('ver', instance='8')[0] == 0, HANG_LIMIT_S, 'the winner answers')
                    self.assertIsNone(winner.poll(), attempt)
                    self.assertEqual(client('shutdown', instance='8')[0], 0)
                    self.assertEqual(winner.wait(timeout=HANG_LIMIT_S), 0)
                    self.assertFalse(os.path.exists(socket_path('8')), 'the winner removes its socket')
                finally:
                    for p in procs:
                        if p.poll() is None:
                            p.kill()
                        p.wait()
                        outputs.append(p.stdout.read())
                        p.stdout.close()

    def test_client_gives_up_when_the_daemon_does_not_answer(self):
        # A daemon that is wedged: the socket accepts connections, nobody answers.
        path = socket_path('9')
        os.makedirs(os.path.dirname(path), mode=0o700, exist_ok=True)
        if os.path.exists(path):
            os.unlink(path)
        server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        server.bind(path)
        server.listen(4)
        try:
            start = time.monotonic()
            status, out = client('ver', instance='9')
            self.assertEqual(status, 1)
            self.assertIn('did not answer within 10 s', out)
            self.assertLess(time.monotonic() - start, 30)
        finally:
            server.close()
            os.unlink(path)

    def test_client_without_daemon(self):
        status, out = client('uorb', 'status', instance='6')
        self.assertNotEqual(status, 0)
        self.assertIn('no rfa daemon is running for instance 6', out)

    def test_broken_startup_script_names_file_and_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            script = os.path.join(tmp, 'broken.rfa')
            with open(script, 'w') as f:
                f.write('ver\nnosuchcommand\nver\n')
            proc, out = start_daemon(os.path.join(tmp, 'work'), '-s', script)
            self.assertEqual(proc.wait(timeout=HANG_LIMIT_S), 1)
            proc.stdout.close()
            self.assertIn(f"{script}:2: unknown command 'nosuchcommand'", out)

    def test_prompt_on_a_terminal(self):
        import pty
        with tempfile.TemporaryDirectory() as tmp:
            master, slave = pty.openpty()
            proc = subprocess.Popen([os.path.join(BIN, 'rfa'), '-i', '7', '-w', tmp],
                                    stdin=slave, stdout=slave, stderr=slave)
            os.close(slave)
            seen = b''

            def read_until(marker):
                nonlocal seen
                selector = selectors.DefaultSelector()
                selector.register(master, selectors.EVENT_READ)
                while marker not in seen:
                    if not selector.select(timeout=HANG_LIMIT_S):
                        proc.kill()
                        raise AssertionError('no prompt:\n' + seen.decode(errors='replace'))
                    seen += os.read(master, 65536)
                found = seen
                seen = b''
                return found.decode(errors='replace')

            read_until(b'rfa> ')
            os.write(master, b'param get VEH_RPM_MAX\n')
            self.assertIn('25000', read_until(b'rfa> '))
            os.write(master, b'bogus\n')
            self.assertIn("unknown command 'bogus'", read_until(b'rfa> '))
            os.write(master, b'shutdown\n')
            self.assertEqual(proc.wait(timeout=HANG_LIMIT_S), 0)
            os.close(master)

    def test_bad_options(self):
        result = subprocess.run([os.path.join(BIN, 'rfa'), '-i', 'x'], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        result = subprocess.run([os.path.join(BIN, 'rfa-uorb'), '--instance'], capture_output=True, text=True)
        self.assertNotEqual(result.returncode, 0)


if __name__ == '__main__':
    BIN = os.path.abspath(sys.argv.pop(1))
    # The crowds of ChannelTest hold hundreds of sockets.
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))
    unittest.main(verbosity=2)
