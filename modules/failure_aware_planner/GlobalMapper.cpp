// SPDX-License-Identifier: MIT
#include "GlobalMapper.hpp"

#include <algorithm>

#include <octomap/OcTree.h>

#include <time/perf_counter.hpp>

namespace rfa::planner
{

GlobalMapper::GlobalMapper() : WorkItem("planner_map", wq_configurations::lp_default)
{
	_points.resize(kMaxPoints);
	_path.resize(kMaxPathPoints);
	_changes.resize(kMaxPendingChanges);
}

GlobalMapper::~GlobalMapper()
{
	deinit();
}

bool GlobalMapper::configure(const GlobalMapperSettings &settings)
{
	if (busy() || !settings.octomap.valid() || !(settings.z_max_m > settings.z_min_m) || !(settings.search_margin_m >= 0.0)) {
		return false;
	}

	GridAstarSettings search;
	search.resolution_m = 2.0 * settings.octomap.resolution_m;
	search.max_nodes = settings.max_nodes;
	search.heuristic_weight = 1.5;  // a guide, not the shortest path: far fewer expansions

	GlobalOctoMapSettings octomap = settings.octomap;
	octomap.track_changes = true;  // drained after every insertion
	const std::lock_guard lock(_map_mutex);

	if (!search.valid() || !_astar.configure(search) || !_map.configure(octomap)) {
		return false;
	}

	_settings = settings;
	forget_path();
	return true;
}

bool GlobalMapper::offer(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m,
			 const Eigen::Vector3d &position_m, const Eigen::Vector3d &goal_m, bool want_path)
{
	if (busy()) {
		return false;
	}

	_point_count = std::min(points_m.size(), _points.size());
	std::copy_n(points_m.begin(), _point_count, _points.begin());
	_origin_m = sensor_origin_m;
	_position_m = position_m;
	_goal_m = goal_m;
	_want_path = want_path;
	_busy.store(true, std::memory_order_release);
	ScheduleNow();
	return true;
}

void GlobalMapper::Run()
{
	if (!busy()) {
		return;
	}

	const uint64_t started = perf_counter_ns();
	uint64_t inserted = 0;
	uint32_t leaves = 0, memory_kb = 0;
	{
		// save() prunes the tree, so everything that reads it holds the same lock as the insertion.
		const std::lock_guard lock(_map_mutex);
		_map.insert_frame(_origin_m, {_points.data(), _point_count});
		queue_changes();
		inserted = perf_counter_ns();

		if (_want_path) {
			search_path();
		}

		leaves = static_cast<uint32_t>(_map.leaf_count());
		memory_kb = static_cast<uint32_t>(_map.memory_bytes() / 1024);
	}
	const uint64_t searched = perf_counter_ns();
	uint32_t pending = 0, dropped = 0;
	{
		const std::lock_guard lock(_changes_mutex);
		pending = static_cast<uint32_t>(_changes_size);
		dropped = _changes_dropped;
	}
	{
		const std::lock_guard lock(_path_mutex);
		_stats.frames++;
		_stats.leaves = leaves;
		_stats.memory_kb = memory_kb;
		_stats.time_insert_us = static_cast<float>(inserted - started) * 1e-3f;
		_stats.time_search_us = static_cast<float>(searched - inserted) * 1e-3f;
		_stats.cells_pending = pending;
		_stats.cells_dropped = dropped;
	}
	_busy.store(false, std::memory_order_release);
}

void GlobalMapper::search_path()
{
	const octomap::OcTree &tree = _map.tree();
	const unsigned depth = tree.getTreeDepth() - 1;  // nodes of twice the resolution
	// Inner nodes hold their most occupied child, so one lookup per search cell.
	const auto blocked = [&](const Eigen::Vector3d &p) {
		const octomap::OcTreeNode *node = tree.search(p.x(), p.y(), p.z(), depth);
		return node != nullptr && tree.isNodeOccupied(node);
	};
	const Eigen::Vector3d margin(_settings.search_margin_m, _settings.search_margin_m, 0.0);
	SearchBox box;
	box.min_m = _position_m.cwiseMin(_goal_m) - margin;
	box.max_m = _position_m.cwiseMax(_goal_m) + margin;
	box.min_m.z() = std::min(_settings.z_min_m, _position_m.z());
	box.max_m.z() = std::max(_settings.z_max_m, _position_m.z());

	const SearchResult result = _astar.search(_position_m, _goal_m, box, blocked);
	const std::lock_guard lock(_path_mutex);
	_stats.search = result;

	if (result != SearchResult::found) {
		return;  // the last path stays until a new one is found
	}

	const std::span<const Eigen::Vector3d> path = _astar.path();
	_path_size = std::min(path.size(), _path.size());
	std::copy_n(path.begin(), _path_size, _path.begin());
	_path_goal_m = _goal_m;
	_stats.path_points = static_cast<uint32_t>(_path_size);
	_stats.path_sequence++;
}

void GlobalMapper::queue_changes()
{
	const double res = _settings.octomap.resolution_m;
	const double z_lo = _settings.z_min_m - res;
	const double z_hi = _settings.z_max_m - res;
	const std::lock_guard lock(_changes_mutex);

	_map.drain_changes([&](const Eigen::Vector3d &centre_m, bool occupied) {
		if (centre_m.z() < z_lo || centre_m.z() > z_hi) {
			return;
		}

		if (_changes_size == _changes.size()) {
			// Full: the oldest goes, as a bus queue does.
			_changes_head = (_changes_head + 1) % _changes.size();
			_changes_size--;
			_changes_dropped++;
		}

		_changes[(_changes_head + _changes_size) % _changes.size()] = {centre_m.cast<float>(), occupied};
		_changes_size++;
	});
}

size_t GlobalMapper::take_changes(std::span<MapChange> out)
{
	const std::lock_guard lock(_changes_mutex);
	const size_t n = std::min(out.size(), _changes_size);

	for (size_t i = 0; i < n; i++) {
		out[i] = _changes[(_changes_head + i) % _changes.size()];
	}

	_changes_head = (_changes_head + n) % _changes.size();
	_changes_size -= n;
	return n;
}

size_t GlobalMapper::global_path(const Eigen::Vector3d &goal_m, std::span<Eigen::Vector3d> out) const
{
	const std::lock_guard lock(_path_mutex);

	if (_path_size < 2 || (goal_m - _path_goal_m).norm() > 1e-6) {
		return 0;
	}

	const size_t n = std::min(_path_size, out.size());
	std::copy_n(_path.begin(), n, out.begin());
	return n;
}

void GlobalMapper::forget_path()
{
	const std::lock_guard lock(_path_mutex);
	_path_size = 0;
	_stats.path_points = 0;
}

MapFileResult GlobalMapper::save(const std::string &path)
{
	const std::lock_guard lock(_map_mutex);
	return _map.save(path);
}

GlobalMapperStats GlobalMapper::stats() const
{
	const std::lock_guard lock(_path_mutex);
	return _stats;
}

}  // namespace rfa::planner
