// SPDX-License-Identifier: MIT
// The script interpreter on any file: its status is one the shell defines, and running the file
// gives the same commands, output and status as running its lines one by one, unless it sources
// itself: the file run starts one level deeper, so it reaches the nesting limit one level sooner.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <shell/CommandRegistry.hpp>
#include <shell/ScriptInterpreter.hpp>

#include "fuzz_check.hpp"

namespace
{

struct Recorder {
	rfa::CommandRegistry commands;
	std::vector<rfa::CommandArgs> calls;

	Recorder()
	{
		auto record = [this](int status) {
			return [this, status](const rfa::CommandArgs & args, rfa::Console &) {
				calls.push_back(args);
				return status;
			};
		};
		commands.add("true", "", record(rfa::kCommandOk));
		commands.add("false", "", record(rfa::kCommandFailed));
		commands.add("usage", "", record(rfa::kCommandUsage));
	}
};

const char *const kScript = "script.rfa";

}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
	// `source` of a relative path finds the script itself or nothing.
	FUZZ_CHECK(chdir(fuzz_temp_dir("script").c_str()) == 0);
	return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const std::string text(reinterpret_cast<const char *>(data), size);
	std::ofstream(kScript, std::ios::binary | std::ios::trunc) << text;

	Recorder file_recorder;
	rfa::ScriptInterpreter file_interpreter(file_recorder.commands);
	rfa::StringConsole file_console;
	const int status = file_interpreter.run_file(kScript, file_console);
	FUZZ_CHECK(status == rfa::kCommandOk || status == rfa::kCommandFailed || status == rfa::kCommandUsage
		   || status == rfa::kCommandNotFound);

	// A file with a NUL byte is refused whole before its first line runs; line by line it is not.
	if (text.find('\0') != std::string::npos) {
		FUZZ_CHECK(status == rfa::kCommandUsage);
		FUZZ_CHECK(file_recorder.calls.empty());
		return 0;
	}

	Recorder line_recorder;
	rfa::ScriptInterpreter line_interpreter(line_recorder.commands);
	rfa::StringConsole line_console;
	int line_status = rfa::kCommandOk;
	size_t start = 0;
	int number = 0;

	// Lines as std::getline sees them: a final '\n' ends the last line, it does not start one.
	while (line_status == rfa::kCommandOk && start < text.size()) {
		const size_t end = std::min(text.find('\n', start), text.size());
		line_status = line_interpreter.run_line(std::string_view(text).substr(start, end - start), line_console, kScript,
							++number);
		start = end + 1;
	}

	const std::string_view kNested = "nested deeper than";

	if (file_console.text().find(kNested) != std::string::npos || line_console.text().find(kNested) != std::string::npos) {
		return 0;
	}

	FUZZ_CHECK(line_status == status);
	FUZZ_CHECK(line_recorder.calls == file_recorder.calls);
	FUZZ_CHECK(line_console.text() == file_console.text());
	return 0;
}
