# SPDX-License-Identifier: MIT
# IMU dead reckoning held to the odometry source (inertial_odometry module).
group: Inertial odometry
parameters:
  INAV_W_POS:
    type: float
    default: 1.0
    min: 0.05
    max: 20.0
    unit: rad/s
    description: Bandwidth of the position, velocity and accelerometer-bias loop on the odometry residual.
  INAV_W_ATT:
    type: float
    default: 0.5
    min: 0.05
    max: 20.0
    unit: rad/s
    description: Bandwidth of the attitude and gyro-bias loop on the odometry residual.
  INAV_DR_MAX:
    type: float
    default: 60.0
    min: 1.0
    max: 600.0
    unit: s
    description: Longest flight on the IMU alone that is still published valid (a landing from COM_MAX_ALT at COM_LAND_SPEED fits).
  INAV_IMU_POS_X:
    type: float
    default: 0.01
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position from the centre of gravity, body frame x (FLU); its centripetal acceleration in a spin is removed before integrating.
  INAV_IMU_POS_Y:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position from the centre of gravity, body frame y (FLU); its centripetal acceleration in a spin is removed before integrating.
  INAV_IMU_POS_Z:
    type: float
    default: 0.02
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position from the centre of gravity, body frame z (FLU); its centripetal acceleration in a spin is removed before integrating.
