// SPDX-License-Identifier: MIT
#include "LioModule.hpp"

#include <cmath>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>
#include <time/perf_counter.hpp>

namespace rfa::lio
{

namespace
{

constexpr size_t kMaxSweepPoints = 65536;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// The host's clock for the phase times: in lockstep hrt_absolute_time() stands still while lio computes.
uint64_t host_clock_us()
{
	return perf_counter_ns() / 1000;
}

const char *state_name(uint8_t state)
{
	static const char *names[] = {"initialising (hold still)", "tracking", "lost (reset to restart)"};
	return state < 3 ? names[state] : "?";
}

}  // namespace

LioModule::LioModule() : WorkItem("lio", wq_configurations::lio)
{
	_sweep.reserve(kMaxSweepPoints);
	_pending.reserve(kMaxSweepPoints);
}

LioModule::~LioModule()
{
	stop();
}

LioSettings LioModule::settings_from_params()
{
	using params::ParamId;
	LioSettings s;
	s.imu_position_m = {param_get<ParamId::LIO_IMU_POS_X>(), param_get<ParamId::LIO_IMU_POS_Y>(), param_get<ParamId::LIO_IMU_POS_Z>()};
	s.lidar_position_m = {param_get<ParamId::LIO_LID_POS_X>(), param_get<ParamId::LIO_LID_POS_Y>(), param_get<ParamId::LIO_LID_POS_Z>()};
	s.lidar_rotation = (Eigen::AngleAxisd(param_get<ParamId::LIO_LID_YAW>() * kDegToRad, Eigen::Vector3d::UnitZ())
			    * Eigen::AngleAxisd(param_get<ParamId::LIO_LID_PITCH>() * kDegToRad, Eigen::Vector3d::UnitY())
			    * Eigen::AngleAxisd(param_get<ParamId::LIO_LID_ROLL>() * kDegToRad, Eigen::Vector3d::UnitX()))
				   .toRotationMatrix();
	s.scan_leaf_m = param_get<ParamId::LIO_SCAN_LEAF>();
	s.max_update_points = static_cast<size_t>(param_get<ParamId::LIO_MAX_PTS>());
	s.map.resolution_m = param_get<ParamId::LIO_MAP_RES>();
	s.map.radius_m = param_get<ParamId::LIO_MAP_RAD>();
	s.max_iterations = param_get<ParamId::LIO_MAX_ITER>();
	s.point_sigma_m = param_get<ParamId::LIO_PT_STD>();
	s.degenerate_eigenvalue = param_get<ParamId::LIO_DEGEN>();
	return s;
}

int LioModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[lio] start takes no options");
		return kCommandUsage;
	}

	_enabled = param_get<params::ParamId::LIO_EN>() != 0;

	if (!_enabled) {
		console.print("lio: idle (LIO_EN 0)\n");
		return kCommandOk;
	}

	if (!_lio.configure(settings_from_params())) {
		console.error("[lio] LIO_* parameters are inconsistent (LIO_MAP_RES must divide the 0.5 m voxels into at most 8 cells)");
		return kCommandFailed;
	}

	_odometry_pub.advertise();
	_status_pub.advertise();
	const bool lidar_imu = param_get<params::ParamId::LIO_IMU_SRC>() == 1;
	_imu_sub = lidar_imu ? &_lidar_imu_sub : &_fc_imu_sub;
	_imu_clock_offset_us = param_get<params::ParamId::LIO_IMU_DT>();

	if (!_imu_sub->register_callback()) {
		console.error("[lio] cannot subscribe to %s", lidar_imu ? "sensor_imu_lidar" : "sensor_imu");
		return kCommandFailed;
	}

	return kCommandOk;
}

void LioModule::stop()
{
	_lidar_imu_sub.unregister_callback();
	_fc_imu_sub.unregister_callback();
	deinit();
}

int LioModule::status(Console &console)
{
	if (!_enabled) {
		console.print("idle (LIO_EN 0): vehicle_odometry comes from elsewhere\n");
		return kCommandOk;
	}

	if (!_lidar_seen.load()) {
		console.print("waiting for the first LiDAR sweep (sensor_lidar_points); until then vehicle_odometry comes from elsewhere\n");
	}

	console.print("%s, on %s\n", state_name(_shown_state.load()),
		      _imu_sub == &_lidar_imu_sub ? "the LiDAR's IMU (sensor_imu_lidar)" : "the flight controller's IMU (sensor_imu)");
	console.print("sweeps %llu, updated %llu, dropped %llu (IMU behind); odometry published %llu\n",
		      static_cast<unsigned long long>(_sweeps.load()), static_cast<unsigned long long>(_updates.load()),
		      static_cast<unsigned long long>(_dropped_sweeps.load()), static_cast<unsigned long long>(_published.load()));
	console.print("last sweep: %u planes, residual rms %.3f m, smallest eigenvalue %.1f, %.2f ms; map %u points\n",
		      _shown_residuals.load(), static_cast<double>(_shown_rms_m.load()), static_cast<double>(_shown_eigenvalue.load()),
		      static_cast<double>(_shown_scan_ms.load()), _shown_map_points.load());
	return kCommandOk;
}

int LioModule::custom_command(const CommandArgs &args, Console &console)
{
	if (args.size() == 1 && args[0] == "reset") {
		_reset_requested.store(true);  // taken by Run() on its own thread
		console.print("lio: reset, initialising again (hold the vehicle still)\n");
		return kCommandOk;
	}

	console.error("[lio] unknown command '%s' (lio start|stop|status|reset)", args.empty() ? "" : args[0].c_str());
	return kCommandUsage;
}

void LioModule::take_lidar()
{
	sensor_lidar_points_s packet{};

	while (_lidar_sub.update(packet)) {
		if (_sweep_started && packet.frame_index != _sweep_index) {
			// A new sweep begins: the last one is complete. One waits at most; an older one is dropped.
			if (!_pending.empty()) {
				_dropped_sweeps.fetch_add(1, std::memory_order_relaxed);
			}

			_pending.swap(_sweep);
			_pending_end_us = _pending.empty() ? 0 : _pending.back().time_us;
			_sweep.clear();
		}

		_sweep_index = packet.frame_index;
		_sweep_started = true;
		_lidar_seen = true;
		const int count = std::min<int>(packet.point_count, static_cast<int>(sizeof(packet.x_m) / sizeof(packet.x_m[0])));

		for (int i = 0; i < count && _sweep.size() < kMaxSweepPoints; i++) {
			_sweep.push_back({Eigen::Vector3f(packet.x_m[i], packet.y_m[i], packet.z_m[i]),
					  packet.timestamp_sample + packet.time_offset_ns[i] / 1000});
		}
	}
}

void LioModule::process_pending_sweep()
{
	if (_pending.empty()) {
		return;
	}

	const uint64_t started_ns = perf_counter_ns();
	const auto result = _lio.process_scan(_pending, _pending_end_us, &host_clock_us);

	if (result == LidarInertialOdometry::ScanResult::waiting_for_imu) {
		return;
	}

	_pending.clear();

	if (result == LidarInertialOdometry::ScanResult::not_initialised) {
		return;
	}

	_sweeps.fetch_add(1, std::memory_order_relaxed);
	const ScanReport &r = _lio.last_scan();
	_updates.fetch_add(r.updated ? 1 : 0, std::memory_order_relaxed);

	lio_status_s status{};
	status.timestamp = hrt_absolute_time();
	status.timestamp_sample = r.time_us;
	status.time_deskew_us = static_cast<float>(r.phase_us[0]);
	status.time_downsample_us = static_cast<float>(r.phase_us[1]);
	status.time_search_us = static_cast<float>(r.phase_us[2]);
	status.time_update_us = static_cast<float>(r.phase_us[3]);
	status.time_map_us = static_cast<float>(r.phase_us[4]);
	status.points_in = r.points_in;
	status.points_rejected = r.points_rejected;
	status.points_used = r.points_used;
	status.residuals = r.residuals;
	status.map_points = static_cast<uint32_t>(_lio.map().point_count());
	status.map_voxels = static_cast<uint32_t>(_lio.map().voxel_count());
	status.residual_rms_m = static_cast<float>(r.residual_rms_m);
	status.min_eigenvalue = static_cast<float>(r.min_eigenvalue);
	status.iterations = static_cast<uint8_t>(r.iterations);
	status.degenerate = r.degenerate;
	status.updated = r.updated;
	status.state = static_cast<uint8_t>(_lio.state());
	_status_pub.publish(status);

	_shown_map_points.store(status.map_points);
	_shown_residuals.store(r.residuals);
	_shown_rms_m.store(status.residual_rms_m);
	_shown_eigenvalue.store(status.min_eigenvalue);
	_shown_scan_ms.store(static_cast<float>(perf_counter_ns() - started_ns) * 1e-6f);
}

void LioModule::publish_odometry(uint64_t now_us)
{
	const OdometryEstimate e = _lio.odometry();

	if (e.time_us == 0) {
		return;  // initialising: nothing to say yet
	}

	vehicle_odometry_s out{};
	out.timestamp = now_us;
	out.timestamp_sample = e.time_us;

	for (int i = 0; i < 3; i++) {
		out.position_m[i] = static_cast<float>(e.position_m[i]);
		out.velocity_m_s[i] = static_cast<float>(e.velocity_m_s[i]);
		out.angular_velocity_rad_s[i] = static_cast<float>(e.body_rate_rad_s[i]);
		out.position_variance_m2[i] = static_cast<float>(e.position_variance_m2[i]);
		out.orientation_variance_rad2[i] = static_cast<float>(e.attitude_variance_rad2[i]);
		out.velocity_variance_m2_s2[i] = static_cast<float>(e.velocity_variance_m2_s2[i]);
	}

	out.q[0] = static_cast<float>(e.attitude.w());
	out.q[1] = static_cast<float>(e.attitude.x());
	out.q[2] = static_cast<float>(e.attitude.y());
	out.q[3] = static_cast<float>(e.attitude.z());
	out.valid = e.valid;
	_odometry_pub.publish(out);
	_published.fetch_add(1, std::memory_order_relaxed);
}

void LioModule::Run()
{
	if (_reset_requested.exchange(false)) {
		_lio.reset();
		_sweep.clear();
		_pending.clear();
		_sweep_started = false;
	}

	sensor_imu_s imu{};
	bool new_imu = false;

	while (_imu_sub->update(imu)) {
		const Eigen::Vector3d gyro(imu.gyro_rad_s[0], imu.gyro_rad_s[1], imu.gyro_rad_s[2]);
		const Eigen::Vector3d accel(imu.accel_m_s2[0], imu.accel_m_s2[1], imu.accel_m_s2[2]);
		const int64_t stamp = static_cast<int64_t>(imu.timestamp_sample) - _imu_clock_offset_us;
		new_imu = (stamp > 0 && _lio.add_imu({static_cast<uint64_t>(stamp), gyro, accel})) || new_imu;
	}

	take_lidar();
	process_pending_sweep();

	if (new_imu && _lidar_seen) {
		publish_odometry(hrt_absolute_time());
	}

	_shown_state.store(static_cast<uint8_t>(_lio.state()));
}

}  // namespace rfa::lio

namespace rfa
{

void rfa_register_lio(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"reset", "", "clear the map and initialise again (the vehicle standing still)"},
	};
	registry.add(ModuleDescriptor{.command = "lio",
		.description = "LiDAR-inertial odometry: vehicle_odometry from the LiDAR and the IMU (LIO_EN 1)",
		.custom_commands = kUsage,
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<lio::LioModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
