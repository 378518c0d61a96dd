// SPDX-License-Identifier: MIT
#include "ModuleBase.hpp"

namespace rfa
{

int ModuleBase::custom_command(const CommandArgs &args, Console &console)
{
	console.error("unknown sub-command '%s'", args.empty() ? "" : args[0].c_str());
	return kCommandUsage;
}

}  // namespace rfa
