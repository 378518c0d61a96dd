// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>

#include <Eigen/Core>

#include <minco/DynamicLimits.hpp>
#include <minco/MincoJerk.hpp>

namespace rfa::planner
{

/// An obstacle that moves, held at constant velocity: a vertical cylinder of radius_m between
/// z_min_m and z_max_m round position_m.
struct MovingObstacle {
	Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};
	Eigen::Vector2d velocity_m_s{Eigen::Vector2d::Zero()};
	double radius_m{0.0};
	double z_min_m{0.0}, z_max_m{0.0};

	/// Horizontal distance from `p` to its surface `after_s` from now (0 inside), infinity when
	/// `p` is `margin_m` or more above or below it.
	double distance_m(const Eigen::Vector3d &p, double after_s, double margin_m) const;
};

inline bool finite(const BoundaryState &s)
{
	return s.position_m.allFinite() && s.velocity_m_s.allFinite() && s.acceleration_m_s2.allFinite();
}

/// One planning request: where the trajectory starts (the reference being flown at start_us, or
/// the vehicle when it strayed from it), where it goes, and the limits in force.
struct PlanRequest {
	uint64_t start_us{0};
	BoundaryState head;
	Eigen::Vector3d goal_m{Eigen::Vector3d::Zero()};
	DynamicLimits limits;
	double yaw_rad{0.0};
	double z_min_m{0.3};  ///< the flying band the guide path keeps to
	double z_max_m{3.0};
	/// A guide to a goal beyond the local map (the global map's path), empty if none: the local
	/// target is taken along it instead of along the straight line.
	std::span<const Eigen::Vector3d> global_path{};
	/// What moves among the obstacles (a walking person), as of start_us: the stop is chosen
	/// against where each will be. (The plan itself sees their sweep in the map.)
	std::span<const MovingObstacle> moving{};
};

}  // namespace rfa::planner
