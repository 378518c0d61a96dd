// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include <module/ModuleBase.hpp>
#include <module/SettingsRejection.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/vehicle_angular_acceleration.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include <fdd/FailureDetector.hpp>
#include <fdd/FixedTimeDetector.hpp>
#include <vehicle_model/VehicleModel.hpp>

namespace rfa::fdd
{

/// `fdd`: the composite failure detector at 200 Hz on rate_ctrl, ahead of the NMPC in the same
/// tick. Publishes rotor_failure_status every tick (and at once on a change) and a log message on
/// every detection; resets on disarm and on `fdd reset`.
class FddModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	FddModule();
	~FddModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;
	int custom_command(const CommandArgs &args, Console &console) override;

private:
	void Run() override;
	static DetectorSettings detector_settings_from_params(const VehicleModel &vehicle);
	/// On parameter_update: the new thresholds from the next tick, or the old ones and a warning.
	void apply_parameter_changes(uint64_t now_us);
	bool gather(DetectorInput &input);
	void publish(uint64_t now_us, uint64_t sample_us);
	void announce(uint64_t now_us);

	FailureDetector _composite;
	FixedTimeDetector _fixed_time;      ///< the FixedA baseline (FDD_METHOD 1), for benchmarks
	RotorFailureDetector *_detector{&_composite};
	uint8_t _method{0};                 ///< rotor_failure_status METHOD_*
	std::atomic<bool> _reset_requested{false};
	bool _was_armed{false};
	std::array<RotorState, 4> _announced{};
	VehicleModel _vehicle{};
	SettingsRejection _rejection{"fdd"};

	uORB::Subscription<vehicle_imu_s> _imu_sub{topic::vehicle_imu};
	uORB::Subscription<vehicle_angular_acceleration_s> _angular_acceleration_sub{topic::vehicle_angular_acceleration};
	uORB::Subscription<esc_status_s> _esc_sub{topic::esc_status};
	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<actuator_motors_s> _motors_sub{topic::actuator_motors};
	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};
	uORB::Subscription<rotor_failure_status_s> _published_sub{topic::rotor_failure_status};  ///< for `fdd status`
	uORB::Subscription<rotor_failure_status_s> _oracle_sub{topic::rotor_failure_oracle};
	uORB::Subscription<parameter_update_s> _parameter_update_sub{topic::parameter_update};
	uORB::Publication<rotor_failure_status_s> _failure_pub{topic::rotor_failure_status};
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
};

}  // namespace rfa::fdd
