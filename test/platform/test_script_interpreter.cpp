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

TEST_F(InterpreterTest, MissingFileAndSourceLoop)
{
	EXPECT_NE(interpreter.run_file((dir / "missing").string(), console), rfa::kCommandOk);
	EXPECT_NE(console.text().find("cannot open script"), std::string::npos);

	const std::string loop = (dir / "loop").string();
	write("loop", "source " + loop + "\n");
	EXPECT_NE(interpreter.run_file(loop, console), rfa::kCommandOk);
	EXPECT_NE(console.text().find("nested deeper"), std::string::npos);
}

}  // namespace
