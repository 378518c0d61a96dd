#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""flight_report.py LOG.ulg -o DIR: the figures that matter after a rotor failure, and index.html.

Figures: top view and 3D trajectory (reference and flown; failure and detection marked), position
error, rotor rpm commanded vs measured, rotor thrusts, FDD indices M_i and P_i with their
thresholds, the failure window (failure -0.1 s to +0.4 s: indices, rpm and rates, the detection
latency written on it), the per-rotor thrust-loss estimate, attitude (yaw unwrapped on its own axis)
and body rates (the spin), altitude, NMPC solve-time histogram; for a flight of the planner, the top
view over the map it built (occupied cells, waypoints, guide and global paths, planned and flown) and
its replan times. Every figure as PNG and SVG, one legend each; index.html states the run's headline
figures above them.
"""
import argparse
import html
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'ulog'))
from ulog import ULog, ULogError  # noqa: E402

ROTOR_COLOURS = ['tab:red', 'tab:blue', 'tab:green', 'tab:orange']
RATE_COLOURS = ['tab:cyan', 'tab:olive', 'tab:brown']  # body rates x, y, z: never a rotor's colour
# One style each, in every figure: the reference, the failure's instant and the detection's.
REFERENCE = dict(color='k', linestyle='--', linewidth=1.0)
FAILURE = dict(color='0.25', linestyle='-', linewidth=1.4)
DETECTION = dict(color='tab:purple', linestyle=(0, (1, 1)), linewidth=1.8)
WINDOW_BEFORE_S, WINDOW_AFTER_S = 0.1, 0.4


def seconds(columns):
    return columns['timestamp'] * 1e-6


def reference_positions(log, times_s):
    """The trajectory topic's piecewise polynomials evaluated at `times_s` (NaN before the first)."""
    traj = log.topic('trajectory')
    out = np.full((len(times_s), 3), np.nan)
    if traj is None:
        return out
    stamps = traj['timestamp'] * 1e-6
    for row, t in enumerate(times_s):
        k = np.searchsorted(stamps, t, side='right') - 1
        if k < 0:
            continue
        count = int(traj['piece_count'][k])
        if count < 1:
            continue
        local = max(0.0, t - traj['start_time_us'][k] * 1e-6)
        piece = 0
        while piece < count - 1 and local > traj[f'duration_s[{piece}]'][k]:
            local -= traj[f'duration_s[{piece}]'][k]
            piece += 1
        local = min(local, traj[f'duration_s[{piece}]'][k])
        for axis in range(3):
            c = [traj[f'coefficients[{(piece * 3 + axis) * 8 + n}]'][k] for n in range(8)]
            out[row, axis] = np.polyval(c[::-1], local)
    return out


def euler_deg(q):
    w, x, y, z = q
    roll = np.degrees(np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)))
    pitch = np.degrees(np.arcsin(np.clip(2 * (w * y - z * x), -1, 1)))
    yaw = np.degrees(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
    return roll, pitch, yaw


class Report:
    def __init__(self, log, out):
        self.log = log
        self.out = out
        self.figures = []
        self.failure_s, self.detection_s, self.failure_text = self._events()

    def _events(self):
        failure_s = detection_s = None
        text = ''
        sim = self.log.topic('simulator_status')
        if sim is not None:
            times = sim['last_failure_time_s']
            hit = np.nonzero(times >= 0)[0]
            if len(hit):
                failure_s = float(times[hit[0]])
                text = f"failure of rotor {int(sim['last_failure_rotor'][hit[0]])} at {failure_s:.3f} s"
        fdd = self.log.topic('rotor_failure_status')
        if fdd is not None:
            detected = np.nonzero(fdd['failed_rotor'] != 255)[0]
            if len(detected):
                rotor = int(fdd['failed_rotor'][detected[0]])
                detection_s = fdd[f'detection_time_us[{rotor}]'][detected[0]] * 1e-6
                text += f"; detected rotor {rotor} at {detection_s:.3f} s"
        return failure_s, detection_s, text

    def mark(self, ax, origin_s=0.0, scale=1.0):
        """The failure and detection instants as vertical lines (time axis (t - origin) * scale)."""
        if self.failure_s is not None:
            ax.axvline((self.failure_s - origin_s) * scale, label='failure', **FAILURE)
        if self.detection_s is not None:
            ax.axvline((self.detection_s - origin_s) * scale, label='detection', **DETECTION)

    def save(self, fig, name, title):
        """PNG and SVG, with one legend for the whole figure (each label once, in drawing order)."""
        handles, labels = [], []
        for ax in fig.axes:
            for handle, label in zip(*ax.get_legend_handles_labels()):
                if label not in labels and not label.startswith('_'):
                    handles.append(handle)
                    labels.append(label)
            if ax.get_legend() is not None:
                ax.get_legend().remove()
        fig.tight_layout()
        if labels:
            columns = min(len(labels), 5)
            rows = (len(labels) + columns - 1) // columns
            fig.subplots_adjust(bottom=fig.subplotpars.bottom + (0.22 * rows + 0.1) / fig.get_figheight())
            fig.legend(handles, labels, loc='lower center', ncol=columns, fontsize=8, bbox_to_anchor=(0.5, 0.0),
                       frameon=False)
        path = os.path.join(self.out, name)
        fig.savefig(path, dpi=110)
        fig.savefig(os.path.splitext(path)[0] + '.svg')
        plt.close(fig)
        self.figures.append((name, title))

    def flown(self):
        truth = self.log.topic('vehicle_odometry_groundtruth') or self.log.topic('vehicle_odometry')
        if truth is None:
            raise ULogError('the log has neither vehicle_odometry_groundtruth nor vehicle_odometry')
        t = seconds(truth)
        p = np.stack([truth[f'position_m[{i}]'] for i in range(3)], axis=1)
        return truth, t, p

    def trajectory(self):
        _, t, p = self.flown()
        ref = reference_positions(self.log, t)

        def marker(ax, time_s, style, label, three_d=False):
            if time_s is None:
                return
            k = min(np.searchsorted(t, time_s), len(t) - 1)
            if three_d:
                ax.scatter(p[k, 0], p[k, 1], p[k, 2], marker=style, s=80, color='k', label=label)
            else:
                ax.plot(p[k, 0], p[k, 1], style, markersize=10, color='k', label=label)

        fig, ax = plt.subplots(figsize=(7, 6))
        ax.plot(ref[:, 0], ref[:, 1], label='reference', **REFERENCE)
        ax.plot(p[:, 0], p[:, 1], color='tab:blue', linewidth=1.2, label='flown')
        marker(ax, self.failure_s, 'x', 'failure')
        marker(ax, self.detection_s, 'o', 'detection')
        ax.set_xlabel('x [m]')
        ax.set_ylabel('y [m]')
        ax.set_aspect('equal', adjustable='datalim')
        ax.set_title('Top view')
        ax.legend()
        self.save(fig, 'top_view.png', 'Top view: reference and flown')

        fig = plt.figure(figsize=(8, 6))
        ax = fig.add_subplot(projection='3d')
        ax.plot(ref[:, 0], ref[:, 1], ref[:, 2], label='reference', **REFERENCE)
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color='tab:blue', linewidth=1.2, label='flown')
        marker(ax, self.failure_s, 'x', 'failure', True)
        marker(ax, self.detection_s, 'o', 'detection', True)
        ax.set_xlabel('x [m]')
        ax.set_ylabel('y [m]')
        ax.set_zlabel('z [m]')
        ax.set_title('3D trajectory')
        ax.legend()
        self.save(fig, 'trajectory_3d.png', '3D trajectory')

        fig, ax = plt.subplots(figsize=(9, 4))
        error = np.linalg.norm(p - ref, axis=1)
        ax.plot(t, error, color='tab:blue', label='|flown - reference|')
        self.mark(ax)
        ax.set_xlabel('time [s]')
        ax.set_ylabel('position error [m]')
        ax.set_title('Position error')
        ax.legend()
        self.save(fig, 'position_error.png', 'Position error')

        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, ref[:, 2], label='reference', **REFERENCE)
        ax.plot(t, p[:, 2], color='tab:blue', label='flown')
        self.mark(ax)
        ax.set_xlabel('time [s]')
        ax.set_ylabel('altitude [m]')
        ax.set_title('Altitude')
        ax.legend()
        self.save(fig, 'altitude.png', 'Altitude')

    def rotors(self):
        motors = self.log.topic('actuator_motors')
        esc = self.log.topic('esc_status')
        if motors is None or esc is None:
            return
        kn = self.log.params.get('VEH_KN', 1.41e-8)
        fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
        for i, ax in enumerate(axes):
            ax.plot(seconds(motors), motors[f'rpm_setpoint[{i}]'], label='commanded', **REFERENCE)
            ax.plot(seconds(esc), esc[f'rpm[{i}]'], color=ROTOR_COLOURS[i], linewidth=1, label=f'rotor {i} measured')
            self.mark(ax)
            ax.set_ylabel(f'rotor {i} [rpm]')
            ax.legend(loc='upper right', fontsize=7)
        axes[0].set_title('Rotor speeds, commanded and measured (ESC telemetry)')
        axes[-1].set_xlabel('time [s]')
        self.save(fig, 'rotor_rpm.png', 'Rotor speeds: commanded vs measured')

        fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
        for i, ax in enumerate(axes):
            ax.plot(seconds(motors), motors[f'thrust_setpoint_n[{i}]'], label='commanded', **REFERENCE)
            ax.plot(seconds(esc), kn * esc[f'rpm[{i}]'] ** 2, color=ROTOR_COLOURS[i], linewidth=1,
                    label=f'rotor {i}: k_n w^2 (measured speed)')
            self.mark(ax)
            ax.set_ylabel(f'rotor {i} [N]')
            ax.legend(loc='upper right', fontsize=7)
        axes[0].set_title('Rotor thrusts')
        axes[-1].set_xlabel('time [s]')
        self.save(fig, 'rotor_thrust.png', 'Rotor thrusts')

    def fdd(self):
        fdd = self.log.topic('rotor_failure_status')
        if fdd is None:
            return
        t = seconds(fdd)
        gamma_m = self.log.params.get('FDD_GAMMA_M', 0.2)
        gamma_p = self.log.params.get('FDD_GAMMA_P', 0.8)
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
        for i in range(4):
            top.plot(t, fdd[f'motor_index[{i}]'], color=ROTOR_COLOURS[i], linewidth=1, label=f'M_{i}')
            bottom.plot(t, fdd[f'propeller_index[{i}]'], color=ROTOR_COLOURS[i], linewidth=1, label=f'P_{i}')
        top.axhline(gamma_m, color='k', linestyle='-.', linewidth=1, label=f'gamma_M = {gamma_m:g}')
        bottom.axhline(gamma_p, color='k', linestyle='-.', linewidth=1, label=f'gamma_P = {gamma_p:g}')
        for ax in (top, bottom):
            self.mark(ax)
            ax.legend(loc='upper right', fontsize=7, ncol=2)
        # After a detection the failed rotor is commanded down and its indices stop meaning anything.
        top.set_ylim(-0.05, 1.5)
        bottom.set_ylim(-0.5, 1.5)
        top.set_ylabel('M_i = w_meas / w_expected [-]')
        bottom.set_ylabel('P_i = lost / expected thrust [-]')
        bottom.set_xlabel('time [s]')
        top.set_title('Failure detection indices')
        self.save(fig, 'fdd_indices.png', 'FDD indices M_i and P_i with thresholds')

    def attitude(self):
        truth, t, _ = self.flown()
        roll, pitch, yaw = euler_deg([truth[f'q[{i}]'] for i in range(4)])
        # Yaw on its own axis and unwrapped: spinning at 11 rad/s it winds through thousands of
        # degrees, which would flatten roll and pitch (or saw-tooth over them, wrapped).
        yaw_turns = np.unwrap(np.radians(yaw)) / (2 * np.pi)
        fig, (top, middle, bottom) = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
        top.plot(t, roll, label='roll', color='tab:blue')
        top.plot(t, pitch, label='pitch', color='tab:orange')
        top.set_ylabel('roll, pitch [deg]')
        top.set_title('Attitude and body rates')
        middle.plot(t, yaw_turns, label='yaw (unwrapped)', color='tab:green')
        middle.set_ylabel('yaw [turns]')
        for i, axis in enumerate('xyz'):
            bottom.plot(t, truth[f'angular_velocity_rad_s[{i}]'], color=RATE_COLOURS[i],
                        label=f'w_{axis}' + (' (spin)' if axis == 'z' else ''))
        bottom.set_ylabel('body rate [rad/s]')
        bottom.set_xlabel('time [s]')
        for ax in (top, middle, bottom):
            self.mark(ax)
        self.save(fig, 'attitude_rates.png', 'Attitude (yaw unwrapped) and body rates (the spin)')

    def failure_window(self):
        """The paper's close-up: failure -0.1 s to +0.4 s, in ms from the failure."""
        fdd = self.log.topic('rotor_failure_status')
        motors = self.log.topic('actuator_motors')
        esc = self.log.topic('esc_status')
        if self.failure_s is None or fdd is None or motors is None or esc is None:
            return
        truth, t, _ = self.flown()
        f = self.failure_s

        def window(columns_t):
            return (columns_t >= f - WINDOW_BEFORE_S) & (columns_t <= f + WINDOW_AFTER_S)

        def ms(columns_t):
            return (columns_t - f) * 1e3

        fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
        tf = seconds(fdd)
        w = window(tf)
        for i in range(4):
            axes[0].plot(ms(tf[w]), fdd[f'motor_index[{i}]'][w], color=ROTOR_COLOURS[i], label=f'rotor {i}')
            axes[1].plot(ms(tf[w]), fdd[f'propeller_index[{i}]'][w], color=ROTOR_COLOURS[i])
        axes[0].axhline(self.log.params.get('FDD_GAMMA_M', 0.2), color='0.5', linestyle='-.', linewidth=1, label='threshold')
        axes[1].axhline(self.log.params.get('FDD_GAMMA_P', 0.8), color='0.5', linestyle='-.', linewidth=1)
        axes[0].set_ylabel('M_i [-]')
        axes[0].set_ylim(-0.05, 1.5)
        axes[1].set_ylabel('P_i [-]')
        axes[1].set_ylim(-0.5, 1.5)
        tm, te = seconds(motors), seconds(esc)
        for i in range(4):
            axes[2].plot(ms(tm[window(tm)]), motors[f'rpm_setpoint[{i}]'][window(tm)], color=ROTOR_COLOURS[i],
                         linestyle='--', linewidth=1)
            axes[2].plot(ms(te[window(te)]), esc[f'rpm[{i}]'][window(te)], color=ROTOR_COLOURS[i], linewidth=1.2)
        axes[2].plot([], [], color='0.4', linestyle='--', linewidth=1, label='commanded rpm (dashed)')
        axes[2].set_ylabel('rotor speed [rpm]')
        wt = window(t)
        for i, axis in enumerate('xyz'):
            axes[3].plot(ms(t[wt]), truth[f'angular_velocity_rad_s[{i}]'][wt], color=RATE_COLOURS[i], label=f'w_{axis}')
        axes[3].set_ylabel('body rate [rad/s]')
        axes[3].set_xlabel('time from the failure [ms]')
        for ax in axes:
            self.mark(ax, f, 1e3)
            ax.set_xlim(-WINDOW_BEFORE_S * 1e3, WINDOW_AFTER_S * 1e3)
        if self.detection_s is not None:
            latency_ms = (self.detection_s - f) * 1e3
            axes[0].annotate(f'detected {latency_ms:.0f} ms after the failure', xy=(latency_ms, 1.3),
                             xytext=(latency_ms + 25, 1.3), fontsize=9, color=DETECTION['color'],
                             arrowprops=dict(arrowstyle='->', color=DETECTION['color']))
        else:
            axes[0].text(0.02, 0.9, 'not detected in the window', transform=axes[0].transAxes, fontsize=9)
        axes[0].set_title('Failure window: indices, rotor speeds and body rates')
        self.save(fig, 'failure_window.png', 'Failure window (-0.1 s to +0.4 s) with the detection latency')

    def thrust_loss(self):
        """The per-rotor estimate of the thrust lost (the paper's propeller-failure flight, Fig. B)."""
        fdd = self.log.topic('rotor_failure_status')
        if fdd is None or 'thrust_loss_estimate[0]' not in fdd:
            return
        t = seconds(fdd)
        fig, axes = plt.subplots(4, 1, figsize=(9, 8), sharex=True, sharey=True)
        for i, ax in enumerate(axes):
            ax.plot(t, 100 * fdd[f'thrust_loss_estimate[{i}]'], color=ROTOR_COLOURS[i], label=f'rotor {i}')
            ax.set_ylabel(f'rotor {i} [%]')
            ax.set_ylim(-10, 110)
            self.mark(ax)
        axes[0].set_title('Estimated thrust loss per rotor')
        axes[-1].set_xlabel('time [s]')
        self.save(fig, 'thrust_loss.png', 'Per-rotor thrust-loss estimate')

    def headline(self):
        """The run's figures that the paper reports, from the log (truth where the log has it)."""
        truth, t, p = self.flown()
        ref = reference_positions(self.log, t)
        rows = []
        if self.failure_s is not None:
            after = t >= self.failure_s
            if self.detection_s is not None:
                rows.append(('detection latency', f'{(self.detection_s - self.failure_s) * 1e3:.0f} ms'))
            else:
                rows.append(('detection latency', 'not detected'))
            rows.append(('largest spin rate after the failure',
                         f'{np.abs(truth["angular_velocity_rad_s[2]"][after]).max():.1f} rad/s' if after.any() else '/'))
            drop = ref[after, 2] - p[after, 2]
            drop = drop[np.isfinite(drop)]
            rows.append(('altitude lost after the failure (below the reference)', f'{max(0.0, drop.max()):.3f} m' if len(drop) else '/'))
            error = np.linalg.norm(p[after] - ref[after], axis=1)
            error = error[np.isfinite(error)]
            if len(error):
                rows.append(('position RMSE from the failure to the end of the log', f'{np.sqrt(np.mean(error ** 2)):.3f} m'))
                rows.append(('largest position error after the failure', f'{error.max():.3f} m'))
        else:
            error = np.linalg.norm(p - ref, axis=1)
            error = error[np.isfinite(error)]
            if len(error):
                rows.append(('position RMSE', f'{np.sqrt(np.mean(error ** 2)):.3f} m'))
        rows.append(('flight time in the log', f'{t[-1] - t[0]:.1f} s'))
        return rows

    def solve_time(self):
        status = self.log.topic('nmpc_status')
        if status is None:
            return
        times = status['solve_time_us'][status['solve_time_us'] > 0] * 1e-3
        fig, ax = plt.subplots(figsize=(8, 4))
        if len(times):
            ax.hist(times, bins=60, color='tab:blue', label=f'{len(times)} solves, mean {times.mean():.3f} ms, '
                    f'p99 {np.percentile(times, 99):.3f} ms')
        ax.set_xlabel('solve time [ms]')
        ax.set_ylabel('ticks [-]')
        ax.set_title('NMPC solve time (host)')
        ax.legend()
        self.save(fig, 'nmpc_solve_time.png', 'NMPC solve-time histogram')
        self.solve_phases(status)
        self.disturbance(status)

    def disturbance(self, status):
        """Offset-free NMPC's disturbance estimate: what the vehicle does beyond the model."""
        if 'disturbance_force_n[0]' not in status:
            return  # a log from before the estimate was published
        t = status['timestamp'] * 1e-6
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for i, axis in enumerate('xyz'):
            top.plot(t, status[f'disturbance_force_n[{i}]'], label=f'F_{axis} (world)')
            bottom.plot(t, status[f'disturbance_torque_n_m[{i}]'], label=f'tau_{axis} (body)')
        top.set_ylabel('force [N]')
        top.set_title('NMPC disturbance estimate')
        bottom.set_ylabel('torque [N m]')
        bottom.set_xlabel('time [s]')
        for ax in (top, bottom):
            self.mark(ax)
            ax.legend(loc='upper right', fontsize=7)
        self.save(fig, 'nmpc_disturbance.png', 'NMPC disturbance estimate')

    def solve_phases(self, status):
        """The solve's phases over the flight (acados' time_lin / time_qp habit), stacked."""
        phases = [('time_linearise_us', 'linearise'), ('time_costs_us', 'costs'), ('time_condense_us', 'condense'),
                  ('time_hessian_us', 'Hessian'), ('time_qp_us', 'QP')]
        if any(field not in status for field, _ in phases):
            return  # a log from before the phases were published
        solved = status['solve_time_us'] > 0
        if not solved.any():
            return
        t = status['timestamp'][solved] * 1e-6
        layers = [status[field][solved] * 1e-3 for field, _ in phases]
        fig, ax = plt.subplots(figsize=(10, 4))
        labels = [f'{name} (mean {layer.mean() * 1e3:.0f} us)' for (_, name), layer in zip(phases, layers)]
        ax.stackplot(t, *layers, labels=labels, linewidth=0)
        self.mark(ax)
        ax.set_xlabel('time [s]')
        ax.set_ylabel('phase time [ms]')
        ax.set_ylim(0, 1.5 * np.percentile(sum(layers), 99))  # host hiccups beyond: the histogram shows them
        ax.set_title('NMPC solve by phase (host)')
        ax.legend(loc='upper right', fontsize=7)
        self.save(fig, 'nmpc_phases.png', 'NMPC solve time by phase')

    def map_cells(self):
        """The planner's global map at the end of the log: planner_map_cells replayed in order, the
        cells above the floor and below the ceiling (z in 0.15 .. 2.9 m) as (x, y) centres."""
        cells = self.log.topic('planner_map_cells')
        if cells is None:
            return None, 0.1
        occupied = {}
        resolution = float(cells['resolution_m'][0]) if len(cells['timestamp']) else 0.1
        if not np.isfinite(resolution) or resolution <= 0:
            resolution = 0.1
        for k in range(len(cells['timestamp'])):
            for i in range(min(int(cells['cell_count'][k]), 64)):
                # Centres lie half a voxel off the grid lines: floor, not round (which ties to even).
                key = tuple(int(np.floor(float(cells[f'{axis}_m[{i}]'][k]) / resolution)) for axis in 'xyz')
                occupied[key] = bool(cells[f'occupied[{i}]'][k])
        keep = [(x, y) for (x, y, z), on in occupied.items() if on and 0.15 <= (z + 0.5) * resolution <= 2.9]
        columns = (np.array(sorted(set(keep)), dtype=float).reshape(-1, 2) + 0.5) * resolution
        return columns, resolution

    def planning(self):
        status = self.log.topic('planner_status')
        if status is None or not np.any(status['mission_id'] > 0):
            return
        _, t, p = self.flown()
        ref = reference_positions(self.log, t)
        fig, ax = plt.subplots(figsize=(10, 7))
        columns, resolution = self.map_cells()
        if columns is not None and len(columns):
            ax.scatter(columns[:, 0], columns[:, 1], s=4, marker='s', color='0.55', linewidths=0,
                       label=f'map: occupied cells ({len(columns)} columns of {resolution:.2f} m)')
        guides = self.log.topic('planner_guide_path')
        if guides is not None:
            for k in range(len(guides['timestamp'])):
                n = min(int(guides['point_count'][k]), 64)
                xs = [guides[f'x_m[{i}]'][k] for i in range(n)]
                ys = [guides[f'y_m[{i}]'][k] for i in range(n)]
                ax.plot(xs, ys, color='tab:orange', linewidth=0.6, alpha=0.35,
                        label='guide paths (front end)' if k == 0 else None)
        global_paths = self.log.topic('planner_global_path')
        if global_paths is not None and len(global_paths['timestamp']):
            k = len(global_paths['timestamp']) - 1
            n = min(int(global_paths['point_count'][k]), 64)
            ax.plot([global_paths[f'x_m[{i}]'][k] for i in range(n)], [global_paths[f'y_m[{i}]'][k] for i in range(n)],
                    color='tab:green', linestyle='-.', linewidth=1, label='global path (OctoMap)')
        ax.plot(ref[:, 0], ref[:, 1], label='planned (published trajectories)', **REFERENCE)
        ax.plot(p[:, 0], p[:, 1], color='tab:blue', linewidth=1.3, label='flown')
        mission = self.log.topic('planner_mission')
        if mission is not None and len(mission['timestamp']):
            k = len(mission['timestamp']) - 1
            n = min(int(mission['waypoint_count'][k]), 32)
            wx = [mission[f'x_m[{i}]'][k] for i in range(n)]
            wy = [mission[f'y_m[{i}]'][k] for i in range(n)]
            ax.plot(wx, wy, 'D', color='tab:purple', markersize=7, label='waypoints')
            for i in range(n):
                ax.annotate(str(i + 1), (wx[i], wy[i]), textcoords='offset points', xytext=(6, 6), color='tab:purple')
        for time_s, style, label in ((self.failure_s, 'x', 'failure'), (self.detection_s, 'o', 'detection')):
            if time_s is not None:
                k = min(np.searchsorted(t, time_s), len(t) - 1)
                ax.plot(p[k, 0], p[k, 1], style, markersize=11, markeredgewidth=2, color='tab:red', fillstyle='none',
                        label=label)
        ax.set_xlabel('x [m]')
        ax.set_ylabel('y [m]')
        ax.set_aspect('equal', adjustable='datalim')
        ax.set_title('Top view over the planner\'s map')
        ax.legend(loc='upper left', bbox_to_anchor=(1.01, 1.0), fontsize=8)
        self.save(fig, 'planning_top_view.png', 'Planning: top view over the map (waypoints, guide paths, planned, flown)')

        ts = seconds(status)
        fig, ax = plt.subplots(figsize=(9, 4))
        replanned = np.nonzero(np.diff(status['replans'], prepend=0) > 0)[0]
        for field, label in (('time_front_end_us', 'front end'), ('time_back_end_us', 'back end'),
                             ('time_check_us', 'final check')):
            ax.plot(ts[replanned], status[field][replanned] * 1e-3, '.', markersize=4, label=label)
        ax.plot(ts, status['time_map_us'] * 1e-3, color='0.6', linewidth=0.8, label='local map update')
        self.mark(ax)
        ax.set_xlabel('time [s]')
        ax.set_ylabel('[ms]')
        ax.legend(fontsize=8)
        self.save(fig, 'planner_times.png', 'Planner: time per replan and per map update')

    def index(self):
        rows = '\n'.join(f'<h2>{html.escape(title)}</h2>\n<img src="{name}" alt="{html.escape(title)}">'
                         for name, title in self.figures)
        info = ', '.join(f'{html.escape(k)}: {html.escape(str(v))}' for k, v in sorted(self.log.info.items()))
        headline = ''.join(f'<tr><td>{html.escape(name)}</td><td><b>{html.escape(value)}</b></td></tr>'
                           for name, value in self.headline())
        messages = '\n'.join(f'<li>{t * 1e-6:.3f} s: {html.escape(text)}</li>' for _, t, text in self.log.logged_messages)
        page = (f'<!DOCTYPE html>\n<html><head><meta charset="utf-8"><title>rfa flight report</title>\n'
                f'<style>body{{font-family:sans-serif;max-width:1000px;margin:auto}}img{{max-width:100%}}</style>'
                f'</head><body>\n<h1>Flight report: {html.escape(os.path.basename(self.log.path))}</h1>\n'
                f'<p>{html.escape(self.failure_text or "no failure in this log")}</p>\n'
                f'<table>{headline}</table>\n<p>{info}</p>\n'
                f'<ul>{messages}</ul>\n{rows}\n</body></html>\n')
        with open(os.path.join(self.out, 'index.html'), 'w') as f:
            f.write(page)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('log')
    parser.add_argument('-o', '--out', required=True)
    args = parser.parse_args()
    try:
        log = ULog(args.log)
    except (OSError, ULogError) as e:
        print(f'flight_report: {e}', file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    report = Report(log, args.out)
    try:
        report.trajectory()
    except ULogError as e:
        print(f'flight_report: {e}', file=sys.stderr)
        return 1
    report.planning()
    report.rotors()
    report.fdd()
    report.failure_window()
    report.thrust_loss()
    report.attitude()
    report.solve_time()
    report.index()
    print(f'{len(report.figures)} figures and index.html in {args.out}')
    for offset, what in log.errors:
        print(f'warning: corrupt message at byte {offset}: {what}', file=sys.stderr)
    return 0


if __name__ == '__main__':
    sys.exit(main())
