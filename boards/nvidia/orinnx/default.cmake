# SPDX-License-Identifier: MIT
# NVIDIA Jetson Orin NX companion (aarch64 Linux). `make nvidia_orinnx_default`.
set(RFA_PLATFORM posix)
set(RFA_TOOLCHAIN aarch64-linux-gnu)
set(RFA_LOCKSTEP OFF)            # real-time threads on the monotonic clock
set(RFA_MODULES
	sensors
	inertial_odometry
	lio_estimator
	fdd_monitor
	nmpc_controller
	commander
	logger
)
