// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <map/LocalOccupancyGrid.hpp>
#include <search/GridAstar.hpp>
#include <search/KinodynamicAstar.hpp>
#include <minco/MincoJerk.hpp>
#include <minco/TrajectoryObjective.hpp>
#include <trajectory/PolynomialTrajectory.hpp>

#include "PlanRequest.hpp"
#include "PlannerSettings.hpp"
#include "StopPlanner.hpp"

namespace rfa::planner
{

enum class PlanStatus : uint8_t {
	planned,              ///< a checked trajectory to the goal or the local target
	no_guide_path,        ///< the front end found no way (search says why)
	optimisation_failed,  ///< the optimiser gave nothing usable
	check_failed,         ///< the optimised trajectory failed the final collision or limit check
	invalid_request,
};

const char *to_string(PlanStatus status);

struct PlanOutcome {
	PlanStatus status{PlanStatus::invalid_request};
	trajectory::PolynomialTrajectory trajectory;  ///< for planned only
	Eigen::Vector3d target_m{Eigen::Vector3d::Zero()};  ///< the goal, or the local target on the way to it
	bool reaches_goal{false};          ///< the target is the goal itself
	SearchResult search{SearchResult::invalid_input};  ///< of the search that gave the guide path (or the last tried)
	FrontEnd front_end{FrontEnd::geometric};          ///< which search gave the guide path
	MinimizeReport optimisation;
	CostBreakdown cost;
	/// Of the checked trajectory, up to C_o, over its samples near an obstacle (within the grid's
	/// inflation radius of an occupied cell's centre); the others are at least that radius less a
	/// cell diagonal clear and count as C_o.
	double min_clearance_m{0.0};
	double time_front_end_us{0.0};     ///< host time of the phases, from the injected clock
	double time_back_end_us{0.0};
	double time_check_us{0.0};
};

/// The paper's planning step on the local grid: guide path by the kinodynamic A* from the
/// vehicle's position and velocity (shortened to free chords; the geometric A* if it finds
/// nothing) on the inflated grid (unknown space counts as free, as in EGO-Planner, and the map is
/// refreshed at 10 Hz), MINCO pieces along it with obstacle planes from it, L-BFGS, and a final
/// dense check against the raw grid. No bus, no threads; the work space is allocated in the
/// constructor and configure().
class LocalPlanner
{
public:
	/// `clock_ns` (host time in ns) times the phases; nullptr leaves the times 0.
	explicit LocalPlanner(const LocalPlannerSettings &settings = {}, uint64_t (*clock_ns)() = nullptr);

	bool configure(const LocalPlannerSettings &settings);
	const LocalPlannerSettings &settings() const { return _settings; }

	PlanOutcome plan(const PlanRequest &request, const LocalOccupancyGrid &grid);

	/// A stop to a hover when no safe plan exists (StopPlanner): straight ahead while that keeps
	/// clear, else aside, away from the map and from where the moving obstacles will be.
	/// `quality`, if given, gets how clear it keeps.
	trajectory::PolynomialTrajectory brake(const PlanRequest &request, const LocalOccupancyGrid &grid, StopQuality *quality = nullptr);
	/// The same measure for a trajectory being flown (a stop made earlier), from from_us on.
	StopQuality stop_quality(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const PlanRequest &request,
				 const LocalOccupancyGrid &grid) const;

	/// Whether `t` between from_us and its end (its end point if from_us is past it) comes nearer
	/// an occupied cell than tube_clearance_m (an obstacle entered its tube): the module's replan
	/// trigger, and while braking the trigger of a new stop.
	bool violates(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const LocalOccupancyGrid &grid, double *clearance_m = nullptr) const;

	/// The last guide path (start to target), for the log and the report.
	std::span<const Eigen::Vector3d> guide_path() const { return {_guide.data(), _guide_size}; }

private:
	Eigen::Vector3d local_target(const PlanRequest &request, const LocalOccupancyGrid &grid, bool &is_goal) const;
	/// The guide path into _guide by the configured front end; false if none was found.
	bool guide(const PlanRequest &request, const SearchBox &box, BlockedQuery blocked, const Eigen::Vector3d &target, PlanOutcome &out);
	/// Pieces along the guide path's edges: waypoints (3 x (M - 1)) and initial durations.
	int lay_pieces(const PlanRequest &request, int &edges_used);
	bool check(const MincoJerk &t, const DynamicLimits &limits, const LocalOccupancyGrid &grid, double &clearance_m) const;
	double now_us() const { return _clock_ns != nullptr ? static_cast<double>(_clock_ns()) * 1e-3 : 0.0; }

	LocalPlannerSettings _settings;
	uint64_t (*_clock_ns)();
	GridAstar _astar;
	KinodynamicAstar _kinodynamic;
	std::vector<PathSample> _samples;
	std::vector<Eigen::Vector3d> _sample_points;
	std::vector<size_t> _kept;
	std::vector<double> _guide_times_s;  ///< arrival time at each guide point (kinodynamic), else empty
	size_t _guide_times_size{0};
	TrajectoryObjective _objective;
	std::unique_ptr<Minimizer> _minimizer;
	std::vector<Eigen::Vector3d> _guide;
	size_t _guide_size{0};
	Eigen::Matrix3Xd _waypoints;
	std::vector<double> _durations_s;
	std::vector<double> _x, _gradient;
	std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> _piece_segments;  ///< the guide edge part of each piece
	StopPlanner _stopper;
};

}  // namespace rfa::planner
