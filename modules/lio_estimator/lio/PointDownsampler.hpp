// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace rfa::lio
{

/// Keeps the first point of each cube of `leaf_m` (a voxel-grid filter without the averaging:
/// the kept points are measured ones). The table is sized once for `capacity` points.
class PointDownsampler
{
public:
	explicit PointDownsampler(size_t capacity = 32768);

	/// Indices into `points` of the kept ones, in input order; at most capacity of them.
	std::span<const uint32_t> filter(std::span<const Eigen::Vector3f> points, float leaf_m);

private:
	std::vector<uint64_t> _slots;   ///< cell keys, open addressing; kEmpty where free
	std::vector<uint32_t> _kept;
	size_t _capacity;
};

}  // namespace rfa::lio
