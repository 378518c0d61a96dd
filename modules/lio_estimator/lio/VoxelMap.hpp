// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace rfa::lio
{

struct VoxelMapSettings {
	double voxel_size_m{0.5};         ///< search voxels; nearest neighbours are exact within this distance
	double resolution_m{0.1};         ///< downsampling on insert: one point per cell of this size
					  ///< (voxel_size_m / resolution_m between 1 and 8)
	size_t max_voxels{40000};         ///< the least recently touched voxels beyond this are dropped
	double radius_m{60.0};            ///< voxels farther than this from the vehicle are dropped

	bool valid() const;
};

/// The incremental local map of the estimator: an iVox-like voxel hash (Bai et al., Faster-LIO,
/// RA-L 2022). Debian packages no incremental k-d tree or voxel map, and nanoflann's tree must be
/// rebuilt on every insert, which a map growing every 100 ms cannot afford.
///
/// Each voxel holds at most one point per resolution cell (the first one kept), so inserting the
/// same surface again costs a lookup and adds nothing. Nearest-neighbour queries look in the 27
/// voxels around the query point: every map point within voxel_size_m is found, so the answers
/// equal a brute-force search within that radius. Memory is allocated at configure() only.
class VoxelMap
{
public:
	static constexpr int kMaxNeighbours = 8;

	explicit VoxelMap(const VoxelMapSettings &settings = {}) { configure(settings); }
	/// Empties the map and sizes it for `settings`; false (and nothing changed) if invalid.
	bool configure(const VoxelMapSettings &settings);
	void clear();

	/// Adds world-frame points; returns how many were kept (the others fell into occupied cells).
	size_t insert(std::span<const Eigen::Vector3f> points_m);

	/// Drops the voxels farther than radius_m from `centre_m` (the vehicle's position).
	size_t drop_far_voxels(const Eigen::Vector3f &centre_m);

	/// The k (<= kMaxNeighbours) nearest map points within max_distance_m (<= voxel_size_m) of
	/// `query_m`, nearest first, with their squared distances; returns how many were found.
	int nearest(const Eigen::Vector3f &query_m, int k, float max_distance_m, std::array<Eigen::Vector3f, kMaxNeighbours> &points,
		    std::array<float, kMaxNeighbours> &squared_distances) const;

	size_t point_count() const { return _point_count; }
	size_t voxel_count() const { return _voxels.size() - _free.size(); }
	const VoxelMapSettings &settings() const { return _settings; }
	/// Every point, in no particular order (tests, map export).
	std::vector<Eigen::Vector3f> points() const;

private:
	struct Key {
		int32_t x, y, z;
		bool operator==(const Key &other) const = default;
	};
	static constexpr int kMaxCellsPerAxis = 8;
	/// A surface crossing a voxel fills about (voxel / resolution)^2 cells: 25 at the defaults.
	static constexpr int kPointsPerVoxel = 32;

	struct Voxel {
		Key key{};
		std::bitset<kMaxCellsPerAxis * kMaxCellsPerAxis * kMaxCellsPerAxis> occupied;
		std::array<Eigen::Vector3f, kPointsPerVoxel> points;  ///< the first points_used are valid
		uint16_t points_used{0};
		uint32_t prev{kNone}, next{kNone};  ///< recency list, most recent at the head
	};
	static constexpr uint32_t kNone = UINT32_MAX;

	Key key_of(const Eigen::Vector3f &p) const;
	size_t home_slot(const Key &key) const;
	uint32_t find(const Key &key) const;  ///< the voxel, kNone if absent
	uint32_t voxel_for_insert(const Key &key);
	void erase_slot(size_t slot);
	void unlink(uint32_t v);
	void push_front(uint32_t v);
	void release(uint32_t v);

	VoxelMapSettings _settings;
	float _inverse_voxel_size{2.0f};
	int _cells_per_axis{5};
	std::vector<Voxel> _voxels;           ///< pool, max_voxels long
	std::vector<uint32_t> _free;          ///< unused pool entries
	/// Open addressing with linear probing, at most half full: voxel per slot, kNone where empty.
	std::vector<uint32_t> _slots;
	size_t _slot_mask{0};
	uint32_t _head{kNone}, _tail{kNone};
	size_t _point_count{0};
};

}  // namespace rfa::lio
