// SPDX-License-Identifier: MIT
#include "StopPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "MincoToPolynomial.hpp"

namespace rfa::planner
{

double MovingObstacle::distance_m(const Eigen::Vector3d &p, double after_s, double margin_m) const
{
	if (p.z() < z_min_m - margin_m || p.z() > z_max_m + margin_m) {
		return std::numeric_limits<double>::infinity();
	}

	return std::max(0.0, (p.head<2>() - (position_m + after_s * velocity_m_s)).norm() - radius_m);
}

bool StopQuality::better_than(const StopQuality &other) const
{
	// 0.1 s at 1 cm short, or 1 cm^2 s: what sampling and the map's cells make of equal stops.
	constexpr double kEqual_m2s = 1e-5;
	constexpr double kEqual_m = 0.02;

	if (!(other.shortfall_m2s < std::numeric_limits<double>::infinity())) {
		return shortfall_m2s < std::numeric_limits<double>::infinity();
	}

	if (shortfall_m2s < other.shortfall_m2s - kEqual_m2s) {
		return true;
	}

	return shortfall_m2s <= other.shortfall_m2s + kEqual_m2s && moving_m > other.moving_m + kEqual_m;
}

template <class Position>
StopQuality StopPlanner::score(const Position &position, double duration_s, double offset_s, const PlanRequest &request,
			       const LocalOccupancyGrid &grid) const
{
	StopQuality s;
	s.shortfall_m2s = 0.0;
	double nearest_static = _settings.static_reach_m;
	double nearest_moving = _settings.moving_reach_m;
	double static_here = _settings.static_reach_m;
	const double end_s = std::min(duration_s + _settings.hold_s, _settings.max_look_ahead_s + duration_s);
	const int samples = std::max(1, static_cast<int>(std::ceil(end_s / _settings.sample_step_s)));

	for (int j = 1; j <= samples; j++) {
		const double at_s = end_s * j / samples;
		const Eigen::Vector3d p = position(std::min(at_s, duration_s));

		// The map's cells do not move: at the hover point once is enough.
		if (at_s <= duration_s + 0.5 * _settings.sample_step_s) {
			static_here = std::min(_settings.static_reach_m, grid.nearest_occupied_distance(p, _settings.static_reach_m, true));
			nearest_static = std::min(nearest_static, static_here);
		}

		const double ahead_s = std::min(offset_s + at_s, _settings.max_look_ahead_s);
		double moving_here = _settings.moving_reach_m;

		for (const MovingObstacle &o : request.moving) {
			moving_here = std::min(moving_here, o.distance_m(p, ahead_s, _settings.static_reach_m));
		}

		nearest_moving = std::min(nearest_moving, moving_here);
		const double shortfall = std::max(0.0, _settings.static_reach_m - std::min(static_here, moving_here));
		s.shortfall_m2s += shortfall * shortfall * (end_s / samples);
	}

	s.moving_m = nearest_moving;
	s.clearance_m = std::min(nearest_static, nearest_moving);
	return s;
}

trajectory::PolynomialTrajectory StopPlanner::plan(const PlanRequest &request, const LocalOccupancyGrid &grid, StopQuality *quality)
{
	const BoundaryState &head = request.head;
	trajectory::PolynomialTrajectory best;
	StopQuality best_score;

	if (quality != nullptr) {
		*quality = StopQuality{};
	}

	if (!finite(head) || !request.limits.valid()) {
		return best;
	}

	const double speed = head.velocity_m_s.norm();
	const double a_max = request.limits.a_max_m_s2;
	// Half the acceleration limit for the straight stop: a stop, not a manoeuvre; at least 0.5 s.
	const double straight_s = std::max(0.5, 2.0 * speed / (0.5 * a_max));
	const Eigen::Vector3d straight_stop = head.position_m + 0.5 * straight_s * head.velocity_m_s;

	const auto consider = [&](const Eigen::Vector3d &stop, double duration_s) {
		BoundaryState tail;
		tail.position_m = stop;
		// Into the flying band (a vehicle sinking fast after a failure still gets a stop).
		tail.position_m.z() = std::clamp(stop.z(), request.z_min_m, request.z_max_m);
		const double durations[1] = {duration_s};

		if (!_stop.generate(head, tail, Eigen::Matrix3Xd(3, 0), {durations, 1})) {
			return false;
		}

		const StopQuality s = score([&](double at_s) { return _stop.derivative(0, at_s, 0); }, duration_s, 0.0, request, grid);

		if (s.better_than(best_score)) {
			best_score = s;
			best = to_polynomial(_stop, request.start_us, request.yaw_rad);
		}

		return s.clearance_m >= _settings.safe_m;
	};

	if (!consider(straight_stop, straight_s)) {
		// At the full limit the stop is half as long; round either stop point, the offsets take
		// as long again as a rest-to-rest move of their length at half the limit.
		constexpr double kOffsets_m[] = {0.3, 0.6, 1.0};

		for (const double stop_s : {0.5 * straight_s, straight_s}) {
			const Eigen::Vector3d centre = head.position_m + 0.5 * stop_s * head.velocity_m_s;
			consider(centre, stop_s);

			for (const double offset : kOffsets_m) {
				const double duration_s = stop_s + 2.0 * std::sqrt(offset / (0.5 * a_max));

				for (int dx = -1; dx <= 1; dx++) {
					for (int dy = -1; dy <= 1; dy++) {
						for (int dz = -1; dz <= 1; dz++) {
							if (dx != 0 || dy != 0 || dz != 0) {
								consider(centre + offset * Eigen::Vector3d(dx, dy, dz).normalized(), duration_s);
							}
						}
					}
				}
			}
		}
	}

	if (quality != nullptr) {
		*quality = best_score;
	}

	return best;
}

StopQuality StopPlanner::quality(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const PlanRequest &request,
				 const LocalOccupancyGrid &grid) const
{
	if (!t.valid()) {
		return {};
	}

	const uint64_t start_us = std::max(from_us, t.start_us);
	const double offset_s = start_us > request.start_us ? static_cast<double>(start_us - request.start_us) * 1e-6 : 0.0;
	const double elapsed_s = static_cast<double>(start_us - t.start_us) * 1e-6;
	const double remaining_s = std::max(0.0, t.total_duration_s() - elapsed_s);
	const auto position = [&](double at_s) { return t.evaluate(start_us + static_cast<uint64_t>(at_s * 1e6)).position; };
	return score(position, remaining_s, offset_s, request, grid);
}

}  // namespace rfa::planner
