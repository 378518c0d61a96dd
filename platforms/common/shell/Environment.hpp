// SPDX-License-Identifier: MIT
#pragma once

#include "Console.hpp"
#include "ScriptInterpreter.hpp"

namespace rfa
{

/// RFA_<NAME>=value entries of `environment` (a NULL-terminated environ) become script variable
/// NAME, which the startup scripts read (RFA_SIM_SPEED, RFA_WORLD, even RFA_ROMFS: another ROMFS).
/// Only where `honoured` (the SITL board, whose runs are set up this way): on a vehicle, the
/// environment of whoever starts the daemon must not replace its startup scripts or switch
/// failure injection on, so each entry is refused with a warning on `console`. Returns the number
/// of variables set.
int import_environment(ScriptInterpreter &interpreter, char **environment, bool honoured, Console &console);

}  // namespace rfa
