// SPDX-License-Identifier: MIT
// Bus costs: publish, copy, publish+copy for 64 B and 1 KiB messages, and publish-to-wakeup of a
// work item on another thread (real-time executor). Goals: publish+copy of 64 B <= 100 ns,
// publish-to-wakeup <= 5 us.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>

#include <ThreadedExecutor.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/SubscriptionCallbackWorkItem.hpp>
#include <uORB/topics/orb_test.hpp>
#include <uORB/topics/orb_test_large.hpp>

namespace
{

template<typename T>
uORB::Topic<T> topic_of();
template<>
uORB::Topic<orb_test_s> topic_of() { return topic::orb_test; }
template<>
uORB::Topic<orb_test_large_s> topic_of() { return topic::orb_test_large; }

template<typename T>
void BM_Publish(benchmark::State &state)
{
	uORB::Bus bus;
	uORB::Publication<T> pub{topic_of<T>(), bus};
	pub.advertise();
	T message{};

	for (auto _ : state) {
		message.sequence++;
		pub.publish(message);
	}

	state.SetBytesProcessed(state.iterations() * sizeof(T));
}

template<typename T>
void BM_Copy(benchmark::State &state)
{
	uORB::Bus bus;
	uORB::Publication<T> pub{topic_of<T>(), bus};
	uORB::Subscription<T> sub{topic_of<T>(), 0, bus};
	T message{};
	pub.publish(message);

	for (auto _ : state) {
		sub.copy(message);
		benchmark::DoNotOptimize(message);
	}

	state.SetBytesProcessed(state.iterations() * sizeof(T));
}

template<typename T>
void BM_PublishCopy(benchmark::State &state)
{
	uORB::Bus bus;
	uORB::Publication<T> pub{topic_of<T>(), bus};
	uORB::Subscription<T> sub{topic_of<T>(), 0, bus};
	pub.advertise();
	sub.subscribe();
	T out{};
	T message{};

	for (auto _ : state) {
		message.sequence++;
		pub.publish(message);
		sub.update(out);
		benchmark::DoNotOptimize(out);
	}

	state.SetBytesProcessed(state.iterations() * sizeof(T));
}

int64_t now_ns()
{
	return std::chrono::duration_cast<std::chrono::nanoseconds>(
		       std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Runs on the rate_ctrl queue thread; records when it ran after each publish.
template<typename T>
class WakeProbe final : public rfa::WorkItem
{
public:
	WakeProbe(rfa::Scheduler &scheduler, uORB::Bus &bus) :
		WorkItem("probe", wq_configurations::rate_ctrl, scheduler), _sub(this, topic_of<T>(), 0, bus)
	{
		_sub.register_callback();
	}
	~WakeProbe() override
	{
		_sub.unregister_callback();
		deinit();
	}

	std::atomic<uint64_t> acknowledged{0};
	std::atomic<int64_t> one_way_ns_total{0};

protected:
	void Run() override
	{
		const int64_t woke = now_ns();
		T message{};

		while (_sub.update(message)) {
			one_way_ns_total.fetch_add(woke - static_cast<int64_t>(message.timestamp), std::memory_order_relaxed);
			acknowledged.store(message.sequence, std::memory_order_release);
		}
	}

private:
	uORB::SubscriptionCallbackWorkItem<T> _sub;
};

/// Iteration time is the round trip publish -> queue thread runs -> acknowledgment seen;
/// `one_way_ns` is publish -> Run() on the other thread.
template<typename T>
void BM_PublishToWakeup(benchmark::State &state)
{
	rfa::Scheduler scheduler;
	uORB::Bus bus;
	WakeProbe<T> probe(scheduler, bus);
	rfa::ThreadedExecutor executor(scheduler, static_cast<uint32_t>(state.range(0)));
	executor.start();
	uORB::Publication<T> pub{topic_of<T>(), bus};
	pub.advertise();
	T message{};

	for (auto _ : state) {
		message.sequence++;
		message.timestamp = static_cast<uint64_t>(now_ns());
		pub.publish(message);

		while (probe.acknowledged.load(std::memory_order_acquire) != message.sequence) {}
	}

	executor.stop();
	state.counters["one_way_ns"] = benchmark::Counter(static_cast<double>(probe.one_way_ns_total.load()) /
				       static_cast<double>(state.iterations()));
}

BENCHMARK_TEMPLATE(BM_Publish, orb_test_s)->Name("publish/64B");
BENCHMARK_TEMPLATE(BM_Publish, orb_test_large_s)->Name("publish/1KiB");
BENCHMARK_TEMPLATE(BM_Copy, orb_test_s)->Name("copy/64B");
BENCHMARK_TEMPLATE(BM_Copy, orb_test_large_s)->Name("copy/1KiB");
BENCHMARK_TEMPLATE(BM_PublishCopy, orb_test_s)->Name("publish+copy/64B");
BENCHMARK_TEMPLATE(BM_PublishCopy, orb_test_large_s)->Name("publish+copy/1KiB");
// Argument: the queue thread's spin window in us before it sleeps (0: always through the futex).
BENCHMARK_TEMPLATE(BM_PublishToWakeup, orb_test_s)->Name("publish_to_wakeup/64B/spin_us")->Arg(50)->Arg(0)->UseRealTime();
BENCHMARK_TEMPLATE(BM_PublishToWakeup, orb_test_large_s)->Name("publish_to_wakeup/1KiB/spin_us")->Arg(50)->Arg(0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
