// SPDX-License-Identifier: MIT
#include "SimulatorModule.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>

#include <param/param.hpp>
#include <text/DecimalNumber.hpp>
#include <time/TimePump.hpp>
#include <time/hrt.hpp>
#include <timing/SampleTiming.hpp>
#include <work_queue/Scheduler.hpp>
#include <work_queue/ThreadPriority.hpp>
#include <work_queue/WorkQueueConfig.hpp>

#include <world/WorldFile.hpp>

#include "simulator_params.hpp"

namespace rfa::sim
{

namespace
{

constexpr uint64_t kStatusInterval_us = 100000;      // 10 Hz
constexpr uint64_t kClearanceInterval_us = 10000;     // 100 Hz
constexpr double kClearanceRange_m = 2.0;
constexpr uint64_t kActuatorMaxAge_us = 100000;      // ESCs stop without fresh commands

void to_odometry(const RigidBodyState &state, uint64_t now_us, uint64_t sample_us, vehicle_odometry_s &out)
{
	out = {};
	out.timestamp = now_us;
	out.timestamp_sample = sample_us;

	for (int i = 0; i < 3; i++) {
		out.position_m[i] = static_cast<float>(state.position_m[i]);
		out.velocity_m_s[i] = static_cast<float>(state.velocity_m_s[i]);
		out.angular_velocity_rad_s[i] = static_cast<float>(state.angular_velocity_rad_s[i]);
	}

	out.q[0] = static_cast<float>(state.attitude.w());
	out.q[1] = static_cast<float>(state.attitude.x());
	out.q[2] = static_cast<float>(state.attitude.y());
	out.q[3] = static_cast<float>(state.attitude.z());
	out.valid = true;
}

sim_vehicle_s to_sim_vehicle(const Simulation &simulation)
{
	const SimulatorConfig &config = simulation.config();
	const VehicleTruth &t = simulation.plant().truth();
	const VehicleDeviation &d = config.plant.deviation;
	sim_vehicle_s v{};
	v.timestamp = simulation.time_us();
	v.seed = config.seed;
	v.uncertainty = static_cast<float>(config.uncertainty);
	v.exact = d.exact();
	v.mass_kg = static_cast<float>(t.mass_kg);

	for (int i = 0; i < 3; i++) {
		v.cog_offset_m[i] = static_cast<float>(t.cog_offset_m[i]);
		v.inertia_kg_m2[i] = static_cast<float>(t.inertia_kg_m2[i]);
		v.drag_kg_s[i] = static_cast<float>(t.drag_kg_s[i]);
		v.imu_misalignment_rad[i] = static_cast<float>(d.imu_misalignment_rad[i]);
		v.accel_scale[i] = static_cast<float>(d.accel_scale[i]);
		v.gyro_scale[i] = static_cast<float>(d.gyro_scale[i]);
	}

	for (int i = 0; i < 4; i++) {
		v.thrust_coefficient_n_rpm2[i] = static_cast<float>(t.rotors[i].thrust_coefficient_n_rpm2);
		v.yaw_torque_coefficient_m[i] = static_cast<float>(t.rotors[i].yaw_torque_coefficient_m);
		v.motor_time_constant_s[i] = static_cast<float>(t.rotors[i].time_constant_s);
		v.rpm_max[i] = static_cast<float>(t.rotors[i].rpm_max);
	}

	v.yaw_damping_n_m_s = static_cast<float>(t.yaw_damping_n_m_s);
	v.rotor_inertia_kg_m2 = static_cast<float>(t.rotor_inertia_kg_m2);

	for (int i = 0; i < 4; i++) {
		const RelaxedHover hover = three_rotor_hover(t, config.plant.vehicle.rotor_distance_m, i, config.plant.gravity_m_s2);
		v.three_rotor_cone_rad[i] = hover.feasible ? static_cast<float>(hover.cone_rad) : NAN;
	}
	return v;
}

/// "+3.1 %" of a flown value against its model value.
std::string relative(double flown, double model)
{
	char text[32];
	std::snprintf(text, sizeof(text), "%+.1f %%", model != 0.0 ? (flown / model - 1.0) * 100.0 : 0.0);
	return text;
}

/// One IMU sample as its driver would publish it; `stamp_us` on the sensor's own clock.
sensor_imu_s to_sensor_imu(const ImuSample &sample, uint64_t now_us, uint64_t stamp_us, uint32_t device_id, float temperature_degc)
{
	sensor_imu_s imu{};
	imu.timestamp = now_us;
	imu.timestamp_sample = stamp_us;
	imu.device_id = device_id;

	for (int i = 0; i < 3; i++) {
		imu.accel_m_s2[i] = static_cast<float>(sample.accel_m_s2[i]);
		imu.gyro_rad_s[i] = static_cast<float>(sample.gyro_rad_s[i]);
	}

	imu.temperature_degc = temperature_degc;
	return imu;
}

FailureRequest request_from_command(const vehicle_command_s &command)
{
	FailureRequest request;
	request.unit = static_cast<FailureRequest::Unit>(std::lround(command.param1));
	request.type = static_cast<FailureRequest::Type>(std::lround(command.param2));
	request.rotor = static_cast<int>(std::lround(command.param3));
	request.duration_s = command.param4;
	request.thrust_loss = command.param7;
	request.at_time_s = command.param5;
	return request;
}

}  // namespace

SimulatorModule::SimulatorModule() = default;

SimulatorModule::~SimulatorModule()
{
	stop();
}

int SimulatorModule::start(const CommandArgs &args, Console &console)
{
	std::string world_path;

	for (size_t i = 0; i < args.size(); i++) {
		if (args[i] == "-w" && i + 1 < args.size()) {
			world_path = args[++i];
			continue;
		}

		if (args[i] == "--driven") {
			_driven = true;
			continue;
		}

		if (args[i] == "--speed" && i + 1 < args.size()) {
			if (!parse_decimal(args[++i], _speed) || !(_speed >= 0.0) || _speed > 1000.0) {
				console.error("[sim] --speed needs a factor of real time in [0, 1000] (0: as fast as possible)");
				return kCommandUsage;
			}

		} else {
			console.error("[sim] unknown option '%s'", args[i].c_str());
			return kCommandUsage;
		}
	}

	if (!hrt::lockstep_enabled()) {
		console.error("[sim] the simulator owns time: start the daemon in lockstep mode (not --realtime)");
		return kCommandFailed;
	}

	SimulatorConfig config = simulator_config_from_params();
	std::string reason;

	if (1000 % config.dt_us != 0) {
		console.error("[sim] SIM_DT_US must divide 1000 us (250, 500 or 1000), not %u", config.dt_us);
		return kCommandFailed;
	}

	if (!config.plant.vehicle.valid(&reason)) {
		console.error("[sim] vehicle parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	if (!config.plant.effects.valid()) {
		console.error("[sim] unmodelled-effect parameters (SIM_RDRAG ... SIM_BAT_*) out of range");
		return kCommandFailed;
	}

	World world;

	if (!world_path.empty()) {
		const WorldLoad load = load_world_file(world_path, world);

		if (!load.ok) {
			console.error("[sim] %s", load.error.c_str());
			return kCommandFailed;
		}
	}

	_simulation = std::make_unique<Simulation>(config);
	_simulation->set_world(std::move(world));
	_simulation->reset(RigidBodyState{}, true, hrt_absolute_time());
	_lidar_pub.advertise();

	for (auto *pub : {&_groundtruth_pub, &_odometry_pub}) {
		pub->advertise();
	}

	_imu_pub.advertise();
	_lidar_imu_pub.advertise();
	_esc_pub.advertise();
	_status_pub.advertise();
	_vehicle_pub.publish(to_sim_vehicle(*_simulation));
	_ack_pub.advertise();
	_command_sub.subscribe();

	_oracle_pub.advertise();
	hrt::lockstep_advance_to(_simulation->time_us());

	if (_driven) {
		set_time_pump([this] { step_once(); });

	} else {
		_running.store(true);
		_thread = std::thread([this] { run(); });
	}

	console.print("sim: started, world %s (%zu obstacles), dt %u us, seed %llu, speed %s, lidar %s\n",
		      world_path.empty() ? "empty" : world_path.c_str(), _simulation->world().obstacle_count(), config.dt_us,
		      static_cast<unsigned long long>(config.seed), _speed > 0 ? std::to_string(_speed).c_str() : "max",
		      config.lidar_enabled ? "on" : "off");

	if (config.plant.effects.enabled) {
		console.print("sim: unmodelled effects on: rotor drag, inflow, ground effect, rotor vibration, battery %s\n",
			      _simulation->plant().battery_modelled() ? "sag" : "ideal");
	}

	return kCommandOk;
}

void SimulatorModule::stop()
{
	if (_driven) {
		set_time_pump({});
		_driven = false;
	}

	_running.store(false);

	if (_thread.joinable()) {
		_thread.join();
	}
}

int SimulatorModule::status(Console &console)
{
	simulator_status_s s{};

	if (!_status_sub.copy(s)) {
		console.print("sim: running, no status yet\n");
		return kCommandOk;
	}

	const char *contact[] = {"airborne", "on ground", "CRASHED"};
	const char *crash[] = {"", " (ground impact too fast)", " (tilted over 70 deg at contact)", " (obstacle contact)"};
	const char *motor[] = {"ok", "stopped", "freewheeling", "jammed"};
	console.print("sim time %.3f s, real-time factor %.1f%s, %s%s\n", s.sim_time_s, static_cast<double>(s.realtime_factor),
		      _realtime_priority.load() ? " (real-time priority)" : "", contact[s.contact < 3 ? s.contact : 0],
		      crash[s.crash_reason < 4 ? s.crash_reason : 0]);
	console.print("position [%.3f %.3f %.3f] m, velocity [%.3f %.3f %.3f] m/s, yaw rate %.2f rad/s\n",
		      static_cast<double>(s.position_m[0]), static_cast<double>(s.position_m[1]), static_cast<double>(s.position_m[2]),
		      static_cast<double>(s.velocity_m_s[0]), static_cast<double>(s.velocity_m_s[1]),
		      static_cast<double>(s.velocity_m_s[2]), static_cast<double>(s.yaw_rate_rad_s));
	console.print("rotor  rpm      motor         propeller\n");

	for (int i = 0; i < 4; i++) {
		char propeller[32];

		if (s.thrust_loss[i] >= 1.f) {
			std::snprintf(propeller, sizeof(propeller), "lost");

		} else if (s.thrust_loss[i] > 0.f) {
			std::snprintf(propeller, sizeof(propeller), "damaged (-%.0f %%)", static_cast<double>(s.thrust_loss[i]) * 100.0);

		} else {
			std::snprintf(propeller, sizeof(propeller), "ok");
		}

		console.print("%5d  %7.0f  %-12s  %s\n", i, static_cast<double>(s.rotor_rpm[i]),
			      motor[s.motor_failure[i] < 4 ? s.motor_failure[i] : 0], propeller);
	}

	console.print("failures injected: %u, pending: %u\n", s.failures_injected, s.failures_pending);

	if (_battery_modelled.load()) {
		console.print("battery %.2f V, %.1f A, charge %.1f %%\n", _battery_voltage_v.load(), _battery_current_a.load(),
			      _battery_soc.load() * 100.0);
	}

	print_vehicle(console);
	return kCommandOk;
}

void SimulatorModule::print_three_rotor_hover(Console &console, const sim_vehicle_s &v)
{
	console.print("  relaxed hover on three rotors, cone of z_B round the spin, with rotor");

	for (int i = 0; i < 4; i++) {
		const float cone = v.three_rotor_cone_rad[i];

		if (std::isfinite(cone)) {
			console.print(" %d lost: %.1f deg%s", i, static_cast<double>(cone) * 57.29578, i < 3 ? "," : "\n");

		} else {
			console.print(" %d lost: none%s", i, i < 3 ? "," : "\n");
		}
	}
}

void SimulatorModule::print_vehicle(Console &console)
{
	sim_vehicle_s v{};

	if (!_vehicle_sub.copy(v)) {
		return;
	}

	const VehicleModel &m = _simulation->config().plant.vehicle;

	if (v.exact) {
		console.print("vehicle: the airframe model itself (SIM_UNCERTAINTY %.2f, seed %llu)\n", static_cast<double>(v.uncertainty),
			      static_cast<unsigned long long>(v.seed));
		print_three_rotor_hover(console, v);
		return;
	}

	console.print("vehicle drawn with SIM_UNCERTAINTY %.2f, seed %llu (flown against the model):\n",
		      static_cast<double>(v.uncertainty), static_cast<unsigned long long>(v.seed));
	console.print("  mass %.4f kg (%s), CoG offset [%.1f %.1f %.1f] mm\n", static_cast<double>(v.mass_kg),
		      relative(v.mass_kg, m.mass_kg).c_str(), v.cog_offset_m[0] * 1e3, v.cog_offset_m[1] * 1e3, v.cog_offset_m[2] * 1e3);
	console.print("  inertia [%.3e %.3e %.3e] kg m^2 (%s, %s, %s)\n", static_cast<double>(v.inertia_kg_m2[0]),
		      static_cast<double>(v.inertia_kg_m2[1]), static_cast<double>(v.inertia_kg_m2[2]),
		      relative(v.inertia_kg_m2[0], m.inertia_xx_kg_m2).c_str(), relative(v.inertia_kg_m2[1], m.inertia_yy_kg_m2).c_str(),
		      relative(v.inertia_kg_m2[2], m.inertia_zz_kg_m2).c_str());
	console.print("  rotor  k_n            kappa_t        sigma          rpm max\n");

	for (int i = 0; i < 4; i++) {
		console.print("  %5d  %-13s  %-13s  %-13s  %s\n", i, relative(v.thrust_coefficient_n_rpm2[i], m.thrust_coefficient_n_rpm2).c_str(),
			      relative(v.yaw_torque_coefficient_m[i], m.yaw_torque_coefficient_m).c_str(),
			      relative(v.motor_time_constant_s[i], m.motor_time_constant_s).c_str(), relative(v.rpm_max[i], m.rpm_max).c_str());
	}

	console.print("  drag (%s, %s, %s), yaw damping %s, rotor inertia %.2e kg m^2\n",
		      relative(v.drag_kg_s[0], m.drag_x_kg_s).c_str(), relative(v.drag_kg_s[1], m.drag_y_kg_s).c_str(),
		      relative(v.drag_kg_s[2], m.drag_z_kg_s).c_str(), relative(v.yaw_damping_n_m_s, m.yaw_damping_n_m_s).c_str(),
		      static_cast<double>(v.rotor_inertia_kg_m2));
	console.print("  IMU misalignment [%.2f %.2f %.2f] deg, accel scale %s %s %s, gyro scale %s %s %s\n",
		      v.imu_misalignment_rad[0] * 57.29578, v.imu_misalignment_rad[1] * 57.29578, v.imu_misalignment_rad[2] * 57.29578,
		      relative(v.accel_scale[0], 1.0).c_str(), relative(v.accel_scale[1], 1.0).c_str(), relative(v.accel_scale[2], 1.0).c_str(),
		      relative(v.gyro_scale[0], 1.0).c_str(), relative(v.gyro_scale[1], 1.0).c_str(), relative(v.gyro_scale[2], 1.0).c_str());
	print_three_rotor_hover(console, v);
}

void SimulatorModule::run()
{
	// Paced, this thread owns time and runs every work queue in lockstep: the control path. It
	// gets the control queue's real-time priority where allowed, so that shell clients and other
	// programs do not preempt it. Unpaced (as fast as possible) it would hold a core: it stays normal.
	if (_speed > 0.0) {
		_realtime_priority = set_realtime_priority(pthread_self(), wq_configurations::rate_ctrl.priority);
	}

	const auto wall_start = std::chrono::steady_clock::now();
	const uint64_t sim_start_us = _simulation->time_us();

	while (_running.load(std::memory_order_acquire)) {
		step_once();

		// Pacing and the real-time factor are the one place that looks at the host clock.
		const double sim_elapsed_s = (_simulation->time_us() - sim_start_us) * 1e-6;
		const auto wall_elapsed = std::chrono::steady_clock::now() - wall_start;
		const double wall_elapsed_s = std::chrono::duration<double>(wall_elapsed).count();
		_realtime_factor = wall_elapsed_s > 0 ? sim_elapsed_s / wall_elapsed_s : 0.0;

		if (_speed > 0.0) {
			std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
							      std::chrono::duration<double>(sim_elapsed_s / _speed)));
		}
	}
}

void SimulatorModule::step_once()
{
	Scheduler &scheduler = Scheduler::global();
	handle_commands();
	publish_sensors(_simulation->sensors());
	publish_status(false);
	publish_oracle();
	_last_failures_applied = _simulation->failures_applied();
	scheduler.run_pending();

	// Read live, as SIM_ODOM_EN: a blackout starts and ends in flight.
	_simulation->set_lidar_blocked(param_get<params::ParamId::SIM_LIDAR_BLOCK>() != 0);
	_simulation->step(rotor_setpoints());
	scheduler.advance_to(_simulation->time_us());
}

void SimulatorModule::publish_oracle()
{
	const uint32_t applied = _simulation->failures_applied();

	if (param_get<params::ParamId::SIM_ORACLE>() == 0 || applied == 0) {
		return;
	}

	const bool new_failure = applied != _last_failures_applied;

	if (new_failure) {
		const FailureRequest &f = _simulation->last_failure();
		_oracle.failed_rotor = static_cast<uint8_t>(f.rotor);
		_oracle.method = rotor_failure_status_s::METHOD_ORACLE;
		uint8_t state = rotor_failure_status_s::STATE_MOTOR_FAILED;

		if (f.unit == FailureRequest::Unit::propeller) {
			state = f.type == FailureRequest::Type::partial ? rotor_failure_status_s::STATE_DEGRADED
				: rotor_failure_status_s::STATE_PROPELLER_FAILED;
		}

		_oracle.state[f.rotor] = f.type == FailureRequest::Type::ok ? rotor_failure_status_s::STATE_OK : state;
		_oracle.detector[f.rotor] = rotor_failure_status_s::DETECTOR_ORACLE;
		_oracle.detection_time_us[f.rotor] = static_cast<uint64_t>(_simulation->last_failure_time_s() * 1e6);
		_oracle.thrust_loss_estimate[f.rotor] = f.unit == FailureRequest::Unit::propeller && f.type == FailureRequest::Type::partial
							? static_cast<float>(f.thrust_loss) : 1.f;
		_oracle_active = true;
	}

	if (_oracle_active && (new_failure || _simulation->time_us() % 5000 == 0)) {
		_oracle.timestamp = _simulation->time_us();
		_oracle.timestamp_sample = _oracle.timestamp;
		_oracle_pub.publish(_oracle);
	}
}

void SimulatorModule::handle_commands()
{
	// Switching injection off also cancels what was scheduled while it was on.
	if (_simulation->pending_failure_count() > 0 && param_get<params::ParamId::SYS_FAILURE_EN>() == 0) {
		_simulation->cancel_pending_failures();
	}

	vehicle_command_s command{};

	while (_command_sub.update(command)) {
		if (command.command != vehicle_command_s::VEHICLE_CMD_INJECT_FAILURE) {
			continue;
		}

		vehicle_command_ack_s ack{};
		ack.timestamp = _simulation->time_us();
		ack.command = command.command;
		ack.command_sequence = command.sequence;
		const FailureRequest request = request_from_command(command);

		// Read at every command: enabling or disabling injection takes effect at once.
		if (param_get<params::ParamId::SYS_FAILURE_EN>() == 0) {
			ack.result = vehicle_command_ack_s::RESULT_DENIED;

		} else if (!request.check().empty()) {
			ack.result = vehicle_command_ack_s::RESULT_FAILED;

		} else {
			_simulation->schedule_failure(request);
			ack.result = vehicle_command_ack_s::RESULT_ACCEPTED;
		}

		_ack_pub.publish(ack);
	}
}

void SimulatorModule::publish_sensors(const SensorOutputs &out)
{
	if (out.imu_due) {
		_imu_pub.publish(to_sensor_imu(out.imu, out.time_us, out.time_us, 1, 35.f));
	}

	if (out.lidar_imu_due) {
		_lidar_imu_pub.publish(to_sensor_imu(out.lidar_imu, out.time_us, out.lidar_imu_stamp_us, 2, 40.f));
	}

	if (out.esc_due) {
		esc_telemetry_s esc{};
		esc.timestamp = out.time_us;

		for (int i = 0; i < 4; i++) {
			esc.timestamp_sample[i] = out.esc_measured_us;
			esc.telemetry_word[i] = out.esc_words[i];
		}

		esc.received_mask = 0x0F;
		_esc_pub.publish(esc);
	}

	if (out.groundtruth_due) {
		vehicle_odometry_s odometry{};
		to_odometry(out.groundtruth, out.time_us, out.time_us, odometry);
		_groundtruth_pub.publish(odometry);
	}

	// Read live: switching the odometry stand-in off in flight is how tests lose odometry. With the
	// LiDAR on and lio enabled, lio's estimate is the only vehicle_odometry.
	const bool lio_in_charge = _simulation->config().lidar_enabled && param_get<params::ParamId::LIO_EN>() != 0;

	if (out.odometry_due && param_get<params::ParamId::SIM_ODOM_EN>() != 0 && !lio_in_charge) {
		vehicle_odometry_s odometry{};
		to_odometry(out.odometry, out.time_us, out.odometry_measured_us, odometry);
		const OdometryNoiseParams &noise = _simulation->config().odometry;

		for (int i = 0; i < 3; i++) {
			odometry.position_variance_m2[i] = static_cast<float>(noise.position_std_m * noise.position_std_m);
			odometry.velocity_variance_m2_s2[i] = static_cast<float>(noise.velocity_std_m_s * noise.velocity_std_m_s);
			odometry.orientation_variance_rad2[i] = static_cast<float>(noise.attitude_std_rad * noise.attitude_std_rad);
		}

		_odometry_pub.publish(odometry);
	}

	publish_lidar(out.lidar);
}

void SimulatorModule::publish_lidar(std::span<const LidarReturn> returns)
{
	constexpr size_t kCapacity = sizeof(_lidar_packet.x_m) / sizeof(_lidar_packet.x_m[0]);
	sensor_lidar_points_s &packet = _lidar_packet;

	auto flush = [&] {
		if (packet.point_count > 0) {
			packet.timestamp = _simulation->time_us();
			_lidar_pub.publish(packet);
			packet.point_count = 0;
		}
	};

	for (const LidarReturn &point : returns) {
		if (packet.point_count > 0 && point.frame_index != packet.frame_index) {
			flush();  // packets never span two frames
		}

		if (packet.point_count == 0) {
			packet.timestamp_sample = point.time_ns / 1000;
			packet.frame_index = point.frame_index;
		}

		const size_t i = packet.point_count;
		packet.x_m[i] = point.point_m.x();
		packet.y_m[i] = point.point_m.y();
		packet.z_m[i] = point.point_m.z();
		packet.time_offset_ns[i] = static_cast<uint32_t>(point.time_ns - packet.timestamp_sample * 1000);
		packet.reflectivity[i] = point.reflectivity;
		packet.point_count++;

		if (packet.point_count == kCapacity) {
			flush();
		}
	}
}

void SimulatorModule::publish_status(bool force)
{
	const QuadrotorPlant &plant = _simulation->plant();
	const uint8_t contact = static_cast<uint8_t>(plant.contact());
	const bool changed = contact != _last_contact || _simulation->failures_applied() != _last_failures_applied;

	// The gap to the obstacles at 100 Hz, its minimum reported with each status: a scenario's
	// min_clearance_m. The ground is the plant's own contact, not an obstacle.
	if (_simulation->time_us() % kClearanceInterval_us == 0 && _simulation->world().obstacle_count() > 0) {
		const double gap = _simulation->world().clearance(plant.state().position_m, plant.params().body_radius_m, kClearanceRange_m,
								 _simulation->time_s());
		_clearance_since_status_m = std::min(_clearance_since_status_m, gap);
	}

	if (!force && !changed && _simulation->time_us() % kStatusInterval_us != 0) {
		return;
	}

	_last_contact = contact;
	simulator_status_s s{};
	s.timestamp = _simulation->time_us();
	s.sim_time_s = _simulation->time_s();
	s.realtime_factor = static_cast<float>(_realtime_factor);
	const RigidBodyState &state = plant.state();

	for (int i = 0; i < 3; i++) {
		s.position_m[i] = static_cast<float>(state.position_m[i]);
		s.velocity_m_s[i] = static_cast<float>(state.velocity_m_s[i]);
	}

	s.yaw_rate_rad_s = static_cast<float>(state.angular_velocity_rad_s.z());
	s.impact_speed_m_s = static_cast<float>(plant.impact_speed_m_s());
	s.obstacle_clearance_m = static_cast<float>(_clearance_since_status_m);
	_clearance_since_status_m = std::numeric_limits<double>::infinity();

	for (int i = 0; i < 4; i++) {
		const Motor &m = plant.motor(i);
		s.rotor_rpm[i] = static_cast<float>(m.speed_rpm());
		s.thrust_loss[i] = m.propeller_attached() ? static_cast<float>(m.thrust_loss()) : 1.f;
		s.motor_failure[i] = static_cast<uint8_t>(m.motor_failure());
	}

	s.failures_injected = _simulation->failures_applied();
	s.failures_pending = static_cast<uint32_t>(_simulation->pending_failure_count());
	s.last_failure_time_s = _simulation->last_failure_time_s();
	s.last_failure_unit = static_cast<uint8_t>(_simulation->last_failure().unit);
	s.last_failure_type = static_cast<uint8_t>(_simulation->last_failure().type);
	s.last_failure_rotor = static_cast<uint8_t>(std::max(0, _simulation->last_failure().rotor));
	s.contact = contact;
	s.crash_reason = static_cast<uint8_t>(plant.crash_reason());
	_status_pub.publish(s);

	if (plant.battery_modelled()) {
		_battery_voltage_v = plant.battery().voltage_v();
		_battery_current_a = plant.battery().current_a();
		_battery_soc = plant.battery().state_of_charge();
		_battery_modelled = true;
	}
}

std::array<double, 4> SimulatorModule::rotor_setpoints()
{
	std::array<double, 4> setpoints{0.0, 0.0, 0.0, 0.0};
	actuator_motors_s command{};

	if (_actuator_sub.copy(command) && timing::fresh(command.timestamp, _simulation->time_us(), kActuatorMaxAge_us)) {
		for (int i = 0; i < 4; i++) {
			// A frame the ESC cannot decode (NaN) drives nothing.
			setpoints[i] = std::isfinite(command.rpm_setpoint[i]) ? command.rpm_setpoint[i] : 0.0;
		}
	}

	return setpoints;
}

}  // namespace rfa::sim
