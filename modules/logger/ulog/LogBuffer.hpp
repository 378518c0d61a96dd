// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

namespace rfa::ulog
{

/// Single-producer single-consumer byte ring between the logger's collection loop and the writer
/// thread. push() never blocks and never allocates: a message that does not fit is refused whole
/// (the caller records a dropout), so the file only ever holds complete messages.
class LogBuffer
{
public:
	explicit LogBuffer(size_t capacity) : _capacity(capacity), _bytes(std::make_unique<uint8_t[]>(capacity)) {}

	bool push(const uint8_t *data, size_t size)
	{
		const uint64_t head = _head.load(std::memory_order_relaxed);
		const uint64_t tail = _tail.load(std::memory_order_acquire);

		if (size > _capacity - (head - tail)) {
			return false;
		}

		copy_in(static_cast<size_t>(head % _capacity), data, size);

		_head.store(head + size, std::memory_order_release);
		return true;
	}

	/// Up to `max` bytes into `out`; returns how many.
	size_t pop(uint8_t *out, size_t max)
	{
		const uint64_t tail = _tail.load(std::memory_order_relaxed);
		const uint64_t head = _head.load(std::memory_order_acquire);
		const size_t count = static_cast<size_t>(head - tail) < max ? static_cast<size_t>(head - tail) : max;

		const size_t start = static_cast<size_t>(tail % _capacity);
		const size_t first = std::min(count, _capacity - start);  // up to the end of the storage, then from 0
		std::memcpy(out, &_bytes[start], first);
		std::memcpy(out + first, &_bytes[0], count - first);

		_tail.store(tail + count, std::memory_order_release);
		return count;
	}

	size_t used() const { return static_cast<size_t>(_head.load(std::memory_order_acquire) - _tail.load(std::memory_order_acquire)); }
	size_t capacity() const { return _capacity; }

private:
	void copy_in(size_t start, const uint8_t *data, size_t size)
	{
		const size_t first = std::min(size, _capacity - start);
		std::memcpy(&_bytes[start], data, first);
		std::memcpy(&_bytes[0], data + first, size - first);
	}

	const size_t _capacity;
	std::unique_ptr<uint8_t[]> _bytes;
	std::atomic<uint64_t> _head{0};  ///< bytes pushed since start
	std::atomic<uint64_t> _tail{0};  ///< bytes popped since start
};

}  // namespace rfa::ulog
