// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <span>
#include <vector>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/planner_map_cells.hpp>
#include <uORB/topics/planner_mission.hpp>
#include <uORB/topics/planner_path.hpp>
#include <uORB/topics/planner_status.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/sensor_lidar_points.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_command.hpp>
#include <uORB/topics/vehicle_command_ack.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include "GlobalMapper.hpp"

#include <map/LocalOccupancyGrid.hpp>
#include <map/MovingObstacleTracker.hpp>
#include <planning/LocalPlanner.hpp>
#include <planning/MissionProgress.hpp>
#include <planning/PoseHistory.hpp>

namespace rfa::planner
{

/// `planner`: maps the LiDAR frames into the local grid and flies the commander's missions by
/// planned trajectories (the `trajectory` topic) while the commander is in the mission mode. Replans
/// on a new waypoint, when an obstacle enters the trajectory's tube, when a rotor failure is
/// reported (post-failure limits from then on), and while the goal lies beyond the horizon; without
/// a safe trajectory it brakes to a hover and says so.
class PlannerModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	PlannerModule();
	~PlannerModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;
	int custom_command(const CommandArgs &args, Console &console) override;

private:
	struct Limits {
		DynamicLimits normal;
		DynamicLimits failure;
	};

	void Run() override;
	void take_odometry();
	void take_lidar();
	void insert_frame(uint64_t now_us);
	/// Tracks the frame's objects and marks the sweep of the moving ones in the local grid.
	void predict_moving_obstacles(uint64_t now_us, const Eigen::Vector3d &position_m);
	void take_global_path();
	void publish_map_changes(uint64_t now_us);
	void publish_path(uORB::Publication<planner_path_s> &pub, std::span<const Eigen::Vector3d> path, uint32_t sequence, uint64_t now_us);
	int map_command(const CommandArgs &args, Console &console);
	void answer_commands(uint64_t now_us);
	void follow_mission(uint64_t now_us);
	uint8_t replan_trigger(uint64_t now_us);
	void replan(uint64_t now_us, uint8_t reason);
	void publish_trajectory(const trajectory::PolynomialTrajectory &t, uint64_t now_us);
	void publish_status(uint64_t now_us);
	void report(uint8_t severity, const char *text, uint64_t now_us);
	static LocalPlannerSettings settings_from_params();
	static Limits limits_from_params();

	LocalOccupancyGrid _grid;
	MovingObstacleTracker _tracker;
	double _moving_horizon_s{1.0};  ///< 0: no tracking
	std::array<PredictedObstacle, 16> _predicted;
	std::array<MovingObstacle, 16> _moving;       ///< the same obstacles as the stop sees them, as of _moving_time_us
	std::array<MovingObstacle, 16> _moving_now;   ///< and moved on to the request's start
	size_t _moving_count{0};
	uint64_t _moving_time_us{0};
	GlobalMapper _mapper;
	double _octomap_period_s{1.0};  ///< 0: no global map
	uint64_t _last_offer_us{0};
	std::array<Eigen::Vector3d, GlobalMapper::kMaxPathPoints> _global_path;
	size_t _global_path_size{0};
	uint32_t _global_path_sequence{0};
	uint32_t _guide_sequence{0};
	uint32_t _cells_sequence{0};
	std::array<MapChange, planner_map_cells_s::MAX_CELLS> _cells;
	LocalPlanner _planner;
	PoseHistory _poses;
	MissionProgress _mission;
	Limits _limits;
	double _deviation_max_m{0.3};
	double _replan_interval_s{1.0};
	double _z_min_m{0.3}, _z_max_m{3.0};
	Eigen::Vector3d _lidar_position_m{Eigen::Vector3d::Zero()};  ///< the LiDAR's mount (LIO_LID_*)
	Eigen::Matrix3d _lidar_rotation{Eigen::Matrix3d::Identity()};

	std::vector<Eigen::Vector3f> _frame;  ///< the frame being assembled, world frame
	Eigen::Vector3d _frame_origin_m{Eigen::Vector3d::Zero()};
	uint32_t _frame_index{0};
	bool _frame_started{false};
	bool _map_changed{false};

	vehicle_odometry_s _odometry{};
	vehicle_status_s _vehicle_status{};
	planner_mission_s _uploaded{};
	bool _failure_mode{false};
	bool _failure_replanned{false};
	trajectory::PolynomialTrajectory _trajectory;
	bool _have_trajectory{false};
	bool _reaches_goal{false};
	double _yaw_rad{0.0};
	uint64_t _last_plan_us{0};
	uint8_t _state{planner_status_s::STATE_IDLE};
	planner_status_s _status{};

	std::atomic<uint32_t> _shown_occupied{0};

	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<sensor_lidar_points_s> _lidar_sub{topic::sensor_lidar_points};
	uORB::Subscription<rotor_failure_status_s> _failure_sub{topic::rotor_failure_status};
	uORB::Subscription<vehicle_status_s> _vehicle_status_sub{topic::vehicle_status};
	uORB::Subscription<planner_mission_s> _mission_sub{topic::planner_mission};
	uORB::Subscription<vehicle_command_s> _command_sub{topic::vehicle_command};
	uORB::Subscription<planner_status_s> _status_sub{topic::planner_status};  ///< for `planner status`
	uORB::Publication<trajectory_s> _trajectory_pub{topic::trajectory};
	uORB::Publication<planner_path_s> _guide_pub{topic::planner_guide_path};
	uORB::Publication<planner_path_s> _global_path_pub{topic::planner_global_path};
	uORB::Publication<planner_map_cells_s> _map_cells_pub{topic::planner_map_cells};
	uORB::Publication<planner_status_s> _status_pub{topic::planner_status};
	uORB::Publication<vehicle_command_ack_s> _ack_pub{topic::vehicle_command_ack};
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
};

}  // namespace rfa::planner
