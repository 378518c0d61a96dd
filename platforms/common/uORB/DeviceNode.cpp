// SPDX-License-Identifier: MIT
#include "DeviceNode.hpp"

#include <cstring>
#include <thread>

#include "SubscriptionCallback.hpp"

namespace uORB
{

DeviceNode::DeviceNode(const orb_metadata *meta, uint8_t instance) :
	_meta(meta),
	_instance(instance),
	_words_per_message(meta->o_size / sizeof(uint64_t)),
	_queue_mask(meta->o_queue - 1u),
	_sequence(new std::atomic<uint64_t>[meta->o_queue]),
	_words(new std::atomic<uint64_t>[static_cast<size_t>(meta->o_queue) * (meta->o_size / sizeof(uint64_t))])
{
	for (uint32_t slot = 0; slot < meta->o_queue; slot++) {
		_sequence[slot].store(0, std::memory_order_relaxed);
	}

	for (uint32_t i = 0; i < meta->o_queue * _words_per_message; i++) {
		_words[i].store(0, std::memory_order_relaxed);
	}
}

void DeviceNode::publish(const void *data)
{
	const auto *src = static_cast<const unsigned char *>(data);

	{
		std::lock_guard<std::mutex> lock(_writer_mutex);
		const uint64_t g = _generation.load(std::memory_order_relaxed);
		const uint64_t slot = g & _queue_mask;
		std::atomic<uint64_t> *words = &_words[slot * _words_per_message];

		// Release stores keep the odd sequence ahead of every data word: a reader that sees any
		// new word also sees the sequence move. (No standalone fences: ThreadSanitizer models these.)
		_sequence[slot].store(2 * g + 1, std::memory_order_relaxed);

		for (uint32_t w = 0; w < _words_per_message; w++) {
			uint64_t value;
			std::memcpy(&value, src + w * sizeof(uint64_t), sizeof(value));
			words[w].store(value, std::memory_order_release);
		}

		_sequence[slot].store(2 * g + 2, std::memory_order_release);
		_generation.store(g + 1, std::memory_order_release);
	}

	// seq_cst pairs with unregister_callback(): either it sees us dispatching, or we see its null.
	_dispatching.fetch_add(1, std::memory_order_seq_cst);

	for (auto &slot : _callbacks) {
		SubscriptionCallback *callback = slot.load(std::memory_order_seq_cst);

		if (callback != nullptr) {
			callback->call();
		}
	}

	_dispatching.fetch_sub(1, std::memory_order_seq_cst);
}

DeviceNode::ReadResult DeviceNode::read(uint64_t generation, void *dst) const
{
	const uint64_t slot = generation & _queue_mask;
	const uint64_t complete = 2 * generation + 2;
	const std::atomic<uint64_t> *words = &_words[slot * _words_per_message];
	auto *out = static_cast<unsigned char *>(dst);

	for (;;) {
		const uint64_t before = _sequence[slot].load(std::memory_order_acquire);

		if (before > complete) {
			return ReadResult::overwritten;
		}

		if (before == complete - 1) {
			// The writer is in the middle of this very message.
			std::this_thread::yield();
			continue;
		}

		if (before < complete) {
			return ReadResult::not_published;
		}

		// Acquire loads keep the second sequence read after every data word.
		for (uint32_t w = 0; w < _words_per_message; w++) {
			const uint64_t value = words[w].load(std::memory_order_acquire);
			std::memcpy(out + w * sizeof(uint64_t), &value, sizeof(value));
		}

		if (_sequence[slot].load(std::memory_order_relaxed) == before) {
			return ReadResult::ok;
		}

		return ReadResult::overwritten;
	}
}

bool DeviceNode::try_claim_exclusive_publisher()
{
	int expected = 0;
	return _publisher_count.compare_exchange_strong(expected, 1, std::memory_order_acq_rel);
}

bool DeviceNode::register_callback(SubscriptionCallback *callback)
{
	for (auto &slot : _callbacks) {
		SubscriptionCallback *expected = nullptr;

		if (slot.compare_exchange_strong(expected, callback, std::memory_order_seq_cst)) {
			return true;
		}
	}

	return false;
}

void DeviceNode::unregister_callback(SubscriptionCallback *callback)
{
	for (auto &slot : _callbacks) {
		SubscriptionCallback *expected = callback;
		slot.compare_exchange_strong(expected, nullptr, std::memory_order_seq_cst);
	}

	// A publisher that loaded the pointer before it was cleared may still be inside call().
	while (_dispatching.load(std::memory_order_seq_cst) != 0) {
		std::this_thread::yield();
	}
}

}  // namespace uORB
