// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "BlockedQuery.hpp"
#include "IndexedMinHeap.hpp"
#include "NodeTable.hpp"
#include "SearchBox.hpp"
#include "SearchResult.hpp"

namespace rfa::planner
{

struct GridAstarSettings {
	double resolution_m{0.1};          ///< search cells, aligned to the box's minimum corner
	uint32_t max_nodes{200000};        ///< node budget: cells looked at (free or blocked)
	double heuristic_weight{1.0};      ///< 1: shortest paths; above 1: weighted A*, faster, longer
	/// A diagonal move needs its axis-aligned sub-moves free too, so paths never squeeze between
	/// two blocked cells that touch at an edge or corner.
	bool allow_corner_cutting{false};
	/// Line-of-sight pruning of the cell path: a point is dropped when the segment past it crosses
	/// only free cells (every cell it crosses is tested, not samples along it).
	bool shorten_path{true};

	bool valid() const;
};

/// Geometric A* on a 26-connected grid (EGO-Planner uses it to guide the optimiser around
/// obstacles) over any occupancy query. The heuristic is the exact cost of 26-connected moves in
/// free space (3-D octile distance), admissible and consistent, so with weight 1 the path is a
/// shortest grid path. Blocked cells are queried once per search and remembered. Node pool, table
/// and heap are sized in configure(); a search allocates nothing.
class GridAstar
{
public:
	explicit GridAstar(const GridAstarSettings &settings = {}) { configure(settings); }
	bool configure(const GridAstarSettings &settings);

	/// From the cell of `start_m` to the cell of `goal_m` within `box`. The path (path()) runs
	/// from start_m through the centres of the cells between to goal_m.
	SearchResult search(const Eigen::Vector3d &start_m, const Eigen::Vector3d &goal_m, const SearchBox &box, BlockedQuery blocked);

	/// The last found path, shortened if the settings say so; empty after a failed search.
	std::span<const Eigen::Vector3d> path() const { return {_path.data(), _path_size}; }
	/// The same before shortening: neighbouring cells only.
	std::span<const Eigen::Vector3d> cell_path() const { return {_cell_path.data(), _cell_path_size}; }
	static double length_m(std::span<const Eigen::Vector3d> path);

	uint32_t expanded_nodes() const { return _expanded; }
	uint32_t created_nodes() const { return _node_count; }
	const GridAstarSettings &settings() const { return _settings; }

private:
	enum class State : uint8_t { blocked, unvisited, open, closed };

	struct Node {
		Eigen::Vector3i cell;
		double g;
		uint32_t parent;
		State state;
	};

	uint64_t key(const Eigen::Vector3i &cell) const;
	bool in_grid(const Eigen::Vector3i &cell) const;
	Eigen::Vector3d centre(const Eigen::Vector3i &cell) const;
	double heuristic(const Eigen::Vector3i &cell) const;
	/// The node of `cell`, created (its blocked state queried) if new; kNone if the budget is spent.
	uint32_t node_of(const Eigen::Vector3i &cell, BlockedQuery blocked);
	/// Whether the move from `from` by `step` stays off blocked cells (corner cutting rule);
	/// false with `budget_spent` set if the budget ran out while asking.
	bool move_free(const Eigen::Vector3i &from, const Eigen::Vector3i &step, BlockedQuery blocked, bool &budget_spent);
	bool segment_free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, BlockedQuery blocked) const;
	void build_path(uint32_t goal_node, const Eigen::Vector3d &start_m, const Eigen::Vector3d &goal_m, BlockedQuery blocked);

	GridAstarSettings _settings;
	std::vector<Node> _nodes;
	uint32_t _node_count{0};
	uint32_t _expanded{0};
	NodeTable _table;
	IndexedMinHeap _open;
	std::vector<Eigen::Vector3d> _cell_path;
	size_t _cell_path_size{0};
	std::vector<Eigen::Vector3d> _path;
	size_t _path_size{0};

	// The current query.
	SearchBox _box;
	Eigen::Vector3i _cells{0, 0, 0};  ///< grid size in cells
	Eigen::Vector3i _goal_cell{0, 0, 0};
};

}  // namespace rfa::planner
