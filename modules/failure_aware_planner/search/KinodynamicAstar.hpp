// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "BlockedQuery.hpp"
#include "CubicSegment.hpp"
#include "IndexedMinHeap.hpp"
#include "NodeTable.hpp"
#include "SearchBox.hpp"
#include "SearchResult.hpp"

namespace rfa::planner
{

/// The front end's dynamic limits. The planner lowers a_max_m_s2 to a_max,f (paper Eq. 33) once
/// the FDD reports a rotor failure; they are per query, so that needs no reconfiguration.
struct KinodynamicLimits {
	double v_max_m_s{2.0};
	double a_max_m_s2{3.0};

	bool valid() const;
};

struct KinodynamicAstarSettings {
	/// Accelerations per axis: -a_max .. a_max in 2 levels + 1 steps (2: 5 x 5 x 5 inputs), the
	/// grid pulled radially into the ball |a| <= a_max, which is the limit the back end enforces.
	int acceleration_levels{2};
	double primitive_duration_s{0.6};
	double time_weight{10.0};            ///< rho of J = integral |a|^2 + rho T [(m/s^2)^2]
	/// f = g + weight h: above 1 the search trades optimality for far fewer expansions
	/// (Fast-Planner's lambda_heu is 5).
	double heuristic_weight{5.0};
	double hash_resolution_m{0.1};       ///< one state per cell of this size: the closed-set pruning
	double collision_step_m{0.05};       ///< primitives are checked at points at most this far apart
	double shot_distance_m{3.0};         ///< expanded states this close to the goal try the analytic connection
	uint32_t max_nodes{30000};           ///< node budget

	bool valid() const;
};

/// A sample of the found path.
struct PathSample {
	double time_s;
	Eigen::Vector3d position_m;
	Eigen::Vector3d velocity_m_s;
	Eigen::Vector3d acceleration_m_s2;
};

/// The paper's front end ("dynamic A*"; Zhou et al., "Robust and efficient quadrotor trajectory
/// generation for fast autonomous flight", RA-L 2019): A* over double-integrator states [p, v]
/// with constant-acceleration primitives, cost J = integral |a|^2 + rho T, the closed-form
/// minimum of that cost as heuristic, one state per position cell (a cheaper arrival replaces the
/// open one), and a one-shot cubic connection to the goal state once near it. Every primitive
/// and the connection are checked against the occupancy query (use the inflated map) at points
/// collision_step_m apart, and against v_max (exact: |v| of a primitive peaks at an end) and
/// a_max. Node pool, table, heap and path storage are sized in configure(); a search allocates
/// nothing.
class KinodynamicAstar
{
public:
	explicit KinodynamicAstar(const KinodynamicAstarSettings &settings = {}) { configure(settings); }
	bool configure(const KinodynamicAstarSettings &settings);

	SearchResult search(const Eigen::Vector3d &start_m, const Eigen::Vector3d &start_velocity_m_s, const Eigen::Vector3d &goal_m,
			    const Eigen::Vector3d &goal_velocity_m_s, const KinodynamicLimits &limits, const SearchBox &box,
			    BlockedQuery blocked);

	/// The last found path: the primitives in order, then the analytic connection; empty after a
	/// failed search.
	std::span<const CubicSegment> segments() const { return {_segments.data(), _segment_count}; }
	double duration_s() const { return _duration_s; }
	/// Cost J of the found path.
	double cost() const { return _cost; }

	/// Samples at 0, interval_s, 2 interval_s, ... and at the end; returns how many were written
	/// (at most out.size()). sample_count() says how many there are.
	size_t sample(double interval_s, std::span<PathSample> out) const;
	size_t sample_count(double interval_s) const;

	uint32_t expanded_nodes() const { return _expanded; }
	uint32_t created_nodes() const { return _node_count; }
	const KinodynamicAstarSettings &settings() const { return _settings; }

private:
	enum class State : uint8_t { open, closed };

	struct Node {
		Eigen::Vector3d p;
		Eigen::Vector3d v;
		Eigen::Vector3d input;   ///< acceleration of the primitive from the parent
		double g;
		uint64_t key;
		uint32_t parent;
		State state;
	};

	uint64_t key(const Eigen::Vector3d &p) const;
	double heuristic(const Eigen::Vector3d &p, const Eigen::Vector3d &v, double *duration_s) const;
	bool primitive_free(const Eigen::Vector3d &p, const Eigen::Vector3d &v, const Eigen::Vector3d &a, double speed_bound,
			    BlockedQuery blocked) const;
	/// The connection from a node to the goal, checked; true and `shot` set if it holds.
	bool try_shot(const Node &node, BlockedQuery blocked, CubicSegment &shot) const;
	void build_path(uint32_t last, const CubicSegment &shot);

	KinodynamicAstarSettings _settings;
	std::vector<Eigen::Vector3d> _inputs;   ///< the primitives' accelerations for the current a_max
	std::vector<Node> _nodes;
	uint32_t _node_count{0};
	uint32_t _expanded{0};
	NodeTable _table;
	IndexedMinHeap _open;
	std::vector<CubicSegment> _segments;
	size_t _segment_count{0};
	double _duration_s{0.0};
	double _cost{0.0};

	// The current query.
	KinodynamicLimits _limits;
	SearchBox _box;
	Eigen::Vector3d _goal{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _goal_velocity{Eigen::Vector3d::Zero()};
};

}  // namespace rfa::planner
