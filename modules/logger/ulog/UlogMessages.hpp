// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <type_traits>

namespace rfa::ulog
{

/// One ULog message built in place (little-endian, packed: ../shared/reference/ulog.md): a 3-byte
/// header (uint16 payload size, uint8 type) and the payload. Fixed capacity, no allocation; a
/// message that would not fit is marked invalid and must not be written.
class Message
{
public:
	static constexpr size_t kCapacity = 3 + 4096;

	explicit Message(char type) { _bytes[2] = static_cast<uint8_t>(type); }

	template<typename T>
	Message &put(const T &value)
	{
		return put_bytes(&value, sizeof(T));  // x86-64 and aarch64 are little-endian
	}

	Message &put_bytes(const void *data, size_t size)
	{
		if (_size + size > kCapacity) {
			_valid = false;
			return *this;
		}

		std::memcpy(_bytes + _size, data, size);
		_size += size;
		return *this;
	}

	Message &put_text(std::string_view text) { return put_bytes(text.data(), text.size()); }

	/// The finished message: payload size patched into the header.
	const uint8_t *data()
	{
		const uint16_t payload = static_cast<uint16_t>(_size - 3);
		std::memcpy(_bytes, &payload, 2);
		return _bytes;
	}

	size_t size() const { return _size; }
	bool valid() const { return _valid; }

private:
	uint8_t _bytes[kCapacity]{};
	size_t _size{3};
	bool _valid{true};
};

/// The file header: magic, version 1, start timestamp.
inline void file_header(uint8_t out[16], uint64_t start_us)
{
	const uint8_t magic[8] = {'U', 'L', 'o', 'g', 0x01, 0x12, 0x35, 0x01};
	std::memcpy(out, magic, 8);
	std::memcpy(out + 8, &start_us, 8);
}

/// 'B': flag bits, first after the header: compatibility flag DEFAULT_PARAMETERS (the 'Q'
/// messages follow the parameters), nothing appended.
inline Message flag_bits()
{
	Message m('B');
	uint8_t flags[40] = {};
	flags[0] = 1;  // compat_flags[0] bit 0: DEFAULT_PARAMETERS
	m.put_bytes(flags, sizeof(flags));
	return m;
}

/// 'F': "name:field;field;...".
inline Message format(std::string_view name, std::string_view fields)
{
	Message m('F');
	m.put_text(name).put_text(":").put_text(fields);
	return m;
}

/// 'I' with a string value: key "char[N] name".
inline Message info(std::string_view key, std::string_view value)
{
	Message m('I');
	char key_text[96];
	const int n = std::snprintf(key_text, sizeof(key_text), "char[%zu] %.*s", value.size(), static_cast<int>(key.size()), key.data());
	m.put<uint8_t>(static_cast<uint8_t>(n)).put_text(std::string_view(key_text, n)).put_text(value);
	return m;
}

/// 'I' with a 32-bit number, key "TYPE name": uint32_t (PX4's ver_sw_release, a version code) or
/// int32_t (PX4's time_ref_utc, seconds from UTC).
template<typename T>
requires(std::is_same_v<T, uint32_t> || std::is_same_v<T, int32_t>)
inline Message info(std::string_view key, T value)
{
	Message m('I');
	char key_text[96];
	const int n = std::snprintf(key_text, sizeof(key_text), "%s %.*s", std::is_same_v<T, uint32_t> ? "uint32_t" : "int32_t",
				    static_cast<int>(key.size()), key.data());
	m.put<uint8_t>(static_cast<uint8_t>(n)).put_text(std::string_view(key_text, n)).put<T>(value);
	return m;
}

/// 'Q' default parameter: which defaults it is (bit 0 the system's, bit 1 the airframe's, PX4's
/// "current setup"), then as 'P'.
inline Message parameter_default(uint8_t default_types, std::string_view name, bool is_float, uint32_t bits)
{
	Message m('Q');
	char key_text[64];
	const int n = std::snprintf(key_text, sizeof(key_text), "%s %.*s", is_float ? "float" : "int32_t",
				    static_cast<int>(name.size()), name.data());
	m.put<uint8_t>(default_types).put<uint8_t>(static_cast<uint8_t>(n)).put_text(std::string_view(key_text, n)).put<uint32_t>(bits);
	return m;
}

/// 'P' parameter: "int32_t NAME" or "float NAME" and the value.
inline Message parameter(std::string_view name, bool is_float, uint32_t bits)
{
	Message m('P');
	char key_text[64];
	const int n = std::snprintf(key_text, sizeof(key_text), "%s %.*s", is_float ? "float" : "int32_t",
				    static_cast<int>(name.size()), name.data());
	m.put<uint8_t>(static_cast<uint8_t>(n)).put_text(std::string_view(key_text, n)).put<uint32_t>(bits);
	return m;
}

/// 'A' subscription: multi id, message id, format name.
inline Message subscription(uint8_t multi_id, uint16_t msg_id, std::string_view name)
{
	Message m('A');
	m.put<uint8_t>(multi_id).put<uint16_t>(msg_id).put_text(name);
	return m;
}

/// 'D' data: message id and the struct (its first field is the uint64 timestamp).
inline Message data(uint16_t msg_id, const void *payload, size_t size)
{
	Message m('D');
	m.put<uint16_t>(msg_id).put_bytes(payload, size);
	return m;
}

/// 'L' logged string: syslog level as an ASCII digit ('0' + level, as PX4 writes it), time, text.
inline Message logged_string(uint8_t level, uint64_t timestamp_us, std::string_view text)
{
	Message m('L');
	m.put<uint8_t>(static_cast<uint8_t>('0' + (level > 7 ? 7 : level))).put<uint64_t>(timestamp_us).put_text(text);
	return m;
}

/// 'S' sync: the magic readers resynchronise on after corruption.
inline Message sync()
{
	Message m('S');
	const uint8_t magic[8] = {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};
	m.put_bytes(magic, sizeof(magic));
	return m;
}

/// 'O' dropout: how long data had to be dropped [ms].
inline Message dropout(uint16_t duration_ms)
{
	Message m('O');
	m.put<uint16_t>(duration_ms);
	return m;
}

}  // namespace rfa::ulog
