// SPDX-License-Identifier: MIT
#include "KinodynamicAstar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "DoubleIntegratorCost.hpp"

namespace rfa::planner
{

namespace
{

constexpr int kAxisBits = 21;
/// Limits are checked with this relative slack, for rounding only.
constexpr double kSlack = 1e-9;
/// Velocity along the connection is checked at least this often [s]: |v| is a quartic in t there.
constexpr double kConnectionCheck_s = 0.01;

}  // namespace

bool KinodynamicLimits::valid() const
{
	return std::isfinite(v_max_m_s) && v_max_m_s > 0.0 && std::isfinite(a_max_m_s2) && a_max_m_s2 > 0.0;
}

bool KinodynamicAstarSettings::valid() const
{
	return acceleration_levels >= 1 && acceleration_levels <= 5 && std::isfinite(primitive_duration_s) && primitive_duration_s > 0.0
	       && primitive_duration_s <= 5.0 && std::isfinite(time_weight) && time_weight > 0.0 && std::isfinite(heuristic_weight)
	       && heuristic_weight >= 1.0 && std::isfinite(hash_resolution_m) && hash_resolution_m > 0.0 && std::isfinite(collision_step_m)
	       && collision_step_m > 0.0 && std::isfinite(shot_distance_m) && shot_distance_m >= 0.0 && max_nodes >= 2
	       && max_nodes <= (1u << 24);
}

bool KinodynamicAstar::configure(const KinodynamicAstarSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	const int per_axis = 2 * settings.acceleration_levels + 1;
	_inputs.assign(static_cast<size_t>(per_axis * per_axis * per_axis), Eigen::Vector3d::Zero());
	_nodes.assign(settings.max_nodes, Node{});
	_table.reserve(settings.max_nodes);
	_open.reserve(settings.max_nodes);
	_segments.assign(settings.max_nodes + 1, CubicSegment{});
	_segment_count = 0;
	_node_count = 0;
	return true;
}

uint64_t KinodynamicAstar::key(const Eigen::Vector3d &p) const
{
	const Eigen::Vector3d cell = ((p - _box.min_m) / _settings.hash_resolution_m).array().floor();
	return (static_cast<uint64_t>(cell.x()) << (2 * kAxisBits)) | (static_cast<uint64_t>(cell.y()) << kAxisBits)
	       | static_cast<uint64_t>(cell.z());
}

double KinodynamicAstar::heuristic(const Eigen::Vector3d &p, const Eigen::Vector3d &v, double *duration_s) const
{
	// No path is shorter in time than the straight line at top speed.
	const double min_duration_s = (_goal - p).norm() / _limits.v_max_m_s;
	const TimedCost c = min_time_weighted_cost(p, v, _goal, _goal_velocity, _settings.time_weight, min_duration_s);

	if (duration_s != nullptr) {
		*duration_s = c.duration_s;
	}

	return c.cost;
}

bool KinodynamicAstar::primitive_free(const Eigen::Vector3d &p, const Eigen::Vector3d &v, const Eigen::Vector3d &a, double speed_bound,
				      BlockedQuery blocked) const
{
	// The speed along a primitive never exceeds the larger end speed (|v| is convex in t), so
	// these samples are at most collision_step_m apart.
	const double tau = _settings.primitive_duration_s;
	const int n = std::max(1, static_cast<int>(std::ceil(speed_bound * tau / _settings.collision_step_m)));

	for (int i = 1; i <= n; i++) {
		const double t = tau * i / n;
		const Eigen::Vector3d q = p + t * (v + 0.5 * t * a);

		if (!_box.contains(q) || blocked(q)) {
			return false;
		}
	}

	return true;
}

bool KinodynamicAstar::try_shot(const Node &node, BlockedQuery blocked, CubicSegment &shot) const
{
	double best_s = 0.0;
	heuristic(node.p, node.v, &best_s);

	if (best_s <= 0.0) {
		shot = CubicSegment{node.p, node.v, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0};
		return true;
	}

	const double v_max = _limits.v_max_m_s * (1.0 + kSlack);
	const double a_max = _limits.a_max_m_s2 * (1.0 + kSlack);

	// The cost-optimal duration may demand more than a_max (the heuristic knows no limits):
	// slower connections ask less, so a few longer ones are tried before giving up.
	for (const double stretch : {1.0, 1.25, 1.6, 2.0, 2.5, 3.2}) {
		const double duration_s = best_s * stretch;
		const CubicSegment s = connect_states(node.p, node.v, _goal, _goal_velocity, duration_s);

		// |a| is linear in t, so it peaks at an end.
		if (s.acceleration(0.0).norm() > a_max || s.acceleration(duration_s).norm() > a_max) {
			continue;
		}

		const int n = std::max({1, static_cast<int>(std::ceil(duration_s * _limits.v_max_m_s / _settings.collision_step_m)),
					static_cast<int>(std::ceil(duration_s / kConnectionCheck_s))});
		bool within_limits = true;

		for (int i = 1; i <= n && within_limits; i++) {
			within_limits = s.velocity(duration_s * i / n).norm() <= v_max;
		}

		if (!within_limits) {
			continue;
		}

		// Within v_max the samples are at most collision_step_m apart.
		for (int i = 1; i <= n; i++) {
			const Eigen::Vector3d q = s.position(duration_s * i / n);

			if (!_box.contains(q) || blocked(q)) {
				return false;
			}
		}

		shot = s;
		return true;
	}

	return false;
}

SearchResult KinodynamicAstar::search(const Eigen::Vector3d &start_m, const Eigen::Vector3d &start_velocity_m_s, const Eigen::Vector3d &goal_m,
				      const Eigen::Vector3d &goal_velocity_m_s, const KinodynamicLimits &limits, const SearchBox &box,
				      BlockedQuery blocked)
{
	_segment_count = 0;
	_duration_s = 0.0;
	_cost = 0.0;
	_node_count = 0;
	_expanded = 0;
	_table.reset();
	_open.clear();

	if (!limits.valid() || !box.valid() || !box.contains(start_m) || !box.contains(goal_m) || !start_velocity_m_s.allFinite()
	    || !goal_velocity_m_s.allFinite() || goal_velocity_m_s.norm() > limits.v_max_m_s
	    || ((box.max_m - box.min_m) / _settings.hash_resolution_m).maxCoeff() >= (1 << kAxisBits) - 1) {
		return SearchResult::invalid_input;
	}

	if (blocked(start_m)) {
		return SearchResult::start_blocked;
	}

	if (blocked(goal_m)) {
		return SearchResult::goal_blocked;
	}

	_limits = limits;
	_box = box;
	_goal = goal_m;
	_goal_velocity = goal_velocity_m_s;

	// The input grid for this a_max, pulled radially into the ball |a| <= a_max.
	const int levels = _settings.acceleration_levels;
	const double a_step = limits.a_max_m_s2 / levels;
	size_t count = 0;

	for (int i = -levels; i <= levels; i++) {
		for (int j = -levels; j <= levels; j++) {
			for (int k = -levels; k <= levels; k++) {
				Eigen::Vector3d a = Eigen::Vector3d(i, j, k) * a_step;
				const double norm = a.norm();

				if (norm > limits.a_max_m_s2) {
					a *= limits.a_max_m_s2 / norm;
				}

				_inputs[count++] = a;
			}
		}
	}

	const double tau = _settings.primitive_duration_s;
	const double rho = _settings.time_weight;
	const double weight = _settings.heuristic_weight;
	const double v_max = limits.v_max_m_s * (1.0 + kSlack);

	const uint32_t start = _node_count++;
	_nodes[start] = {start_m, start_velocity_m_s, Eigen::Vector3d::Zero(), 0.0, key(start_m), NodeTable::kNone, State::open};
	_table.insert(_nodes[start].key, start);
	_open.push(start, weight * heuristic(start_m, start_velocity_m_s, nullptr));

	while (!_open.empty()) {
		const uint32_t current = _open.pop();
		Node &node = _nodes[current];
		node.state = State::closed;
		_expanded++;

		if ((node.p - goal_m).norm() <= _settings.shot_distance_m) {
			CubicSegment shot;

			if (try_shot(node, blocked, shot)) {
				build_path(current, shot);
				return SearchResult::found;
			}
		}

		for (const Eigen::Vector3d &a : _inputs) {
			const Eigen::Vector3d v1 = node.v + a * tau;
			const double speed1 = v1.norm();

			if (speed1 > v_max) {
				continue;
			}

			const Eigen::Vector3d p1 = node.p + tau * (node.v + 0.5 * tau * a);

			if (!box.contains(p1)) {
				continue;
			}

			const uint64_t k1 = key(p1);

			if (k1 == node.key) {
				continue;  // no progress beyond the cell
			}

			const uint32_t existing = _table.find(k1);

			if (existing != NodeTable::kNone && _nodes[existing].state == State::closed) {
				continue;
			}

			const double g1 = node.g + (a.squaredNorm() + rho) * tau;

			if (existing != NodeTable::kNone && g1 >= _nodes[existing].g) {
				continue;
			}

			if (!primitive_free(node.p, node.v, a, std::max(node.v.norm(), speed1), blocked)) {
				continue;
			}

			const double f1 = g1 + weight * heuristic(p1, v1, nullptr);

			if (existing != NodeTable::kNone) {
				// A cheaper arrival in an open cell replaces the state there.
				Node &n = _nodes[existing];
				n.p = p1;
				n.v = v1;
				n.input = a;
				n.g = g1;
				n.parent = current;
				_open.update(existing, f1);
				continue;
			}

			if (_node_count >= _settings.max_nodes) {
				return SearchResult::budget_exhausted;
			}

			const uint32_t n = _node_count++;
			_nodes[n] = {p1, v1, a, g1, k1, current, State::open};
			_table.insert(k1, n);
			_open.push(n, f1);
		}
	}

	return SearchResult::no_path;
}

void KinodynamicAstar::build_path(uint32_t last, const CubicSegment &shot)
{
	size_t primitives = 0;

	for (uint32_t n = last; _nodes[n].parent != NodeTable::kNone; n = _nodes[n].parent) {
		primitives++;
	}

	const double tau = _settings.primitive_duration_s;
	size_t i = primitives;

	for (uint32_t n = last; _nodes[n].parent != NodeTable::kNone; n = _nodes[n].parent) {
		const Node &parent = _nodes[_nodes[n].parent];
		_segments[--i] = CubicSegment{parent.p, parent.v, 0.5 * _nodes[n].input, Eigen::Vector3d::Zero(), tau};
	}

	_segment_count = primitives;
	_duration_s = static_cast<double>(primitives) * tau;
	_cost = _nodes[last].g;

	if (shot.duration_s > 0.0 || _segment_count == 0) {
		_segments[_segment_count++] = shot;
		_duration_s += shot.duration_s;
		_cost += connection_effort(shot.p0_m, shot.v0_m_s, _goal, _goal_velocity, shot.duration_s)
			 + _settings.time_weight * shot.duration_s;
	}
}

size_t KinodynamicAstar::sample_count(double interval_s) const
{
	if (_segment_count == 0 || !std::isfinite(interval_s) || interval_s <= 0.0) {
		return 0;
	}

	const double steps = std::floor(_duration_s / interval_s + 1e-9);
	return static_cast<size_t>(steps) + 1 + (steps * interval_s < _duration_s - 1e-9 ? 1 : 0);
}

size_t KinodynamicAstar::sample(double interval_s, std::span<PathSample> out) const
{
	const size_t count = std::min(sample_count(interval_s), out.size());
	size_t segment = 0;
	double segment_start_s = 0.0;

	for (size_t k = 0; k < count; k++) {
		const double t = std::min(static_cast<double>(k) * interval_s, _duration_s);

		while (segment + 1 < _segment_count && t > segment_start_s + _segments[segment].duration_s) {
			segment_start_s += _segments[segment].duration_s;
			segment++;
		}

		const CubicSegment &s = _segments[segment];
		const double local = std::clamp(t - segment_start_s, 0.0, s.duration_s);
		out[k] = {t, s.position(local), s.velocity(local), s.acceleration(local)};
	}

	if (count > 0 && count == sample_count(interval_s)) {
		// The last sample is the end exactly.
		const CubicSegment &s = _segments[_segment_count - 1];
		out[count - 1] = {_duration_s, s.position(s.duration_s), s.velocity(s.duration_s), s.acceleration(s.duration_s)};
	}

	return count;
}

}  // namespace rfa::planner
