// SPDX-License-Identifier: MIT
#include "InertialOdometryModule.hpp"

#include <cmath>
#include <cstdio>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>

namespace rfa::inertial
{

namespace
{

// Without an odometry sample for this long the module says it is dead reckoning (status and a
// log message); the controller and commander judge freshness with their own timeouts.
constexpr uint64_t kOdometryLost_us = 100000;

// Coarse error growth on the IMU alone, at the residual bias levels the filter reaches:
// 0.02 m/s^2 of acceleration and 0.5 mrad/s of rate.
constexpr double kResidualAccel_m_s2 = 0.02;
constexpr double kResidualRate_rad_s = 5e-4;

const char *to_string(uint8_t mode)
{
	static const char *names[] = {"waiting for the first odometry", "held to the odometry", "dead reckoning on the IMU",
				      "invalid (dead reckoning too long)"};
	return mode < 4 ? names[mode] : "?";
}

}  // namespace

InertialOdometryModule::InertialOdometryModule() : WorkItem("inertial_odometry", wq_configurations::hp_default) {}

InertialOdometryModule::~InertialOdometryModule()
{
	stop();
}

InertialOdometrySettings InertialOdometryModule::settings_from_params()
{
	using params::ParamId;
	InertialOdometrySettings settings;
	settings.position_bandwidth_rad_s = param_get<ParamId::INAV_W_POS>();
	settings.attitude_bandwidth_rad_s = param_get<ParamId::INAV_W_ATT>();
	settings.max_dead_reckoning_s = param_get<ParamId::INAV_DR_MAX>();
	settings.imu_position_m = Eigen::Vector3d(param_get<ParamId::INAV_IMU_POS_X>(), param_get<ParamId::INAV_IMU_POS_Y>(),
					      param_get<ParamId::INAV_IMU_POS_Z>());
	return settings;
}

int InertialOdometryModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[inertial_odometry] start takes no options");
		return kCommandUsage;
	}

	const InertialOdometrySettings settings = settings_from_params();
	std::string reason;

	if (!settings.valid(&reason) || !_filter.configure(settings)) {
		console.error("[inertial_odometry] INAV_* parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	_inertial_pub.advertise();
	_log_pub.advertise();
	_rejection.advertise();

	if (!_imu_sub.register_callback()) {
		console.error("[inertial_odometry] cannot subscribe to vehicle_imu");
		return kCommandFailed;
	}

	return kCommandOk;
}

void InertialOdometryModule::stop()
{
	_imu_sub.unregister_callback();
	deinit();
}

int InertialOdometryModule::status(Console &console)
{
	const Mode mode = _shown_mode.load();
	console.print("%s", to_string(static_cast<uint8_t>(mode)));

	if (mode == Mode::dead_reckoning || mode == Mode::invalid) {
		console.print(" for %.2f s", static_cast<double>(_shown_dead_reckoning_s.load()));
	}

	console.print("\npublished %llu, odometry corrections %llu, inputs refused %llu\n",
		      static_cast<unsigned long long>(_published.load()), static_cast<unsigned long long>(_corrections.load()),
		      static_cast<unsigned long long>(_refused.load()));
	_rejection.print(console);
	return kCommandOk;
}

void InertialOdometryModule::take_odometry()
{
	vehicle_odometry_s odometry{};

	while (_odometry_sub.update(odometry)) {
		if (!odometry.valid) {
			continue;
		}

		const Eigen::Vector3d position(odometry.position_m[0], odometry.position_m[1], odometry.position_m[2]);
		const Eigen::Vector3d velocity(odometry.velocity_m_s[0], odometry.velocity_m_s[1], odometry.velocity_m_s[2]);
		const Eigen::Quaterniond attitude(odometry.q[0], odometry.q[1], odometry.q[2], odometry.q[3]);

		if (_filter.correct(odometry.timestamp_sample, position, velocity, attitude)) {
			_corrections.fetch_add(1, std::memory_order_relaxed);

		} else {
			_refused.fetch_add(1, std::memory_order_relaxed);
		}
	}
}

void InertialOdometryModule::Run()
{
	if (_parameter_update_sub.updated()) {
		parameter_update_s update{};
		_parameter_update_sub.copy(update);
		std::string reason;
		const InertialOdometrySettings settings = settings_from_params();

		if (!settings.valid(&reason) || !_filter.configure(settings)) {
			_rejection.report(reason, hrt_absolute_time());
		}
	}

	vehicle_imu_s imu{};

	while (_imu_sub.update(imu)) {
		// Odometry first: a sample it measured before this IMU sample corrects the past state.
		take_odometry();

		const Eigen::Vector3d accel(imu.accel_m_s2[0], imu.accel_m_s2[1], imu.accel_m_s2[2]);
		const Eigen::Vector3d gyro(imu.gyro_rad_s[0], imu.gyro_rad_s[1], imu.gyro_rad_s[2]);

		if (!_filter.predict(imu.timestamp_sample, imu.dt_s, accel, gyro)) {
			if (_filter.initialised()) {
				_refused.fetch_add(1, std::memory_order_relaxed);
			}

			continue;
		}

		const uint64_t now = hrt_absolute_time();
		report_transitions(now);
		publish(now, imu.timestamp_sample);
	}
}

void InertialOdometryModule::report_transitions(uint64_t now_us)
{
	const double dead_reckoning_s = _filter.dead_reckoning_s(now_us);
	const Mode mode = !_filter.valid(now_us) ? Mode::invalid
			  : dead_reckoning_s * 1e6 > kOdometryLost_us ? Mode::dead_reckoning : Mode::anchored;
	_shown_dead_reckoning_s.store(static_cast<float>(dead_reckoning_s));

	if (mode == _mode) {
		if (mode != Mode::anchored) {
			_outage_s = dead_reckoning_s;
		}

		return;
	}

	log_message_s message{};
	message.timestamp = now_us;
	message.severity = mode == Mode::anchored ? log_message_s::LEVEL_INFO : log_message_s::LEVEL_WARNING;

	if (mode == Mode::anchored && _mode != Mode::waiting) {
		std::snprintf(message.text, sizeof(message.text), "inertial_odometry: odometry back after %.2f s on the IMU alone",
			      _outage_s);

	} else {
		std::snprintf(message.text, sizeof(message.text), "inertial_odometry: %s", to_string(static_cast<uint8_t>(mode)));
	}

	if (_mode != Mode::waiting || mode != Mode::anchored) {
		_log_pub.publish(message);
	}

	_mode = mode;
	_shown_mode.store(mode);
}

void InertialOdometryModule::publish(uint64_t now_us, uint64_t sample_us)
{
	const InertialState &s = _filter.state();
	const double t = _filter.dead_reckoning_s(now_us);
	vehicle_odometry_s out{};
	out.timestamp = now_us;
	out.timestamp_sample = sample_us;

	for (int i = 0; i < 3; i++) {
		out.position_m[i] = static_cast<float>(s.position_m[i]);
		out.velocity_m_s[i] = static_cast<float>(s.velocity_m_s[i]);
		out.angular_velocity_rad_s[i] = static_cast<float>(s.angular_velocity_rad_s[i]);
		out.position_variance_m2[i] = static_cast<float>(std::pow(0.5 * kResidualAccel_m_s2 * t * t, 2));
		out.velocity_variance_m2_s2[i] = static_cast<float>(std::pow(kResidualAccel_m_s2 * t, 2));
		out.orientation_variance_rad2[i] = static_cast<float>(std::pow(kResidualRate_rad_s * t, 2));
	}

	out.q[0] = static_cast<float>(s.attitude.w());
	out.q[1] = static_cast<float>(s.attitude.x());
	out.q[2] = static_cast<float>(s.attitude.y());
	out.q[3] = static_cast<float>(s.attitude.z());
	out.valid = _filter.valid(now_us);
	_inertial_pub.publish(out);
	_published.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace rfa::inertial

namespace rfa
{

void rfa_register_inertial_odometry(ModuleRegistry &registry)
{
	registry.add(ModuleDescriptor{.command = "inertial_odometry",
		.description = "IMU dead reckoning held to the odometry: what the vehicle lands on when the odometry drops out",
		.custom_commands = {},
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<inertial::InertialOdometryModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
