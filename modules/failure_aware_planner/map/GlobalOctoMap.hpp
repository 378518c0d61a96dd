// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <Eigen/Core>

#include "CellState.hpp"

namespace octomap
{
class OcTree;
class Pointcloud;
}  // namespace octomap

namespace rfa::planner
{

struct GlobalOctoMapSettings {
	double resolution_m{0.1};
	double max_range_m{10.0};         ///< longer beams are cut here (cleared up to it, no hit)
	/// OctoMap's own defaults, in probabilities as its setters take them.
	double prob_hit{0.7};
	double prob_miss{0.4};
	double clamp_min{0.1192};
	double clamp_max{0.971};
	double occupancy_threshold{0.5};

	bool valid() const;
};

/// The outcome of save() or load(); `error` says what failed and where.
struct MapFileResult {
	bool ok{false};
	std::string error{};
};

struct OctoMapInsert {
	bool origin_valid{true};
	uint32_t points{0};
	uint32_t invalid_points{0};   ///< non-finite, skipped
};

/// The persistent global map: a thin wrapper of OctoMap's OcTree (Hornung et al., Autonomous
/// Robots 2013; Debian's liboctomap-dev). OctoMap grows a pointer octree node by node, so it
/// allocates as it learns and inserts a frame in hundreds of milliseconds (bench_planner_map):
/// it is fed at a low rate off the planning loop, which uses LocalOccupancyGrid. save() writes
/// a .bt file that octovis opens.
class GlobalOctoMap
{
public:
	explicit GlobalOctoMap(const GlobalOctoMapSettings &settings = {});
	~GlobalOctoMap();
	GlobalOctoMap(const GlobalOctoMap &) = delete;
	GlobalOctoMap &operator=(const GlobalOctoMap &) = delete;

	/// Empties the map with new settings; false, and nothing changed, if invalid.
	bool configure(const GlobalOctoMapSettings &settings);
	void clear();

	/// OctoMap's insertPointCloud (each voxel updated once per frame, hits win) from
	/// `sensor_origin_m`, beams cut at max_range_m. Non-finite points are skipped and counted; a
	/// non-finite origin skips the frame.
	OctoMapInsert insert_frame(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m);

	CellState state(const Eigen::Vector3d &point_m) const;
	bool occupied(const Eigen::Vector3d &point_m) const { return state(point_m) == CellState::occupied; }
	bool known(const Eigen::Vector3d &point_m) const { return state(point_m) != CellState::unknown; }

	/// Writes the maximum-likelihood map as a .bt file (OctoMap's binary format). The tree is
	/// pruned first (lossless) but keeps its probabilities, so mapping can go on.
	MapFileResult save(const std::string &path);
	/// Replaces the map by a .bt file's (its resolution included).
	MapFileResult load(const std::string &path);

	size_t leaf_count() const;
	size_t node_count() const;
	size_t memory_bytes() const;
	double resolution_m() const;
	const octomap::OcTree &tree() const { return *_tree; }
	const GlobalOctoMapSettings &settings() const { return _settings; }

private:
	GlobalOctoMapSettings _settings;
	std::unique_ptr<octomap::OcTree> _tree;
	std::unique_ptr<octomap::Pointcloud> _cloud;   ///< reused from frame to frame
};

}  // namespace rfa::planner
