// SPDX-License-Identifier: MIT
// The encoder's sequence of ULog messages: definitions first, a subscription before a stream's
// first sample, message ids in order of first data, changed parameters only, one sync a second.
#include <gtest/gtest.h>

#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include <ulog/LogWriter.hpp>
#include <ulog/UlogEncoder.hpp>

namespace
{

using namespace rfa::ulog;

class MemorySink final : public LogSink
{
public:
	int write(const uint8_t *data, size_t size) override
	{
		std::lock_guard<std::mutex> lock(mutex);
		bytes.insert(bytes.end(), data, data + size);
		return 0;
	}

	std::mutex mutex;
	std::vector<uint8_t> bytes;
};

struct Record {
	char type;
	std::vector<uint8_t> payload;
};

std::vector<Record> records(const std::vector<uint8_t> &bytes)
{
	std::vector<Record> out;
	size_t offset = 16;

	while (offset + 3 <= bytes.size()) {
		uint16_t size;
		std::memcpy(&size, &bytes[offset], 2);
		out.push_back({static_cast<char>(bytes[offset + 2]),
			       std::vector<uint8_t>(bytes.begin() + offset + 3, bytes.begin() + offset + 3 + size)});
		offset += 3 + size;
	}

	EXPECT_EQ(offset, bytes.size()) << "complete messages only";
	return out;
}

std::string types_of(const std::vector<Record> &rs)
{
	std::string s;

	for (const Record &r : rs) {
		s += r.type;
	}

	return s;
}

uint16_t msg_id_of(const Record &r)
{
	uint16_t id;
	std::memcpy(&id, r.type == 'A' ? &r.payload[1] : &r.payload[0], 2);
	return id;
}

TEST(UlogEncoder, DefinitionsThenSubscriptionsAtFirstDataWithIdsInOrder)
{
	MemorySink sink;
	UlogEncoder encoder;
	const int a0 = encoder.add_stream("alpha", 0);
	const int a1 = encoder.add_stream("alpha", 1);
	const int b0 = encoder.add_stream("beta", 0);
	encoder.set_parameter_count(2);
	{
		LogWriter writer(sink, 64 * 1024);
		writer.start(0);
		const UlogEncoder::Format formats[] = {{"alpha", "uint64_t timestamp;"}, {"beta", "uint64_t timestamp;"}};
		encoder.begin(writer, 0, {{"sys_name", "rfa"}}, formats);
		encoder.parameter(writer, 0, 0, "P_A", true, 1, false);
		encoder.parameter(writer, 0, 1, "P_B", false, 2, false);
		const uint64_t stamp = 42;
		encoder.sample(writer, 10, b0, &stamp, sizeof(stamp));  // beta gets id 0: the first with data
		encoder.sample(writer, 20, a1, &stamp, sizeof(stamp));
		encoder.sample(writer, 30, b0, &stamp, sizeof(stamp));
		encoder.sample(writer, 40, 7, &stamp, sizeof(stamp));   // unknown stream: nothing written
		encoder.parameter(writer, 50, 0, "P_A", true, 1, true);  // unchanged: nothing
		encoder.parameter(writer, 50, 1, "P_B", false, 3, true);
		writer.stop();
	}
	(void)a0;

	const std::vector<Record> rs = records(sink.bytes);
	EXPECT_EQ(types_of(rs), "BIFFPPADADDP");
	EXPECT_EQ(msg_id_of(rs[6]), 0);
	EXPECT_EQ(std::string(rs[6].payload.begin() + 3, rs[6].payload.end()), "beta");
	EXPECT_EQ(rs[8].payload[0], 1) << "multi-instance index of alpha[1]";
	EXPECT_EQ(msg_id_of(rs[8]), 1);
	EXPECT_EQ(msg_id_of(rs[10]), 0);
}

TEST(UlogEncoder, InfoAsTextOrAsAVersionCode)
{
	MemorySink sink;
	UlogEncoder encoder;
	{
		LogWriter writer(sink, 64 * 1024);
		writer.start(0);
		encoder.begin(writer, 0, {{"sys_name", "rfa"}, {"ver_sw_release", uint32_t{0x01020300}}}, {});
		writer.stop();
	}

	const std::vector<Record> rs = records(sink.bytes);
	ASSERT_EQ(types_of(rs), "BII");
	// key length, key, value: PX4's encodings of a string and of ver_sw_release.
	const std::string text_key = "char[3] sys_name";
	ASSERT_EQ(rs[1].payload.size(), 1 + text_key.size() + 3);
	EXPECT_EQ(rs[1].payload[0], text_key.size());
	EXPECT_EQ(std::string(rs[1].payload.begin() + 1, rs[1].payload.end()), text_key + "rfa");
	const std::string code_key = "uint32_t ver_sw_release";
	ASSERT_EQ(rs[2].payload.size(), 1 + code_key.size() + 4);
	EXPECT_EQ(std::string(rs[2].payload.begin() + 1, rs[2].payload.begin() + 1 + static_cast<long>(code_key.size())), code_key);
	uint32_t code = 0;
	std::memcpy(&code, rs[2].payload.data() + 1 + code_key.size(), sizeof(code));
	EXPECT_EQ(code, 0x01020300u);
}

TEST(UlogEncoder, SignedInfoAndDefaultParametersAsPx4WritesThem)
{
	MemorySink sink;
	UlogEncoder encoder;
	{
		LogWriter writer(sink, 64 * 1024);
		writer.start(0);
		encoder.begin(writer, 0, {{"time_ref_utc", int32_t{-3600}}}, {});
		encoder.parameter_defaults(writer, 0, "AT_DEFAULT", true, 7, 7, 7);          // nothing
		encoder.parameter_defaults(writer, 0, "CHANGED", false, 5, 3, 3);            // one, both bits
		encoder.parameter_defaults(writer, 0, "AIRFRAME_SET", false, 9, 3, 9);       // two
		writer.stop();
	}

	const std::vector<Record> rs = records(sink.bytes);
	ASSERT_EQ(types_of(rs), "BIQQQ");
	EXPECT_EQ(rs[0].payload[0], 1) << "compat flag DEFAULT_PARAMETERS";
	const std::string key = "int32_t time_ref_utc";
	ASSERT_EQ(rs[1].payload.size(), 1 + key.size() + 4);
	int32_t offset_s = 0;
	std::memcpy(&offset_s, rs[1].payload.data() + 1 + key.size(), sizeof(offset_s));
	EXPECT_EQ(offset_s, -3600);

	// default types (bit 0 system, bit 1 airframe), key length, key, value.
	auto check = [](const Record &r, uint8_t types, const std::string &k, int32_t value) {
		ASSERT_EQ(r.payload.size(), 2 + k.size() + 4);
		EXPECT_EQ(r.payload[0], types);
		EXPECT_EQ(r.payload[1], k.size());
		EXPECT_EQ(std::string(r.payload.begin() + 2, r.payload.begin() + 2 + static_cast<long>(k.size())), k);
		int32_t v = 0;
		std::memcpy(&v, r.payload.data() + 2 + k.size(), sizeof(v));
		EXPECT_EQ(v, value);
	};
	check(rs[2], 3, "int32_t CHANGED", 3);
	check(rs[3], 1, "int32_t AIRFRAME_SET", 3);
	check(rs[4], 2, "int32_t AIRFRAME_SET", 9);
}

TEST(UlogEncoder, OneSyncPerSecond)
{
	MemorySink sink;
	UlogEncoder encoder;
	const int s = encoder.add_stream("alpha", 0);
	{
		LogWriter writer(sink, 64 * 1024);
		writer.start(0);
		encoder.begin(writer, 0, {}, {});

		for (uint64_t t_us = 0; t_us <= 2'500'000; t_us += 100'000) {
			encoder.sync_if_due(writer, t_us);
		}

		const uint64_t stamp = 1;
		encoder.sample(writer, 2'500'000, s, &stamp, sizeof(stamp));
		writer.stop();
	}

	const std::string types = types_of(records(sink.bytes));
	EXPECT_EQ(std::count(types.begin(), types.end(), 'S'), 3) << "at 0, 1 and 2 s: " << types;
}

}  // namespace
