// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <span>

#include <map/LocalOccupancyGrid.hpp>
#include <minco/MincoJerk.hpp>
#include <trajectory/PolynomialTrajectory.hpp>

#include "PlanRequest.hpp"

namespace rfa::planner
{

struct StopSettings {
	double static_reach_m{0.3};     ///< C_o: the map's cells count up to this far
	double moving_reach_m{1.5};     ///< a moving obstacle counts up to this far
	double safe_m{0.25};            ///< a stop this clear of everything is taken as it is
	double sample_step_s{0.04};
	/// A stop ends in a hover: it is checked against the moving obstacles for this long after.
	double hold_s{2.0};
	double max_look_ahead_s{3.0};   ///< beyond this a constant velocity says little
};

/// How clear a stop keeps: its smallest clearance, and how deep and how long it stays within
/// C_o of something (the integral of the squared shortfall, m^2 s): where a person walks up to
/// the vehicle no stop keeps C_o for its first instants, and what tells the stops apart is how
/// soon they get out of the way.
struct StopQuality {
	double clearance_m{-1.0};   ///< min of the map's (up to C_o) and the moving obstacles'
	double shortfall_m2s{std::numeric_limits<double>::infinity()};
	double moving_m{0.0};       ///< the moving obstacles' clearance alone, up to moving_reach_m

	/// Less shortfall; about as little: farther from the moving obstacles.
	bool better_than(const StopQuality &other) const;
};

/// The stop to a hover when no plan is safe: a single min-jerk piece from the head to rest,
/// straight ahead while that keeps safe_m (the tube clearance) of everything; else to the best
/// point (StopQuality) among points up to 1 m round the straight stop, counting where each moving
/// obstacle will be, so that a vehicle in the way of a person walking up steps aside, and not
/// into its way. Ties go to the stop tried first (the straight one, the nearer offsets).
class StopPlanner
{
public:
	explicit StopPlanner(const StopSettings &settings = {}) : _settings(settings) {}

	void set_settings(const StopSettings &settings) { _settings = settings; }
	const StopSettings &settings() const { return _settings; }

	/// An invalid trajectory for a bad request. `quality`, if given, gets the stop's.
	trajectory::PolynomialTrajectory plan(const PlanRequest &request, const LocalOccupancyGrid &grid, StopQuality *quality = nullptr);

	/// The same for `t` from `from_us` on (its end held for hold_s), against the moving
	/// obstacles of `request` (as of request.start_us).
	StopQuality quality(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const PlanRequest &request,
			    const LocalOccupancyGrid &grid) const;

private:
	/// Of the path position(s), s in [0, duration_s], starting `offset_s` after the request.
	template <class Position>
	StopQuality score(const Position &position, double duration_s, double offset_s, const PlanRequest &request, const LocalOccupancyGrid &grid) const;

	StopSettings _settings;
	MincoJerk _stop{1};
};

}  // namespace rfa::planner
