#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Shell load against the control loop: a real-time daemon hovers while clients hammer its socket.

Starts `rfa -d` with the simulator at real-time speed (RFA_SIM_SPEED=1: on SITL the simulator owns
time and refuses --realtime, so "real time" is lockstep paced at 1x), arms, takes off and hovers,
then measures two windows of equal length:
unloaded, and with CLIENTS concurrent clients running a mix of listener, param show, uorb and status
commands back to back. Per window it reports the samples lost on the control topics (sensor_imu,
actuator_motors, rotor_failure_status: the #LOST column of `uorb status`, whose subscribers are the
modules; the load's listeners copy the latest sample and lose nothing) and the NMPC solve time p99
(`nmpc status`, over its last 2000 ticks).

Usage: shell_load.py BIN_DIR [--clients 20] [--seconds 30] [--instance 11] [--client-nice N] [--check]
  --check   exit 1 if the loaded window lost any control sample (the short test in ctest)
  --max-p99-ratio R   also exit 1 if the loaded p99 exceeds R times the unloaded one
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time

CONTROL_TOPICS = ('sensor_imu', 'actuator_motors', 'rotor_failure_status')
LOAD_MIX = (
    ['listener', 'sensor_imu'], ['listener', 'vehicle_status', '-n', '3'], ['param', 'show'],
    ['param', 'show', 'NMPC_*'], ['uorb', 'status'], ['uorb', 'top'], ['nmpc', 'status'], ['fdd', 'status'],
    ['commander', 'status'], ['sensors', 'status'], ['sim', 'status'], ['logger', 'status'], ['ver'],
)
HANG_LIMIT_S = 120


class Daemon:
    def __init__(self, bin_dir, instance, workdir):
        self.bin_dir, self.instance = bin_dir, str(instance)
        env = dict(os.environ, RFA_SIM_SPEED='1')
        self.proc = subprocess.Popen([os.path.join(bin_dir, 'rfa'), '-d', '-i', self.instance, '-w', workdir],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        output = ''
        deadline = time.monotonic() + HANG_LIMIT_S
        while 'ready, commands on' not in output:
            line = self.proc.stdout.readline()
            if not line or time.monotonic() > deadline:
                raise RuntimeError('daemon did not come up:\n' + output)
            output += line
        threading.Thread(target=self.proc.stdout.read, daemon=True).start()  # keep its pipe drained

    def run(self, *args, nice=0):
        result = subprocess.run([os.path.join(self.bin_dir, f'rfa-{args[0]}'), '--instance', self.instance, *args[1:]],
                                capture_output=True, text=True, timeout=HANG_LIMIT_S,
                                preexec_fn=(lambda: os.nice(nice)) if nice else None)
        return result.returncode, result.stdout + result.stderr

    def lost(self):
        status, out = self.run('uorb', 'status')
        lost = {topic: 0 for topic in CONTROL_TOPICS}
        for line in out.splitlines():
            words = line.split()
            if words and words[0] in lost:
                lost[words[0]] += int(words[7])  # TOPIC INST #SUB #PUB #Q SIZE #MSG #LOST
        return lost

    def nmpc_p99_us(self):
        match = re.search(r'p99 ([0-9.]+) us, max ([0-9.]+) us', self.run('nmpc', 'status')[1])
        return (float(match.group(1)), float(match.group(2))) if match else (float('nan'), float('nan'))

    def stop(self):
        if self.proc.poll() is None:
            self.run('shutdown')
            try:
                self.proc.wait(timeout=HANG_LIMIT_S)
            except subprocess.TimeoutExpired:
                self.proc.kill()


def hammer(daemon, stop_at, counts, index, nice):
    i = index
    while time.monotonic() < stop_at:
        status, _ = daemon.run(*LOAD_MIX[i % len(LOAD_MIX)], nice=nice)
        counts[index][0 if status == 0 else 1] += 1
        i += 1


def window(daemon, seconds, clients, nice=0):
    """Lost control samples and NMPC p99/max over `seconds`, with `clients` hammering threads."""
    before = daemon.lost()
    stop_at = time.monotonic() + seconds
    counts = [[0, 0] for _ in range(clients)]
    threads = [threading.Thread(target=hammer, args=(daemon, stop_at, counts, i, nice)) for i in range(clients)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    if clients == 0:
        time.sleep(seconds)
    after = daemon.lost()
    p99, worst = daemon.nmpc_p99_us()  # the last 2000 ticks: the end of this window
    return {'lost': {t: after[t] - before[t] for t in CONTROL_TOPICS}, 'nmpc_p99_us': p99, 'nmpc_max_us': worst,
            'commands_ok': sum(c[0] for c in counts), 'commands_failed': sum(c[1] for c in counts)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bin_dir')
    parser.add_argument('--clients', type=int, default=20)
    parser.add_argument('--seconds', type=float, default=30)
    parser.add_argument('--instance', type=int, default=11)
    parser.add_argument('--check', action='store_true')
    parser.add_argument('--client-nice', type=int, default=0,
                        help='run the client processes at this nice value: separates what the daemon does under load '
                             'from the CPU the client processes themselves take on a small machine')
    parser.add_argument('--max-p99-ratio', type=float)
    options = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        daemon = Daemon(os.path.abspath(options.bin_dir), options.instance, os.path.join(tmp, 'work'))
        try:
            for command in (['commander', 'arm'], ['commander', 'takeoff', '1.0']):
                status, out = daemon.run(*command)
                if status != 0:
                    raise RuntimeError(f'{command}: {out}')
            deadline = time.monotonic() + HANG_LIMIT_S
            while 'phase flying' not in daemon.run('commander', 'status')[1]:
                if time.monotonic() > deadline:
                    raise RuntimeError('never flying')
                time.sleep(0.5)
            time.sleep(5)  # settle into the hover
            unloaded = window(daemon, options.seconds, 0)
            loaded = window(daemon, options.seconds, options.clients, options.client_nice)
            flying = 'phase flying' in daemon.run('commander', 'status')[1]
        finally:
            daemon.stop()

    ratio = loaded['nmpc_p99_us'] / unloaded['nmpc_p99_us']
    print(f'{"window":10} {"lost " + "/".join(CONTROL_TOPICS):58} {"nmpc p99 us":>12} {"max us":>9} {"commands":>9}')
    for name, result in (('unloaded', unloaded), (f'{options.clients} clients', loaded)):
        lost = '/'.join(str(result['lost'][t]) for t in CONTROL_TOPICS)
        print(f'{name:10} {lost:58} {result["nmpc_p99_us"]:12.1f} {result["nmpc_max_us"]:9.1f} '
              f'{result["commands_ok"]:5d} ok {result["commands_failed"]} failed')
    print(f'p99 ratio loaded/unloaded: {ratio:.3f}; still flying: {flying}')
    print(json.dumps({'seconds': options.seconds, 'clients': options.clients, 'unloaded': unloaded, 'loaded': loaded,
                      'p99_ratio': ratio, 'flying': flying}))

    failures = []
    if options.check and any(loaded['lost'].values()):
        failures.append(f'control samples lost under load: {loaded["lost"]}')
    if options.check and (not flying or loaded['commands_ok'] == 0):
        failures.append('the vehicle stopped flying or no command ran')
    if options.max_p99_ratio is not None and not ratio <= options.max_p99_ratio:
        failures.append(f'NMPC p99 {ratio:.2f} x unloaded, above {options.max_p99_ratio}')
    for failure in failures:
        print('FAIL: ' + failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
