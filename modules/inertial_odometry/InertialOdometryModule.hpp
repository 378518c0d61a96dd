// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>

#include <module/ModuleBase.hpp>
#include <module/SettingsRejection.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <work_queue/WorkItem.hpp>

#include <inertial/InertialOdometry.hpp>

namespace rfa::inertial
{

/// `inertial_odometry`: strapdown navigation on vehicle_imu, held to vehicle_odometry while it
/// arrives, published as vehicle_odometry_inertial at the IMU rate. When the odometry stops, the
/// controller and commander fly on it (a landing on the IMU alone). Runs on hp_default whenever
/// vehicle_imu is published.
class InertialOdometryModule final : public ModuleBase, public WorkItem
{
public:
	InertialOdometryModule();
	~InertialOdometryModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;

private:
	static InertialOdometrySettings settings_from_params();
	void Run() override;
	void take_odometry();
	void publish(uint64_t now_us, uint64_t sample_us);
	void report_transitions(uint64_t now_us);

	InertialOdometry _filter;
	enum class Mode : uint8_t { waiting, anchored, dead_reckoning, invalid };
	Mode _mode{Mode::waiting};
	double _outage_s{0.0};  ///< length of the current or last stretch on the IMU alone
	// Read by `inertial_odometry status` on the shell thread.
	std::atomic<Mode> _shown_mode{Mode::waiting};
	std::atomic<float> _shown_dead_reckoning_s{0.0f};
	std::atomic<uint64_t> _published{0};
	std::atomic<uint64_t> _corrections{0};
	std::atomic<uint64_t> _refused{0};
	uint64_t _odometry_timeout_us{100000};

	uORB::SubscriptionCallbackWorkItem<vehicle_imu_s> _imu_sub{this, topic::vehicle_imu};
	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<parameter_update_s> _parameter_update_sub{topic::parameter_update};
	uORB::Publication<vehicle_odometry_s> _inertial_pub{topic::vehicle_odometry_inertial};
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
	SettingsRejection _rejection{"inertial_odometry"};
};

}  // namespace rfa::inertial
