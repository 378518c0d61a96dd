// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <vector>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/lio_status.hpp>
#include <uORB/topics/sensor_imu.hpp>
#include <uORB/topics/sensor_lidar_points.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <work_queue/WorkItem.hpp>

#include <lio/LidarInertialOdometry.hpp>

namespace rfa::lio
{

/// `lio`: LiDAR-inertial odometry on sensor_lidar_points and sensor_imu, published as
/// vehicle_odometry at the IMU rate and lio_status per sweep. Runs on wq:lio, woken by the IMU;
/// idle unless LIO_EN is 1.
class LioModule final : public ModuleBase, public WorkItem
{
public:
	LioModule();
	~LioModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;
	int custom_command(const CommandArgs &args, Console &console) override;

private:
	static LioSettings settings_from_params();
	void Run() override;
	void take_lidar();
	void process_pending_sweep();
	void publish_odometry(uint64_t now_us);

	LidarInertialOdometry _lio;
	std::vector<LidarPoint> _sweep;    ///< the sweep being received
	std::vector<LidarPoint> _pending;  ///< the last complete sweep, until the IMU reaches its end
	uint64_t _pending_end_us{0};
	uint32_t _sweep_index{0};
	bool _sweep_started{false};
	std::atomic<bool> _lidar_seen{false};  // no LiDAR, no odometry from here: another source may publish it
	bool _enabled{false};
	std::atomic<bool> _reset_requested{false};

	// Read by `lio status` on the shell thread.
	std::atomic<uint8_t> _shown_state{0};
	std::atomic<uint64_t> _sweeps{0}, _updates{0}, _dropped_sweeps{0}, _published{0};
	std::atomic<uint32_t> _shown_map_points{0}, _shown_residuals{0};
	std::atomic<float> _shown_rms_m{0.0f}, _shown_eigenvalue{0.0f}, _shown_scan_ms{0.0f};

	/// The IMU the estimator runs on (LIO_IMU_SRC): only one of the two wakes the module.
	uORB::SubscriptionCallbackWorkItem<sensor_imu_s> _lidar_imu_sub{this, topic::sensor_imu_lidar};
	uORB::SubscriptionCallbackWorkItem<sensor_imu_s> _fc_imu_sub{this, topic::sensor_imu};
	uORB::SubscriptionCallbackWorkItem<sensor_imu_s> *_imu_sub{&_lidar_imu_sub};
	int64_t _imu_clock_offset_us{0};
	uORB::Subscription<sensor_lidar_points_s> _lidar_sub{topic::sensor_lidar_points};
	uORB::Publication<vehicle_odometry_s> _odometry_pub{topic::vehicle_odometry};
	uORB::Publication<lio_status_s> _status_pub{topic::lio_status};
};

}  // namespace rfa::lio
