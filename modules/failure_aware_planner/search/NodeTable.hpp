// SPDX-License-Identifier: MIT
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rfa::planner
{

/// The searches' closed/open-set lookup: 64-bit cell keys to node indices, open addressing with
/// linear probing, sized once for a node budget and never more than half full. reset() starts a
/// new generation: slots of older ones read as empty, so a query clears nothing.
class NodeTable
{
public:
	static constexpr uint32_t kNone = UINT32_MAX;

	void reserve(size_t max_entries)
	{
		_slots.assign(std::bit_ceil(2 * max_entries + 2), Slot{});
		_mask = _slots.size() - 1;
		_generation = 1;
	}

	void reset()
	{
		if (++_generation == 0) {
			_slots.assign(_slots.size(), Slot{});
			_generation = 1;
		}
	}

	/// The node of `key`, kNone if absent.
	uint32_t find(uint64_t key) const
	{
		for (size_t s = home(key);; s = (s + 1) & _mask) {
			const Slot &slot = _slots[s];

			if (slot.generation != _generation) {
				return kNone;
			}

			if (slot.key == key) {
				return slot.node;
			}
		}
	}

	/// Adds `key` (absent) -> `node`; the caller keeps entries within the reserved count.
	void insert(uint64_t key, uint32_t node)
	{
		size_t s = home(key);

		while (_slots[s].generation == _generation) {
			s = (s + 1) & _mask;
		}

		_slots[s] = {key, node, _generation};
	}

private:
	struct Slot {
		uint64_t key{0};
		uint32_t node{0};
		uint32_t generation{0};
	};

	/// Fibonacci hashing: the multiplication spreads neighbouring cells over the table.
	size_t home(uint64_t key) const { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 17) & _mask; }

	std::vector<Slot> _slots;
	size_t _mask{0};
	uint32_t _generation{1};
};

}  // namespace rfa::planner
