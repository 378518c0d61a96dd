// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "Protocol.hpp"
#include "RequestReader.hpp"

namespace rfa
{

/// A request read whole and the connection to answer it on; whoever holds it closes `fd`.
struct Request {
	int fd{-1};
	std::vector<std::string> args;
};

/// Accepts connections and reads their requests, all on one thread with poll(), so that clients
/// which connect and send nothing (or send slowly) hold no command thread: only a slot among
/// kMaxPending pending connections, for at most the request timeout. Each complete request goes to
/// `deliver` at once. Never blocks on a client: the few error replies it sends fit in an empty
/// socket buffer and are dropped otherwise.
class Reception
{
public:
	/// Enough for any number of honest clients; beyond it, what waits longest is dropped.
	static constexpr size_t kMaxPending = 256;

	using Deliver = std::function<void(Request &&request)>;

	Reception(int listen_fd, int wake_fd, std::chrono::milliseconds request_timeout, Deliver deliver);
	~Reception();

	/// Serves until `wake_fd` becomes readable, then closes the connections still pending.
	void run();

private:
	struct Pending {
		int fd;
		protocol::Clock::time_point deadline;
		protocol::RequestReader reader;
	};

	/// Accepts what the backlog holds (up to a batch, so the pending ones are read in between).
	void accept_some();
	/// Reads what `pending` sent; false once it left the pending set (delivered or refused).
	bool read(Pending &pending);
	/// Answers and closes the oldest pending connection that has sent nothing yet (an honest client
	/// sends its request right after connect(), so a request under way is the last to go), or the
	/// oldest of all when every one has started.
	void drop_oldest(const char *why);
	int poll_timeout_ms(protocol::Clock::time_point now) const;

	const int _listen_fd;
	const int _wake_fd;
	const std::chrono::milliseconds _request_timeout;
	const Deliver _deliver;
	const size_t _max_pending;
	std::vector<Pending> _pending;  // oldest first
	/// Set when accept() ran out of descriptors with nothing pending to drop: the listening socket
	/// stays readable then, so it sits out of the poll set until this time.
	protocol::Clock::time_point _accept_paused_until{};
};

}  // namespace rfa
