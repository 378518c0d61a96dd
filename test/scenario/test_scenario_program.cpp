// SPDX-License-Identifier: MIT
// `rfa scenario`: the command line, and the program the module registers for the `rfa` binary.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <module/ModuleRegistry.hpp>
#include <options/ScenarioOptions.hpp>

namespace rfa
{
void rfa_register_scenario(ModuleRegistry &registry);
}

namespace
{

using rfa::scenario::ScenarioOptions;

bool parse(std::vector<const char *> args, ScenarioOptions &options, std::string &error)
{
	args.insert(args.begin(), "scenario");
	return rfa::scenario::parse_scenario_options(static_cast<int>(args.size()), args.data(), options, error);
}

TEST(ScenarioOptions, EveryOption)
{
	ScenarioOptions options;
	std::string error;
	ASSERT_TRUE(parse({"hover.rfa", "--seed", "5", "--set", "A=1", "--set", "B=x=y", "--json", "out.json", "--log-dir", "logs"},
			  options, error)) << error;
	EXPECT_EQ(options.file, "hover.rfa");
	EXPECT_EQ(options.seed, 5);
	ASSERT_EQ(options.settings.size(), 2u);
	EXPECT_EQ(options.settings[1].first, "B");
	EXPECT_EQ(options.settings[1].second, "x=y");
	EXPECT_EQ(options.json_path, "out.json");
	EXPECT_EQ(options.log_dir, "logs");
}

TEST(ScenarioOptions, DefaultsAndBadCommandLines)
{
	ScenarioOptions options;
	std::string error;
	ASSERT_TRUE(parse({"hover.rfa"}, options, error));
	EXPECT_EQ(options.seed, 1);
	EXPECT_TRUE(options.json_path.empty());

	struct Case {
		std::vector<const char *> args;
		const char *error;  ///< "" : the usage line
	};
	const Case cases[] = {
		{{}, ""},
		{{"a.rfa", "b.rfa"}, ""},
		{{"a.rfa", "--json"}, ""},
		{{"a.rfa", "--verbose"}, ""},
		{{"a.rfa", "--seed", "x"}, "rfa scenario: --seed needs an integer 0..2147483647\n"},
		{{"a.rfa", "--seed", "-1"}, "rfa scenario: --seed needs an integer 0..2147483647\n"},
		{{"a.rfa", "--seed", "2147483648"}, "rfa scenario: --seed needs an integer 0..2147483647\n"},
		{{"a.rfa", "--set", "=1"}, "rfa scenario: --set needs NAME=VALUE, not '=1'\n"},
		{{"a.rfa", "--set", "NAME"}, "rfa scenario: --set needs NAME=VALUE, not 'NAME'\n"},
	};

	for (const Case &c : cases) {
		ScenarioOptions bad;
		EXPECT_FALSE(parse(c.args, bad, error)) << (c.args.empty() ? "(none)" : c.args.back());
		EXPECT_EQ(error, c.error);
	}
}

TEST(ScenarioProgram, TheModuleRegistersTheProgramOnly)
{
	rfa::CommandRegistry commands;
	rfa::ModuleRegistry registry(commands);
	rfa::rfa_register_scenario(registry);
	const rfa::ProgramDescriptor *program = registry.find_program("scenario");
	ASSERT_NE(program, nullptr);
	EXPECT_STREQ(program->name, "scenario");
	EXPECT_NE(program->main, nullptr);
	EXPECT_EQ(registry.find_program("scenari"), nullptr);
	EXPECT_TRUE(commands.commands().empty()) << "no shell command";
	EXPECT_FALSE(registry.add_program(*program)) << "a name is taken once";
}

}  // namespace
