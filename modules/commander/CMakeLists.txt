# SPDX-License-Identifier: MIT
# Commander: arming, flight phases, modes; publishes the `trajectory` reference.
rfa_add_params(commander_params.yaml)
rfa_add_module(NAME commander COMMAND commander REGISTER rfa_register_commander
	SRCS CommanderModule.cpp DEPENDS trajectory_message)
