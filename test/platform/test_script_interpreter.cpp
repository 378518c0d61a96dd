// SPDX-License-Identifier: MIT
// Startup scripts: variables, source, and errors that name the file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <thread>

#include <file/RegularFile.hpp>
#include <shell/Environment.hpp>
#include <shell/ScriptInterpreter.hpp>

using namespace std::string_literals;

namespace
{

class InterpreterTest : public ::testing::Test
{
protected:
	void SetUp() override
	{
		std::filesystem::create_directories(dir);
		commands.add("record", "", [this](const rfa::CommandArgs & args, rfa::Console &) {
			std::string line;

			for (size_t i = 1; i < args.size(); i++) {
				line += (i > 1 ? "|" : "") + args[i];
			}

			recorded.push_back(line);
			return rfa::kCommandOk;
		});
		commands.add("fail", "", [](const rfa::CommandArgs &, rfa::Console &) { return 3; });
	}

	void TearDown() override { std::filesystem::remove_all(dir); }

	std::string write(const std::string &name, const std::string &text)
	{
		const std::string path = (dir / name).string();
		std::ofstream(path) << text;
		return path;
	}

	std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rfa_script_test_" + std::to_string(getpid()));
	rfa::CommandRegistry commands;
	rfa::ScriptInterpreter interpreter{commands};
	rfa::StringConsole console;
	std::vector<std::string> recorded;
};

TEST_F(InterpreterTest, VariablesCommentsAndSource)
{
	write("inner", "record inner $WHO\nset WHO changed\n");
	const std::string main = write("main", "# header\n\nset WHO world  \nset DIR " + dir.string()
				       + "\nrecord hello $WHO  # comment\nsource $DIR/inner\nrecord after \"$WHO\"\n");
	interpreter.set_variable("UNUSED", "x");
	EXPECT_EQ(interpreter.run_file(main, console), rfa::kCommandOk) << console.text();
	EXPECT_EQ(recorded, (std::vector<std::string> {"hello|world", "inner|world", "after|changed"}));
}

TEST_F(InterpreterTest, SetJoinsTheRestOfTheLine)
{
	EXPECT_EQ(interpreter.run_line("set GREETING hello there", console), rfa::kCommandOk);
	EXPECT_EQ(interpreter.variable("GREETING"), "hello there");
	EXPECT_NE(interpreter.run_line("set 9LIVES x", console), rfa::kCommandOk);
	EXPECT_NE(interpreter.run_line("set", console), rfa::kCommandOk);
}

TEST_F(InterpreterTest, UnknownCommandStopsWithFileAndLine)
{
	const std::string path = write("broken", "record one\n\nnosuchcommand arg\nrecord never\n");
	EXPECT_EQ(interpreter.run_file(path, console), rfa::kCommandNotFound);
	EXPECT_NE(console.text().find(path + ":3: unknown command 'nosuchcommand'"), std::string::npos) << console.text();
	EXPECT_EQ(recorded, (std::vector<std::string> {"one"}));
}

TEST_F(InterpreterTest, FailingCommandStopsTheScript)
{
	const std::string path = write("failing", "record one\nfail\nrecord never\n");
	EXPECT_EQ(interpreter.run_file(path, console), 3);
	EXPECT_NE(console.text().find(path + ":2: 'fail' failed (status 3)"), std::string::npos) << console.text();
	EXPECT_EQ(recorded.size(), 1u);
}

TEST_F(InterpreterTest, ErrorsInsideASourcedFileNameBothLocations)
{
	const std::string inner = write("inner", "record ok\necho $UNDEFINED\n");
	const std::string outer = write("outer", "record first\nsource " + inner + "\nrecord never\n");
	EXPECT_NE(interpreter.run_file(outer, console), rfa::kCommandOk);
	EXPECT_NE(console.text().find(inner + ":2: undefined variable 'UNDEFINED'"), std::string::npos) << console.text();
	EXPECT_NE(console.text().find(outer + ":2: in 'source"), std::string::npos) << console.text();
	EXPECT_EQ(recorded, (std::vector<std::string> {"first", "ok"}));
}

TEST_F(InterpreterTest, MissingFileDirectoryAndSourceLoopAreBrokenScripts)
{
	// Usage, not a failed command: a scenario runner tells a broken script from a failed flight.
	EXPECT_EQ(interpreter.run_file((dir / "missing").string(), console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("cannot open script"), std::string::npos);

	const std::string loop = (dir / "loop").string();
	write("loop", "source " + loop + "\n");
	EXPECT_EQ(interpreter.run_file(loop, console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("nested deeper"), std::string::npos);

	const std::string sources_a_directory = write("dir_source", "source " + dir.string() + "\nrecord never\n");
	EXPECT_EQ(interpreter.run_file(dir.string(), console), rfa::kCommandUsage);
	EXPECT_EQ(interpreter.run_file(sources_a_directory, console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("cannot open script " + dir.string() + ": not a regular file"), std::string::npos);
	EXPECT_TRUE(recorded.empty());
}

TEST_F(InterpreterTest, ExpansionHasASizeCap)
{
	// Doubling a variable each line would exhaust memory (std::bad_alloc) without the cap.
	const std::string doubling = write("doubling", "set A x\n" + [] {
		std::string lines;

		for (int i = 0; i < 64; i++) {
			lines += "set A $A$A\n";
		}

		return lines;
	}() + "record never\n");
	EXPECT_EQ(interpreter.run_file(doubling, console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("doubling:17: expanding 'A' makes the line longer than 65536 bytes"), std::string::npos)
			<< console.text();
	EXPECT_EQ(interpreter.variable("A")->size(), 32768u) << "the refused line changed nothing";
	EXPECT_TRUE(recorded.empty());

	interpreter.set_variable("B", std::string(30000, 'b'));
	EXPECT_EQ(interpreter.run_line("record $B $B", console), rfa::kCommandOk) << "60000 bytes fit";
	EXPECT_EQ(interpreter.run_line("record $B $B $B", console), rfa::kCommandUsage) << "90000 do not, across words too";
}

TEST_F(InterpreterTest, SourceTakesOnlyRegularFiles)
{
	// A directory once ran as an empty script (status 0) and a FIFO blocked the shell until a writer came.
	// Each is a broken script (usage), as a missing file is.
	const std::string fifo = (dir / "fifo").string();
	ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);

	// /proc/self/status: regular, of size 0, its text made when read (it once ran as a script).
	for (const std::string &path : {dir.string(), fifo, std::string("/dev/zero"), std::string("/proc/self/status")}) {
		console.clear();
		EXPECT_EQ(interpreter.run_line("source " + path, console), rfa::kCommandUsage) << path;
		EXPECT_NE(console.text().find(path + ": not a regular file"), std::string::npos) << console.text();
	}

	const std::string big = write("big", std::string(rfa::kMaxShellFileBytes + 1, '#'));
	console.clear();
	EXPECT_EQ(interpreter.run_file(big, console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("larger than"), std::string::npos) << console.text();
	EXPECT_TRUE(recorded.empty());
}

TEST_F(InterpreterTest, ANulByteIsABrokenScriptAndNothingRuns)
{
	// A sourced file with a NUL byte once ran, and its messages were cut at the NUL
	// ("unknown parameter 'COM_TKO_ALT" without the closing quote).
	const std::string script = write("nul", "record 1\nrecord COM_TKO_ALT\0 5\nrecord 3\n"s);
	EXPECT_EQ(interpreter.run_line("source " + script, console), rfa::kCommandUsage);
	EXPECT_NE(console.text().find(script + ":2: contains a NUL byte"), std::string::npos) << console.text();
	EXPECT_TRUE(recorded.empty()) << "the check comes before the first line";

	console.clear();
	EXPECT_EQ(interpreter.run_line("record a\0b"s, console, "cmd", 7), rfa::kCommandUsage);
	EXPECT_NE(console.text().find("cmd:7: contains a NUL byte"), std::string::npos) << console.text();
	EXPECT_TRUE(recorded.empty());
}

/// Reports a hang-up from its third check on, like a client that went away mid-script.
class HangingUpConsole final : public rfa::Console
{
public:
	void write(std::string_view) override {}
	bool cancelled() override { return ++_checks > 2; }

private:
	int _checks{0};
};

TEST_F(InterpreterTest, ACancelledScriptStopsBetweenLines)
{
	const std::string script = write("long", "record 1\nrecord 2\nrecord 3\nrecord 4\n");
	HangingUpConsole gone;
	EXPECT_EQ(interpreter.run_file(script, gone), rfa::kCommandFailed);
	EXPECT_EQ(recorded, (std::vector<std::string> {"1", "2"}));
}

TEST_F(InterpreterTest, ErrorsEscapeBytesThatAreNotPrintable)
{
	// An unknown command echoes the client's bytes: a terminal escape must not reach the terminal raw.
	EXPECT_EQ(interpreter.run_words({"\x1b[2J\x1b]0;owned\x07x\xff"}, console), rfa::kCommandNotFound);
	EXPECT_EQ(console.text().find('\x1b'), std::string::npos) << console.text();
	EXPECT_NE(console.text().find("'\\x1b[2J\\x1b]0;owned\\x07x\\xff'"), std::string::npos) << console.text();
	EXPECT_EQ(rfa::printable("tab\there"), "tab\\x09here");
}

TEST_F(InterpreterTest, VariablesFromSeveralThreads)
{
	// Clients run concurrently: set and $VAR on other threads must not tear the variable table.
	std::vector<std::thread> threads;

	for (int t = 0; t < 4; t++) {
		threads.emplace_back([this, t] {
			rfa::StringConsole own;

			for (int i = 0; i < 200; i++) {
				const std::string name = "V" + std::to_string(t) + "_" + std::to_string(i % 10);
				interpreter.run_line("set " + name + " " + std::to_string(i), own);
				EXPECT_TRUE(interpreter.variable(name).has_value());
			}
		});
	}

	for (std::thread &thread : threads) {
		thread.join();
	}

	EXPECT_EQ(interpreter.variable("V3_9"), std::optional<std::string>("199"));
}

TEST(Environment, RfaVariablesOnlyWhereHonoured)
{
	rfa::CommandRegistry commands;
	rfa::ScriptInterpreter interpreter(commands);
	char romfs[] = "RFA_ROMFS=/tmp/fake";
	char speed[] = "RFA_SIM_SPEED=0";
	char other[] = "HOME=/root";
	char empty[] = "RFA_=x";
	char *environment[] = {romfs, speed, other, empty, nullptr};
	rfa::StringConsole console;

	// A vehicle: a fake ROMFS once replaced the startup scripts and switched failure injection on.
	EXPECT_EQ(rfa::import_environment(interpreter, environment, false, console), 0);
	EXPECT_FALSE(interpreter.variable("ROMFS").has_value());
	EXPECT_NE(console.text().find("WARN  [rfa] ignoring RFA_ROMFS"), std::string::npos) << console.text();
	EXPECT_NE(console.text().find("ignoring RFA_SIM_SPEED"), std::string::npos) << console.text();

	EXPECT_EQ(rfa::import_environment(interpreter, environment, true, console), 1);  // SITL
	EXPECT_EQ(interpreter.variable("SIM_SPEED"), std::optional<std::string>("0"));
	EXPECT_FALSE(interpreter.variable("ROMFS").has_value()) << "the daemon's own variables: never from outside";
}

TEST(Environment, TheDaemonsOwnVariablesNeverComeFromTheEnvironment)
{
	// RFA_BOARD once ran another board's rc files in SITL (no simulator, time stood still).
	rfa::CommandRegistry commands;
	rfa::ScriptInterpreter interpreter(commands);
	interpreter.set_variable("BOARD", "rfa_sitl_default");
	char board[] = "RFA_BOARD=nvidia_orinnx_default";
	char instance[] = "RFA_INSTANCE=7";
	char workdir[] = "RFA_WORKDIR=/";
	char romfs[] = "RFA_ROMFS=/tmp/fake";
	char *environment[] = {board, instance, workdir, romfs, nullptr};
	rfa::StringConsole console;
	EXPECT_EQ(rfa::import_environment(interpreter, environment, true, console), 0);
	EXPECT_EQ(interpreter.variable("BOARD"), std::optional<std::string>("rfa_sitl_default"));
	EXPECT_FALSE(interpreter.variable("INSTANCE").has_value());
	EXPECT_FALSE(interpreter.variable("WORKDIR").has_value());

	for (const char *name : {"BOARD", "INSTANCE", "WORKDIR", "ROMFS"}) {
		EXPECT_NE(console.text().find(std::string("ignoring RFA_") + name), std::string::npos) << name;
	}
}

}  // namespace
