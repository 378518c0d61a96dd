# SPDX-License-Identifier: MIT
group: Simulator
parameters:
  SIM_SEED:
    type: int32
    default: 1
    min: 0
    max: 2147483647
    unit: ''
    description: Seed of every random process of the plant (noise, gusts, LiDAR pattern).
