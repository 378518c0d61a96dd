// SPDX-License-Identifier: MIT
#include "LocalPlanner.hpp"

#include <algorithm>
#include <cmath>

#include <optim/LewisOvertonLbfgs.hpp>
#include <optim/NloptLbfgs.hpp>

#include "GuidePath.hpp"
#include "MincoToPolynomial.hpp"
#include "ObstaclePlaneFinder.hpp"

namespace rfa::planner
{
namespace
{

constexpr int kMaxPieces = trajectory::PolynomialTrajectory::kMaxPieces;
constexpr int kMaxVariables = 4 * kMaxPieces - 3;
constexpr size_t kMaxGuidePoints = 512;
/// The kinodynamic path is sampled this often before it is shortened to free chords.
constexpr double kSampleInterval_s = 0.05;
/// Occupied cells this far beyond C_o of a piece give it planes: near enough to matter once
/// the optimiser moves the piece, few enough to keep the search cheap.
constexpr double kPlaneSearchMargin_m = 0.4;
constexpr double kPlaneMinAngle_rad = 45.0 * M_PI / 180.0;

}  // namespace

const char *to_string(PlanStatus status)
{
	switch (status) {
	case PlanStatus::planned: return "planned";
	case PlanStatus::no_guide_path: return "no guide path";
	case PlanStatus::optimisation_failed: return "optimisation failed";
	case PlanStatus::check_failed: return "failed the final check";
	case PlanStatus::invalid_request: return "invalid request";
	}

	return "?";
}

LocalPlanner::LocalPlanner(const LocalPlannerSettings &settings, uint64_t (*clock_ns)())
	: _clock_ns(clock_ns), _objective(kMaxPieces)
{
	_guide.resize(kMaxGuidePoints);
	_samples.resize(kMaxGuidePoints);
	_sample_points.resize(kMaxGuidePoints);
	_kept.resize(kMaxGuidePoints);
	_guide_times_s.resize(kMaxGuidePoints);
	_waypoints.setZero(3, kMaxPieces);
	_durations_s.resize(kMaxPieces);
	_x.resize(kMaxVariables);
	_gradient.resize(kMaxVariables);
	_piece_segments.resize(kMaxPieces);
	configure(settings);
}

bool LocalPlanner::configure(const LocalPlannerSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	StopSettings stop;
	stop.static_reach_m = settings.cost.clearance_m;
	stop.safe_m = settings.tube_clearance_m;
	_stopper.set_settings(stop);
	// The geometric A* is the fallback where the kinodynamic one found nothing, often because
	// there is no way: a budget it exhausts in 50-70 ms (forest, C_o 0.4 m) instead of 300 ms.
	GridAstarSettings search;
	search.max_nodes = 50000;
	_astar.configure(search);
	_kinodynamic.configure(settings.kinodynamic);

	if (settings.backend == OptimiserBackend::nlopt) {
		_minimizer = std::make_unique<NloptLbfgs>(kMaxVariables, settings.lbfgs);
	} else {
		_minimizer = std::make_unique<LewisOvertonLbfgs>(kMaxVariables, settings.lbfgs);
	}

	return true;
}

Eigen::Vector3d LocalPlanner::local_target(const PlanRequest &request, const LocalOccupancyGrid &grid, bool &is_goal) const
{
	const Eigen::Vector3d start = request.head.position_m;
	const Eigen::Vector3d to_goal = request.goal_m - start;
	const double distance = to_goal.norm();
	const double margin = _settings.cost.clearance_m;
	const Eigen::Vector3d lo = grid.window_min_m() + Eigen::Vector3d::Constant(margin);
	const Eigen::Vector3d hi = grid.window_max_m() - Eigen::Vector3d::Constant(margin);
	is_goal = distance <= _settings.horizon_m && (request.goal_m.array() >= lo.array()).all() && (request.goal_m.array() <= hi.array()).all();

	if (is_goal) {
		return request.goal_m;
	}

	Eigen::Vector3d target = start + to_goal * (std::min(distance, _settings.horizon_m) / std::max(distance, 1e-9));
	const std::span<const Eigen::Vector3d> path = request.global_path;

	if (path.size() >= 2) {
		// Along the global path from its point nearest the vehicle, as far as the horizon and the
		// window allow.
		size_t nearest = 0;

		for (size_t i = 1; i < path.size(); i++) {
			nearest = (path[i] - start).squaredNorm() < (path[nearest] - start).squaredNorm() ? i : nearest;
		}

		const double step = grid.settings().resolution_m;
		target = path[nearest];

		for (size_t i = nearest; i + 1 < path.size(); i++) {
			const Eigen::Vector3d edge = path[i + 1] - path[i];
			const int n = std::max(1, static_cast<int>(std::ceil(edge.norm() / step)));
			bool beyond = false;

			for (int k = 1; k <= n && !beyond; k++) {
				const Eigen::Vector3d p = path[i] + edge * (static_cast<double>(k) / n);
				beyond = (p - start).norm() > _settings.horizon_m || (p.array() < lo.array()).any() || (p.array() > hi.array()).any();
				target = beyond ? target : p;
			}

			if (beyond) {
				break;
			}
		}
	}

	target = target.cwiseMax(lo).cwiseMin(hi);
	target.z() = std::clamp(target.z(), request.z_min_m, request.z_max_m);
	const double step = grid.settings().resolution_m;

	// On the way, not the goal: a blocked local target moves back towards the vehicle.
	for (int i = 0; i < 200 && grid.occupied_inflated(target) && (target - start).norm() > step; i++) {
		target -= (target - start).normalized() * step;
	}

	return target;
}

bool LocalPlanner::guide(const PlanRequest &request, const SearchBox &box, BlockedQuery blocked, const Eigen::Vector3d &target,
			 PlanOutcome &out)
{
	const Eigen::Vector3d start = request.head.position_m;
	_guide_size = 0;
	_guide_times_size = 0;

	if (_settings.front_end == FrontEnd::kinodynamic) {
		// From the state being flown: a vehicle faster than the limits (they just dropped after a
		// failure) may still start at its own speed.
		const KinodynamicLimits limits{std::max(request.limits.v_max_m_s, 1.01 * request.head.velocity_m_s.norm()),
					       request.limits.a_max_m_s2};
		out.search = _kinodynamic.search(start, request.head.velocity_m_s, target, Eigen::Vector3d::Zero(), limits, box, blocked);
		out.front_end = FrontEnd::kinodynamic;

		if (out.search == SearchResult::found) {
			const double interval_s = std::max(kSampleInterval_s, _kinodynamic.duration_s() / static_cast<double>(_samples.size() - 1));
			const size_t n = _kinodynamic.sample(interval_s, _samples);

			for (size_t i = 0; i < n; i++) {
				_sample_points[i] = _samples[i].position_m;
			}

			_guide_size = shorten_to_edges({_sample_points.data(), n}, 0.5 * _astar.settings().resolution_m, _settings.guide_edge_max_m,
						       blocked, _kept);

			for (size_t i = 0; i < _guide_size; i++) {
				_guide[i] = _samples[_kept[i]].position_m;
				_guide_times_s[i] = _samples[_kept[i]].time_s;
			}

			_guide_times_size = _guide_size;

			if (_guide_size >= 2) {
				return true;
			}
		}
	}

	out.search = _astar.search(start, target, box, blocked);
	out.front_end = FrontEnd::geometric;
	_guide_times_size = 0;

	if (out.search != SearchResult::found || _astar.path().size() < 2) {
		return false;
	}

	const std::span<const Eigen::Vector3d> path = _astar.path();
	_guide_size = std::min(path.size(), _guide.size());
	std::copy(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(_guide_size), _guide.begin());
	return true;
}

int LocalPlanner::lay_pieces(const PlanRequest &request, int &edges_used)
{
	// Each guide edge gets whole pieces of about piece_length_m (at least one), so that no piece's
	// chord cuts a corner of the guide path; at most kMaxPieces in all, edges beyond are left out.
	int pieces = 0;
	edges_used = 0;

	const double speed = _settings.initial_speed_fraction * request.limits.v_max_m_s;
	const bool timed = _guide_times_size == _guide_size;

	for (size_t e = 0; e + 1 < _guide_size && pieces < kMaxPieces; e++) {
		const Eigen::Vector3d a = _guide[e];
		const Eigen::Vector3d b = _guide[e + 1];
		const double length = (b - a).norm();
		const int n = std::clamp(static_cast<int>(std::lround(length / _settings.piece_length_m)), 1, kMaxPieces - pieces);
		// The kinodynamic path's own timing where there is one (it keeps to v_max and a_max);
		// else the speed fraction, and never faster than a rest-to-rest move under a_max, so that
		// the first guess of a short edge is not far beyond the limits.
		const double edge_s = timed ? _guide_times_s[e + 1] - _guide_times_s[e] : length / speed;
		const double piece_s = std::max({0.2, edge_s / n, 2.0 * std::sqrt(length / n / request.limits.a_max_m_s2)});

		for (int k = 0; k < n; k++) {
			_piece_segments[static_cast<size_t>(pieces + k)] = {a + (b - a) * (static_cast<double>(k) / n), a + (b - a) * (static_cast<double>(k + 1) / n)};
			_durations_s[static_cast<size_t>(pieces + k)] = piece_s;
		}

		pieces += n;
		edges_used++;
	}

	for (int i = 0; i + 1 < pieces; i++) {
		_waypoints.col(i) = _piece_segments[static_cast<size_t>(i)].second;
	}

	return pieces;
}

bool LocalPlanner::check(const MincoJerk &t, const DynamicLimits &limits, const LocalOccupancyGrid &grid, double &clearance_m) const
{
	const double tolerance = _settings.limit_tolerance;
	const double reach = _settings.cost.clearance_m;
	const Eigen::Vector3d start = t.derivative(0, 0.0, 0);
	// Where the vehicle already is nearer an obstacle than the check allows (a person stepped up
	// to it), the way out may not come nearer still; beyond C_o of the start the check's own value.
	const double own_radius = reach + grid.settings().resolution_m;
	const double near_start_m = std::min(_settings.min_clearance_m, grid.nearest_occupied_distance(start, reach) - 0.02);
	// A sample whose cell no occupied cell centre lies within the grid's inflation radius of is
	// farther than that radius less a cell diagonal from every occupied cell (half a diagonal at
	// each end): one lookup instead of a search where that already clears the check.
	const double res = grid.settings().resolution_m;
	const double clear_if_not_inflated_m = grid.settings().inflation_radius_m - std::sqrt(3.0) * res;
	clearance_m = reach;
	bool ok = true;

	for (int i = 0; i < t.piece_count(); i++) {
		const int samples = std::max(1, static_cast<int>(std::ceil(t.duration_s(i) / _settings.check_step_s)));

		for (int j = 0; j <= samples; j++) {
			const double at = t.duration_s(i) * j / samples;
			const Eigen::Vector3d p = t.derivative(i, at, 0);
			const double required = (p - start).norm() <= own_radius ? near_start_m : _settings.min_clearance_m;
			const bool searched = clear_if_not_inflated_m < required || grid.occupied_inflated(p) || !p.allFinite();
			const double clearance = searched ? grid.nearest_occupied_distance(p, reach) : reach;
			clearance_m = std::min(clearance_m, clearance);
			ok = ok && clearance >= required && t.derivative(i, at, 1).norm() <= tolerance * limits.v_max_m_s
			     && t.derivative(i, at, 2).norm() <= tolerance * limits.a_max_m_s2;
		}
	}

	return ok;
}

PlanOutcome LocalPlanner::plan(const PlanRequest &request, const LocalOccupancyGrid &grid)
{
	PlanOutcome out;

	if (!finite(request.head) || !request.goal_m.allFinite() || !request.limits.valid() || !(request.z_max_m > request.z_min_m)) {
		return out;
	}

	const double t0 = now_us();
	const Eigen::Vector3d start = request.head.position_m;
	bool is_goal = false;
	out.target_m = local_target(request, grid, is_goal);

	SearchBox box;
	box.min_m = grid.window_min_m();
	box.max_m = grid.window_max_m();
	box.min_m.z() = std::max(box.min_m.z(), std::min(request.z_min_m, start.z()));
	box.max_m.z() = std::min(box.max_m.z(), std::max(request.z_max_m, start.z()));
	// The vehicle itself may sit within C_o of an obstacle (pushed there after a failure): the
	// cells about it do not block, or no search could leave.
	const double own_radius = _settings.cost.clearance_m + grid.settings().resolution_m;
	const auto blocked = [&](const Eigen::Vector3d &p) { return (p - start).norm() > own_radius && grid.occupied_inflated(p); };

	if (!guide(request, box, blocked, out.target_m, out)) {
		out.status = PlanStatus::no_guide_path;
		out.time_front_end_us = now_us() - t0;
		return out;
	}

	const double t1 = now_us();
	out.time_front_end_us = t1 - t0;

	int edges_used = 0;
	const int pieces = lay_pieces(request, edges_used);
	out.reaches_goal = is_goal && edges_used == static_cast<int>(_guide_size) - 1;

	if (!out.reaches_goal) {
		out.target_m = _guide[static_cast<size_t>(edges_used)];
	}

	BoundaryState tail;
	tail.position_m = out.target_m;
	TrajectoryCostSettings cost = _settings.cost;
	cost.limits = {request.limits.v_max_m_s * _settings.limit_margin, request.limits.a_max_m_s2 * _settings.limit_margin,
		       request.limits.j_max_m_s3 * _settings.limit_margin};
	bool passed = false;
	const int n = 4 * pieces - 3;
	const std::span<double> x{_x.data(), static_cast<size_t>(n)};
	const std::span<double> gradient{_gradient.data(), static_cast<size_t>(n)};

	// A trajectory that fails the check is optimised again with stronger penalties.
	for (int attempt = 0; attempt < 2 && !passed; attempt++) {
		if (!_objective.set_problem(request.head, tail, pieces, cost)) {
			out.status = PlanStatus::invalid_request;
			return out;
		}

		for (int i = 0; i < pieces; i++) {
			const auto &[a, b] = _piece_segments[static_cast<size_t>(i)];
			add_obstacle_planes(grid, a, b, cost.clearance_m + kPlaneSearchMargin_m, kPlaneMinAngle_rad, i, _objective.planes());
		}

		_objective.pack(_waypoints.leftCols(pieces - 1), {_durations_s.data(), static_cast<size_t>(pieces)}, x);
		out.optimisation = _minimizer->minimize(_objective, x);

		if (!out.optimisation.usable() || !std::isfinite(_objective.evaluate(x, gradient))) {
			out.status = PlanStatus::optimisation_failed;
			break;
		}

		out.cost = _objective.last_breakdown();
		const double check_start = now_us();
		passed = check(_objective.trajectory(), request.limits, grid, out.min_clearance_m);
		out.time_check_us += now_us() - check_start;
		out.status = passed ? PlanStatus::planned : PlanStatus::check_failed;
		cost.weights.collision *= 10.0;
		cost.weights.dynamics *= 10.0;
	}

	out.time_back_end_us = now_us() - t1 - out.time_check_us;

	if (passed) {
		out.trajectory = to_polynomial(_objective.trajectory(), request.start_us, request.yaw_rad);
	}

	return out;
}

trajectory::PolynomialTrajectory LocalPlanner::brake(const PlanRequest &request, const LocalOccupancyGrid &grid, StopQuality *quality)
{
	return _stopper.plan(request, grid, quality);
}

StopQuality LocalPlanner::stop_quality(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const PlanRequest &request,
				       const LocalOccupancyGrid &grid) const
{
	return _stopper.quality(t, from_us, request, grid);
}

bool LocalPlanner::violates(const trajectory::PolynomialTrajectory &t, uint64_t from_us, const LocalOccupancyGrid &grid, double *clearance_m) const
{
	const uint64_t end_us = t.start_us + static_cast<uint64_t>(t.total_duration_s() * 1e6);
	const uint64_t step_us = std::max<uint64_t>(1, static_cast<uint64_t>(_settings.check_step_s * 1e6));
	double nearest = _settings.cost.clearance_m;

	// Past its end the trajectory holds its last point (a hover): that point is still checked.
	for (uint64_t at = std::min(std::max(from_us, t.start_us), end_us); at <= end_us; at += step_us) {
		nearest = std::min(nearest, grid.nearest_occupied_distance(t.evaluate(at).position, _settings.cost.clearance_m));
	}

	if (clearance_m != nullptr) {
		*clearance_m = nearest;
	}

	return nearest < _settings.tube_clearance_m;
}

}  // namespace rfa::planner
