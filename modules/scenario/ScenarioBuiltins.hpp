// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <vector>

#include <shell/Shell.hpp>

#include <metrics/Expectation.hpp>

#include "Observer.hpp"

namespace rfa::scenario
{

/// What the builtins of a scenario file and the end of the run share.
struct ScenarioRun {
	Observer observer;
	std::vector<Expectation> expectations;
	bool booted{false};
	bool timed_out{false};  ///< a wait_until ran out of time
};

/// Adds the builtins `boot`, `wait_until`, `measure`, `must_fail` and `expect` to the shell.
/// `boot` runs `romfs_root`/init.d/rcS and then steps the observer after every lockstep step.
void add_scenario_builtins(Shell &shell, ScenarioRun &run, const std::filesystem::path &romfs_root);

}  // namespace rfa::scenario
