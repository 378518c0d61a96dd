// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <work_queue/WorkItem.hpp>

#include <map/GlobalOctoMap.hpp>
#include <search/GridAstar.hpp>

namespace rfa::planner
{

struct GlobalMapperSettings {
	GlobalOctoMapSettings octomap{};
	double z_min_m{0.3};             ///< the band the global path keeps to
	double z_max_m{3.0};
	double search_margin_m{5.0};     ///< the search box: start and goal, this much round them
	/// The global path is searched on cells of twice the map's resolution, blocked where the
	/// octree node of that size holds an occupied leaf: a coarse guide, the local planner keeps C_o.
	uint32_t max_nodes{60000};
};

/// What the mapper did last, for `planner status` and planner_status.
struct GlobalMapperStats {
	uint32_t frames{0};
	uint32_t leaves{0};
	uint32_t memory_kb{0};
	float time_insert_us{0.0f};
	float time_search_us{0.0f};
	SearchResult search{SearchResult::invalid_input};
	uint32_t path_points{0};
	uint32_t path_sequence{0};   ///< counts the global paths found
	uint32_t cells_pending{0};   ///< changed voxels not yet taken (take_changes())
	uint32_t cells_dropped{0};   ///< changed voxels lost because nobody took them in time
};

/// A voxel whose occupancy changed.
struct MapChange {
	Eigen::Vector3f centre_m;
	bool occupied;
};

/// The planner's global map on the low-priority queue: OctoMap takes far longer per frame than
/// the 20 Hz planning loop may, so the loop hands a frame over (offer()) when the mapper is idle
/// and goes on; the mapper inserts it and, if the goal lies beyond the local map, searches a
/// geometric path to it on the octree, which the loop then takes (global_path()). The map is
/// written only here and read by save(), both under one mutex; the path is swapped under another.
class GlobalMapper final : public WorkItem
{
public:
	static constexpr size_t kMaxPoints = 65536;
	static constexpr size_t kMaxPathPoints = 256;
	static constexpr size_t kMaxPendingChanges = 65536;

	GlobalMapper();
	~GlobalMapper() override;

	bool configure(const GlobalMapperSettings &settings);

	/// Hands a frame (world frame, from sensor_origin_m) to the mapper, with where the vehicle is
	/// and the goal (a path is searched only if want_path). False, nothing taken, if the mapper is
	/// still busy with the last one.
	bool offer(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m, const Eigen::Vector3d &position_m,
		   const Eigen::Vector3d &goal_m, bool want_path);

	/// The latest global path into `out` (at most out.size() points); 0 if there is none or it
	/// leads to another goal than `goal_m`.
	size_t global_path(const Eigen::Vector3d &goal_m, std::span<Eigen::Vector3d> out) const;
	void forget_path();

	/// Takes the oldest changed voxels (in the flying band) into `out`; returns how many.
	size_t take_changes(std::span<MapChange> out);
	double resolution_m() const { return _settings.octomap.resolution_m; }

	/// The map as a .bt file (waits for an insertion under way).
	MapFileResult save(const std::string &path);
	GlobalMapperStats stats() const;
	bool busy() const { return _busy.load(std::memory_order_acquire); }

private:
	void Run() override;
	void search_path();
	void queue_changes();

	GlobalMapperSettings _settings;
	GlobalOctoMap _map;
	GridAstar _astar;
	mutable std::mutex _map_mutex;

	// The frame handed over: written by offer() while not busy, read by Run() while busy.
	std::atomic<bool> _busy{false};
	std::vector<Eigen::Vector3f> _points;
	size_t _point_count{0};
	Eigen::Vector3d _origin_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _goal_m{Eigen::Vector3d::Zero()};
	bool _want_path{false};

	mutable std::mutex _path_mutex;  ///< guards the path and _stats; held for copies only
	std::vector<Eigen::Vector3d> _path;
	size_t _path_size{0};
	Eigen::Vector3d _path_goal_m{Eigen::Vector3d::Zero()};
	GlobalMapperStats _stats;

	mutable std::mutex _changes_mutex;  ///< guards the ring below; held for copies only
	std::vector<MapChange> _changes;    ///< ring buffer of kMaxPendingChanges
	size_t _changes_head{0};            ///< oldest
	size_t _changes_size{0};
	uint32_t _changes_dropped{0};
};

}  // namespace rfa::planner
