// SPDX-License-Identifier: MIT
#include <module/ModuleRegistry.hpp>

#include "SimulatorModule.hpp"

namespace rfa::sim
{
void register_failure_command(CommandRegistry &commands);
}

namespace rfa
{

void rfa_register_simulator(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"start", "[-w WORLD_FILE] [--speed F]", "obstacles from WORLD_FILE (default: ground only); F simulated s per host s, 0: max"},
	};
	registry.add(ModuleDescriptor{.command = "sim",
		.description = "SITL plant and owner of lockstep time",
		.custom_commands = kUsage,
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<sim::SimulatorModule>(); },
		.flight_critical = true});
	sim::register_failure_command(registry.commands());
}

}  // namespace rfa
