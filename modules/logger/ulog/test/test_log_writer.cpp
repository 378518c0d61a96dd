// SPDX-License-Identifier: MIT
// The ULog stream: message framing, a slow disk that never blocks the producer but leaves a
// dropout in the file, which still holds only complete messages, and a disk that fills up.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <vector>

#include <ulog/LogWriter.hpp>

namespace
{

using namespace rfa::ulog;

/// A disk that takes nothing until released.
class StuckSink final : public LogSink
{
public:
	int write(const uint8_t *data, size_t size) override
	{
		entered.store(true);

		while (!released.load()) {
			std::this_thread::yield();
		}

		std::lock_guard<std::mutex> lock(mutex);
		bytes.insert(bytes.end(), data, data + size);
		return 0;
	}

	std::atomic<bool> entered{false};
	std::atomic<bool> released{false};
	std::mutex mutex;
	std::vector<uint8_t> bytes;
};

/// A disk with room for `capacity` bytes: it takes what fits of the write that fills it, then ENOSPC.
class FullDiskSink final : public LogSink
{
public:
	explicit FullDiskSink(size_t capacity) : _capacity(capacity) {}

	int write(const uint8_t *data, size_t size) override
	{
		std::lock_guard<std::mutex> lock(mutex);
		calls++;
		const size_t room = _capacity - bytes.size();
		bytes.insert(bytes.end(), data, data + std::min(size, room));
		return size <= room ? 0 : ENOSPC;
	}

	std::mutex mutex;
	std::vector<uint8_t> bytes;
	int calls{0};

private:
	const size_t _capacity;
};

/// Message types in order; false if the stream does not chain exactly from the header to the end.
bool parse(const std::vector<uint8_t> &bytes, std::vector<char> &types)
{
	if (bytes.size() < 16 || std::memcmp(bytes.data(), "ULog\x01\x12\x35", 7) != 0) {
		return false;
	}

	size_t offset = 16;

	while (offset + 3 <= bytes.size()) {
		uint16_t size;
		std::memcpy(&size, &bytes[offset], 2);
		types.push_back(static_cast<char>(bytes[offset + 2]));
		offset += 3 + size;
	}

	return offset == bytes.size();
}

TEST(UlogMessages, FramingAndKeys)
{
	Message info_message = info("sys_name", "rfa");
	const uint8_t *bytes = info_message.data();
	EXPECT_EQ(bytes[2], 'I');
	uint16_t size;
	std::memcpy(&size, bytes, 2);
	EXPECT_EQ(size + 3u, info_message.size());
	EXPECT_EQ(bytes[3], std::strlen("char[3] sys_name"));
	EXPECT_EQ(std::string(reinterpret_cast<const char *>(bytes + 4), size - 1), "char[3] sys_namerfa");

	Message parameter_message = parameter("MPC_Q_XY", true, 0x42c80000u);
	const uint8_t *p = parameter_message.data();
	EXPECT_EQ(std::string(reinterpret_cast<const char *>(p + 4), p[3]), "float MPC_Q_XY");
	uint32_t bits;
	std::memcpy(&bits, p + 4 + p[3], 4);
	EXPECT_EQ(bits, 0x42c80000u);

	Message too_big('D');
	std::vector<uint8_t> large(Message::kCapacity);
	too_big.put_bytes(large.data(), large.size());
	EXPECT_FALSE(too_big.valid()) << "a message that does not fit is never written";
}

TEST(LogWriter, SlowDiskNeverBlocksTheProducerAndLeavesADropout)
{
	StuckSink sink;
	LogWriter writer(sink, 64 * 1024);
	writer.start(0);

	// The writer thread holds the header and is stuck in the sink: from here the buffer alone
	// decides what is accepted, however late the thread was scheduled.
	while (!sink.entered.load()) {
		std::this_thread::yield();
	}
	Message flags = flag_bits();
	ASSERT_TRUE(writer.add(flags, 0));
	uint8_t payload[200] = {};
	int accepted = 0;

	// Far more than the buffer holds while the disk takes nothing: every add() returns (this test
	// would hang otherwise), most are refused.
	for (int i = 0; i < 5000; i++) {
		std::memcpy(payload, &i, sizeof(i));
		Message d = data(0, payload, sizeof(payload));
		accepted += writer.add(d, static_cast<uint64_t>(i) * 1000) ? 1 : 0;
	}

	EXPECT_LT(accepted, 400);
	EXPECT_GT(writer.dropped_messages(), 4000u);
	sink.released.store(true);

	// Once the disk catches up (the writer drains whatever is buffered), data flows again, preceded
	// by the dropout record.
	while (writer.bytes_written() < 16 + 43 + static_cast<uint64_t>(accepted) * 205) {
		std::this_thread::yield();
	}

	Message after = data(0, payload, sizeof(payload));
	EXPECT_TRUE(writer.add(after, 6000000));
	writer.stop();

	std::vector<char> types;
	ASSERT_TRUE(parse(sink.bytes, types)) << "complete messages only";
	EXPECT_EQ(types.front(), 'B');
	EXPECT_EQ(std::count(types.begin(), types.end(), 'O'), 1);
	EXPECT_EQ(types.back(), 'D');
	EXPECT_EQ(types[types.size() - 2], 'O');
	EXPECT_EQ(writer.dropouts(), 1u);
}

TEST(LogWriter, FullDiskEndsTheFileSaysWhyAndCountsTheRestAsDropped)
{
	FullDiskSink sink(10000);
	LogWriter writer(sink, 1 << 20);
	writer.start(0);
	uint8_t payload[200] = {};

	for (int i = 0; i < 30; i++) {
		Message d = data(0, payload, sizeof(payload));
		ASSERT_TRUE(writer.add(d, static_cast<uint64_t>(i) * 1000)) << "the buffer has room: " << i;
	}

	writer.stop();  // drains the 16 + 30 * 205 bytes: fits
	EXPECT_EQ(writer.write_error(), 0);
	EXPECT_EQ(writer.bytes_written(), 16u + 30u * 205u);

	FullDiskSink full(5000);
	LogWriter filling(full, 1 << 20);
	filling.start(0);

	for (int i = 0; i < 30; i++) {
		Message d = data(0, payload, sizeof(payload));
		filling.add(d, static_cast<uint64_t>(i) * 1000);
	}

	filling.stop();
	EXPECT_EQ(filling.write_error(), ENOSPC);
	EXPECT_TRUE(filling.failed());
	EXPECT_LT(filling.bytes_written(), 5000u) << "only writes the disk took whole count as written";
	const int calls = full.calls;

	Message later = data(0, payload, sizeof(payload));
	EXPECT_FALSE(filling.add(later, 60000)) << "a failed file takes nothing more";
	EXPECT_GE(filling.dropped_messages(), 1u);
	EXPECT_EQ(full.calls, calls) << "the sink is not written again";
	EXPECT_EQ(full.bytes.size(), 5000u);
}

}  // namespace
