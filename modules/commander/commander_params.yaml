# SPDX-License-Identifier: MIT
group: Commander
parameters:
  COM_TKO_ALT:
    type: float
    default: 1.0
    min: 0.2
    max: 20.0
    unit: m
    description: Takeoff altitude when `commander takeoff` gives none.
  COM_TKO_SPEED:
    type: float
    default: 0.5
    min: 0.1
    max: 3.0
    unit: m/s
    description: Peak climb speed of a takeoff.
  COM_LAND_SPEED:
    type: float
    default: 0.4
    min: 0.1
    max: 2.0
    unit: m/s
    description: Peak descent speed of a landing.
  COM_MAX_VEL:
    type: float
    default: 1.0
    min: 0.1
    max: 10.0
    unit: m/s
    description: Peak speed of a goto.
  COM_ODOM_TOUT:
    type: int32
    default: 500
    min: 50
    max: 5000
    unit: ms
    description: Odometry older than this while flying triggers the land failsafe.
