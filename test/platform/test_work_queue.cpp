// SPDX-License-Identifier: MIT
// Lockstep scheduling: exact rates, documented order, bit-identical repeated runs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <uORB/Publication.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/orb_test.hpp>
#include <work_queue/ScheduledWorkItem.hpp>
#include <work_queue/Scheduler.hpp>

namespace
{

using rfa::ScheduledWorkItem;
using rfa::Scheduler;
using rfa::WorkItem;

class LockstepTest : public ::testing::Test
{
protected:
	void SetUp() override { hrt::enable_lockstep(0); }
	void TearDown() override { hrt::disable_lockstep(); }
};

class Periodic final : public ScheduledWorkItem
{
public:
	Periodic(const char *name, const wq_config_t &config, Scheduler &scheduler, std::vector<std::string> *trace = nullptr) :
		ScheduledWorkItem(name, config, scheduler), _trace(trace) {}
	~Periodic() override { deinit(); }

	std::vector<hrt_abstime> run_times;

protected:
	void Run() override
	{
		run_times.push_back(hrt_absolute_time());

		if (_trace != nullptr) {
			_trace->push_back(std::string(ItemName()) + "@" + std::to_string(hrt_absolute_time()));
		}
	}

private:
	std::vector<std::string> *_trace;
};

TEST_F(LockstepTest, TwoHundredHertzRunsExactlyTwoHundredTimesPerSecond)
{
	Scheduler scheduler;
	Periodic item{"rate", wq_configurations::rate_ctrl, scheduler};
	item.ScheduleOnInterval(5000);

	for (hrt_abstime t = 1000; t <= 3000000; t += 1000) {  // 1 kHz physics steps
		scheduler.advance_to(t);
	}

	for (int second = 0; second < 3; second++) {
		const auto count = std::count_if(item.run_times.begin(), item.run_times.end(), [&](hrt_abstime t) {
			return t >= second * 1000000ull && t < (second + 1) * 1000000ull;
		});
		EXPECT_EQ(count, 200) << "second " << second;
	}

	// Each run sees its own deadline as the time, not the end of the step.
	for (size_t i = 0; i < item.run_times.size(); i++) {
		EXPECT_EQ(item.run_times[i], i * 5000);
	}
}

TEST_F(LockstepTest, CoarseStepsStillRunEveryDeadline)
{
	Scheduler scheduler;
	Periodic item{"rate", wq_configurations::rate_ctrl, scheduler};
	item.ScheduleOnInterval(5000, 5000);
	scheduler.advance_to(1000000);  // one step over a whole second
	EXPECT_EQ(item.run_times.size(), 200u);
	EXPECT_EQ(item.run_times.front(), 5000u);
	EXPECT_EQ(item.run_times.back(), 1000000u);
}

TEST_F(LockstepTest, HigherPriorityQueueRunsFirstAtTheSameDeadline)
{
	Scheduler scheduler;
	std::vector<std::string> trace;
	Periodic low{"low", wq_configurations::lp_default, scheduler, &trace};
	Periodic high{"high", wq_configurations::rate_ctrl, scheduler, &trace};
	Periodic middle{"middle", wq_configurations::nav_and_controllers, scheduler, &trace};
	low.ScheduleOnInterval(10000);
	high.ScheduleOnInterval(10000);
	middle.ScheduleOnInterval(10000);
	scheduler.advance_to(0);
	EXPECT_EQ(trace, (std::vector<std::string> {"high@0", "middle@0", "low@0"}));
}

TEST_F(LockstepTest, DelayedRunsOnceAndClearCancels)
{
	Scheduler scheduler;
	Periodic once{"once", wq_configurations::lp_default, scheduler};
	Periodic cleared{"cleared", wq_configurations::lp_default, scheduler};
	once.ScheduleDelayed(2500);
	cleared.ScheduleOnInterval(1000);
	cleared.ScheduleClear();
	scheduler.advance_to(100000);
	ASSERT_EQ(once.run_times.size(), 1u);
	EXPECT_EQ(once.run_times[0], 2500u);
	EXPECT_TRUE(cleared.run_times.empty());
	EXPECT_EQ(scheduler.next_deadline(), Scheduler::kNoDeadline);
}

class Manual final : public WorkItem
{
public:
	Manual(Scheduler &scheduler) : WorkItem("manual", wq_configurations::lp_default, scheduler) {}
	~Manual() override { deinit(); }
	int runs{0};

protected:
	void Run() override { runs++; }
};

TEST_F(LockstepTest, ScheduleNowTwiceBeforeARunRunsOnce)
{
	Scheduler scheduler;
	Manual item{scheduler};
	item.ScheduleNow();
	item.ScheduleNow();
	scheduler.run_pending();
	EXPECT_EQ(item.runs, 1);
	item.ScheduleNow();
	scheduler.run_pending();
	EXPECT_EQ(item.runs, 2);
}

/// A producer at 200 Hz, a consumer woken by its topic, a 50 Hz monitor reading the latest value.
struct Pipeline {
	class Producer final : public ScheduledWorkItem
	{
	public:
		Producer(Scheduler &s, uORB::Bus &bus, std::vector<std::string> &trace) :
			ScheduledWorkItem("producer", wq_configurations::hp_default, s), _pub(topic::orb_test, bus), _trace(trace) {}
		~Producer() override { deinit(); }

	protected:
		void Run() override
		{
			orb_test_s m{};
			m.timestamp = hrt_absolute_time();
			m.sequence = ++_sequence;
			// Deterministic pseudo data: the same in every run.
			_state = _state * 6364136223846793005ull + 1442695040888963407ull;
			m.payload[0] = _state;
			_pub.publish(m);
			_trace.push_back("P" + std::to_string(m.timestamp) + ":" + std::to_string(m.payload[0]));
		}

	private:
		uORB::Publication<orb_test_s> _pub;
		std::vector<std::string> &_trace;
		uint64_t _sequence{0};
		uint64_t _state{42};
	};

	class Consumer final : public WorkItem
	{
	public:
		Consumer(Scheduler &s, uORB::Bus &bus, std::vector<std::string> &trace) :
			WorkItem("consumer", wq_configurations::rate_ctrl, s), _sub(this, topic::orb_test, 0, bus), _trace(trace)
		{
			_sub.register_callback();
		}
		~Consumer() override
		{
			_sub.unregister_callback();
			deinit();
		}

	protected:
		void Run() override
		{
			orb_test_s m{};

			while (_sub.update(m)) {
				_trace.push_back("C" + std::to_string(hrt_absolute_time()) + ":" + std::to_string(m.sequence) + ":"
						 + std::to_string(m.payload[0] % 1000));
			}
		}

	private:
		uORB::SubscriptionCallbackWorkItem<orb_test_s> _sub;
		std::vector<std::string> &_trace;
	};

	Pipeline(Scheduler &s, uORB::Bus &bus) : producer(s, bus, trace), consumer(s, bus, trace),
		monitor("monitor", wq_configurations::lp_default, s, &trace)
	{
		producer.ScheduleOnInterval(5000);
		monitor.ScheduleOnInterval(20000, 1234);
	}

	std::vector<std::string> trace;
	Producer producer;
	Consumer consumer;
	Periodic monitor;
};

std::vector<std::string> run_pipeline()
{
	hrt::enable_lockstep(0);
	Scheduler scheduler;
	uORB::Bus bus;
	Pipeline pipeline(scheduler, bus);

	for (hrt_abstime t = 0; t <= 2000000; t += 1000) {
		scheduler.advance_to(t);
	}

	return pipeline.trace;
}

TEST_F(LockstepTest, IdenticalRunsGiveIdenticalTraces)
{
	const std::vector<std::string> first = run_pipeline();
	const std::vector<std::string> second = run_pipeline();
	ASSERT_EQ(first.size(), 401u + 401u + 100u);
	EXPECT_EQ(first, second);

	// The consumer runs in the same step as the publish that woke it, right after it.
	EXPECT_EQ(first[0].rfind("P0:", 0), 0u);
	EXPECT_EQ(first[1].rfind("C0:1:", 0), 0u);
}

}  // namespace
