// SPDX-License-Identifier: MIT
#include "FddModule.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>
#include <timing/SampleTiming.hpp>
#include <vehicle_model/params/VehicleParams.hpp>

namespace rfa::fdd
{

namespace
{

constexpr uint32_t kInterval_us = 5000;  // 200 Hz
constexpr double kRate_hz = 1e6 / kInterval_us;
// Inputs older than this are not used: a few periods of each publisher.
constexpr uint64_t kImuMaxAge_us = 50000;
constexpr uint64_t kEscMaxAge_us = 50000;
constexpr uint64_t kOdometryMaxAge_us = 50000;

uint8_t message_state(RotorState state)
{
	switch (state) {
	case RotorState::ok: return rotor_failure_status_s::STATE_OK;

	case RotorState::motor_failed: return rotor_failure_status_s::STATE_MOTOR_FAILED;

	case RotorState::propeller_failed: return rotor_failure_status_s::STATE_PROPELLER_FAILED;

	case RotorState::degraded: return rotor_failure_status_s::STATE_DEGRADED;

	case RotorState::esc_offline: return rotor_failure_status_s::STATE_ESC_OFFLINE;
	}

	return rotor_failure_status_s::STATE_OK;
}

FlightPhase phase_of(uint8_t phase)
{
	switch (phase) {
	case vehicle_status_s::PHASE_TAKEOFF: return FlightPhase::takeoff;

	case vehicle_status_s::PHASE_FLYING: return FlightPhase::flying;

	case vehicle_status_s::PHASE_LANDING: return FlightPhase::landing;

	default: return FlightPhase::landed;
	}
}

}  // namespace

FddModule::FddModule() : ScheduledWorkItem("fdd", wq_configurations::rate_ctrl) {}

FddModule::~FddModule()
{
	stop();
}

DetectorSettings FddModule::detector_settings_from_params(const VehicleModel &vehicle)
{
	using params::ParamId;
	DetectorSettings settings;
	settings.motor_index_threshold = param_get<ParamId::FDD_GAMMA_M>();
	settings.motor_min_command_rpm = param_get<ParamId::FDD_MOT_MINRPM>();
	settings.motor_confirm_s = param_get<ParamId::FDD_MOT_CONF>();
	settings.response_threshold = param_get<ParamId::FDD_RESP_GAMMA>();
	settings.response_confirm_s = param_get<ParamId::FDD_RESP_CONF>();
	settings.motor_time_constant_tolerance = param_get<ParamId::FDD_MOT_TAU_TOL>();
	settings.propeller_threshold = param_get<ParamId::FDD_GAMMA_P>();
	settings.propeller_isolation = param_get<ParamId::FDD_PROP_ISO>();
	settings.propeller_min_thrust_n = param_get<ParamId::FDD_PROP_MIN_T>();
	settings.propeller_confirm_s = param_get<ParamId::FDD_PROP_CONF>();
	settings.degraded_threshold = param_get<ParamId::FDD_DEGR_GAMMA>();
	settings.degraded_confirm_s = param_get<ParamId::FDD_DEGR_CONF>();
	settings.observer_cutoff_hz = param_get<ParamId::FDD_OBS_CUTOFF>();
	settings.bias_time_constant_s = param_get<ParamId::FDD_BIAS_TAU>();
	settings.takeoff_angular_threshold_rad_s2 = param_get<ParamId::FDD_TKO_ALPHA>();
	settings.takeoff_relative_threshold = param_get<ParamId::FDD_TKO_REL>();
	settings.takeoff_acceleration_threshold_m_s2 = param_get<ParamId::FDD_TKO_ACC>();
	settings.takeoff_confirm_s = param_get<ParamId::FDD_TKO_CONF>();
	settings.motor_time_constant_s = vehicle.motor_time_constant_s;
	settings.rpm_max = vehicle.rpm_max;
	return settings;
}

int FddModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[fdd] start takes no options");
		return kCommandUsage;
	}

	using params::ParamId;
	const VehicleModel vehicle = vehicle_model_from_params();
	std::string reason;

	if (!vehicle.valid(&reason)) {
		console.error("[fdd] vehicle parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	_vehicle = vehicle;
	ObserverModel model{rigid_body_params(vehicle)};
	// The expected angular acceleration goes through the filter the sensors module applies to the measured one.
	// The sensors filter at 333 Hz and may cut above this module's Nyquist frequency; such a filter's
	// lag is under a millisecond, so its copy here is bounded just below 100 Hz.
	const double highest_hz = 0.45 * kRate_hz;
	model.angular_acceleration_cutoff_hz = std::min<double>(param_get<ParamId::SENS_AACC_CUTOFF>(), highest_hz);
	model.specific_force_cutoff_hz = std::min<double>(param_get<ParamId::SENS_ACC_CUTOFF>(), highest_hz);
	const DetectorSettings settings = detector_settings_from_params(vehicle);

	if (!settings.valid(&reason)) {
		console.error("[fdd] FDD_* parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	if (!_composite.configure(settings, model, kRate_hz)) {
		console.error("[fdd] FDD_OBS_CUTOFF must stay below %.0f Hz", kRate_hz / 2);
		return kCommandFailed;
	}

	FixedTimeSettings fixed_time;
	fixed_time.bandwidth_rad_s = param_get<ParamId::FDD_FXT_BW>();
	fixed_time.loss_threshold = settings.propeller_threshold;
	fixed_time.confirm_s = settings.propeller_confirm_s;
	fixed_time.force_cutoff_hz = settings.observer_cutoff_hz;
	fixed_time.motor_time_constant_s = vehicle.motor_time_constant_s;

	if (!_fixed_time.configure(fixed_time, model, kRate_hz)) {
		console.error("[fdd] invalid FDD_FXT_BW");
		return kCommandFailed;
	}

	const int method = param_get<ParamId::FDD_METHOD>();
	_method = method == 1 ? rotor_failure_status_s::METHOD_FIXED_TIME_OBSERVER
		  : method == 2 ? rotor_failure_status_s::METHOD_ORACLE : rotor_failure_status_s::METHOD_COMPOSITE;
	_detector = method == 1 ? static_cast<RotorFailureDetector *>(&_fixed_time) : &_composite;

	_failure_pub.advertise();
	_log_pub.advertise();
	_rejection.advertise();
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

void FddModule::apply_parameter_changes(uint64_t now_us)
{
	std::string reason;

	// FDD_OBS_CUTOFF and FDD_BIAS_TAU need a restart (their reboot flag): the running filters stay.
	DetectorSettings settings = detector_settings_from_params(_vehicle);
	settings.observer_cutoff_hz = _composite.settings().observer_cutoff_hz;
	settings.bias_time_constant_s = _composite.settings().bias_time_constant_s;

	if (_composite.set_thresholds(settings, &reason)) {
		return;
	}

	_rejection.report(reason, now_us);
}

void FddModule::stop()
{
	ScheduleClear();
	deinit();
}

int FddModule::status(Console &console)
{
	rotor_failure_status_s s{};

	if (!_published_sub.copy(s)) {
		console.print("method: composite, no status published yet\n");
		return kCommandOk;
	}

	const char *states[] = {"ok", "motor failed", "propeller failed", "degraded", "esc offline"};
	const char *detectors[] = {"-", "motor index", "propeller observer", "takeoff", "oracle", "motor response",
				   "fixed-time observer"};
	console.print("method: %s\n", s.method == rotor_failure_status_s::METHOD_FIXED_TIME_OBSERVER
		      ? "FixedA baseline (fixed-time fault observer on the commanded thrusts)"
		      : s.method == rotor_failure_status_s::METHOD_ORACLE ? "oracle (the simulator's truth, SITL tests)"
		      : "composite (motor index, motor response, propeller observer, takeoff index)");
	_rejection.print(console);

	console.print("rotor  state              M_i     P_i     loss   detector             time [s]\n");

	for (int i = 0; i < 4; i++) {
		char time[24] = "-";

		if (s.detection_time_us[i] > 0) {
			std::snprintf(time, sizeof(time), "%.3f", s.detection_time_us[i] * 1e-6);
		}

		console.print("%-6d %-18s %6.3f  %6.3f  %5.2f   %-20s %s\n", i, states[std::min<int>(s.state[i], 4)],
			      static_cast<double>(s.motor_index[i]), static_cast<double>(s.propeller_index[i]),
			      static_cast<double>(s.thrust_loss_estimate[i]), detectors[std::min<int>(s.detector[i], 6)], time);
	}

	return kCommandOk;
}

int FddModule::custom_command(const CommandArgs &args, Console &console)
{
	if (args.size() == 1 && args[0] == "reset") {
		_reset_requested.store(true);  // taken by Run() on its own thread
		console.print("fdd: detections cleared\n");
		return kCommandOk;
	}

	console.error("[fdd] unknown command '%s' (fdd start|stop|status|reset)", args.empty() ? "" : args[0].c_str());
	return kCommandUsage;
}

bool FddModule::gather(DetectorInput &in)
{
	const uint64_t now = in.time_us;
	vehicle_imu_s imu{};
	vehicle_angular_acceleration_s angular{};
	esc_status_s esc{};
	vehicle_odometry_s odometry{};
	actuator_motors_s motors{};
	vehicle_status_s status{};
	_status_sub.copy(status);
	in.armed = status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
	in.phase = phase_of(status.flight_phase);

	using timing::fresh;

	if (!_imu_sub.copy(imu) || !_angular_acceleration_sub.copy(angular) || !_esc_sub.copy(esc) || !_odometry_sub.copy(odometry)
	    || !_motors_sub.copy(motors) || !fresh(imu.timestamp, now, kImuMaxAge_us) || !fresh(esc.timestamp, now, kEscMaxAge_us)
	    || !fresh(odometry.timestamp, now, kOdometryMaxAge_us) || !odometry.valid) {
		return false;
	}

	in.sample_time_us = imu.timestamp;

	for (int i = 0; i < 4; i++) {
		in.command_rpm[i] = motors.rpm_setpoint[i];
		in.command_thrust_n[i] = motors.thrust_setpoint_n[i];
		in.measured_rpm[i] = esc.rpm[i];
		in.attitude[i] = odometry.q[i];
	}

	for (int i = 0; i < 3; i++) {
		in.specific_force_m_s2[i] = imu.accel_m_s2[i];
		in.angular_acceleration_rad_s2[i] = angular.xyz_rad_s2[i];
		in.angular_velocity_rad_s[i] = imu.gyro_rad_s[i];
		in.velocity_m_s[i] = odometry.velocity_m_s[i];
	}

	in.position_z_m = odometry.position_m[2];
	in.esc_online_mask = esc.online_mask;
	return true;
}

void FddModule::publish(uint64_t now_us, uint64_t sample_us)
{
	if (_method == rotor_failure_status_s::METHOD_ORACLE) {
		rotor_failure_status_s oracle{};

		if (!_oracle_sub.copy(oracle)) {
			oracle.failed_rotor = rotor_failure_status_s::NO_ROTOR;
		}

		oracle.timestamp = now_us;
		oracle.method = rotor_failure_status_s::METHOD_ORACLE;
		_failure_pub.publish(oracle);
		return;
	}

	rotor_failure_status_s s{};
	s.timestamp = now_us;
	s.timestamp_sample = sample_us;
	s.method = _method;
	s.failed_rotor = _detector->failed_rotor() >= 0 ? static_cast<uint8_t>(_detector->failed_rotor()) : rotor_failure_status_s::NO_ROTOR;

	for (int i = 0; i < 4; i++) {
		const RotorReport &r = _detector->rotors()[i];
		s.state[i] = message_state(r.state);
		s.detector[i] = static_cast<uint8_t>(r.detector);
		s.detection_time_us[i] = r.detection_time_us;
		s.motor_index[i] = static_cast<float>(r.motor_index);
		s.propeller_index[i] = static_cast<float>(r.propeller_index);
		s.thrust_loss_estimate[i] = static_cast<float>(r.thrust_loss);
	}

	_failure_pub.publish(s);
}

void FddModule::announce(uint64_t now_us)
{
	for (int i = 0; i < 4; i++) {
		const RotorReport &r = _detector->rotors()[i];

		if (r.state == _announced[i]) {
			continue;
		}

		_announced[i] = r.state;

		if (r.state == RotorState::ok) {
			continue;
		}

		log_message_s message{};
		message.timestamp = now_us;
		message.severity = r.state == RotorState::degraded || r.state == RotorState::esc_offline ? log_message_s::LEVEL_WARNING
				   : log_message_s::LEVEL_ERROR;
		std::snprintf(message.text, sizeof(message.text), "fdd: rotor %d %s (%s, M %.2f, P %.2f) at %.3f s", i,
			      to_string(r.state), to_string(r.detector), r.motor_index, r.propeller_index, r.detection_time_us * 1e-6);
		_log_pub.publish(message);
	}
}

void FddModule::Run()
{
	DetectorInput input;
	input.time_us = hrt_absolute_time();

	if (_parameter_update_sub.updated()) {
		parameter_update_s update{};
		_parameter_update_sub.copy(update);
		apply_parameter_changes(input.time_us);
	}

	const bool complete = gather(input);

	// Latched until disarm or `fdd reset`.
	if (_reset_requested.exchange(false) || (_was_armed && !input.armed)) {
		_detector->reset();
		_announced = {};
	}

	_was_armed = input.armed;

	if (complete) {
		_detector->update(input);
	}

	publish(input.time_us, complete ? input.sample_time_us : 0);

	if (_detector->take_new_detection()) {
		announce(input.time_us);
	}
}

}  // namespace rfa::fdd

namespace rfa
{

void rfa_register_fdd(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"reset", "", "clear the latched detections"},
	};
	registry.add(ModuleDescriptor{.command = "fdd",
		.description = "rotor failure detection (motor index, propeller observer, takeoff index)",
		.custom_commands = kUsage,
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<fdd::FddModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
