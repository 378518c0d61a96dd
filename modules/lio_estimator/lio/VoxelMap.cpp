// SPDX-License-Identifier: MIT
#include "VoxelMap.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rfa::lio
{

bool VoxelMapSettings::valid() const
{
	const double cells = voxel_size_m / resolution_m;
	return voxel_size_m > 0.0 && resolution_m > 0.0 && cells >= 1.0 - 1e-9 && cells <= 8.0 + 1e-9 && max_voxels >= 1
	       && max_voxels <= (1u << 24) && radius_m > voxel_size_m;
}

bool VoxelMap::configure(const VoxelMapSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	_inverse_voxel_size = static_cast<float>(1.0 / settings.voxel_size_m);
	_cells_per_axis = std::clamp(static_cast<int>(std::lround(settings.voxel_size_m / settings.resolution_m)), 1, kMaxCellsPerAxis);
	_voxels.assign(settings.max_voxels, Voxel{});
	_slots.assign(std::bit_ceil(2 * settings.max_voxels), kNone);
	_slot_mask = _slots.size() - 1;
	_free.reserve(settings.max_voxels);
	clear();
	return true;
}

void VoxelMap::clear()
{
	std::fill(_slots.begin(), _slots.end(), kNone);
	_free.clear();

	for (size_t v = _voxels.size(); v-- > 0;) {
		_voxels[v].points_used = 0;
		_voxels[v].occupied.reset();
		_free.push_back(static_cast<uint32_t>(v));
	}

	_head = _tail = kNone;
	_point_count = 0;
}

VoxelMap::Key VoxelMap::key_of(const Eigen::Vector3f &p) const
{
	return {static_cast<int32_t>(std::floor(p.x() * _inverse_voxel_size)), static_cast<int32_t>(std::floor(p.y() * _inverse_voxel_size)),
		static_cast<int32_t>(std::floor(p.z() * _inverse_voxel_size))};
}

size_t VoxelMap::home_slot(const Key &k) const
{
	// The spatial hash of Teschner et al. (2003): three large primes.
	const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(k.x)) * 73856093u)
			   ^ (static_cast<uint64_t>(static_cast<uint32_t>(k.y)) * 19349663u)
			   ^ (static_cast<uint64_t>(static_cast<uint32_t>(k.z)) * 83492791u);
	return static_cast<size_t>(h ^ (h >> 29)) & _slot_mask;
}

uint32_t VoxelMap::find(const Key &key) const
{
	for (size_t slot = home_slot(key);; slot = (slot + 1) & _slot_mask) {
		const uint32_t v = _slots[slot];

		if (v == kNone || _voxels[v].key == key) {
			return v;
		}
	}
}

void VoxelMap::erase_slot(size_t hole)
{
	// Backward-shift deletion: later entries of the probe run move into the hole unless that
	// would put them before their home slot.
	for (size_t next = (hole + 1) & _slot_mask; _slots[next] != kNone; next = (next + 1) & _slot_mask) {
		const size_t home = home_slot(_voxels[_slots[next]].key);
		const bool home_after_hole = ((next - home) & _slot_mask) < ((next - hole) & _slot_mask);

		if (!home_after_hole) {
			_slots[hole] = _slots[next];
			hole = next;
		}
	}

	_slots[hole] = kNone;
}

void VoxelMap::unlink(uint32_t v)
{
	Voxel &voxel = _voxels[v];
	(voxel.prev == kNone ? _head : _voxels[voxel.prev].next) = voxel.next;
	(voxel.next == kNone ? _tail : _voxels[voxel.next].prev) = voxel.prev;
	voxel.prev = voxel.next = kNone;
}

void VoxelMap::push_front(uint32_t v)
{
	Voxel &voxel = _voxels[v];
	voxel.prev = kNone;
	voxel.next = _head;

	if (_head != kNone) {
		_voxels[_head].prev = v;
	}

	_head = v;

	if (_tail == kNone) {
		_tail = v;
	}
}

void VoxelMap::release(uint32_t v)
{
	Voxel &voxel = _voxels[v];
	size_t slot = home_slot(voxel.key);

	while (_slots[slot] != v) {
		slot = (slot + 1) & _slot_mask;
	}

	erase_slot(slot);
	unlink(v);
	_point_count -= voxel.points_used;
	voxel.points_used = 0;
	voxel.occupied.reset();
	_free.push_back(v);
}

uint32_t VoxelMap::voxel_for_insert(const Key &key)
{
	uint32_t v = find(key);

	if (v != kNone) {
		if (v != _head) {
			unlink(v);
			push_front(v);
		}

		return v;
	}

	if (_free.empty()) {
		release(_tail);  // the least recently extended voxel
	}

	v = _free.back();
	_free.pop_back();
	_voxels[v].key = key;
	size_t slot = home_slot(key);

	while (_slots[slot] != kNone) {
		slot = (slot + 1) & _slot_mask;
	}

	_slots[slot] = v;
	push_front(v);
	return v;
}

size_t VoxelMap::insert(std::span<const Eigen::Vector3f> points_m)
{
	const float voxel_size = static_cast<float>(_settings.voxel_size_m);
	const float cells_per_m = static_cast<float>(_cells_per_axis) * _inverse_voxel_size;
	size_t kept = 0;

	for (const Eigen::Vector3f &p : points_m) {
		// Beyond +-1e6 m the voxel coordinates would overflow; nothing real is there.
		if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 1e6f) {
			continue;
		}

		const Key key = key_of(p);
		const uint32_t v = voxel_for_insert(key);
		Voxel &voxel = _voxels[v];
		const Eigen::Vector3f corner(static_cast<float>(key.x) * voxel_size, static_cast<float>(key.y) * voxel_size,
					     static_cast<float>(key.z) * voxel_size);
		int cell = 0;

		for (int axis = 0; axis < 3; axis++) {
			const int c = std::clamp(static_cast<int>((p[axis] - corner[axis]) * cells_per_m), 0, _cells_per_axis - 1);
			cell = cell * kMaxCellsPerAxis + c;
		}

		if (!voxel.occupied.test(static_cast<size_t>(cell)) && voxel.points_used < kPointsPerVoxel) {
			voxel.occupied.set(static_cast<size_t>(cell));
			voxel.points[voxel.points_used++] = p;
			_point_count++;
			kept++;
		}
	}

	return kept;
}

size_t VoxelMap::drop_far_voxels(const Eigen::Vector3f &centre_m)
{
	const float voxel_size = static_cast<float>(_settings.voxel_size_m);
	const float radius = static_cast<float>(_settings.radius_m);
	size_t dropped = 0;

	for (uint32_t v = _head; v != kNone;) {
		const uint32_t next = _voxels[v].next;
		const Key &k = _voxels[v].key;
		const Eigen::Vector3f centre = (Eigen::Vector3f(static_cast<float>(k.x), static_cast<float>(k.y), static_cast<float>(k.z))
						+ Eigen::Vector3f::Constant(0.5f)) * voxel_size;

		if ((centre - centre_m).norm() > radius) {
			release(v);
			dropped++;
		}

		v = next;
	}

	return dropped;
}

int VoxelMap::nearest(const Eigen::Vector3f &query_m, int k, float max_distance_m, std::array<Eigen::Vector3f, kMaxNeighbours> &points,
		      std::array<float, kMaxNeighbours> &squared_distances) const
{
	k = std::clamp(k, 0, kMaxNeighbours);

	if (k == 0 || !query_m.allFinite() || query_m.cwiseAbs().maxCoeff() > 1e6f || !(max_distance_m > 0.0f)) {
		return 0;
	}

	const float max_distance = std::min(max_distance_m, static_cast<float>(_settings.voxel_size_m));
	const float max_squared = max_distance * max_distance;
	const Key centre = key_of(query_m);
	const float voxel_size = static_cast<float>(_settings.voxel_size_m);
	// Where the query lies inside its voxel: the distance to a neighbour voxel is the distance to
	// the faces it shares, so that voxels beyond the kth best (or the radius) are never read.
	const Eigen::Vector3f inside = query_m - Eigen::Vector3f(static_cast<float>(centre.x), static_cast<float>(centre.y),
							       static_cast<float>(centre.z)) * voxel_size;
	int found = 0;

	// The centre first, then faces, edges and corners: the near voxels tighten the bound early.
	for (int ring = 0; ring <= 3; ring++) {
		for (int dx = -1; dx <= 1; dx++) {
			for (int dy = -1; dy <= 1; dy++) {
				for (int dz = -1; dz <= 1; dz++) {
					if (std::abs(dx) + std::abs(dy) + std::abs(dz) != ring) {
						continue;
					}

					float box2 = 0.0f;
					const int offset[3] = {dx, dy, dz};

					for (int axis = 0; axis < 3; axis++) {
						const float gap = offset[axis] < 0 ? inside[axis] : (offset[axis] > 0 ? voxel_size - inside[axis] : 0.0f);
						box2 += gap * gap;
					}

					const float bound = found == k ? std::min(max_squared, squared_distances[k - 1]) : max_squared;

					if (box2 > bound) {
						continue;
					}

					const uint32_t v = find({centre.x + dx, centre.y + dy, centre.z + dz});

					if (v == kNone) {
						continue;
					}

					const Voxel &voxel = _voxels[v];

					for (int i = 0; i < voxel.points_used; i++) {
						const float d2 = (voxel.points[i] - query_m).squaredNorm();

						if (d2 > max_squared || (found == k && d2 >= squared_distances[k - 1])) {
							continue;
						}

						// Insertion into the sorted list of the k best.
						int j = found < k ? found++ : k - 1;

						for (; j > 0 && squared_distances[j - 1] > d2; j--) {
							squared_distances[j] = squared_distances[j - 1];
							points[j] = points[j - 1];
						}

						squared_distances[j] = d2;
						points[j] = voxel.points[i];
					}
				}
			}
		}
	}

	return found;
}

std::vector<Eigen::Vector3f> VoxelMap::points() const
{
	std::vector<Eigen::Vector3f> all;
	all.reserve(_point_count);

	for (uint32_t v = _head; v != kNone; v = _voxels[v].next) {
		all.insert(all.end(), _voxels[v].points.begin(), _voxels[v].points.begin() + _voxels[v].points_used);
	}

	return all;
}

}  // namespace rfa::lio
