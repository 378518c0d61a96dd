// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include <module/ModuleBase.hpp>
#include <module/SettingsRejection.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/esc_telemetry.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/sensor_imu.hpp>
#include <uORB/topics/vehicle_angular_acceleration.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <work_queue/WorkItem.hpp>

#include "processing/EscTelemetryDecoder.hpp"
#include "processing/ImuProcessor.hpp"

namespace rfa::sensors
{

/// `sensors`: raw IMU -> vehicle_imu + vehicle_angular_acceleration; ESC telemetry -> esc_status.
/// Runs on hp_default whenever sensor_imu or esc_telemetry is published.
class SensorsModule final : public ModuleBase, public WorkItem
{
public:
	SensorsModule();
	~SensorsModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;

private:
	static ImuProcessorParams imu_params_from_params();
	/// On parameter_update: the new filter cutoffs from the next sample, or the old ones and a warning.
	void apply_parameter_changes();
	void Run() override;
	void process_imu();
	void process_esc();

	ImuProcessor _imu;
	EscTelemetryDecoder _esc;
	// Counters read by `sensors status` on the shell thread.
	std::atomic<uint32_t> _imu_rejects_by_reason[4] {};
	std::atomic<uint64_t> _imu_published{0};
	std::atomic<uint64_t> _esc_published{0};
	uORB::Subscription<esc_status_s> _esc_status_sub{topic::esc_status};  ///< for `sensors status`

	uORB::SubscriptionCallbackWorkItem<sensor_imu_s> _imu_sub{this, topic::sensor_imu};
	uORB::SubscriptionCallbackWorkItem<esc_telemetry_s> _esc_sub{this, topic::esc_telemetry};
	uORB::Publication<vehicle_imu_s> _vehicle_imu_pub{topic::vehicle_imu};
	uORB::Publication<vehicle_angular_acceleration_s> _angular_acceleration_pub{topic::vehicle_angular_acceleration};
	uORB::Publication<esc_status_s> _esc_status_pub{topic::esc_status};
	uORB::Subscription<parameter_update_s> _parameter_update_sub{topic::parameter_update};
	SettingsRejection _rejection{"sensors"};
};

}  // namespace rfa::sensors
