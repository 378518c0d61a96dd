// SPDX-License-Identifier: MIT
#include "GridAstar.hpp"

#include <map/VoxelTraversal.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rfa::planner
{

namespace
{

constexpr int kAxisBits = 21;
constexpr int kMaxCellsPerAxis = 1 << kAxisBits;

/// The 26 neighbour steps with their lengths in cells.
struct Step {
	Eigen::Vector3i d;
	double length;
};

std::array<Step, 26> make_steps()
{
	std::array<Step, 26> steps{};
	size_t n = 0;

	for (int x = -1; x <= 1; x++) {
		for (int y = -1; y <= 1; y++) {
			for (int z = -1; z <= 1; z++) {
				if (x != 0 || y != 0 || z != 0) {
					steps[n++] = {{x, y, z}, std::sqrt(static_cast<double>(x * x + y * y + z * z))};
				}
			}
		}
	}

	return steps;
}

const std::array<Step, 26> kSteps = make_steps();

}  // namespace

bool GridAstarSettings::valid() const
{
	return std::isfinite(resolution_m) && resolution_m > 0.0 && max_nodes >= 2 && max_nodes <= (1u << 26)
	       && std::isfinite(heuristic_weight) && heuristic_weight >= 1.0;
}

bool GridAstar::configure(const GridAstarSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	_nodes.assign(settings.max_nodes, Node{});
	_table.reserve(settings.max_nodes);
	_open.reserve(settings.max_nodes);
	_cell_path.assign(settings.max_nodes + 2, Eigen::Vector3d::Zero());
	_path.assign(settings.max_nodes + 2, Eigen::Vector3d::Zero());
	_node_count = 0;
	_cell_path_size = _path_size = 0;
	return true;
}

uint64_t GridAstar::key(const Eigen::Vector3i &cell) const
{
	return (static_cast<uint64_t>(cell.x()) << (2 * kAxisBits)) | (static_cast<uint64_t>(cell.y()) << kAxisBits)
	       | static_cast<uint64_t>(cell.z());
}

bool GridAstar::in_grid(const Eigen::Vector3i &cell) const
{
	return (cell.array() >= 0).all() && (cell.array() < _cells.array()).all();
}

Eigen::Vector3d GridAstar::centre(const Eigen::Vector3i &cell) const
{
	return _box.min_m + (cell.cast<double>() + Eigen::Vector3d::Constant(0.5)) * _settings.resolution_m;
}

double GridAstar::heuristic(const Eigen::Vector3i &cell) const
{
	// 3-D octile distance: sqrt(3) along the smallest difference, sqrt(2) along the next.
	Eigen::Vector3d d = (cell - _goal_cell).cwiseAbs().cast<double>();
	std::sort(d.data(), d.data() + 3);
	const double cells = (std::sqrt(3.0) - std::sqrt(2.0)) * d[0] + (std::sqrt(2.0) - 1.0) * d[1] + d[2];
	return _settings.heuristic_weight * cells * _settings.resolution_m;
}

uint32_t GridAstar::node_of(const Eigen::Vector3i &cell, BlockedQuery blocked)
{
	const uint64_t k = key(cell);
	const uint32_t found = _table.find(k);

	if (found != NodeTable::kNone) {
		return found;
	}

	if (_node_count >= _settings.max_nodes) {
		return NodeTable::kNone;
	}

	// The goal's cell is free whatever its centre is: goal_m is (as the start's is, start_m).
	const bool is_blocked = cell != _goal_cell && blocked(centre(cell));
	const uint32_t n = _node_count++;
	_nodes[n] = {cell, std::numeric_limits<double>::infinity(), NodeTable::kNone, is_blocked ? State::blocked : State::unvisited};
	_table.insert(k, n);
	return n;
}

bool GridAstar::move_free(const Eigen::Vector3i &from, const Eigen::Vector3i &step, BlockedQuery blocked, bool &budget_spent)
{
	const int axes = step.cwiseAbs().sum();

	if (axes < 2 || _settings.allow_corner_cutting) {
		return true;
	}

	// Every proper sub-move of a diagonal step (its non-zero components, some left out).
	for (int mask = 1; mask < 7; mask++) {
		Eigen::Vector3i sub = Eigen::Vector3i::Zero();
		bool proper = true;

		for (int i = 0; i < 3; i++) {
			if (mask & (1 << i)) {
				proper = proper && step[i] != 0;
				sub[i] = step[i];
			}
		}

		if (!proper || sub == step) {
			continue;
		}

		const uint32_t n = node_of(from + sub, blocked);

		if (n == NodeTable::kNone) {
			budget_spent = true;
			return false;
		}

		if (_nodes[n].state == State::blocked) {
			return false;
		}
	}

	return true;
}

SearchResult GridAstar::search(const Eigen::Vector3d &start_m, const Eigen::Vector3d &goal_m, const SearchBox &box, BlockedQuery blocked)
{
	_cell_path_size = _path_size = 0;
	_node_count = 0;
	_expanded = 0;
	_table.reset();
	_open.clear();

	if (!box.valid() || !box.contains(start_m) || !box.contains(goal_m)) {
		return SearchResult::invalid_input;
	}

	const Eigen::Vector3d extent = (box.max_m - box.min_m) / _settings.resolution_m;

	if (extent.maxCoeff() >= kMaxCellsPerAxis - 1) {
		return SearchResult::invalid_input;
	}

	_box = box;
	_cells = extent.array().ceil().cast<int>().max(1).matrix();
	const auto cell_of = [&](const Eigen::Vector3d &p) {
		return ((p - box.min_m) / _settings.resolution_m).array().floor().cast<int>().min(_cells.array() - 1).matrix().eval();
	};
	const Eigen::Vector3i start_cell = cell_of(start_m);
	_goal_cell = cell_of(goal_m);

	if (blocked(start_m)) {
		return SearchResult::start_blocked;
	}

	if (blocked(goal_m)) {
		return SearchResult::goal_blocked;
	}

	// The start node is free whatever its cell centre is: the vehicle is at start_m.
	const uint32_t start = _node_count++;
	_nodes[start] = {start_cell, 0.0, NodeTable::kNone, State::open};
	_table.insert(key(start_cell), start);
	_open.push(start, heuristic(start_cell));

	while (!_open.empty()) {
		const uint32_t current = _open.pop();
		Node &node = _nodes[current];
		node.state = State::closed;
		_expanded++;

		if (node.cell == _goal_cell) {
			build_path(current, start_m, goal_m, blocked);
			return SearchResult::found;
		}

		const Eigen::Vector3i cell = node.cell;
		const double g = node.g;

		for (const Step &step : kSteps) {
			const Eigen::Vector3i next_cell = cell + step.d;

			if (!in_grid(next_cell)) {
				continue;
			}

			const uint32_t next = node_of(next_cell, blocked);

			if (next == NodeTable::kNone) {
				return SearchResult::budget_exhausted;
			}

			const State state = _nodes[next].state;
			const double cost = g + step.length * _settings.resolution_m;

			if (state == State::blocked || state == State::closed || cost >= _nodes[next].g) {
				continue;
			}

			bool budget_spent = false;

			if (!move_free(cell, step.d, blocked, budget_spent)) {
				if (budget_spent) {
					return SearchResult::budget_exhausted;
				}

				continue;
			}

			Node &n = _nodes[next];
			n.g = cost;
			n.parent = current;

			if (state == State::open) {
				_open.update(next, cost + heuristic(next_cell));
			} else {
				n.state = State::open;
				_open.push(next, cost + heuristic(next_cell));
			}
		}
	}

	return SearchResult::no_path;
}

bool GridAstar::segment_free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, BlockedQuery blocked) const
{
	// Every search cell the segment crosses, as the search sees cells (by their centres), after
	// the first, which is the anchor's own (the start's centre may be blocked: start_m is not).
	bool first = true;
	bool free = true;
	traverse_voxels((a - _box.min_m) / _settings.resolution_m, (b - _box.min_m) / _settings.resolution_m,
			[&](const Eigen::Vector3i &cell) {
				if (!first) {
					free = in_grid(cell) && !blocked(centre(cell));
				}

				first = false;
				return free;
			});
	return free;
}

void GridAstar::build_path(uint32_t goal_node, const Eigen::Vector3d &start_m, const Eigen::Vector3d &goal_m, BlockedQuery blocked)
{
	size_t count = 0;

	for (uint32_t n = goal_node; n != NodeTable::kNone; n = _nodes[n].parent) {
		count++;
	}

	// start_m, the centres of the cells after the start's and before the goal's, goal_m.
	_cell_path_size = std::max<size_t>(count, 2);
	size_t i = count - 1;

	for (uint32_t n = goal_node; n != NodeTable::kNone; n = _nodes[n].parent) {
		_cell_path[i--] = centre(_nodes[n].cell);
	}

	_cell_path[0] = start_m;
	_cell_path[_cell_path_size - 1] = goal_m;

	if (!_settings.shorten_path) {
		std::copy_n(_cell_path.begin(), _cell_path_size, _path.begin());
		_path_size = _cell_path_size;
		return;
	}

	// Line-of-sight pruning: from each kept point, jump to the farthest point still in sight.
	_path[0] = _cell_path[0];
	_path_size = 1;
	size_t anchor = 0;

	while (anchor + 1 < _cell_path_size) {
		size_t next = anchor + 1;

		while (next + 1 < _cell_path_size && segment_free(_cell_path[anchor], _cell_path[next + 1], blocked)) {
			next++;
		}

		_path[_path_size++] = _cell_path[next];
		anchor = next;
	}
}

double GridAstar::length_m(std::span<const Eigen::Vector3d> path)
{
	double length = 0.0;

	for (size_t i = 1; i < path.size(); i++) {
		length += (path[i] - path[i - 1]).norm();
	}

	return length;
}

}  // namespace rfa::planner
