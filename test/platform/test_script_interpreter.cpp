// SPDX-License-Identifier: MIT
// Startup scripts: variables, source, and errors that name the file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <shell/ScriptInterpreter.hpp>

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
	EXPECT_NE(console.text().find("cannot open script '" + dir.string() + "': is a directory"), std::string::npos);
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

}  // namespace
