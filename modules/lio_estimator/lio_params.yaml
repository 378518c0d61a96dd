# SPDX-License-Identifier: MIT
# LiDAR-inertial odometry (lio module).
group: LiDAR-inertial odometry
parameters:
  LIO_EN:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: "1: lio publishes vehicle_odometry from the LiDAR and the IMU once the first sweep arrives (in SITL with SIM_LIDAR_EN 1 the simulator's stand-in odometry is then off); 0: lio stays idle."
    reboot_required: true
  LIO_IMU_SRC:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: "The IMU the estimator runs on: 1 the LiDAR's own (sensor_imu_lidar, the MID-360's ICM-40609, as FAST-LIO2 on the paper's vehicle), 0 the flight controller's (sensor_imu). LIO_IMU_POS_* is where it sits."
    reboot_required: true
  LIO_IMU_POS_X:
    type: float
    default: 0.011
    min: -0.5
    max: 0.5
    unit: m
    description: "Position of the estimator's IMU in the body frame, x (forward): the MID-360's IMU by default (SIM_LIMU_X); the flight controller's is at (0.01, 0, 0.02)."
    reboot_required: true
  LIO_IMU_POS_Y:
    type: float
    default: 0.0233
    min: -0.5
    max: 0.5
    unit: m
    description: Position of the estimator's IMU in the body frame, y (left).
    reboot_required: true
  LIO_IMU_POS_Z:
    type: float
    default: 0.0559
    min: -0.5
    max: 0.5
    unit: m
    description: Position of the estimator's IMU in the body frame, z (up).
    reboot_required: true
  LIO_IMU_DT:
    type: int32
    default: 0
    min: -5000
    max: 5000
    unit: us
    description: "Calibrated clock offset of the estimator's IMU to the LiDAR, taken off its time stamps (the inverse of SIM_LIMU_DT)."
    reboot_required: true
  LIO_LID_POS_X:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: LiDAR origin in the body frame, x.
    reboot_required: true
  LIO_LID_POS_Y:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: LiDAR origin in the body frame, y.
    reboot_required: true
  LIO_LID_POS_Z:
    type: float
    default: 0.10
    min: -0.5
    max: 0.5
    unit: m
    description: LiDAR origin in the body frame, z (the paper's layout, LiDAR on top; SIM_LID_POS_Z).
    reboot_required: true
  LIO_LID_ROLL:
    type: float
    default: 0.0
    min: -180.0
    max: 180.0
    unit: deg
    description: LiDAR mounting roll in the body frame (LiDAR to body, then pitch, then yaw).
    reboot_required: true
  LIO_LID_PITCH:
    type: float
    default: 0.0
    min: -90.0
    max: 90.0
    unit: deg
    description: LiDAR mounting pitch in the body frame.
    reboot_required: true
  LIO_LID_YAW:
    type: float
    default: 0.0
    min: -180.0
    max: 180.0
    unit: deg
    description: LiDAR mounting yaw in the body frame.
    reboot_required: true
  LIO_SCAN_LEAF:
    type: float
    default: 0.25
    min: 0.05
    max: 2.0
    unit: m
    description: Downsampling of each sweep before the update (one point per cube of this size).
    reboot_required: true
  LIO_MAX_PTS:
    type: int32
    default: 2500
    min: 100
    max: 60000
    unit: ''
    description: The update uses at most this many points of a sweep, spread over it.
    reboot_required: true
  LIO_MAP_RES:
    type: float
    default: 0.1
    min: 0.0625
    max: 0.5
    unit: m
    description: Map resolution (one point per cell); the map's 0.5 m voxels hold up to 8 cells per axis.
    reboot_required: true
  LIO_MAP_RAD:
    type: float
    default: 60.0
    min: 5.0
    max: 500.0
    unit: m
    description: Map voxels farther than this from the vehicle are dropped.
    reboot_required: true
  LIO_MAX_ITER:
    type: int32
    default: 4
    min: 1
    max: 20
    unit: ''
    description: Iterations of the filter update per sweep at most.
    reboot_required: true
  LIO_PT_STD:
    type: float
    default: 0.03
    min: 0.005
    max: 1.0
    unit: m
    description: Standard deviation of a point-to-plane residual.
    reboot_required: true
  LIO_DEGEN:
    type: float
    default: 15.0
    min: 0.0
    max: 10000.0
    unit: ''
    description: "A sweep is degenerate when the smallest eigenvalue of the planes' sum(n n') is below this (points' worth along the weakest direction: a bare wall, a corridor)."
    reboot_required: true
