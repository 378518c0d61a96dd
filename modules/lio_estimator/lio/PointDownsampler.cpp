// SPDX-License-Identifier: MIT
#include "PointDownsampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rfa::lio
{

namespace
{

constexpr uint64_t kEmpty = UINT64_MAX;

}  // namespace

PointDownsampler::PointDownsampler(size_t capacity) : _capacity(capacity)
{
	_slots.assign(std::bit_ceil(2 * std::max<size_t>(capacity, 1)), kEmpty);
	_kept.reserve(capacity);
}

std::span<const uint32_t> PointDownsampler::filter(std::span<const Eigen::Vector3f> points, float leaf_m)
{
	std::fill(_slots.begin(), _slots.end(), kEmpty);
	_kept.clear();

	if (!(leaf_m > 0.0f)) {
		return {};
	}

	const float inverse = 1.0f / leaf_m;
	const size_t mask = _slots.size() - 1;

	for (size_t i = 0; i < points.size() && _kept.size() < _capacity; i++) {
		const Eigen::Vector3f &p = points[i];

		// 21 bits per axis: +-1e6 cells, +-100 km at 0.1 m; farther is no LiDAR return.
		if (!p.allFinite() || (p * inverse).cwiseAbs().maxCoeff() > 1e6f) {
			continue;
		}

		const auto cell = [&](float v) { return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v * inverse)) + (1 << 20)) & 0x1FFFFF; };
		const uint64_t key = (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
		size_t slot = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;

		while (_slots[slot] != kEmpty && _slots[slot] != key) {
			slot = (slot + 1) & mask;
		}

		if (_slots[slot] == kEmpty) {
			_slots[slot] = key;
			_kept.push_back(static_cast<uint32_t>(i));
		}
	}

	return _kept;
}

}  // namespace rfa::lio
