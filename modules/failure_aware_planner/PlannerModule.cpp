// SPDX-License-Identifier: MIT
#include "PlannerModule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>
#include <time/perf_counter.hpp>
#include <trajectory/TrajectoryMessage.hpp>

namespace rfa::planner
{
namespace
{

constexpr uint32_t kInterval_us = 50000;  // 20 Hz: every 10 Hz LiDAR frame is mapped the tick it ends
constexpr size_t kMaxFramePoints = 65536;
constexpr double kDegToRad = M_PI / 180.0;
/// Round a moving obstacle's sweep: its centroid is that of the side in view, and a person may
/// turn within the look-ahead.
constexpr double kMovingMargin_m = 0.1;
using Command = vehicle_command_s;
using Ack = vehicle_command_ack_s;

uint64_t host_clock_ns()
{
	return perf_counter_ns();
}

bool rotor_failed(const rotor_failure_status_s &s)
{
	return std::any_of(std::begin(s.state), std::end(s.state), [](uint8_t state) {
		return state == rotor_failure_status_s::STATE_MOTOR_FAILED || state == rotor_failure_status_s::STATE_PROPELLER_FAILED;
	});
}

}  // namespace

PlannerModule::PlannerModule() : ScheduledWorkItem("planner", wq_configurations::planner), _planner({}, &host_clock_ns)
{
	_frame.reserve(kMaxFramePoints);
}

PlannerModule::~PlannerModule()
{
	stop();
}

LocalPlannerSettings PlannerModule::settings_from_params()
{
	using params::ParamId;
	LocalPlannerSettings s;
	s.cost.clearance_m = param_get<ParamId::PLN_CLEARANCE>();
	s.cost.weights = {param_get<ParamId::PLN_W_TIME>(), param_get<ParamId::PLN_W_SMOOTH>(), param_get<ParamId::PLN_W_DYN>(),
			  param_get<ParamId::PLN_W_COLL>()};
	s.horizon_m = param_get<ParamId::PLN_HORIZON>();
	s.min_clearance_m = param_get<ParamId::PLN_CHECK_CLR>();
	s.tube_clearance_m = param_get<ParamId::PLN_TUBE_CLR>();
	s.backend = param_get<ParamId::PLN_OPTIMISER>() == 1 ? OptimiserBackend::nlopt : OptimiserBackend::lewis_overton;
	s.front_end = param_get<ParamId::PLN_FRONT_END>() == 1 ? FrontEnd::geometric : FrontEnd::kinodynamic;
	return s;
}

PlannerModule::Limits PlannerModule::limits_from_params()
{
	using params::ParamId;
	Limits l;
	l.normal = {param_get<ParamId::PLN_VEL_MAX>(), param_get<ParamId::PLN_ACC_MAX>(), param_get<ParamId::PLN_JERK_MAX>()};
	// Eq. (33) from the vehicle's parameters: two rotors' thrust after the drag at the failure speed.
	FailureAccelerationModel m;
	m.mass_kg = param_get<ParamId::VEH_MASS>();
	const double rpm_max = param_get<ParamId::VEH_RPM_MAX>();
	m.rotor_max_thrust_n = param_get<ParamId::VEH_KN>() * rpm_max * rpm_max;
	m.drag_max_kg_s = std::max({param_get<ParamId::VEH_DRAG_X>(), param_get<ParamId::VEH_DRAG_Y>(), param_get<ParamId::VEH_DRAG_Z>()});
	m.v_max_m_s = param_get<ParamId::PLN_VEL_MAX_F>();
	m.safety_factor = param_get<ParamId::PLN_ACC_GAMMA>();
	const double a_max_f = post_failure_acceleration_limit(m);
	l.failure = {m.v_max_m_s, std::min(l.normal.a_max_m_s2, a_max_f), l.normal.j_max_m_s3};
	return l;
}

int PlannerModule::start(const CommandArgs &args, Console &console)
{
	using params::ParamId;

	if (!args.empty()) {
		console.error("[planner] start takes no options");
		return kCommandUsage;
	}

	const LocalPlannerSettings settings = settings_from_params();
	_limits = limits_from_params();

	if (!_planner.configure(settings) || !_limits.normal.valid() || !_limits.failure.valid()) {
		console.error("[planner] PLN_* parameters are inconsistent (PLN_CHECK_CLR <= PLN_TUBE_CLR <= PLN_CLEARANCE; "
			      "the failure limits need two rotors' thrust above the weight)");
		return kCommandFailed;
	}

	LocalOccupancyGridSettings grid;
	grid.inflation_radius_m = settings.cost.clearance_m;

	if (!_grid.configure(grid)) {
		console.error("[planner] the local grid cannot be configured for PLN_CLEARANCE %.2f m", settings.cost.clearance_m);
		return kCommandFailed;
	}

	_moving_horizon_s = param_get<ParamId::PLN_MOV_HORIZON>();
	MovingObstacleSettings tracking;
	tracking.min_speed_m_s = param_get<ParamId::PLN_MOV_MIN_SPD>();

	if (!_tracker.configure(tracking)) {
		console.error("[planner] the moving-obstacle tracker cannot be configured for PLN_MOV_MIN_SPD %.2f m/s", tracking.min_speed_m_s);
		return kCommandFailed;
	}

	MissionProgressSettings progress;
	progress.reach_radius_m = param_get<ParamId::PLN_WP_RADIUS>();
	_mission.set_settings(progress);
	_deviation_max_m = param_get<ParamId::PLN_DEV_MAX>();
	_replan_interval_s = param_get<ParamId::PLN_REPLAN_S>();
	_z_min_m = param_get<ParamId::PLN_Z_MIN>();
	_z_max_m = param_get<ParamId::PLN_Z_MAX>();
	_lidar_position_m = {param_get<ParamId::LIO_LID_POS_X>(), param_get<ParamId::LIO_LID_POS_Y>(), param_get<ParamId::LIO_LID_POS_Z>()};
	_lidar_rotation = (Eigen::AngleAxisd(param_get<ParamId::LIO_LID_YAW>() * kDegToRad, Eigen::Vector3d::UnitZ())
			   * Eigen::AngleAxisd(param_get<ParamId::LIO_LID_PITCH>() * kDegToRad, Eigen::Vector3d::UnitY())
			   * Eigen::AngleAxisd(param_get<ParamId::LIO_LID_ROLL>() * kDegToRad, Eigen::Vector3d::UnitX()))
				  .toRotationMatrix();

	if (!(_z_max_m > _z_min_m)) {
		console.error("[planner] PLN_Z_MIN must be below PLN_Z_MAX");
		return kCommandFailed;
	}

	GlobalMapperSettings global;
	global.z_min_m = _z_min_m;
	global.z_max_m = _z_max_m;
	_octomap_period_s = param_get<ParamId::PLN_OCT_PERIOD>();

	if (!_mapper.configure(global)) {
		console.error("[planner] the global map cannot be configured");
		return kCommandFailed;
	}

	_status_pub.advertise();
	_trajectory_pub.advertise();
	_ack_pub.advertise();
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

void PlannerModule::stop()
{
	ScheduleClear();
	deinit();
}

void PlannerModule::take_odometry()
{
	vehicle_odometry_s o{};

	while (_odometry_sub.update(o)) {
		if (!o.valid) {
			continue;
		}

		PoseHistory::Pose pose;
		pose.time_us = o.timestamp_sample;
		pose.position_m = Eigen::Vector3d(o.position_m[0], o.position_m[1], o.position_m[2]);
		pose.attitude = Eigen::Quaterniond(o.q[0], o.q[1], o.q[2], o.q[3]);

		if (_poses.add(pose)) {
			_odometry = o;
		}
	}
}

void PlannerModule::take_lidar()
{
	sensor_lidar_points_s packet{};

	while (_lidar_sub.update(packet)) {
		if (_frame_started && packet.frame_index != _frame_index) {
			insert_frame(packet.timestamp);
		}

		PoseHistory::Pose pose;

		// Each packet at its own pose: the vehicle may spin at 11 rad/s.
		if (!_poses.at(packet.timestamp_sample, pose)) {
			continue;
		}

		const Eigen::Matrix3d rotation = pose.attitude.toRotationMatrix() * _lidar_rotation;
		const Eigen::Vector3d origin = pose.position_m + pose.attitude * _lidar_position_m;

		if (!_frame_started || packet.frame_index != _frame_index) {
			_frame_origin_m = origin;
			_frame_index = packet.frame_index;
			_frame_started = true;
		}

		const int count = std::min<int>(packet.point_count, static_cast<int>(std::size(packet.x_m)));

		for (int i = 0; i < count && _frame.size() < kMaxFramePoints; i++) {
			const Eigen::Vector3d p = origin + rotation * Eigen::Vector3d(packet.x_m[i], packet.y_m[i], packet.z_m[i]);
			_frame.emplace_back(p.cast<float>());
		}
	}
}

void PlannerModule::insert_frame(uint64_t now_us)
{
	const uint64_t started = perf_counter_ns();
	const Eigen::Vector3d position(_odometry.position_m[0], _odometry.position_m[1], _odometry.position_m[2]);
	_grid.move_to(position);
	const FrameUpdate update = _grid.insert_frame(_frame_origin_m, _frame);
	_map_changed = _map_changed || update.flips > 0;
	_status.time_map_us = static_cast<float>(perf_counter_ns() - started) * 1e-3f;
	predict_moving_obstacles(now_us, position);

	// The global map takes a frame now and then; the path is searched only for a goal the
	// local map cannot hold.
	const double since_s = static_cast<double>(now_us - _last_offer_us) * 1e-6;

	if (_octomap_period_s > 0.0 && (_last_offer_us == 0 || since_s >= _octomap_period_s)) {
		const bool goal_far = _mission.count() > 0 && !_mission.complete()
				      && (_mission.current() - position).norm() > _planner.settings().horizon_m;

		if (_mapper.offer(_frame_origin_m, _frame, position, goal_far ? _mission.current() : position, goal_far)) {
			_last_offer_us = now_us;
		}
	}

	_frame.clear();
	_frame_started = false;
}

void PlannerModule::predict_moving_obstacles(uint64_t now_us, const Eigen::Vector3d &position_m)
{
	if (_moving_horizon_s <= 0.0) {
		return;
	}

	const uint64_t started = perf_counter_ns();
	// The map as observed: the last frame's predictions would join a person to its own sweep.
	_grid.set_predicted({});
	const double res = _grid.settings().resolution_m;
	const auto occupied_column = [&](double x_m, double y_m) {
		for (double dz = -0.5; dz <= 0.5; dz += res) {
			if (_grid.occupied({x_m, y_m, position_m.z() + dz})) {
				return true;
			}
		}

		return false;
	};
	_tracker.update(now_us, _frame, position_m, occupied_column);
	size_t count = 0;

	for (const TrackedObstacle &t : _tracker.tracks()) {
		if (!t.moving || count == _predicted.size()) {
			continue;
		}

		// From where it is to where it will be: a plan through its way is unsafe for the whole
		// look-ahead, not only where the map last saw it. Down to the ground: the band cut its legs.
		// Up to the highest flight altitude: a person is never flown over, because the LiDAR sees
		// nothing below 7 degrees under its horizon, and a person 0.5 m below the vehicle is out
		// of view within 4 m and walks on unseen.
		PredictedObstacle &p = _predicted[count];
		p.from_m = t.position_m;
		p.to_m = t.position_m + t.velocity_m_s * _moving_horizon_s;
		p.radius_m = t.radius_m + kMovingMargin_m;
		p.z_min_m = std::max(0.0, t.z_min_m - _tracker.settings().band_below_m);
		p.z_max_m = std::max(t.z_max_m + _grid.settings().resolution_m, _z_max_m + _planner.settings().cost.clearance_m);
		MovingObstacle &m = _moving[count];
		m.position_m = t.position_m;
		m.velocity_m_s = t.velocity_m_s;
		m.radius_m = p.radius_m;
		m.z_min_m = p.z_min_m;
		m.z_max_m = p.z_max_m;
		count++;
	}

	_moving_count = count;
	_moving_time_us = now_us;

	const bool had = _status.predicted_cells > 0;
	_status.predicted_cells = _grid.set_predicted({_predicted.data(), count});
	// The tube is checked again while something moves near it, and once when it stopped.
	_map_changed = _map_changed || count > 0 || had;
	_status.tracked_obstacles = static_cast<uint8_t>(std::min<size_t>(_tracker.tracks().size(), 255));
	_status.moving_obstacles = static_cast<uint8_t>(count);
	_status.time_tracking_us = static_cast<float>(perf_counter_ns() - started) * 1e-3f;
}

void PlannerModule::take_global_path()
{
	const GlobalMapperStats stats = _mapper.stats();
	_status.octomap_leaves = stats.leaves;
	_status.octomap_frames = stats.frames;
	_status.time_octomap_us = stats.time_insert_us;
	_status.time_global_search_us = stats.time_search_us;
	_status.global_search_result = static_cast<uint8_t>(stats.search);
	_global_path_size = _mission.count() > 0 && !_mission.complete() ? _mapper.global_path(_mission.current(), _global_path) : 0;
	_status.global_path_points = static_cast<uint16_t>(_global_path_size);

	if (_global_path_size > 0 && stats.path_sequence != _global_path_sequence) {
		_global_path_sequence = stats.path_sequence;
		publish_path(_global_path_pub, {_global_path.data(), _global_path_size}, _global_path_sequence, hrt_absolute_time());
	}
}

void PlannerModule::publish_map_changes(uint64_t now_us)
{
	// A few messages a tick: the logger takes each topic at 200 Hz from a queue of 16.
	constexpr int kMessagesPerTick = 8;

	for (int m = 0; m < kMessagesPerTick; m++) {
		const size_t n = _mapper.take_changes(_cells);

		if (n == 0) {
			return;
		}

		planner_map_cells_s msg{};
		msg.timestamp = now_us;
		msg.sequence = ++_cells_sequence;
		msg.resolution_m = static_cast<float>(_mapper.resolution_m());
		msg.cell_count = static_cast<uint16_t>(n);

		for (size_t i = 0; i < n; i++) {
			msg.x_m[i] = _cells[i].centre_m.x();
			msg.y_m[i] = _cells[i].centre_m.y();
			msg.z_m[i] = _cells[i].centre_m.z();
			msg.occupied[i] = _cells[i].occupied;
		}

		_map_cells_pub.publish(msg);
	}
}

void PlannerModule::publish_path(uORB::Publication<planner_path_s> &pub, std::span<const Eigen::Vector3d> path, uint32_t sequence,
				 uint64_t now_us)
{
	planner_path_s m{};
	m.timestamp = now_us;
	m.sequence = sequence;
	m.original_count = static_cast<uint16_t>(std::min<size_t>(path.size(), 65535));
	const size_t n = std::min<size_t>(path.size(), planner_path_s::MAX_POINTS);

	for (size_t i = 0; i < n; i++) {
		// Evenly thinned, the last point kept.
		const size_t k = n < 2 ? 0 : (i * (path.size() - 1)) / (n - 1);
		m.x_m[i] = static_cast<float>(path[k].x());
		m.y_m[i] = static_cast<float>(path[k].y());
		m.z_m[i] = static_cast<float>(path[k].z());
	}

	m.point_count = static_cast<uint16_t>(n);
	pub.publish(m);
}

void PlannerModule::answer_commands(uint64_t now_us)
{
	vehicle_command_s command{};

	while (_command_sub.update(command)) {
		if (command.command != Command::VEHICLE_CMD_MISSION_CHECK) {
			continue;  // the commander's and the simulator's
		}

		Ack ack{};
		ack.timestamp = now_us;
		ack.command = command.command;
		ack.command_sequence = command.sequence;
		ack.result = Ack::RESULT_ACCEPTED;
		ack.result_param1 = -1;
		_mission_sub.copy(_uploaded);

		if (_uploaded.mission_id != static_cast<uint32_t>(command.param1) || _uploaded.waypoint_count == 0
		    || _uploaded.waypoint_count > planner_mission_s::MAX_WAYPOINTS) {
			ack.result = Ack::RESULT_DENIED;
			ack.reason = Ack::REASON_UNKNOWN_MISSION;
		}

		for (int i = 0; ack.result == Ack::RESULT_ACCEPTED && i < _uploaded.waypoint_count; i++) {
			const Eigen::Vector3d w(_uploaded.x_m[i], _uploaded.y_m[i], _uploaded.z_m[i]);

			// What the map has seen, not where a person may walk: unknown space is accepted and
			// checked again when seen. Within C_o of an obstacle the searches could not end there.
			const double clearance_m = _planner.settings().cost.clearance_m;

			if (!w.allFinite() || _grid.nearest_occupied_distance(w, clearance_m, true) < clearance_m) {
				ack.result = Ack::RESULT_DENIED;
				ack.reason = Ack::REASON_WAYPOINT_BLOCKED;
				ack.result_param1 = i;
				char text[sizeof(log_message_s::text)];
				std::snprintf(text, sizeof(text), "planner: waypoint %d (%.2f, %.2f, %.2f) refused: within %.2f m of an obstacle", i + 1,
					      w.x(), w.y(), w.z(), clearance_m);
				report(log_message_s::LEVEL_WARNING, text, now_us);
			}
		}

		_ack_pub.publish(ack);
	}
}

uint8_t PlannerModule::replan_trigger(uint64_t now_us)
{
	if (!_have_trajectory) {
		return planner_status_s::REPLAN_NEW_GOAL;
	}

	if (_failure_mode && !_failure_replanned) {
		return planner_status_s::REPLAN_FAILURE;
	}

	if (_map_changed) {
		double clearance_m = 0.0;
		const bool violated = _planner.violates(_trajectory, now_us, _grid, &clearance_m);
		_status.tube_clearance_m = static_cast<float>(clearance_m);

		if (violated) {
			return planner_status_s::REPLAN_OBSTACLE;
		}
	}

	if (_state == planner_status_s::STATE_BRAKING) {
		return planner_status_s::REPLAN_OBSTACLE;  // try again every tick until a safe plan exists
	}

	const double since_s = static_cast<double>(now_us - _last_plan_us) * 1e-6;

	if (!_reaches_goal && since_s >= _replan_interval_s) {
		return planner_status_s::REPLAN_HORIZON;
	}

	return planner_status_s::REPLAN_NONE;
}

void PlannerModule::replan(uint64_t now_us, uint8_t reason)
{
	const Eigen::Vector3d position(_odometry.position_m[0], _odometry.position_m[1], _odometry.position_m[2]);
	const Eigen::Vector3d velocity(_odometry.velocity_m_s[0], _odometry.velocity_m_s[1], _odometry.velocity_m_s[2]);
	PlanRequest request;
	request.start_us = now_us;
	request.head.position_m = position;
	request.head.velocity_m_s = velocity;

	if (_have_trajectory) {
		// From the reference being flown, so that it stays smooth; from the vehicle if it strayed.
		const trajectory::FlatState s = _trajectory.evaluate(now_us);

		if ((s.position - position).norm() <= _deviation_max_m) {
			request.head.position_m = s.position;
			request.head.velocity_m_s = s.velocity;
			request.head.acceleration_m_s2 = s.acceleration;
		}
	}

	request.goal_m = _mission.current();
	request.limits = _failure_mode ? _limits.failure : _limits.normal;
	request.yaw_rad = _yaw_rad;
	request.z_min_m = _z_min_m;
	request.z_max_m = _z_max_m;
	request.global_path = {_global_path.data(), _global_path_size};
	// Held at the look-ahead: without new frames a prediction says no more.
	const double moved_s = std::min(static_cast<double>(now_us - std::min(now_us, _moving_time_us)) * 1e-6, _moving_horizon_s);

	for (size_t i = 0; i < _moving_count; i++) {
		_moving_now[i] = _moving[i];
		_moving_now[i].position_m += moved_s * _moving[i].velocity_m_s;
	}

	request.moving = {_moving_now.data(), _moving_count};
	const PlanOutcome out = _planner.plan(request, _grid);
	_last_plan_us = now_us;
	_map_changed = false;
	_failure_replanned = _failure_mode;
	_status.replans++;
	_status.replan_reason = reason;
	_status.front_end_result = static_cast<uint8_t>(out.search);
	_status.front_end = out.front_end == FrontEnd::kinodynamic ? planner_status_s::FRONT_END_KINODYNAMIC : planner_status_s::FRONT_END_GEOMETRIC;
	_status.optimiser_result = static_cast<uint8_t>(out.optimisation.result);
	_status.time_front_end_us = static_cast<float>(out.time_front_end_us);
	_status.time_back_end_us = static_cast<float>(out.time_back_end_us);
	_status.time_check_us = static_cast<float>(out.time_check_us);
	_status.cost_time = static_cast<float>(out.cost.time);
	_status.cost_smoothness = static_cast<float>(out.cost.smoothness);
	_status.cost_dynamics = static_cast<float>(out.cost.dynamics);
	_status.cost_collision = static_cast<float>(out.cost.collision);
	_status.iterations = static_cast<uint16_t>(std::min(out.optimisation.iterations, 65535));
	_status.evaluations = static_cast<uint16_t>(std::min(out.optimisation.evaluations, 65535));

	if (out.status == PlanStatus::planned) {
		_trajectory = out.trajectory;
		_reaches_goal = out.reaches_goal;
		_status.plan_clearance_m = static_cast<float>(out.min_clearance_m);
		publish_path(_guide_pub, _planner.guide_path(), ++_guide_sequence, now_us);

		if (_state == planner_status_s::STATE_BRAKING) {
			report(log_message_s::LEVEL_INFO, "planner: a safe trajectory again", now_us);
		}

		_state = planner_status_s::STATE_FLYING;
	} else {
		_status.rejected_plans += out.status == PlanStatus::check_failed ? 1 : 0;

		// A new stop when braking starts, and again when something comes near the stop in force
		// (a person walking up to it) and another stop is clearer: not every tick, so that a
		// stop aside is flown and not begun again from the same place.
		if (_state == planner_status_s::STATE_BRAKING) {
			const StopQuality current = _trajectory.valid() ? _planner.stop_quality(_trajectory, now_us, request, _grid) : StopQuality{};

			if (current.clearance_m < _planner.settings().tube_clearance_m) {
				StopQuality quality;
				const trajectory::PolynomialTrajectory stop = _planner.brake(request, _grid, &quality);

				if (stop.valid() && quality.better_than(current)) {
					_trajectory = stop;
				}
			}
		}

		if (_state != planner_status_s::STATE_BRAKING) {
			char text[sizeof(log_message_s::text)];
			std::snprintf(text, sizeof(text), "planner: no safe trajectory (%s, search %s): braking to a hover", to_string(out.status),
				      to_string(out.search));
			report(log_message_s::LEVEL_WARNING, text, now_us);
			_trajectory = _planner.brake(request, _grid);
		}

		_reaches_goal = false;
		_state = planner_status_s::STATE_BRAKING;
	}

	_have_trajectory = _trajectory.valid();

	if (_have_trajectory) {
		publish_trajectory(_trajectory, now_us);
	}
}

void PlannerModule::follow_mission(uint64_t now_us)
{
	const bool in_mission = _vehicle_status.arming_state == vehicle_status_s::ARMING_STATE_ARMED
				&& _vehicle_status.nav_state == vehicle_status_s::NAV_STATE_MISSION;

	if (!in_mission) {
		_mission.clear();
		_have_trajectory = false;
		_state = planner_status_s::STATE_IDLE;
		return;
	}

	if (_mission.mission_id() != _uploaded.mission_id || _mission.count() == 0) {
		std::array<Eigen::Vector3d, planner_mission_s::MAX_WAYPOINTS> waypoints;
		const size_t count = std::min<size_t>(_uploaded.waypoint_count, waypoints.size());

		for (size_t i = 0; i < count; i++) {
			waypoints[i] = Eigen::Vector3d(_uploaded.x_m[i], _uploaded.y_m[i], _uploaded.z_m[i]);
		}

		_mission.start(_uploaded.mission_id, {waypoints.data(), count}, now_us);
		const auto &q = _odometry.q;
		_yaw_rad = std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
		_have_trajectory = false;
	}

	const Eigen::Vector3d position(_odometry.position_m[0], _odometry.position_m[1], _odometry.position_m[2]);
	const Eigen::Vector3d velocity(_odometry.velocity_m_s[0], _odometry.velocity_m_s[1], _odometry.velocity_m_s[2]);
	const bool next_waypoint = _mission.update(position, velocity, now_us);

	if (_mission.complete()) {
		_state = planner_status_s::STATE_COMPLETE;  // the last trajectory ends at rest there
		return;
	}

	const uint8_t reason = next_waypoint ? planner_status_s::REPLAN_WAYPOINT : replan_trigger(now_us);

	if (reason != planner_status_s::REPLAN_NONE) {
		replan(now_us, reason);
	}
}

void PlannerModule::Run()
{
	const uint64_t now = hrt_absolute_time();
	take_odometry();
	take_lidar();

	rotor_failure_status_s failure{};

	if (_failure_sub.copy(failure) && rotor_failed(failure) && !_failure_mode) {
		_failure_mode = true;
		_failure_replanned = false;
		report(log_message_s::LEVEL_WARNING, "planner: rotor failure reported, post-failure limits", now);
	}

	_vehicle_status_sub.copy(_vehicle_status);

	if (_vehicle_status.arming_state != vehicle_status_s::ARMING_STATE_ARMED) {
		_failure_mode = false;  // fdd latches until disarm, and so do the limits
	}

	answer_commands(now);
	_mission_sub.copy(_uploaded);
	take_global_path();
	publish_map_changes(now);
	follow_mission(now);
	publish_status(now);
}

void PlannerModule::publish_trajectory(const trajectory::PolynomialTrajectory &t, uint64_t now_us)
{
	_trajectory_pub.publish(trajectory::to_message(t, now_us));
}

void PlannerModule::publish_status(uint64_t now_us)
{
	_status.timestamp = now_us;
	_status.mission_id = _mission.mission_id();
	_status.state = _state;
	_status.waypoint_count = static_cast<uint8_t>(_mission.count());
	_status.waypoint_index = static_cast<uint8_t>(_mission.count() > 0 ? _mission.index() : 0);
	_status.waypoints_reached = static_cast<uint8_t>(_mission.reached());
	_status.failure_mode = _failure_mode;
	_status.mission_time_s = static_cast<float>(_mission.mission_time_s());
	const DynamicLimits &l = _failure_mode ? _limits.failure : _limits.normal;
	_status.v_max_m_s = static_cast<float>(l.v_max_m_s);
	_status.a_max_m_s2 = static_cast<float>(l.a_max_m_s2);
	_status_pub.publish(_status);
}

void PlannerModule::report(uint8_t severity, const char *text, uint64_t now_us)
{
	log_message_s message{};
	message.timestamp = now_us;
	message.severity = severity;
	std::snprintf(message.text, sizeof(message.text), "%s", text);
	_log_pub.publish(message);
}

int PlannerModule::status(Console &console)
{
	planner_status_s s{};

	if (!_status_sub.copy(s)) {
		console.print("no planner_status yet\n");
		return kCommandOk;
	}

	static const char *states[] = {"idle (no mission)", "flying", "braking (no safe trajectory)", "mission complete"};
	console.print("%s; mission %u, waypoint %u of %u (%u reached)%s\n", s.state < 4 ? states[s.state] : "?", s.mission_id,
		      s.waypoint_index + 1u, s.waypoint_count, s.waypoints_reached, s.failure_mode ? ", post-failure limits" : "");
	console.print("limits: v %.2f m/s, a %.2f m/s^2; %u plans (%u rejected); last: front end %.0f us, back end %.0f us, "
		      "check %.0f us, %u iterations\n",
		      static_cast<double>(s.v_max_m_s), static_cast<double>(s.a_max_m_s2), s.replans, s.rejected_plans,
		      static_cast<double>(s.time_front_end_us), static_cast<double>(s.time_back_end_us), static_cast<double>(s.time_check_us),
		      s.iterations);
	static const char *front_ends[] = {"kinodynamic A*", "geometric A*"};
	console.print("guide path by %s; local map update %.0f us; plan clearance %.2f m\n", s.front_end < 2 ? front_ends[s.front_end] : "?",
		      static_cast<double>(s.time_map_us), static_cast<double>(s.plan_clearance_m));
	console.print("global map: %u frames, %u leaves, last insertion %.1f ms, global path %u points (last search %s, %.1f ms)\n",
		      s.octomap_frames, s.octomap_leaves, static_cast<double>(s.time_octomap_us) * 1e-3, s.global_path_points,
		      to_string(static_cast<SearchResult>(s.global_search_result)), static_cast<double>(s.time_global_search_us) * 1e-3);
	console.print("objects tracked %u, moving %u (%u cells of their sweep occupied), tracking %.0f us\n", s.tracked_obstacles,
		      s.moving_obstacles, s.predicted_cells, static_cast<double>(s.time_tracking_us));
	return kCommandOk;
}

int PlannerModule::map_command(const CommandArgs &args, Console &console)
{
	if (args.size() == 3 && args[1] == "save") {
		if (_octomap_period_s <= 0.0) {
			console.error("[planner] no global map (PLN_OCT_PERIOD 0)");
			return kCommandFailed;
		}

		const MapFileResult saved = _mapper.save(args[2]);

		if (!saved.ok) {
			console.error("[planner] %s", saved.error.c_str());
			return kCommandFailed;
		}

		const GlobalMapperStats stats = _mapper.stats();
		console.print("global map saved to %s (%u frames, %u leaves)\n", args[2].c_str(), stats.frames, stats.leaves);
		return kCommandOk;
	}

	console.error("[planner] usage: planner map save FILE.bt");
	return kCommandUsage;
}

int PlannerModule::custom_command(const CommandArgs &args, Console &console)
{
	if (!args.empty() && args[0] == "map") {
		return map_command(args, console);
	}

	console.error("[planner] unknown command '%s' (planner start|stop|status|map save FILE.bt)", args.empty() ? "" : args[0].c_str());
	return kCommandUsage;
}

}  // namespace rfa::planner

namespace rfa
{

void rfa_register_planner(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"map save", "FILE.bt", "write the global OctoMap (opens in octovis)"},
	};
	registry.add(ModuleDescriptor{.command = "planner",
		.description = "local and global maps from the LiDAR and planned trajectories for the commander's missions",
		.custom_commands = kUsage,
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<planner::PlannerModule>(); }});
}

}  // namespace rfa
