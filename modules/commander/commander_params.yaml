# SPDX-License-Identifier: MIT
group: Commander
parameters:
  COM_TKO_ALT:
    type: float
    default: 1.0
    min: 0.2
    max: 20.0
    unit: m
    description: Takeoff altitude when `commander takeoff` gives none; within [COM_TKO_ALT_MIN, COM_TKO_ALT_MAX].
  COM_TKO_ALT_MIN:
    type: float
    default: 0.2
    min: 0.1
    max: 20.0
    unit: m
    description: Lowest takeoff altitude accepted; below COM_TKO_ALT_MAX and above COM_TKO_ALT_TOL.
  COM_TKO_ALT_MAX:
    type: float
    default: 20.0
    min: 0.2
    max: 100.0
    unit: m
    description: Highest takeoff altitude accepted.
  COM_TKO_SPEED:
    type: float
    default: 0.5
    min: 0.1
    max: 3.0
    unit: m/s
    description: Peak climb speed of a takeoff.
  COM_TKO_ALT_TOL:
    type: float
    default: 0.1
    min: 0.01
    max: 1.0
    unit: m
    description: A takeoff is done once its curve has ended and the altitude is within this of the target; below COM_TKO_ALT_MIN.
  COM_LAND_SPEED:
    type: float
    default: 0.4
    min: 0.1
    max: 2.0
    unit: m/s
    description: Peak descent speed of a landing.
  COM_LAND_DEPTH:
    type: float
    default: 0.1
    min: 0.0
    max: 0.5
    unit: m
    description: A landing aims this far below the ground so that the vehicle settles on it.
  COM_TD_ALT_MAX:
    type: float
    default: 0.05
    min: 0.01
    max: 0.5
    unit: m
    description: Touchdown while landing needs the altitude below this (and the speed below COM_TD_VEL_MAX).
  COM_TD_VEL_MAX:
    type: float
    default: 0.15
    min: 0.01
    max: 1.0
    unit: m/s
    description: Touchdown while landing needs the vertical speed below this (and the altitude below COM_TD_ALT_MAX, and the horizontal speed below COM_TD_XY_MAX).
  COM_TD_XY_MAX:
    type: float
    default: 0.5
    min: 0.01
    max: 5.0
    unit: m/s
    description: Touchdown while landing needs the horizontal speed below this (as PX4's LNDMC_XY_VEL_MAX; a vehicle spinning on three rotors circles a few centimetres about its centre); ignored on the IMU alone, whose horizontal drift says nothing about the ground.
  COM_TD_LAG:
    type: float
    default: 0.3
    min: 0.05
    max: 2.0
    unit: m
    description: Touchdown while landing also when the landing reference is this far below the vehicle and the speed below COM_TD_VEL_MAX (the ground holds it; what a landing on the IMU alone, whose altitude drifts, relies on).
  COM_DR_LAND_DEP:
    type: float
    default: 1.0
    min: 0.1
    max: 10.0
    unit: m
    description: A landing on the IMU alone (odometry lost) aims this far below the ground, so that an altitude drift of up to this much still ends in contact at COM_LAND_SPEED.
  COM_CRASH_TILT:
    type: float
    default: 70.0
    min: 20.0
    max: 180.0
    unit: deg
    description: Armed and tilted beyond this for COM_CRASH_TIME is a crash, and disarms.
  COM_CRASH_TIME:
    type: int32
    default: 500
    min: 50
    max: 10000
    unit: ms
    description: How long a crash condition must hold (tilt beyond COM_CRASH_TILT, or held on the ground below the reference while flying) before it disarms.
  COM_DISARM_LAND:
    type: float
    default: 1.0
    min: 0.1
    max: 20.0
    unit: s
    description: After this long on the ground (touchdown held) a landing disarms.
  COM_MAX_VEL:
    type: float
    default: 1.0
    min: 0.1
    max: 10.0
    unit: m/s
    description: Peak speed of a goto.
  COM_GOTO_ALT_MIN:
    type: float
    default: 0.1
    min: 0.05
    max: 20.0
    unit: m
    description: Lowest goto target altitude accepted.
  COM_LEM_VEL_MAX:
    type: float
    default: 5.0
    min: 0.1
    max: 10.0
    unit: m/s
    description: Highest peak speed a lemniscate may ask for.
  COM_LEM_AXY_MAX:
    type: float
    default: 50.0
    min: 0.1
    max: 200.0
    unit: m
    description: Largest x and y half-width a lemniscate may ask for.
  COM_LEM_AZ_MAX:
    type: float
    default: 10.0
    min: 0.1
    max: 50.0
    unit: m
    description: Largest z half-height a lemniscate may ask for.
  COM_MAX_ALT:
    type: float
    default: 30.0
    min: 1.0
    max: 500.0
    unit: m
    description: Geofence ceiling. Takeoff, goto and lemniscate commands that would fly higher are refused, with the range in the message.
  COM_MAX_DIST:
    type: float
    default: 100.0
    min: 1.0
    max: 10000.0
    unit: m
    description: Geofence radius, horizontal distance from the origin. Goto and lemniscate commands that would fly farther are refused, with the range in the message.
  COM_ARM_MAXAGE:
    type: int32
    default: 100
    min: 10
    max: 1000
    unit: ms
    description: Arming needs odometry, IMU and ESC status younger than this.
  COM_ODOM_TOUT:
    type: int32
    default: 500
    min: 50
    max: 5000
    unit: ms
    description: Odometry older than this while flying triggers the land failsafe.
  COM_PLAN_TOUT:
    type: int32
    default: 500
    min: 50
    max: 5000
    unit: ms
    description: In a mission, a planner_status older than this makes the commander hold where the vehicle is (the planner stopped).
