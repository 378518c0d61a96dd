// SPDX-License-Identifier: MIT
#include "SensorsModule.hpp"

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>

#include <cstdio>

namespace rfa::sensors
{

SensorsModule::SensorsModule() : WorkItem("sensors", wq_configurations::hp_default) {}

SensorsModule::~SensorsModule()
{
	stop();
}

int SensorsModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[sensors] start takes no options");
		return kCommandUsage;
	}

	using params::ParamId;
	const ImuProcessorParams imu = imu_params_from_params();
	std::string reason;

	if (!imu.valid(&reason)) {
		console.error("[sensors] SENS_* parameters: %s (SENS_IMU_RATE %.1f Hz)", reason.c_str(), imu.sample_rate_hz);
		return kCommandFailed;
	}

	_imu.configure(imu);
	_esc.configure(static_cast<uint32_t>(param_get<ParamId::VEH_MOT_POLES>()),
		       static_cast<uint64_t>(param_get<ParamId::SENS_ESC_TOUT>()) * 1000);
	_vehicle_imu_pub.advertise();
	_rejection.advertise();
	_angular_acceleration_pub.advertise();
	_esc_status_pub.advertise();

	if (!_imu_sub.register_callback() || !_esc_sub.register_callback()) {
		console.error("[sensors] cannot subscribe");
		return kCommandFailed;
	}

	return kCommandOk;
}

ImuProcessorParams SensorsModule::imu_params_from_params()
{
	using params::ParamId;
	ImuProcessorParams imu;
	imu.sample_rate_hz = param_get<ParamId::SENS_IMU_RATE>();
	imu.accel_cutoff_hz = param_get<ParamId::SENS_ACC_CUTOFF>();
	imu.gyro_cutoff_hz = param_get<ParamId::SENS_GYR_CUTOFF>();
	imu.angular_acceleration_cutoff_hz = param_get<ParamId::SENS_AACC_CUTOFF>();
	return imu;
}

void SensorsModule::apply_parameter_changes()
{
	// SENS_IMU_RATE and SENS_AACC_CUTOFF need a restart (their reboot flag; the failure detector
	// filters its expected angular acceleration with the same cutoff from its start).
	ImuProcessorParams imu = imu_params_from_params();
	imu.sample_rate_hz = _imu.params().sample_rate_hz;
	imu.angular_acceleration_cutoff_hz = _imu.params().angular_acceleration_cutoff_hz;
	std::string reason;

	if (_imu.set_params(imu, &reason)) {
		return;
	}

	_rejection.report(reason, hrt_absolute_time());
}

void SensorsModule::stop()
{
	_imu_sub.unregister_callback();
	_esc_sub.unregister_callback();
	deinit();
}

int SensorsModule::status(Console &console)
{
	console.print("vehicle_imu published %llu, raw samples refused: not finite %u, out of range %u, not newer %u\n",
		      static_cast<unsigned long long>(_imu_published.load()), _imu_rejects_by_reason[1].load(),
		      _imu_rejects_by_reason[2].load(), _imu_rejects_by_reason[3].load());
	_rejection.print(console);

	esc_status_s esc{};
	_esc_status_sub.copy(esc);
	console.print("esc_status published %llu\nESC  online  rpm      frame errors\n", static_cast<unsigned long long>(_esc_published.load()));

	for (int i = 0; i < EscTelemetryDecoder::kEscCount; i++) {
		console.print("%3d  %-6s  %7.0f  %u\n", i, (esc.online_mask >> i) & 1 ? "yes" : "no", static_cast<double>(esc.rpm[i]),
			      esc.frame_error_count[i]);
	}

	return kCommandOk;
}

void SensorsModule::Run()
{
	if (_parameter_update_sub.updated()) {
		parameter_update_s update{};
		_parameter_update_sub.copy(update);
		apply_parameter_changes();
	}

	process_imu();
	process_esc();
}

void SensorsModule::process_imu()
{
	sensor_imu_s raw{};

	while (_imu_sub.update(raw)) {
		const Eigen::Vector3d accel(raw.accel_m_s2[0], raw.accel_m_s2[1], raw.accel_m_s2[2]);
		const Eigen::Vector3d gyro(raw.gyro_rad_s[0], raw.gyro_rad_s[1], raw.gyro_rad_s[2]);
		ImuOutput out{};
		const ImuReject reject = _imu.update(raw.timestamp_sample, accel, gyro, out);

		if (reject != ImuReject::none) {
			_imu_rejects_by_reason[static_cast<int>(reject)].fetch_add(1, std::memory_order_relaxed);
			continue;
		}

		vehicle_imu_s imu{};
		imu.timestamp = hrt_absolute_time();
		imu.timestamp_sample = raw.timestamp_sample;
		vehicle_angular_acceleration_s angular{};
		angular.timestamp = imu.timestamp;
		angular.timestamp_sample = raw.timestamp_sample;

		for (int i = 0; i < 3; i++) {
			imu.accel_m_s2[i] = static_cast<float>(out.accel_m_s2[i]);
			imu.gyro_rad_s[i] = static_cast<float>(out.gyro_rad_s[i]);
			angular.xyz_rad_s2[i] = static_cast<float>(out.angular_acceleration_rad_s2[i]);
		}

		imu.dt_s = static_cast<float>(out.dt_s);
		imu.rejected_count = _imu.rejected_count();
		_vehicle_imu_pub.publish(imu);
		_angular_acceleration_pub.publish(angular);
		_imu_published.fetch_add(1, std::memory_order_relaxed);
	}
}

void SensorsModule::process_esc()
{
	esc_telemetry_s telemetry{};
	bool received = false;

	while (_esc_sub.update(telemetry)) {
		for (int i = 0; i < EscTelemetryDecoder::kEscCount; i++) {
			if ((telemetry.received_mask >> i) & 1) {
				_esc.update(i, telemetry.telemetry_word[i], telemetry.timestamp_sample[i]);
			}
		}

		received = true;
	}

	if (!received) {
		return;
	}

	esc_status_s status{};
	status.timestamp = hrt_absolute_time();
	status.esc_count = EscTelemetryDecoder::kEscCount;
	status.online_mask = _esc.online_mask(status.timestamp);

	for (int i = 0; i < EscTelemetryDecoder::kEscCount; i++) {
		status.rpm[i] = static_cast<float>(_esc.rpm(i));
		status.timestamp_sample[i] = _esc.last_sample_us(i);
		status.frame_error_count[i] = _esc.error_count(i);
	}

	_esc_status_pub.publish(status);
	_esc_published.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace rfa::sensors

namespace rfa
{

void rfa_register_sensors(ModuleRegistry &registry)
{
	registry.add(ModuleDescriptor{.command = "sensors",
		.description = "IMU filtering, angular acceleration and ESC telemetry decoding",
		.custom_commands = {},
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<sensors::SensorsModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
