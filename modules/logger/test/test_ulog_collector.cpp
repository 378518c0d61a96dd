// SPDX-License-Identifier: MIT
// The collector's account of samples the bus overwrote before it read them: counted per file, said
// once per topic in the log, and nothing counted for what was published while no file was open;
// profiles read from regular files only.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include <UlogCollector.hpp>
#include <param/param.hpp>
#include <uORB/Publication.hpp>
#include <uORB/topics/orb_test.hpp>
#include <uORB/topics/orb_test_queue.hpp>

namespace
{

using namespace rfa;

class MemorySink final : public ulog::LogSink
{
public:
	int write(const uint8_t *data, size_t size) override
	{
		std::lock_guard<std::mutex> lock(mutex);
		bytes.insert(bytes.end(), data, data + size);
		return 0;
	}

	size_t count(const std::string &text)
	{
		std::lock_guard<std::mutex> lock(mutex);
		const std::string all(bytes.begin(), bytes.end());
		size_t n = 0;

		for (size_t at = all.find(text); at != std::string::npos; at = all.find(text, at + 1)) {
			n++;
		}

		return n;
	}

	std::mutex mutex;
	std::vector<uint8_t> bytes;
};

class CollectorTest : public ::testing::Test
{
protected:
	void SetUp() override
	{
		// orb_test has a queue of 1, orb_test_queue of 16; both logged at every message.
		collector.configure({{topic::orb_test.meta, 0}, {topic::orb_test_queue.meta, 0}}, param_store(), bus);
		one.advertise();
		sixteen.advertise();
	}

	void publish(int to_one, int to_sixteen)
	{
		for (int i = 0; i < to_one; i++) {
			one.publish(orb_test_s{});
		}

		for (int i = 0; i < to_sixteen; i++) {
			sixteen.publish(orb_test_queue_s{});
		}
	}

	uORB::Bus bus;
	uORB::Publication<orb_test_s> one{topic::orb_test, bus};
	uORB::Publication<orb_test_queue_s> sixteen{topic::orb_test_queue, bus};
	ulog::UlogCollector collector;
	MemorySink sink;
};

TEST_F(CollectorTest, SamplesOverwrittenBeforeCollectAreCountedAndSaidOnce)
{
	ulog::LogWriter writer(sink, 1 << 20);
	writer.start(0);
	collector.begin(writer, 0, {});

	publish(3, 10);  // the queue of 1 keeps the last of 3; the queue of 16 keeps all 10
	collector.collect(writer, 5000);
	EXPECT_EQ(collector.lost_samples(), 2u);
	EXPECT_EQ(collector.loss_episodes(), 1u);

	publish(1, 16);  // exactly what each queue holds
	collector.collect(writer, 10000);
	EXPECT_EQ(collector.lost_samples(), 2u);
	EXPECT_EQ(collector.loss_episodes(), 1u);

	publish(5, 17);
	collector.collect(writer, 15000);
	EXPECT_EQ(collector.lost_samples(), 2u + 4u + 1u);
	EXPECT_EQ(collector.loss_episodes(), 3u);
	writer.stop();

	EXPECT_EQ(sink.count("logger: orb_test instance 0 lost 2 samples (read too late; queue 1)"), 1u);
	EXPECT_EQ(sink.count("logger: orb_test_queue instance 0 lost 1 samples (read too late; queue 16)"), 1u);
	EXPECT_EQ(sink.count("logger: orb_test instance 0 lost"), 1u) << "once per topic and file";
}

TEST_F(CollectorTest, WhatCameWhileNoFileWasOpenIsNoLossOfTheNextFile)
{
	publish(3, 40);  // before any file: the subscriptions fall far behind
	ulog::LogWriter writer(sink, 1 << 20);
	writer.start(0);
	collector.begin(writer, 0, {});
	publish(1, 1);
	collector.collect(writer, 5000);
	EXPECT_EQ(collector.lost_samples(), 0u);
	EXPECT_EQ(collector.loss_episodes(), 0u);
	writer.stop();
	EXPECT_EQ(sink.count("lost"), 0u);
}

TEST(ReadProfile, OnlyARegularFileIsReadAndNothingBlocks)
{
	char dir_template[] = "/tmp/rfa_profile_XXXXXX";
	const char *dir = mkdtemp(dir_template);
	ASSERT_NE(dir, nullptr);
	const std::string good = std::string(dir) + "/good.txt";
	std::ofstream(good) << "# topics\norb_test 0\norb_test_queue 10  # ms\n";
	const std::string fifo = std::string(dir) + "/fifo";
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);

	std::vector<ulog::ProfileEntry> entries;
	std::string error;
	ASSERT_TRUE(ulog::read_profile(good, entries, error)) << error;
	ASSERT_EQ(entries.size(), 2u);
	EXPECT_EQ(entries[1].interval_us, 10000u);

	// A FIFO without a writer, a directory, an endless device and a /proc file: refused at once,
	// the entries unchanged.
	for (const std::string &bad : {fifo, std::string(dir), std::string("/dev/zero"), std::string("/proc/self/status")}) {
		EXPECT_FALSE(ulog::read_profile(bad, entries, error)) << bad;
		EXPECT_NE(error.find("not a regular file"), std::string::npos) << bad << ": " << error;
		EXPECT_EQ(entries.size(), 2u);
	}

	EXPECT_FALSE(ulog::read_profile(std::string(dir) + "/missing.txt", entries, error));
	unlink(good.c_str());
	unlink(fifo.c_str());
	rmdir(dir);
}

}  // namespace
