# SPDX-License-Identifier: MIT
# Bare-metal STM32H743 platform (Kakute H7): hrt on a hardware timer, work queues on interrupt
# priorities, the bus with interrupt masking instead of std::mutex, DShot600 through DMA.
# It is built with the dshot_output driver; until then this board cannot be built.
message(FATAL_ERROR "board ${RFA_BOARD_NAME}: the bare-metal platform (platforms/h7) is not implemented yet; "
	"build rfa_sitl_default or nvidia_orinnx_default")
