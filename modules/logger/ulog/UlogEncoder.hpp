// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "LogWriter.hpp"

namespace rfa::ulog
{

/// One 'I' message: a text ("char[N] key"), a 32-bit code ("uint32_t key", as PX4 writes
/// ver_sw_release) or a signed 32-bit number ("int32_t key": time_ref_utc).
struct InfoField {
	std::string key;
	std::variant<std::string, uint32_t, int32_t> value;
};
using InfoFields = std::vector<InfoField>;

/// The ULog side of a log file, without knowing where the data comes from: the definitions (flag
/// bits, info, one format per message name, parameters), a subscription ('A') the first time a
/// stream has data, data messages without their tail padding (as PX4 writes them), logged strings,
/// parameter changes and a sync message a second. Streams and parameters are declared before
/// begin(); after that nothing allocates.
class UlogEncoder
{
public:
	/// A message type: its name and ULog field string ("uint64_t timestamp;float x;...").
	struct Format {
		std::string_view name;
		std::string_view fields;
	};

	/// Declares one stream (a message name and its multi-instance index); returns its handle.
	int add_stream(std::string_view name, uint8_t instance);
	/// How many parameters the log tracks (their indices are 0..count-1).
	void set_parameter_count(size_t count) { _logged_param_bits.assign(count, 0); }

	/// Starts a file: flag bits, the info fields and the formats. Streams are announced again.
	void begin(LogWriter &writer, uint64_t now_us, const InfoFields &info, std::span<const Format> formats);

	/// Writes the defaults of a parameter whose value differs from them ('Q'): one message when
	/// the system's and the airframe's default agree, one each when they do not; nothing at its default.
	void parameter_defaults(LogWriter &writer, uint64_t now_us, std::string_view name, bool is_float, uint32_t value_bits,
				uint32_t system_bits, uint32_t airframe_bits);

	/// Writes parameter `index` if `changed_only` is false or its bits differ from the last written.
	void parameter(LogWriter &writer, uint64_t now_us, size_t index, std::string_view name, bool is_float, uint32_t bits,
		       bool changed_only);

	/// One sample of a stream: the first one is preceded by its subscription message.
	void sample(LogWriter &writer, uint64_t now_us, int stream, const void *payload, size_t size_no_padding);

	void logged_string(LogWriter &writer, uint64_t now_us, uint8_t level, uint64_t timestamp_us, std::string_view text);

	/// A sync message when a second has passed since the last one.
	void sync_if_due(LogWriter &writer, uint64_t now_us);

private:
	struct Stream {
		std::string name;
		uint8_t instance{0};
		int msg_id{-1};  ///< assigned with its 'A' when the first sample comes
	};

	std::vector<Stream> _streams;
	std::vector<uint32_t> _logged_param_bits;
	int _next_msg_id{0};
	uint64_t _next_sync_us{0};
};

}  // namespace rfa::ulog
