// SPDX-License-Identifier: MIT
// Several publishers and subscribers on different threads: no torn message ever, and every
// subscriber's received + lost accounts for every message it could have seen; blocking
// subscriptions that come and go while a publisher calls them (a shell command waiting for its ack).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionBlocking.hpp>
#include <uORB/topics/orb_test_large.hpp>
#include <uORB/topics/orb_test_queue.hpp>

namespace
{

template<typename T>
uint64_t checksum_of(const T &m)
{
	uint64_t sum = m.sequence * 0x9E3779B97F4A7C15ull;

	for (uint64_t word : m.payload) {
		sum = (sum ^ word) * 0x100000001B3ull;
	}

	return sum;
}

template<typename T>
T make(uint64_t publisher, uint64_t sequence)
{
	T m{};
	m.timestamp = sequence;
	m.sequence = publisher << 48 | sequence;

	for (size_t i = 0; i < sizeof(m.payload) / sizeof(m.payload[0]); i++) {
		m.payload[i] = m.sequence + i * 0x1111;
	}

	m.checksum = checksum_of(m);
	return m;
}

struct SubscriberResult {
	uint64_t received{0};
	uint64_t torn{0};
	uint64_t lost{0};
	uint64_t out_of_order{0};
};

template<typename T>
void stress(uORB::Topic<T> topic, uint64_t total_messages)
{
	constexpr int kPublishers = 4;
	constexpr int kSubscribers = 4;
	uORB::Bus bus;
	uORB::Publication<T> advertiser{topic, bus};
	ASSERT_TRUE(advertiser.advertise());

	std::atomic<int> publishers_done{0};
	std::atomic<int> subscribers_ready{0};
	std::vector<SubscriberResult> results(kSubscribers);
	std::vector<std::thread> threads;

	for (int s = 0; s < kSubscribers; s++) {
		threads.emplace_back([&, s] {
			uORB::Subscription<T> sub{topic, 0, bus};
			sub.subscribe();
			subscribers_ready.fetch_add(1, std::memory_order_release);
			SubscriberResult &r = results[s];
			uint64_t last_sequence[kPublishers] {};
			T m{};

			auto drain = [&] {
				while (sub.update(m)) {
					r.received++;

					if (m.checksum != checksum_of(m)) {
						r.torn++;
						continue;
					}

					const uint64_t publisher = m.sequence >> 48;
					const uint64_t sequence = m.sequence & 0xFFFFFFFFFFFFull;

					if (publisher >= kPublishers || sequence <= last_sequence[publisher]) {
						r.out_of_order++;

					} else {
						last_sequence[publisher] = sequence;
					}
				}
			};

			while (publishers_done.load(std::memory_order_acquire) < kPublishers) {
				drain();
				std::this_thread::yield();  // 8 threads on few cores: let the publishers run
			}

			drain();
			r.lost = sub.lost_count();
		});
	}

	for (int p = 0; p < kPublishers; p++) {
		threads.emplace_back([&, p] {
			uORB::Publication<T> pub{topic, bus};
			pub.advertise();

			while (subscribers_ready.load(std::memory_order_acquire) < kSubscribers) {
				std::this_thread::yield();
			}

			for (uint64_t i = 1; i <= total_messages / kPublishers; i++) {
				pub.publish(make<T>(p, i));
			}

			publishers_done.fetch_add(1, std::memory_order_release);
		});
	}

	for (auto &thread : threads) {
		thread.join();
	}

	const uint64_t published = bus.find(topic.meta, 0)->generation();
	EXPECT_EQ(published, total_messages);

	for (const SubscriberResult &r : results) {
		EXPECT_EQ(r.torn, 0u);
		EXPECT_EQ(r.out_of_order, 0u) << "messages of one publisher arrive in its order";
		EXPECT_GT(r.received, 0u);
		// Subscribed before the first publish: every message was either received or counted lost.
		EXPECT_EQ(r.received + r.lost, published);
	}
}

TEST(UorbStress, MillionSmallMessagesFourByFourThreads)
{
	stress(topic::orb_test_queue, 1000000);
}

TEST(UorbStress, LargeMessagesFourByFourThreads)
{
	stress(topic::orb_test_large, 200000);
}

// A publisher's thread calls every registered callback while other threads register blocking
// subscriptions, wait on them and destroy them: a subscription must be out of the callback list
// before any part of it is destroyed (ThreadSanitizer checks the object, vtable pointer included).
TEST(UorbStress, BlockingSubscriptionsComeAndGoWhilePublished)
{
	constexpr int kWaiters = 3;
	constexpr int kSubscriptionsPerWaiter = 2000;
	uORB::Bus bus;
	uORB::Publication<orb_test_queue_s> pub{topic::orb_test_queue, bus};
	ASSERT_TRUE(pub.advertise());

	std::atomic<int> waiters_done{0};
	std::atomic<int> woken{0};
	std::vector<std::thread> threads;

	for (int w = 0; w < kWaiters; w++) {
		threads.emplace_back([&] {
			for (int i = 0; i < kSubscriptionsPerWaiter; i++) {
				uORB::SubscriptionBlockingTyped<orb_test_queue_s> sub{topic::orb_test_queue, 0, bus};
				EXPECT_TRUE(sub.register_callback());

				if (sub.wait(std::chrono::milliseconds(10000))) {  // only a bound: woken at once
					woken.fetch_add(1, std::memory_order_relaxed);
				}
			}

			waiters_done.fetch_add(1, std::memory_order_release);
		});
	}

	threads.emplace_back([&] {
		for (uint64_t i = 1; waiters_done.load(std::memory_order_acquire) < kWaiters; i++) {
			pub.publish(make<orb_test_queue_s>(0, i));
		}
	});

	for (auto &thread : threads) {
		thread.join();
	}

	// The publisher never stops while a waiter waits: every wait ends woken, none by its timeout.
	EXPECT_EQ(woken.load(), kWaiters * kSubscriptionsPerWaiter);
}

}  // namespace
