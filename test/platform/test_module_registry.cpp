// SPDX-License-Identifier: MIT
// Module commands: start|stop|status|help and custom commands, one instance at a time.
#include <gtest/gtest.h>

#include <module/ModuleRegistry.hpp>

namespace
{

int g_alive = 0;

class Demo final : public rfa::ModuleBase
{
public:
	Demo() { g_alive++; }
	~Demo() override { g_alive--; }

	int start(const rfa::CommandArgs &args, rfa::Console &console) override
	{
		if (!args.empty() && args[0] == "--broken") {
			console.error("[demo] cannot start");
			return rfa::kCommandFailed;
		}

		return rfa::kCommandOk;
	}

	void stop() override { stopped = true; }
	int status(rfa::Console &console) override
	{
		console.print("demo: %d pings\n", pings);
		return rfa::kCommandOk;
	}

	int custom_command(const rfa::CommandArgs &args, rfa::Console &console) override
	{
		if (args[0] == "ping") {
			pings++;
			return rfa::kCommandOk;
		}

		return ModuleBase::custom_command(args, console);
	}

	bool stopped{false};
	int pings{0};
};

constexpr rfa::UsageLine kDemoUsage[] = {{"ping", "", "count a ping"}};

const rfa::ModuleDescriptor kDemo{"demo", "a module for tests", kDemoUsage,
	[]() -> std::unique_ptr<rfa::ModuleBase> { return std::make_unique<Demo>(); }};

class RegistryTest : public ::testing::Test
{
protected:
	int run(std::initializer_list<std::string> args) { return commands.execute(rfa::CommandArgs(args), console); }

	rfa::CommandRegistry commands;
	rfa::ModuleRegistry modules{commands};
	rfa::StringConsole console;
};

TEST_F(RegistryTest, Lifecycle)
{
	ASSERT_TRUE(modules.add(kDemo));
	EXPECT_FALSE(modules.add(kDemo)) << "one command per name";

	EXPECT_NE(run({"demo", "status"}), rfa::kCommandOk);
	EXPECT_NE(console.text().find("not running"), std::string::npos);
	EXPECT_NE(run({"demo", "ping"}), rfa::kCommandOk) << "custom command of a stopped module";

	EXPECT_EQ(run({"demo", "start"}), rfa::kCommandOk);
	EXPECT_TRUE(modules.running("demo"));
	EXPECT_NE(run({"demo", "start"}), rfa::kCommandOk) << "already running";
	EXPECT_EQ(g_alive, 1);

	EXPECT_EQ(run({"demo", "ping"}), rfa::kCommandOk);
	console.clear();
	EXPECT_EQ(run({"demo", "status"}), rfa::kCommandOk);
	EXPECT_EQ(console.text(), "demo: 1 pings\n");
	EXPECT_EQ(run({"demo", "pong"}), rfa::kCommandUsage);

	EXPECT_EQ(run({"demo", "stop"}), rfa::kCommandOk);
	EXPECT_FALSE(modules.running("demo"));
	EXPECT_EQ(g_alive, 0);
	EXPECT_NE(run({"demo", "stop"}), rfa::kCommandOk);
}

TEST_F(RegistryTest, FailedStartLeavesNothingRunning)
{
	modules.add(kDemo);
	EXPECT_EQ(run({"demo", "start", "--broken"}), rfa::kCommandFailed);
	EXPECT_FALSE(modules.running("demo"));
	EXPECT_EQ(g_alive, 0);
}

TEST_F(RegistryTest, HelpListsStandardAndCustomCommands)
{
	modules.add(kDemo);
	EXPECT_EQ(run({"demo", "help"}), rfa::kCommandOk);

	for (const char *word : {"start", "stop", "status", "help", "ping", "count a ping", "a module for tests"}) {
		EXPECT_NE(console.text().find(word), std::string::npos) << word;
	}

	EXPECT_EQ(run({"demo"}), rfa::kCommandUsage) << "no sub-command: usage and an error status";
}

TEST_F(RegistryTest, StopAllStopsEverything)
{
	modules.add(kDemo);
	run({"demo", "start"});
	modules.stop_all();
	EXPECT_EQ(g_alive, 0);
}

TEST_F(RegistryTest, UnknownCommand)
{
	EXPECT_EQ(run({"nosuch"}), rfa::kCommandNotFound);
	EXPECT_NE(console.text().find("unknown command 'nosuch'"), std::string::npos);
}

}  // namespace
