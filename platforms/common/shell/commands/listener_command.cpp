// SPDX-License-Identifier: MIT
// `listener TOPIC [-i INSTANCE] [-n COUNT]`: prints the latest message, then waits for COUNT-1 more.
#include <chrono>
#include <cstdlib>
#include <vector>

#include <shell/Shell.hpp>
#include <time/hrt.hpp>
#include <uORB/SubscriptionBlocking.hpp>
#include <uORB/topics/all_topics.hpp>

namespace rfa
{

namespace
{

bool parse_count(const std::string &text, long min, long max, long &out)
{
	char *end = nullptr;
	out = std::strtol(text.c_str(), &end, 10);
	return !text.empty() && *end == '\0' && out >= min && out <= max;
}

void print_message(Console &console, const orb_metadata *meta, int instance, const std::vector<uint64_t> &buffer,
		   uint64_t lost)
{
	uint64_t timestamp = buffer[0];
	const hrt_abstime now = hrt_absolute_time();
	std::string text;
	meta->o_print(buffer.data(), text);
	console.print("TOPIC: %s instance %d (%s_s), %.3f s old, %llu lost\n", meta->o_name, instance, meta->o_type,
		      now >= timestamp ? (now - timestamp) * 1e-6 : 0.0, static_cast<unsigned long long>(lost));
	console.write(text);
}

/// Up to 2 s for the next message, in slices so that a client that hung up is noticed soon.
bool wait_for_message(uORB::SubscriptionBlocking &subscription, Console &console)
{
	for (int waited_ms = 0; waited_ms < 2000 && !console.cancelled(); waited_ms += 100) {
		if (subscription.wait(std::chrono::milliseconds(100))) {
			return true;
		}
	}

	return console.cancelled();  // the caller's loop returns on cancellation
}

int usage(Console &console, int status)
{
	console.print("Usage: listener TOPIC [-i INSTANCE] [-n COUNT]\n"
		      "  prints the latest message of TOPIC, then waits for COUNT-1 new ones (2 s each)\n");
	return status;
}

int listener(const CommandArgs &args, Console &console)
{
	if (args.size() < 2 || args[1] == "-h" || args[1] == "help") {
		return usage(console, args.size() < 2 ? kCommandUsage : kCommandOk);
	}

	const orb_metadata *meta = uORB::find_topic(args[1]);

	if (meta == nullptr) {
		console.error("[listener] unknown topic '%s'", args[1].c_str());
		return kCommandFailed;
	}

	long instance = 0;
	long count = 1;

	for (size_t i = 2; i < args.size(); i += 2) {
		const bool has_value = i + 1 < args.size();

		if (args[i] == "-i" && has_value && parse_count(args[i + 1], 0, uORB::kMaxInstances - 1, instance)) {
			continue;
		}

		if (args[i] == "-n" && has_value && parse_count(args[i + 1], 1, 1000000, count)) {
			continue;
		}

		console.error("[listener] bad argument '%s'", args[i].c_str());
		return usage(console, kCommandUsage);
	}

	uORB::SubscriptionBlocking subscription(meta, static_cast<uint8_t>(instance));
	std::vector<uint64_t> buffer(meta->o_size / sizeof(uint64_t));

	if (!subscription.advertised() || !subscription.copy_raw(buffer.data())) {
		console.error("[listener] %s instance %ld: never published", meta->o_name, instance);
		return kCommandFailed;
	}

	print_message(console, meta, instance, buffer, subscription.lost_count());

	if (count > 1 && !subscription.register_callback()) {
		console.error("[listener] %s: no callback slot left", meta->o_name);
		return kCommandFailed;
	}

	for (long printed = 1; printed < count;) {
		if (console.cancelled()) {
			return kCommandFailed;  // the client hung up: nobody reads the rest
		}

		if (subscription.update_raw(buffer.data())) {
			print_message(console, meta, instance, buffer, subscription.lost_count());
			printed++;

		} else if (!wait_for_message(subscription, console)) {
			console.error("[listener] %s: no new message within 2 s", meta->o_name);
			return kCommandFailed;
		}
	}

	return kCommandOk;
}

}  // namespace

void register_listener_command(Shell &shell)
{
	shell.commands().add("listener", "print messages of a topic", listener);
}

}  // namespace rfa
