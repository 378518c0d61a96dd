// SPDX-License-Identifier: MIT
#include "MissionProgress.hpp"

#include <algorithm>

namespace rfa::planner
{

void MissionProgress::start(uint32_t mission_id, std::span<const Eigen::Vector3d> waypoints, uint64_t now_us)
{
	_count = std::min(waypoints.size(), kMaxWaypoints);
	std::copy(waypoints.begin(), waypoints.begin() + static_cast<std::ptrdiff_t>(_count), _waypoints.begin());
	_reached = 0;
	_mission_id = mission_id;
	_started_us = now_us;
	_completed_us = 0;
}

void MissionProgress::clear()
{
	_count = 0;
	_reached = 0;
	_mission_id = 0;
}

bool MissionProgress::update(const Eigen::Vector3d &position_m, const Eigen::Vector3d &velocity_m_s, uint64_t now_us)
{
	const size_t before = _reached;

	while (_reached < _count) {
		const bool last = _reached == _count - 1;
		const bool near = (position_m - _waypoints[_reached]).norm() <= _settings.reach_radius_m;

		if (!near || (last && velocity_m_s.norm() > _settings.final_speed_m_s)) {
			break;
		}

		_reached++;

		if (_reached == _count) {
			_completed_us = now_us;
		}
	}

	return _reached != before && _reached < _count;
}

}  // namespace rfa::planner
