// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rfa::planner
{

/// The searches' open list: a binary min-heap of node indices by cost with key updates (each
/// node remembers its place), so a node is in it at most once and the heap never outgrows the
/// node budget it was sized for.
class IndexedMinHeap
{
public:
	void reserve(size_t max_nodes)
	{
		_heap.assign(max_nodes, Entry{});
		_position.assign(max_nodes, 0);
		_size = 0;
	}

	void clear() { _size = 0; }
	bool empty() const { return _size == 0; }
	size_t size() const { return _size; }

	/// `node` < the reserved count, not in the heap.
	void push(uint32_t node, double cost)
	{
		_heap[_size] = {cost, node};
		_position[node] = static_cast<uint32_t>(_size);
		sift_up(_size++);
	}

	/// `node` is in the heap: its cost becomes `cost` (lower or higher).
	void update(uint32_t node, double cost)
	{
		const size_t i = _position[node];
		const bool lower = cost < _heap[i].cost;
		_heap[i].cost = cost;

		if (lower) {
			sift_up(i);
		} else {
			sift_down(i);
		}
	}

	uint32_t pop()
	{
		const uint32_t top = _heap[0].node;
		_size--;

		if (_size > 0) {
			place(0, _heap[_size]);
			sift_down(0);
		}

		return top;
	}

private:
	struct Entry {
		double cost{0.0};
		uint32_t node{0};
	};

	void place(size_t i, const Entry &e)
	{
		_heap[i] = e;
		_position[e.node] = static_cast<uint32_t>(i);
	}

	void sift_up(size_t i)
	{
		const Entry e = _heap[i];

		while (i > 0) {
			const size_t parent = (i - 1) / 2;

			if (!(e.cost < _heap[parent].cost)) {
				break;
			}

			place(i, _heap[parent]);
			i = parent;
		}

		place(i, e);
	}

	void sift_down(size_t i)
	{
		const Entry e = _heap[i];

		while (true) {
			size_t child = 2 * i + 1;

			if (child >= _size) {
				break;
			}

			if (child + 1 < _size && _heap[child + 1].cost < _heap[child].cost) {
				child++;
			}

			if (!(_heap[child].cost < e.cost)) {
				break;
			}

			place(i, _heap[child]);
			i = child;
		}

		place(i, e);
	}

	std::vector<Entry> _heap;
	std::vector<uint32_t> _position;
	size_t _size{0};
};

}  // namespace rfa::planner
