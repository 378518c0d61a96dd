// SPDX-License-Identifier: MIT
// ParamStore: type and range checks, defaults, reset, save/load; a rejected change changes nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

#include <file/RegularFile.hpp>
#include <param/ParamStore.hpp>

using namespace std::string_literals;

namespace
{

size_t rfa_test_max_bytes() { return rfa::kMaxShellFileBytes; }

// Sorted by name, as the generator emits it.
constexpr ParamInfo kTable[] = {
	{"TST_COUNT", ParamType::int32, ParamValue::of_int(3), ParamValue::of_int(0), ParamValue::of_int(10), "", "Test", "count", false},
	{"TST_GAIN", ParamType::float32, ParamValue::of_float(0.5f), ParamValue::of_float(0.f), ParamValue::of_float(2.f), "", "Test", "gain", false},
	{"TST_MODE", ParamType::int32, ParamValue::of_int(0), ParamValue::of_int(-1), ParamValue::of_int(1), "", "Test", "mode", true},
};

class ParamStoreTest : public ::testing::Test
{
protected:
	rfa::ParamStore store{kTable};
	uint32_t notifications{0};
	uint32_t changed{0};
	std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rfa_param_test_" + std::to_string(getpid()));

	void SetUp() override
	{
		std::filesystem::create_directories(dir);
		store.set_change_listener([this](uint32_t count) {
			notifications++;
			changed += count;
		});
	}

	void TearDown() override { std::filesystem::remove_all(dir); }
};

TEST_F(ParamStoreTest, DefaultsAndLookup)
{
	EXPECT_EQ(store.find("TST_GAIN"), 1);
	EXPECT_EQ(store.find("NOPE"), -1);
	EXPECT_EQ(store.get_int(0), 3);
	EXPECT_FLOAT_EQ(store.get_float(1), 0.5f);
	EXPECT_EQ(store.custom_count(), 0u);
}

TEST_F(ParamStoreTest, SetValidValues)
{
	EXPECT_TRUE(store.set("TST_GAIN", "1.25").ok);
	EXPECT_FLOAT_EQ(store.get_float(1), 1.25f);
	EXPECT_TRUE(store.set("TST_GAIN", "2").ok) << "an integer is a valid float";
	EXPECT_TRUE(store.set("TST_COUNT", "10").ok) << "max is inclusive";
	EXPECT_EQ(store.get_int(0), 10);
	EXPECT_EQ(notifications, 3u);
	EXPECT_TRUE(store.set("TST_COUNT", "10").ok);
	EXPECT_EQ(notifications, 3u) << "no change, no notification";
}

TEST_F(ParamStoreTest, RejectedValuesChangeNothing)
{
	const char *bad_gain[] = {"abc", "", "nan", "inf", "-inf", "1e40", "2.5", "-0.1", "1.0x", " 1", "0x1", "0X1p0", "1 "};

	for (const char *text : bad_gain) {
		const rfa::ParamResult result = store.set("TST_GAIN", text);
		EXPECT_FALSE(result.ok) << text;
		EXPECT_FALSE(result.message.empty());
		EXPECT_FLOAT_EQ(store.get_float(1), 0.5f) << text;
	}

	const char *bad_count[] = {"1.5", "11", "-1", "3e0", "0x3", "99999999999", "three"};

	for (const char *text : bad_count) {
		EXPECT_FALSE(store.set("TST_COUNT", text).ok) << text;
		EXPECT_EQ(store.get_int(0), 3) << text;
	}

	const rfa::ParamResult unknown = store.set("TST_NOPE", "1");
	EXPECT_FALSE(unknown.ok);
	EXPECT_NE(unknown.message.find("unknown parameter 'TST_NOPE'"), std::string::npos);
	EXPECT_EQ(notifications, 0u);
}

TEST_F(ParamStoreTest, MessagesNameTheProblem)
{
	EXPECT_NE(store.set("TST_COUNT", "11").message.find("outside [0, 10]"), std::string::npos);
	EXPECT_NE(store.set("TST_COUNT", "1.5").message.find("not an integer"), std::string::npos);
	EXPECT_NE(store.set("TST_GAIN", "abc").message.find("not a finite number"), std::string::npos);
}

TEST_F(ParamStoreTest, SetDefaultMovesValuesStillAtTheirDefault)
{
	ASSERT_TRUE(store.set_default("TST_GAIN", "1.5").ok);
	EXPECT_FLOAT_EQ(store.get_float(1), 1.5f) << "was at default: follows";
	EXPECT_TRUE(store.is_default(1));

	ASSERT_TRUE(store.set("TST_COUNT", "7").ok);
	ASSERT_TRUE(store.set_default("TST_COUNT", "5").ok);
	EXPECT_EQ(store.get_int(0), 7) << "a user value stays";
	EXPECT_EQ(store.default_value(0).as_int(), 5);
	EXPECT_FALSE(store.set_default("TST_COUNT", "50").ok);
	EXPECT_EQ(store.default_value(0).as_int(), 5);
}

TEST_F(ParamStoreTest, ResetOneAndAll)
{
	store.set("TST_COUNT", "7");
	store.set("TST_GAIN", "1");
	ASSERT_TRUE(store.reset("TST_COUNT").ok);
	EXPECT_EQ(store.get_int(0), 3);
	EXPECT_FALSE(store.reset("TST_NOPE").ok);
	ASSERT_TRUE(store.reset("").ok);
	EXPECT_FLOAT_EQ(store.get_float(1), 0.5f);
	EXPECT_EQ(store.custom_count(), 0u);
}

TEST_F(ParamStoreTest, SaveLoadRoundTripIsExact)
{
	store.set("TST_GAIN", "0.1");
	store.set("TST_MODE", "-1");
	const std::string file = (dir / "params.txt").string();
	ASSERT_TRUE(store.save(file).ok);

	rfa::ParamStore other{kTable};
	ASSERT_TRUE(other.load(file).ok);
	EXPECT_EQ(other.value(1).bits, store.value(1).bits) << "bit-exact float";
	EXPECT_EQ(other.get_int(2), -1);
	EXPECT_EQ(other.get_int(0), 3);
	EXPECT_EQ(other.custom_count(), 2u);
}

TEST_F(ParamStoreTest, LoadWithABadLineChangesNothing)
{
	const std::string file = (dir / "bad.txt").string();
	std::ofstream(file) << "# comment\nTST_GAIN 1.5\nTST_COUNT 12\n";
	const rfa::ParamResult result = store.load(file);
	EXPECT_FALSE(result.ok);
	EXPECT_NE(result.message.find("bad.txt:3:"), std::string::npos) << result.message;
	EXPECT_FLOAT_EQ(store.get_float(1), 0.5f) << "line 2 was valid but the file was rejected whole";

	std::ofstream(file) << "TST_GAIN 1.5 extra\n";
	EXPECT_FALSE(store.load(file).ok);
	std::ofstream(file) << "TST_UNKNOWN 1\n";
	EXPECT_FALSE(store.load(file).ok);
	EXPECT_FALSE(store.load((dir / "missing.txt").string()).ok);
	EXPECT_EQ(notifications, 0u);
}

TEST_F(ParamStoreTest, LoadRefusesANulByteAndChangesNothing)
{
	// "1.5\0junk" once loaded as 1.5 (the number parser stopped at the NUL as at the end), and a
	// name with a NUL was quoted cut short in the message.
	const std::string file = (dir / "nul.txt").string();

	for (const std::string &text : {"TST_COUNT 4\nTST_GAIN 1.5\0junk\n"s, "TST_COUNT 4\nTST_GAIN\0 1.5\n"s}) {
		std::ofstream(file, std::ios::trunc) << text;
		const rfa::ParamResult result = store.load(file);
		EXPECT_FALSE(result.ok);
		EXPECT_NE(result.message.find("nul.txt:2: contains a NUL byte"), std::string::npos) << result.message;
		EXPECT_EQ(store.get_int(0), 3) << "line 1 was valid but the file was rejected whole";
		EXPECT_FLOAT_EQ(store.get_float(1), 0.5f);
	}

	EXPECT_EQ(notifications, 0u);
}

TEST_F(ParamStoreTest, LoadCountsEachChangedValueOnce)
{
	// A name given twice is one value: the listener hears what changed, not how many lines.
	const std::string file = (dir / "twice.txt").string();
	std::ofstream(file) << "TST_GAIN 1.5\nTST_GAIN 0.5\n";
	ASSERT_TRUE(store.load(file).ok);
	EXPECT_EQ(store.get_float(1), 0.5f) << "the last line wins";
	EXPECT_EQ(changed, 0u) << "back at its value before the load";

	std::ofstream(file) << "TST_GAIN 1.5\nTST_COUNT 4\nTST_GAIN 1.25\n";
	ASSERT_TRUE(store.load(file).ok);
	EXPECT_EQ(store.get_float(1), 1.25f);
	EXPECT_EQ(changed, 2u);
	EXPECT_EQ(notifications, 1u);
}

TEST_F(ParamStoreTest, SaveNeverReplacesWhatIsNotARegularFile)
{
	// The save renames a temporary file over the target: over a FIFO (or, as root, /dev/full) that
	// put a regular file in the node's place.
	const std::string fifo = (dir / "fifo").string();
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
	store.set("TST_GAIN", "1.5");

	for (const std::string &path : {fifo, dir.string()}) {
		const rfa::ParamResult result = store.save(path);
		EXPECT_FALSE(result.ok) << path;
		EXPECT_NE(result.message.find("not a regular file"), std::string::npos) << result.message;
	}

	struct stat after {};
	ASSERT_EQ(lstat(fifo.c_str(), &after), 0);
	EXPECT_TRUE(S_ISFIFO(after.st_mode)) << "the FIFO is still a FIFO";
	EXPECT_TRUE(store.save((dir / "new.txt").string()).ok);
	EXPECT_TRUE(store.save((dir / "new.txt").string()).ok) << "a regular file is replaced";
}

TEST_F(ParamStoreTest, LoadTakesOnlySmallRegularFiles)
{
	// Each of these once loaded as an empty file, grew without bound or blocked the shell forever.
	const std::string fifo = (dir / "fifo").string();
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
	store.set("TST_GAIN", "1.5");
	notifications = 0;

	// /proc/self/status: a regular file of size 0 whose text is made when read (it was parsed).
	for (const std::string &path : {dir.string(), fifo, std::string("/dev/zero"), std::string("/proc/self/mem"), std::string("/proc/self/status")}) {
		const rfa::ParamResult result = store.load(path);
		EXPECT_FALSE(result.ok) << path;
		EXPECT_NE(result.message.find(path), std::string::npos) << result.message;
	}

	EXPECT_NE(store.load(dir.string()).message.find("not a regular file"), std::string::npos);

	const std::string big = (dir / "big.txt").string();
	{
		std::ofstream out(big);
		const std::string line = "# a comment line to fill the file up past the limit\n";

		for (size_t written = 0; written <= rfa_test_max_bytes(); written += line.size()) {
			out << line;
		}

		out << "TST_GAIN 0.25\n";
	}
	const rfa::ParamResult result = store.load(big);
	EXPECT_FALSE(result.ok);
	EXPECT_NE(result.message.find("larger than 1048576 bytes"), std::string::npos) << result.message;
	EXPECT_FLOAT_EQ(store.get_float(1), 1.5f) << "nothing changed";
	EXPECT_EQ(notifications, 0u);
}

}  // namespace
