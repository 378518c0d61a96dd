// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "CellState.hpp"

namespace octomap
{
class OcTree;
class Pointcloud;
}  // namespace octomap

namespace rfa::planner
{

/// How many rays insert_frame() casts; every point still marks its end voxel occupied. Measured
/// in bench_planner_map (20 000-point frames of the room and the forest, first 8 frames), against
/// every_point: one_per_end_voxel takes 0.9-0.98 of its time and loses 1-3 % of its occupied
/// voxels (rays to the voxel centres clear neighbours hit before); one per 2^3 end block takes
/// 0.63-0.73 of it, keeps all its occupied voxels (3.5-5 % more, mostly on surfaces that its extra
/// rays graze) and 93-98 % of its known ones; one per 4^3 block 0.35 of it, 74-84 % known.
enum class OctoMapRays : uint8_t {
	/// OctoMap's insertPointCloud: one ray per point.
	every_point,
	/// OctoMap's insertPointCloud with `discretize`: one ray per distinct end voxel, to its centre.
	one_per_end_voxel,
	/// One ray per block of ray_block_voxels^3 voxels holding ray ends, to the first point that
	/// ends in it, as LocalOccupancyGrid's one_per_end_block: the other points' rays differ from
	/// it by less than a block near it and converge towards the sensor.
	one_per_end_block,
};

struct GlobalOctoMapSettings {
	double resolution_m{0.1};
	double max_range_m{10.0};         ///< longer beams are cut here (cleared up to it, no hit)
	OctoMapRays rays{OctoMapRays::one_per_end_block};
	int ray_block_voxels{2};          ///< one_per_end_block: a power of two, at most 8
	/// OctoMap's change detection, for drain_changes(). OctoMap keeps a key for every leaf it
	/// creates until the next drain, so a map that tracks changes must be drained regularly.
	bool track_changes{false};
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
/// allocates as it learns and inserts a 20 000-point frame in 60-200 ms with the default rays,
/// 100-300 ms with one per point (bench_planner_map): it is fed at a low rate off the planning
/// loop, which uses LocalOccupancyGrid. save() writes a .bt file that octovis opens;
/// drain_changes() hands out what changed for a top view of the obstacles.
class GlobalOctoMap
{
public:
	explicit GlobalOctoMap(const GlobalOctoMapSettings &settings = {});
	~GlobalOctoMap();
	GlobalOctoMap(const GlobalOctoMap &) = delete;
	GlobalOctoMap &operator=(const GlobalOctoMap &) = delete;

	/// Empties the map with new settings; false, and nothing changed, if invalid.
	bool configure(const GlobalOctoMapSettings &settings);
	/// Empties the map; the changes not drained yet are dropped with it.
	void clear();

	/// OctoMap's insertPointCloud (each voxel updated once per frame, hits win) from
	/// `sensor_origin_m`, beams cut at max_range_m, with the rays of settings().rays. Non-finite
	/// points are skipped and counted; a non-finite origin skips the frame.
	OctoMapInsert insert_frame(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m);

	CellState state(const Eigen::Vector3d &point_m) const;
	bool occupied(const Eigen::Vector3d &point_m) const { return state(point_m) == CellState::occupied; }
	bool known(const Eigen::Vector3d &point_m) const { return state(point_m) != CellState::unknown; }

	/// Calls `f(const Eigen::Vector3d &centre_m, bool occupied)` for every leaf voxel whose
	/// occupancy changed since the last drain (from the last configure() or load() on), then
	/// forgets them: new occupied voxels and voxels that flipped either way, with their state
	/// now; a voxel that flipped back, or that is new and free, is not reported (unknown counts
	/// as not occupied, as on a top view of the obstacles). Needs settings().track_changes;
	/// returns the number of calls. The voxels come in no particular order.
	template <class F> size_t drain_changes(F &&f)
	{
		using Callable = std::remove_reference_t<F>;
		return drain_changes_to(
			[](void *callable, const Eigen::Vector3d &centre_m, bool occupied) { (*static_cast<Callable *>(callable))(centre_m, occupied); },
			static_cast<void *>(&f));
	}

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
	struct BlockRays;   ///< one_per_end_block's key sets, kept from frame to frame

	size_t drain_changes_to(void (*call)(void *callable, const Eigen::Vector3d &centre_m, bool occupied), void *callable);
	void insert_one_per_end_block(const Eigen::Vector3d &sensor_origin_m);
	void apply_settings(octomap::OcTree &tree) const;

	GlobalOctoMapSettings _settings;
	std::unique_ptr<octomap::OcTree> _tree;
	std::unique_ptr<octomap::Pointcloud> _cloud;   ///< reused from frame to frame
	std::unique_ptr<BlockRays> _block_rays;
};

}  // namespace rfa::planner
