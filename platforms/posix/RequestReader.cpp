// SPDX-License-Identifier: MIT
#include "RequestReader.hpp"

#include <cerrno>
#include <cstring>
#include <sys/socket.h>

#include "Protocol.hpp"

namespace rfa::protocol
{

RequestReader::State RequestReader::read_from(int fd)
{
	for (;;) {
		if (_filled_bytes == _buffer.size()) {
			const State state = field_done();

			if (state != State::kReading) {
				return state;
			}

			continue;  // an empty argument is read whole at once
		}

		const ssize_t got = ::recv(fd, _buffer.data() + _filled_bytes, _buffer.size() - _filled_bytes, MSG_DONTWAIT);

		if (got < 0 && errno == EINTR) {
			continue;
		}

		if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
			return State::kReading;
		}

		if (got <= 0) {
			return State::kMalformed;
		}

		_filled_bytes += static_cast<uint32_t>(got);
	}
}

RequestReader::State RequestReader::field_done()
{
	switch (_field) {
	case Field::kHeader: {
		uint32_t header[2];
		std::memcpy(header, _buffer.data(), sizeof(header));

		if (header[0] != kMagic || header[1] == 0 || header[1] > kMaxArgs) {
			return State::kMalformed;
		}

		_argc = header[1];
		expect(Field::kLength, sizeof(uint32_t));
		return State::kReading;
	}

	case Field::kLength: {
		uint32_t length_bytes = 0;
		std::memcpy(&length_bytes, _buffer.data(), sizeof(length_bytes));

		if (length_bytes > kMaxArgLength) {
			return State::kMalformed;
		}

		expect(Field::kArg, length_bytes);
		return State::kReading;
	}

	case Field::kArg:
		_args.push_back(std::move(_buffer));

		if (_args.size() == _argc) {
			return State::kComplete;
		}

		expect(Field::kLength, sizeof(uint32_t));
		return State::kReading;
	}

	return State::kMalformed;
}

void RequestReader::expect(Field field, uint32_t length_bytes)
{
	_field = field;
	_buffer.assign(length_bytes, '\0');
	_filled_bytes = 0;
}

}  // namespace rfa::protocol
