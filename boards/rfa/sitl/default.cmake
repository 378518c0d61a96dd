# SPDX-License-Identifier: MIT
# POSIX SITL: every module in one process with the simulator, in lockstep. `make rfa_sitl_default`.
set(RFA_PLATFORM posix)
set(RFA_TOOLCHAIN "")            # host compiler
set(RFA_LOCKSTEP ON)             # the simulator owns time
set(RFA_MODULES
	sensors
	inertial_odometry
	lio_estimator
	failure_aware_planner
	simulator
	fdd_monitor
	nmpc_controller
	passive_ftc
	logger
	commander
	scenario
)
