// SPDX-License-Identifier: MIT
// ulog_roundtrip_writer OUT.ulg OUT.json: publishes known values on the bus (orb_test on two
// instances, orb_test_large, vehicle_status), log strings and a parameter change, logs them through
// UlogCollector and LogWriter (the logger module's path), and writes what was published as JSON for
// test_ulog.py to compare field by field with what the Python reader reads back.
#include <cstdio>
#include <fstream>
#include <string>

#include <UlogCollector.hpp>
#include <param/param.hpp>
#include <uORB/Publication.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/orb_test.hpp>
#include <uORB/topics/orb_test_large.hpp>
#include <uORB/topics/vehicle_status.hpp>

using namespace rfa;

int main(int argc, char *argv[])
{
	if (argc != 3) {
		std::fprintf(stderr, "usage: ulog_roundtrip_writer OUT.ulg OUT.json\n");
		return 2;
	}

	publish_parameter_updates();
	uORB::PublicationMulti<orb_test_s> first{topic::orb_test}, second{topic::orb_test};
	uORB::Publication<orb_test_large_s> large{topic::orb_test_large};
	uORB::Publication<vehicle_status_s> status{topic::vehicle_status};
	uORB::Publication<log_message_s> log{topic::log_message};
	first.advertise();
	second.advertise();

	ulog::UlogCollector collector;
	collector.configure({{topic::orb_test.meta, 0}, {topic::orb_test_large.meta, 0}, {topic::vehicle_status.meta, 0}},
			    param_store());
	ulog::FileSink sink;

	if (sink.open(argv[1]) != 0) {
		std::fprintf(stderr, "cannot write %s\n", argv[1]);
		return 1;
	}

	ulog::LogWriter writer(sink, 1 << 20);
	writer.start(0);
	collector.begin(writer, 0, {{"sys_name", "rfa"}, {"ver_hw", "roundtrip"}});
	std::ofstream json(argv[2]);

	std::string orb[2], big, vs, strings;

	for (int k = 1; k <= 50; k++) {
		const uint64_t t_us = 1000ull * k;

		for (int instance = 0; instance < 2; instance++) {
			orb_test_s m{};
			m.timestamp = t_us;
			m.sequence = 100 * instance + k;
			m.checksum = 0xABCD0000ull + k;

			for (int j = 0; j < 5; j++) {
				m.payload[j] = 1000000ull * instance + 1000ull * k + j;
			}

			(instance == 0 ? first : second).publish(m);
			char row[256];
			std::snprintf(row, sizeof(row), "%s[%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu]", orb[instance].empty() ? "" : ",",
				      (unsigned long long)m.timestamp, (unsigned long long)m.sequence, (unsigned long long)m.checksum,
				      (unsigned long long)m.payload[0], (unsigned long long)m.payload[1], (unsigned long long)m.payload[2],
				      (unsigned long long)m.payload[3], (unsigned long long)m.payload[4]);
			orb[instance] += row;
		}

		if (k % 5 == 0) {
			orb_test_large_s m{};
			m.timestamp = t_us;
			m.sequence = k;
			m.payload[0] = 7ull * k;
			m.payload[124] = 11ull * k;
			large.publish(m);
			char row[128];
			std::snprintf(row, sizeof(row), "%s[%llu,%d,%llu,%llu]", big.empty() ? "" : ",", (unsigned long long)t_us, k,
				      (unsigned long long)m.payload[0], (unsigned long long)m.payload[124]);
			big += row;

			vehicle_status_s s{};
			s.timestamp = t_us;
			s.armed_time_us = 500;
			s.arming_state = k % 2;
			s.nav_state = static_cast<uint8_t>(k % 6);
			s.flight_phase = static_cast<uint8_t>(k % 4);
			s.failsafe = k % 3 == 0;
			status.publish(s);
			std::snprintf(row, sizeof(row), "%s[%llu,%d,%d,%d,%d]", vs.empty() ? "" : ",", (unsigned long long)t_us, s.arming_state,
				      s.nav_state, s.flight_phase, s.failsafe ? 1 : 0);
			vs += row;
		}

		if (k % 10 == 0) {
			log_message_s m{};
			m.timestamp = t_us;
			m.severity = log_message_s::LEVEL_WARNING;
			std::snprintf(m.text, sizeof(m.text), "message %d", k);
			log.publish(m);
			strings += std::string(strings.empty() ? "" : ",") + "\"message " + std::to_string(k) + "\"";
		}

		if (k == 25) {
			param_store().set("MPC_Q_XY", "123.5");  // a change: logged again in the data section
		}

		collector.collect(writer, t_us);
	}

	writer.stop();
	json << "{\"orb_test0\": [" << orb[0] << "], \"orb_test1\": [" << orb[1] << "], \"large\": [" << big
	     << "], \"status\": [" << vs << "], \"strings\": [" << strings << "], \"changed\": {\"MPC_Q_XY\": 123.5}}\n";
	return writer.dropped_messages() == 0 && !writer.failed() ? 0 : 1;
}
