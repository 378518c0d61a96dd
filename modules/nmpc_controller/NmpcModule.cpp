// SPDX-License-Identifier: MIT
#include "NmpcModule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>
#include <time/perf_counter.hpp>
#include <timing/SampleTiming.hpp>
#include <trajectory/TrajectoryMessage.hpp>
#include <vehicle_model/params/VehicleParams.hpp>

#include <nmpc/FlatReference.hpp>

namespace rfa::nmpc
{

namespace
{

constexpr uint32_t kInterval_us = 5000;  // 200 Hz
constexpr uint64_t kEscMaxAge_us = 50000;  // older rotor speeds: the thrust states from the last plan
// The warm start moves the plan by the measured tick, kept within a burst and a stall of the queue.
constexpr timing::DtLimits kTickDt{kInterval_us * 1e-6, 0.0005, 0.05};
// The disturbance estimate learns only this far above the ground it stood on: below, ground contact
// and ground effect (strong within about two rotor diameters, 2 x 0.127 m) are no constant disturbance.
constexpr double kDisturbanceMinHeight_m = 0.3;

double yaw_of(const vehicle_odometry_s &o)
{
	return std::atan2(2.0 * (o.q[0] * o.q[3] + o.q[1] * o.q[2]), 1.0 - 2.0 * (o.q[2] * o.q[2] + o.q[3] * o.q[3]));
}

}  // namespace

NmpcModule::NmpcModule() : ScheduledWorkItem("nmpc", wq_configurations::rate_ctrl) {}

NmpcModule::~NmpcModule()
{
	stop();
}

int NmpcModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[nmpc] start takes no options");
		return kCommandUsage;
	}

	using params::ParamId;
	const VehicleModel vehicle = vehicle_model_from_params();
	std::string reason;

	if (!vehicle.valid(&reason)) {
		console.error("[nmpc] vehicle parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	_model = rigid_body_params(vehicle);
	_thrust_coefficient = vehicle.thrust_coefficient_n_rpm2;
	_rpm_idle = vehicle.rpm_idle;
	_rpm_max = vehicle.rpm_max;

	const SolverSettings settings = settings_from_params(vehicle);

	if (!settings.valid(&reason)) {
		console.error("[nmpc] MPC_* parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	_vehicle = vehicle;
	_odometry_timeout_us = static_cast<uint64_t>(param_get<ParamId::MPC_ODOM_TOUT>()) * 1000;
	_solver.set_phase_clock(&perf_counter_ns);

	if (!_solver.configure(_model, settings)) {
		console.error("[nmpc] invalid solver settings");
		return kCommandFailed;
	}

	if (!_observer.configure(_model, observer_params_from_params())) {
		console.error("[nmpc] NMPC_DOB_* parameters are invalid");
		return kCommandFailed;
	}

	_observer_enabled = param_get<ParamId::NMPC_DOB_EN>() != 0;

	_motors_pub.advertise();
	_nmpc_status_pub.advertise();
	_rejection.advertise();
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

SolverSettings NmpcModule::settings_from_params(const VehicleModel &vehicle)
{
	using params::ParamId;
	SolverSettings settings;
	settings.horizon = param_get<ParamId::MPC_HORIZON>();
	settings.dt_s = param_get<ParamId::MPC_DT>();
	settings.substeps = param_get<ParamId::MPC_SUBSTEPS>();
	settings.thrust_max_n = vehicle.max_rotor_thrust_n();
	settings.rate_max_rad_s = {param_get<ParamId::MPC_RATE_XY>(), param_get<ParamId::MPC_RATE_XY>(), param_get<ParamId::MPC_RATE_Z>()};
	CostWeights &w = settings.weights;
	const double qxy = param_get<ParamId::MPC_Q_XY>();
	w.position = {qxy, qxy, param_get<ParamId::MPC_Q_Z>()};
	const double attitude_weight = param_get<ParamId::MPC_Q_ATT>();
	w.attitude = {attitude_weight, attitude_weight, attitude_weight, attitude_weight};
	w.velocity.fill(param_get<ParamId::MPC_Q_VEL>());
	w.rate.fill(param_get<ParamId::MPC_Q_RATE>());
	w.thrust.fill(param_get<ParamId::MPC_Q_THRUST>());
	w.input.fill(param_get<ParamId::MPC_R>());
	return settings;
}

DisturbanceObserverParams NmpcModule::observer_params_from_params()
{
	using params::ParamId;
	DisturbanceObserverParams p;
	p.time_constant_s = param_get<ParamId::NMPC_DOB_TAU>();
	p.force_max_n = param_get<ParamId::NMPC_DOB_FMAX>();
	p.torque_max_n_m = param_get<ParamId::NMPC_DOB_TMAX>();
	return p;
}

void NmpcModule::apply_parameter_changes(uint64_t now_us)
{
	std::string reason;
	_odometry_timeout_us = static_cast<uint64_t>(param_get<params::ParamId::MPC_ODOM_TOUT>()) * 1000;
	const bool enabled = param_get<params::ParamId::NMPC_DOB_EN>() != 0;

	if (enabled != _observer_enabled) {
		// Switched either way: start from zero rather than from what was learnt before.
		_observer.reset();
		_solver.set_disturbance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
		restart_spin_gain(_solver.failed_rotor());
		_observer_enabled = enabled;
	}

	if (!_observer.set_params(observer_params_from_params())) {
		_rejection.report("NMPC_DOB_* parameters are invalid, the previous ones stay", now_us);
	}

	const bool spin_enabled = param_get<params::ParamId::NMPC_SPIN_EST>() != 0;
	SpinGainSettings spin = _spin_gain.settings();
	spin.forgetting_time_s = param_get<params::ParamId::NMPC_SPIN_TAU>();

	if (spin_enabled != _spin_gain_enabled || spin.forgetting_time_s != _spin_gain.settings().forgetting_time_s) {
		// The fit restarts with the new setting; its failure stays.
		_spin_gain_enabled = spin_enabled;

		if (!_spin_gain.configure(spin)) {
			_rejection.report("NMPC_SPIN_TAU is invalid, the previous one stays", now_us);
		}

		restart_spin_gain(_solver.failed_rotor());
	}

	// MPC_HORIZON, MPC_DT and MPC_SUBSTEPS need a restart (their reboot flag): the running shape stays.
	SolverSettings settings = settings_from_params(_vehicle);
	settings.horizon = _solver.settings().horizon;
	settings.dt_s = _solver.settings().dt_s;
	settings.substeps = _solver.settings().substeps;

	if (_solver.update_settings(settings, &reason)) {
		return;
	}

	_rejection.report(reason, now_us);
}

void NmpcModule::stop()
{
	ScheduleClear();
	deinit();
}

int NmpcModule::status(Console &console)
{
	const size_t count = std::min<size_t>(_timing_count.load(), kTimingSamples);
	std::vector<double> times;  // shell thread: allocation is fine here

	for (size_t i = 0; i < count; i++) {
		times.push_back(_solve_ns[i].load(std::memory_order_relaxed) * 1e-3);
	}

	const char *modes[] = {"nominal", "three rotors", "holding last safe inputs"};
	const char *sources[] = {"odometry", "inertial dead reckoning", "none"};
	const int failed = _failed_rotor.load();
	console.print("mode: %s, flying on: %s, failed rotor: %s, solves %llu, failed solves %llu\n",
		      modes[std::min<int>(_mode.load(), 2)], sources[std::min<int>(_odometry_source.load(), 2)],
		      failed >= 0 ? std::to_string(failed).c_str() : "none", static_cast<unsigned long long>(_solves.load()),
		      static_cast<unsigned long long>(_failed_solves.load()));

	const char *disturbance_states[] = {"off", "learning", "held"};
	console.print("disturbance estimate (%s): force %.3f %.3f %.3f N (world), torque %.4f %.4f %.4f N m (body)\n",
		      disturbance_states[std::min<int>(_disturbance_state.load(), 2)], _disturbance[0].load(), _disturbance[1].load(),
		      _disturbance[2].load(), _disturbance[3].load(), _disturbance[4].load(), _disturbance[5].load());
	if (failed >= 0) {
		console.print("relaxed hover: cone %.1f deg round the spin axis, learnt spin gain %.4f N m s (NMPC_SPIN_EST)\n",
			      static_cast<double>(_cone_rad.load()) * 57.29578, static_cast<double>(_spin_gain_n_m_s.load()));
	}

	_rejection.print(console);

	if (times.empty()) {
		console.print("no solve yet\n");
		return kCommandOk;
	}

	std::sort(times.begin(), times.end());
	double mean = 0.0;

	for (double t : times) {
		mean += t / times.size();
	}

	console.print("solve time over the last %zu ticks: mean %.1f us, p99 %.1f us, max %.1f us\n", times.size(), mean,
		      times[std::min(times.size() - 1, static_cast<size_t>(0.99 * times.size()))], times.back());
	return kCommandOk;
}

const vehicle_odometry_s *NmpcModule::select_odometry(uint64_t now_us, uint8_t &source) const
{
	if (_odometry.valid && timing::fresh(_odometry.timestamp, now_us, _odometry_timeout_us)) {
		source = nmpc_status_s::ODOMETRY_PRIMARY;
		return &_odometry;
	}

	if (_inertial.valid && timing::fresh(_inertial.timestamp, now_us, _odometry_timeout_us)) {
		source = nmpc_status_s::ODOMETRY_INERTIAL;
		return &_inertial;
	}

	source = nmpc_status_s::ODOMETRY_NONE;
	return nullptr;
}

bool NmpcModule::build_state(const vehicle_odometry_s &o, StateVector &x0, bool &thrust_measured)
{
	for (int i = 0; i < 3; i++) {
		x0[idx::p + i] = o.position_m[i];
		x0[idx::v + i] = o.velocity_m_s[i];
		x0[idx::w + i] = o.angular_velocity_rad_s[i];
	}

	for (int i = 0; i < 4; i++) {
		x0[idx::q + i] = o.q[i];
	}

	const bool esc_fresh = timing::fresh(_esc.timestamp, hrt_absolute_time(), kEscMaxAge_us);
	thrust_measured = esc_fresh;

	for (int i = 0; i < 4; i++) {
		// Measured rotor thrust k_n w^2; without telemetry, the solver's own prediction.
		const bool online = (_esc.online_mask >> i) & 1;
		thrust_measured = thrust_measured && (online || i == _solver.failed_rotor());
		x0[idx::t + i] = esc_fresh && online ? _thrust_coefficient * _esc.rpm[i] * _esc.rpm[i]
				 : _solver.predicted_state(0)[idx::t + i];
	}

	const double norm = x0.segment<4>(idx::q).norm();

	if (!x0.allFinite() || norm < 0.5) {
		return false;
	}

	x0.segment<4>(idx::q) /= norm;
	return true;
}

uint8_t NmpcModule::update_disturbance(const vehicle_odometry_s &odometry, uint8_t source, const StateVector &x0,
				       const InputVector &commanded, bool thrust_measured)
{
	if (!_observer_enabled) {
		return nmpc_status_s::DISTURBANCE_OFF;
	}

	if (source != _last_source) {
		_observer.restart_interval();  // two estimators' states do not make one interval
		_last_source = source;
	}

	// Learn in the air on the primary odometry with measured thrusts: the IMU dead reckoning drifts,
	// and the last plan's thrusts would only tell the model what it predicted.
	const bool airborne = _vehicle_status.flight_phase != vehicle_status_s::PHASE_LANDED
			      && x0[idx::p + 2] - _ground_z_m > kDisturbanceMinHeight_m;
	const bool learn = airborne && source == nmpc_status_s::ODOMETRY_PRIMARY && thrust_measured;
	const DisturbanceUpdate update = _observer.update(odometry.timestamp_sample, x0, commanded, learn);
	_solver.set_disturbance(_observer.force_n(), _observer.torque_n_m());

	// A stopped motor coasting down (freewheel) still lifts what the model takes as nothing: the fit
	// starts once it has stopped.
	const int failed = _solver.failed_rotor();
	const bool coasting = failed >= 0 && _spin_wait_for_stop && x0[idx::t + failed] > kCoastingThrust_n;

	if (coasting) {
		_spin_sample_us = 0;

	} else if (update == DisturbanceUpdate::updated && _spin_gain_enabled && failed >= 0) {
		if (_spin_sample_us != 0 && odometry.timestamp_sample > _spin_sample_us) {
			_spin_gain.update(static_cast<double>(odometry.timestamp_sample - _spin_sample_us) * 1e-6, _observer.raw_torque_n_m(),
					  x0.segment<3>(idx::w));
			const Eigen::Matrix2d gain = _spin_gain.rate_torque_n_m_s();
			_solver.set_rate_torque(gain);
			_observer.set_rate_torque(gain);
		}

		_spin_sample_us = odometry.timestamp_sample;
	}
	return update == DisturbanceUpdate::updated ? nmpc_status_s::DISTURBANCE_LEARNING : nmpc_status_s::DISTURBANCE_HELD;
}

void NmpcModule::restart_spin_gain(int failed_rotor)
{
	_spin_gain.start(_spin_gain_enabled ? failed_rotor : -1);
	_spin_sample_us = 0;
	_solver.set_rate_torque(Eigen::Matrix2d::Zero());
	_observer.set_rate_torque(Eigen::Matrix2d::Zero());
}

void NmpcModule::update_references(uint64_t now_us, const vehicle_odometry_s &odometry)
{
	const double yaw_rad = yaw_of(odometry);
	const double dt = _solver.settings().dt_s;
	const int failed = _solver.failed_rotor();

	for (int k = 0; k <= _solver.horizon(); k++) {
		const uint64_t t = now_us + static_cast<uint64_t>(k * dt * 1e6);
		trajectory::FlatState flat;

		if (_have_trajectory) {
			flat = _trajectory.evaluate(t);

		} else {
			flat.position = Eigen::Vector3d(odometry.position_m[0], odometry.position_m[1], odometry.position_m[2]);
		}

		const double yaw = failed >= 0 ? yaw_rad : flat.yaw_rad;
		// The solver's model carries the disturbance estimate: the references hold against it.
		_solver.reference(k) = flat_reference(flat, _solver.model(), failed, yaw);
	}

	// The turn from z_B to the spin axis: its angle is the cone.
	const double axis_w = std::clamp(_solver.reference(0).axis[0], -1.0, 1.0);
	_cone_rad.store(static_cast<float>(2.0 * std::acos(std::abs(axis_w))), std::memory_order_relaxed);
}

void NmpcModule::publish_motors(uint64_t now_us, uint64_t sample_us, const InputVector &thrust, bool armed_idle)
{
	actuator_motors_s motors{};
	motors.timestamp = now_us;
	motors.timestamp_sample = sample_us;
	const int failed = _solver.failed_rotor();

	for (int i = 0; i < 4; i++) {
		double rpm = 0.0;

		if (armed_idle) {
			rpm = _rpm_idle;

		} else if (i != failed && thrust[i] > 0.0) {
			rpm = std::clamp(std::sqrt(thrust[i] / _thrust_coefficient), _rpm_idle, _rpm_max);
		}

		motors.rpm_setpoint[i] = static_cast<float>(rpm);
		motors.thrust_setpoint_n[i] = static_cast<float>(armed_idle ? 0.0 : thrust[i]);
	}

	_motors_pub.publish(motors);
}

void NmpcModule::Run()
{
	const uint64_t now = hrt_absolute_time();

	if (_parameter_update_sub.updated()) {
		parameter_update_s update{};
		_parameter_update_sub.copy(update);
		apply_parameter_changes(now);
	}

	_odometry_sub.copy(_odometry);
	_inertial_sub.copy(_inertial);
	_esc_sub.copy(_esc);
	_status_sub.copy(_vehicle_status);
	trajectory_s trajectory_message{};

	if (_trajectory_sub.update(trajectory_message)) {
		_have_trajectory = trajectory::from_message(trajectory_message, _trajectory) || _have_trajectory;
	}

	const bool armed = _vehicle_status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
	const bool flying = armed && _vehicle_status.flight_phase != vehicle_status_s::PHASE_LANDED;

	if (armed && !_was_armed) {
		// A new flight learns its own disturbance (another payload, another battery).
		_observer.reset();
		_solver.set_disturbance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
		restart_spin_gain(_solver.failed_rotor());
	}

	_was_armed = armed;

	if (!armed) {
		_active = false;
		publish_motors(now, now, InputVector::Zero(), false);
		return;
	}

	StateVector x0;
	uint8_t source = nmpc_status_s::ODOMETRY_NONE;
	bool thrust_measured = false;
	const vehicle_odometry_s *odometry = select_odometry(now, source);
	const bool odometry_ok = odometry != nullptr && build_state(*odometry, x0, thrust_measured);
	_odometry_source.store(odometry_ok ? source : nmpc_status_s::ODOMETRY_NONE);

	if (!flying) {
		_active = false;

		if (odometry_ok && source == nmpc_status_s::ODOMETRY_PRIMARY) {
			_ground_z_m = x0[idx::p + 2];
		}

		publish_motors(now, now, InputVector::Zero(), true);
		return;
	}

	rotor_failure_status_s failure{};
	const int failed = _failure_sub.copy(failure) && failure.failed_rotor < 4 ? failure.failed_rotor : -1;

	if (odometry_ok && (!_active || failed != _solver.failed_rotor())) {
		// Start-up from hover inputs, or a failure reconfiguration: both in this very tick.
		const double hover = _model.mass_kg * _model.gravity_m_s2;

		if (!_active) {
			_solver.set_failed_rotor(failed, x0);
			_solver.initialise(x0, InputVector::Constant(hover / 4));

		} else {
			_solver.set_failed_rotor(failed, x0);
		}

		// A new failure configuration keeps the airframe part of the estimate and drops the yaw torque.
		_observer.set_failed_rotor(failed);
		_solver.set_disturbance(_observer.force_n(), _observer.torque_n_m());
		restart_spin_gain(failed);
		_spin_wait_for_stop = failed >= 0 && failure.state[failed] != rotor_failure_status_s::STATE_PROPELLER_FAILED;

		_failed_rotor.store(failed);
		_active = true;
		_last_tick_us = now;
	}

	nmpc_status_s status{};
	status.timestamp = now;
	status.failed_rotor = failed >= 0 ? static_cast<uint8_t>(failed) : 255;
	status.odometry_source = odometry_ok ? source : nmpc_status_s::ODOMETRY_NONE;

	if (!odometry_ok || !_active) {
		// No state to control from: keep flying the last safe inputs.
		_mode.store(nmpc_status_s::MODE_HOLD_LAST);
		status.mode = nmpc_status_s::MODE_HOLD_LAST;
		publish_motors(now, now, _solver.first_input(), false);
		_nmpc_status_pub.publish(status);
		return;
	}

	const uint64_t started_ns = perf_counter_ns();
	const InputVector flown = _solver.first_input();  // commanded since the last tick

	// A plan initialised in this very tick (start-up, failure) starts now: nothing to move.
	if (now != _last_tick_us) {
		_solver.advance(timing::clamped_dt_s(_last_tick_us, now, kTickDt));
	}

	_last_tick_us = now;
	const uint8_t disturbance_state = update_disturbance(*odometry, source, x0, flown, thrust_measured);
	update_references(now, *odometry);
	_solver.prepare();
	const SolveStatus result = _solver.feedback(x0);
	const uint64_t solve_ns = perf_counter_ns() - started_ns;

	const size_t slot = _timing_count.fetch_add(1, std::memory_order_relaxed) % kTimingSamples;
	_solve_ns[slot].store(static_cast<uint32_t>(std::min<uint64_t>(solve_ns, UINT32_MAX)), std::memory_order_relaxed);
	_solves.fetch_add(1, std::memory_order_relaxed);

	const bool ok = result.result == SolveResult::ok;
	const uint8_t mode = !ok ? nmpc_status_s::MODE_HOLD_LAST : (failed >= 0 ? nmpc_status_s::MODE_THREE_ROTORS : nmpc_status_s::MODE_NOMINAL);
	_mode.store(mode);

	if (!ok) {
		_failed_solves.fetch_add(1, std::memory_order_relaxed);
	}

	// On a failed solve the solver kept its previous trajectory: its first input is the last safe one.
	publish_motors(now, odometry->timestamp_sample, _solver.first_input(), false);
	status.solve_time_us = static_cast<float>(solve_ns * 1e-3);
	status.cost = static_cast<float>(result.cost);
	status.residual = static_cast<float>(result.defect);
	status.qp_iterations = static_cast<uint16_t>(result.qp_iterations);
	status.time_linearise_us = static_cast<float>(result.times.linearise_us);
	status.time_costs_us = static_cast<float>(result.times.costs_us);
	status.time_condense_us = static_cast<float>(result.times.condense_us);
	status.time_hessian_us = static_cast<float>(result.times.hessian_us);
	status.time_qp_us = static_cast<float>(result.times.qp_us);
	status.mode = mode;
	status.solve_ok = ok;
	status.disturbance_state = disturbance_state;
	status.spin_gain_n_m_s = static_cast<float>(_spin_gain.gain_n_m_s());
	status.cone_rad = _cone_rad.load(std::memory_order_relaxed);
	_spin_gain_n_m_s.store(status.spin_gain_n_m_s, std::memory_order_relaxed);
	_disturbance_state.store(disturbance_state, std::memory_order_relaxed);

	for (int i = 0; i < 3; i++) {
		status.disturbance_force_n[i] = static_cast<float>(_solver.model().force_disturbance_n[i]);
		status.disturbance_torque_n_m[i] = static_cast<float>(_solver.model().torque_disturbance_n_m[i]);
		_disturbance[i].store(status.disturbance_force_n[i], std::memory_order_relaxed);
		_disturbance[3 + i].store(status.disturbance_torque_n_m[i], std::memory_order_relaxed);
	}

	_nmpc_status_pub.publish(status);
}

}  // namespace rfa::nmpc

namespace rfa
{

void rfa_register_nmpc(ModuleRegistry &registry)
{
	registry.add(ModuleDescriptor{.command = "nmpc",
		.description = "nonlinear MPC on rotor thrusts, reconfigured after a rotor failure",
		.custom_commands = {},
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<nmpc::NmpcModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
