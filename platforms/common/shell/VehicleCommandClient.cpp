// SPDX-License-Identifier: MIT
#include "VehicleCommandClient.hpp"

#include <atomic>
#include <chrono>

#include <time/TimePump.hpp>
#include <uORB/Publication.hpp>
#include <uORB/SubscriptionBlocking.hpp>

namespace rfa
{

bool send_vehicle_command(vehicle_command_s command, vehicle_command_ack_s &ack, int patience_ms)
{
	// Clients' commands run concurrently: the sequence is atomic and the publication is advertised
	// once (a function-local static's initialisation is thread-safe); publish() then only reads it.
	static std::atomic<uint32_t> sequence{0};
	static uORB::Publication<vehicle_command_s> command_pub{topic::vehicle_command};
	[[maybe_unused]] static const bool advertised = command_pub.advertise();
	uORB::SubscriptionBlockingTyped<vehicle_command_ack_s> ack_sub{topic::vehicle_command_ack};
	ack_sub.register_callback();

	while (ack_sub.update(ack)) {}  // older answers are not ours

	command.timestamp = hrt_absolute_time();
	command.sequence = sequence.fetch_add(1, std::memory_order_relaxed) + 1;
	command_pub.publish(command);

	auto answered = [&] {
		while (ack_sub.update(ack)) {
			if (ack.command_sequence == command.sequence && ack.command == command.command) {
				return true;
			}
		}

		return false;
	};

	if (time_pump_installed()) {
		return pump_until(answered, static_cast<hrt_abstime>(patience_ms) * 1000);
	}

	for (int waited_ms = 0; waited_ms < patience_ms; waited_ms += 100) {
		if (answered()) {
			return true;
		}

		ack_sub.wait(std::chrono::milliseconds(100));
	}

	return answered();
}

}  // namespace rfa
