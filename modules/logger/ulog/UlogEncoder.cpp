// SPDX-License-Identifier: MIT
#include "UlogEncoder.hpp"

#include "UlogMessages.hpp"

namespace rfa::ulog
{

int UlogEncoder::add_stream(std::string_view name, uint8_t instance)
{
	_streams.push_back({std::string(name), instance, -1});
	return static_cast<int>(_streams.size()) - 1;
}

void UlogEncoder::begin(LogWriter &writer, uint64_t now_us, const InfoFields &info, std::span<const Format> formats)
{
	_next_msg_id = 0;
	_next_sync_us = now_us;

	for (Stream &s : _streams) {
		s.msg_id = -1;
	}

	Message flags = flag_bits();
	writer.add(flags, now_us);

	for (const InfoField &field : info) {
		Message m = std::visit([&](const auto &value) { return ulog::info(field.key, value); }, field.value);
		writer.add(m, now_us);
	}

	for (const Format &f : formats) {
		Message m = format(f.name, f.fields);
		writer.add(m, now_us);
	}
}

void UlogEncoder::parameter(LogWriter &writer, uint64_t now_us, size_t index, std::string_view name, bool is_float,
			    uint32_t bits, bool changed_only)
{
	if (index >= _logged_param_bits.size() || (changed_only && bits == _logged_param_bits[index])) {
		return;
	}

	_logged_param_bits[index] = bits;
	Message m = ulog::parameter(name, is_float, bits);
	writer.add(m, now_us);
}

void UlogEncoder::parameter_defaults(LogWriter &writer, uint64_t now_us, std::string_view name, bool is_float,
				     uint32_t value_bits, uint32_t system_bits, uint32_t airframe_bits)
{
	constexpr uint8_t kSystem = 1U << 0;
	constexpr uint8_t kAirframe = 1U << 1;

	if (value_bits == system_bits && value_bits == airframe_bits) {
		return;
	}

	if (system_bits == airframe_bits) {
		Message m = ulog::parameter_default(kSystem | kAirframe, name, is_float, system_bits);
		writer.add(m, now_us);
		return;
	}

	Message system = ulog::parameter_default(kSystem, name, is_float, system_bits);
	writer.add(system, now_us);
	Message airframe = ulog::parameter_default(kAirframe, name, is_float, airframe_bits);
	writer.add(airframe, now_us);
}

void UlogEncoder::sample(LogWriter &writer, uint64_t now_us, int stream, const void *payload, size_t size_no_padding)
{
	if (stream < 0 || stream >= static_cast<int>(_streams.size())) {
		return;
	}

	Stream &s = _streams[stream];

	if (s.msg_id < 0) {
		s.msg_id = _next_msg_id++;
		Message a = subscription(s.instance, static_cast<uint16_t>(s.msg_id), s.name);
		writer.add(a, now_us);
	}

	Message d = data(static_cast<uint16_t>(s.msg_id), payload, size_no_padding);
	writer.add(d, now_us);
}

void UlogEncoder::logged_string(LogWriter &writer, uint64_t now_us, uint8_t level, uint64_t timestamp_us, std::string_view text)
{
	Message l = ulog::logged_string(level, timestamp_us, text);
	writer.add(l, now_us);
}

void UlogEncoder::sync_if_due(LogWriter &writer, uint64_t now_us)
{
	if (now_us >= _next_sync_us) {
		Message s = sync();
		writer.add(s, now_us);
		_next_sync_us = now_us + 1000000;
	}
}

}  // namespace rfa::ulog
