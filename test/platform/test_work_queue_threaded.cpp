// SPDX-License-Identifier: MIT
// Real-time mode: queue threads woken by publishes from other threads lose no wake-up, and
// timers drive scheduled items. Run under ThreadSanitizer by `make test`. No timing assertions.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include <ThreadedExecutor.hpp>
#include <uORB/Publication.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/orb_test_queue.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

namespace
{

using rfa::Scheduler;

/// Spins (yielding) until `done` or a generous bound; the bound only catches a hang.
template<typename Predicate>
bool eventually(Predicate done)
{
	for (long i = 0; i < 200000000L; i++) {
		if (done()) {
			return true;
		}

		std::this_thread::yield();
	}

	return false;
}

class Consumer final : public rfa::WorkItem
{
public:
	Consumer(Scheduler &s, uORB::Bus &bus, const wq_config_t &config) :
		WorkItem("consumer", config, s), _sub(this, topic::orb_test_queue, 0, bus)
	{
		_sub.register_callback();
	}
	~Consumer() override
	{
		_sub.unregister_callback();
		deinit();
	}

	uint64_t accounted() const { return _received.load() + _lost.load(); }
	std::atomic<uint64_t> max_sequence{0};
	std::atomic<std::thread::id> thread{};

protected:
	void Run() override
	{
		thread.store(std::this_thread::get_id());
		orb_test_queue_s m{};

		while (_sub.update(m)) {
			_received.fetch_add(1);
			max_sequence.store(std::max(max_sequence.load(), m.sequence));
		}

		_lost.store(_sub.lost_count());
	}

private:
	uORB::SubscriptionCallbackWorkItem<orb_test_queue_s> _sub;
	std::atomic<uint64_t> _received{0};
	std::atomic<uint64_t> _lost{0};
};

TEST(WorkQueueThreaded, PublishesFromTwoThreadsWakeTheConsumerEveryTime)
{
	Scheduler scheduler;
	uORB::Bus bus;
	Consumer consumer(scheduler, bus, wq_configurations::rate_ctrl);
	rfa::ThreadedExecutor executor(scheduler);
	executor.start();

	constexpr uint64_t kPerThread = 50000;
	std::vector<std::thread> publishers;

	for (int p = 0; p < 2; p++) {
		publishers.emplace_back([&bus] {
			uORB::Publication<orb_test_queue_s> pub{topic::orb_test_queue, bus};

			for (uint64_t i = 1; i <= kPerThread; i++) {
				orb_test_queue_s m{};
				m.sequence = i;
				pub.publish(m);
			}
		});
	}

	for (auto &t : publishers) {
		t.join();
	}

	EXPECT_TRUE(eventually([&] { return consumer.accounted() == 2 * kPerThread; }))
			<< "received + lost = " << consumer.accounted();
	EXPECT_EQ(consumer.max_sequence.load(), kPerThread);
	EXPECT_NE(consumer.thread.load(), std::this_thread::get_id()) << "runs on the queue's thread";
	executor.stop();
}

class Ticker final : public rfa::ScheduledWorkItem
{
public:
	Ticker(Scheduler &s) : ScheduledWorkItem("ticker", wq_configurations::lp_default, s) {}
	~Ticker() override { deinit(); }
	std::atomic<int> runs{0};

protected:
	void Run() override { runs.fetch_add(1); }
};

TEST(WorkQueueThreaded, TimerThreadDrivesScheduledItems)
{
	Scheduler scheduler;
	rfa::ThreadedExecutor executor(scheduler);
	Ticker ticker(scheduler);
	executor.start();
	ticker.ScheduleOnInterval(1000);  // 1 kHz
	EXPECT_TRUE(eventually([&] { return ticker.runs.load() >= 20; }));
	ticker.ScheduleClear();
	executor.stop();
}

TEST(WorkQueueThreaded, ItemDestroyedWhilePublishersKeepWakingIt)
{
	Scheduler scheduler;
	uORB::Bus bus;
	rfa::ThreadedExecutor executor(scheduler);
	executor.start();
	std::atomic<bool> stop{false};
	std::thread publisher([&] {
		uORB::Publication<orb_test_queue_s> pub{topic::orb_test_queue, bus};
		orb_test_queue_s m{};

		while (!stop.load()) {
			pub.publish(m);
		}
	});

	for (int i = 0; i < 200; i++) {
		auto consumer = std::make_unique<Consumer>(scheduler, bus, wq_configurations::hp_default);
		eventually([&] { return consumer->accounted() > 0; });
		consumer.reset();  // must not crash or race with a running Run() or a callback
	}

	stop.store(true);
	publisher.join();
	executor.stop();
}

}  // namespace
