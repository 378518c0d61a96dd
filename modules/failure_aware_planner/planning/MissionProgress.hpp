// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

namespace rfa::planner
{

struct MissionProgressSettings {
	double reach_radius_m{0.3};   ///< a waypoint is reached within this distance ...
	double final_speed_m_s{0.3};  ///< ... and the last one below this speed as well
};

/// Which waypoint of a mission is flown to, when each is reached, and the mission's time.
class MissionProgress
{
public:
	static constexpr size_t kMaxWaypoints = 32;

	void set_settings(const MissionProgressSettings &settings) { _settings = settings; }

	/// Starts a mission (the first kMaxWaypoints of `waypoints`) at `now_us`.
	void start(uint32_t mission_id, std::span<const Eigen::Vector3d> waypoints, uint64_t now_us);
	void clear();

	/// Moves on past each waypoint the vehicle has reached; true when the current one changed.
	bool update(const Eigen::Vector3d &position_m, const Eigen::Vector3d &velocity_m_s, uint64_t now_us);

	bool active() const { return _count > 0 && !complete(); }
	bool complete() const { return _count > 0 && _reached == _count; }
	uint32_t mission_id() const { return _mission_id; }
	size_t index() const { return _reached < _count ? _reached : _count - 1; }  ///< the waypoint flown to
	size_t reached() const { return _reached; }
	size_t count() const { return _count; }
	bool on_last() const { return _count > 0 && index() == _count - 1; }
	const Eigen::Vector3d &current() const { return _waypoints[index()]; }
	/// From the start to the last waypoint; 0 until then.
	double mission_time_s() const { return complete() ? static_cast<double>(_completed_us - _started_us) * 1e-6 : 0.0; }

private:
	MissionProgressSettings _settings;
	std::array<Eigen::Vector3d, kMaxWaypoints> _waypoints{};
	size_t _count{0};
	size_t _reached{0};
	uint32_t _mission_id{0};
	uint64_t _started_us{0};
	uint64_t _completed_us{0};
};

}  // namespace rfa::planner
