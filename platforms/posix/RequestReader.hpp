// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rfa::protocol
{

/// Reads one request (Protocol.hpp) from a non-blocking socket in as many pieces as the peer sends
/// it, so that one thread can take requests from many connections at once: a silent or slow peer
/// holds nothing but its own reader. Reads exactly the request, never past it.
class RequestReader
{
public:
	enum class State { kReading, kComplete, kMalformed };

	/// Takes what the socket holds now without blocking. kReading: wait until it is readable again.
	/// kMalformed also covers a peer that hung up (or failed) before the end of its request.
	State read_from(int fd);

	/// Whether any byte of the request has arrived.
	bool started() const { return _field != Field::kHeader || _filled_bytes > 0; }

	/// The request's arguments, once read_from() said kComplete.
	std::vector<std::string> take_args() { return std::move(_args); }

private:
	enum class Field { kHeader, kLength, kArg };

	/// Acts on a field that was read whole: checks it and chooses the next one.
	State field_done();
	void expect(Field field, uint32_t length_bytes);

	Field _field{Field::kHeader};
	std::string _buffer = std::string(8, '\0');  // the field being read
	uint32_t _filled_bytes{0};
	uint32_t _argc{0};
	std::vector<std::string> _args;
};

}  // namespace rfa::protocol
