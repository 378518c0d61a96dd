# SPDX-License-Identifier: MIT
# Holybro Kakute H7 flight controller (STM32H743, bare metal). `make holybro_kakuteh7_default`.
set(RFA_PLATFORM h7)
set(RFA_TOOLCHAIN arm-none-eabi)
set(RFA_LOCKSTEP OFF)
set(RFA_MODULES)
