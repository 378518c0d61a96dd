// SPDX-License-Identifier: MIT
// `uorb status`: every node with its publishers, subscribers, queue and lost samples.
// `uorb top`: message rates since the previous `uorb top` (or boot), one shot.
#include <map>

#include <shell/Shell.hpp>
#include <time/hrt.hpp>
#include <uORB/Bus.hpp>

namespace rfa
{

namespace
{

void print_header(Console &console, bool with_rate)
{
	console.print("%-32s %4s %4s %4s %3s %5s %10s %8s%s\n", "TOPIC", "INST", "#SUB", "#PUB", "#Q", "SIZE", "#MSG",
		      "#LOST", with_rate ? "   RATE[Hz]" : "");
}

int uorb_status(Console &console)
{
	print_header(console, false);
	int count = 0;
	uORB::Bus::global().for_each_node([&](const uORB::DeviceNode & node) {
		console.print("%-32s %4u %4d %4d %3u %5u %10llu %8llu\n", node.meta()->o_name, node.instance(),
			      node.subscriber_count(), node.publisher_count(), node.queue_length(), node.meta()->o_size,
			      static_cast<unsigned long long>(node.generation()),
			      static_cast<unsigned long long>(node.lost_total()));
		count++;
	});
	console.print("%d topic instances\n", count);
	return kCommandOk;
}

int uorb_top(Console &console)
{
	struct Sample {
		uint64_t generation;
		hrt_abstime time_us;
	};
	static std::map<const uORB::DeviceNode *, Sample> previous;  // shell commands are serialised
	const hrt_abstime now = hrt_absolute_time();

	print_header(console, true);
	uORB::Bus::global().for_each_node([&](const uORB::DeviceNode & node) {
		const Sample before = previous.count(&node) ? previous[&node] : Sample{0, 0};
		const uint64_t generation = node.generation();
		const double elapsed_s = (now - before.time_us) * 1e-6;
		const double rate_hz = elapsed_s > 0 ? (generation - before.generation) / elapsed_s : 0.0;
		console.print("%-32s %4u %4d %4d %3u %5u %10llu %8llu %10.1f\n", node.meta()->o_name, node.instance(),
			      node.subscriber_count(), node.publisher_count(), node.queue_length(), node.meta()->o_size,
			      static_cast<unsigned long long>(generation), static_cast<unsigned long long>(node.lost_total()),
			      rate_hz);
		previous[&node] = Sample{generation, now};
	});
	return kCommandOk;
}

}  // namespace

void register_uorb_command(Shell &shell)
{
	shell.commands().add("uorb", "bus state: uorb status | uorb top", [](const CommandArgs & args, Console & console) {
		if (args.size() == 2 && args[1] == "status") {
			return uorb_status(console);
		}

		if (args.size() == 2 && args[1] == "top") {
			return uorb_top(console);
		}

		console.print("Usage: uorb status | uorb top\n"
			      "  status   topics with subscribers, publishers, queue length, messages and lost samples\n"
			      "  top      the same with message rates since the previous 'uorb top'\n");
		return args.size() == 2 && (args[1] == "help" || args[1] == "-h") ? kCommandOk : kCommandUsage;
	});
}

}  // namespace rfa
