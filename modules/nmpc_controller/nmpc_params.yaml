# SPDX-License-Identifier: MIT
# NMPC (paper Section IV-A); weights default to the paper's.
group: NMPC
parameters:
  MPC_HORIZON:
    type: int32
    default: 20
    min: 2
    max: 20
    unit: nodes
    description: Prediction horizon N.
    reboot_required: true
  MPC_DT:
    type: float
    default: 0.05
    min: 0.01
    max: 0.2
    unit: s
    description: Node spacing of the prediction.
    reboot_required: true
  MPC_SUBSTEPS:
    type: int32
    default: 1
    min: 1
    max: 8
    unit: ''
    description: RK4 sub-steps per node.
    reboot_required: true
  MPC_Q_XY:
    type: float
    default: 100.0
    min: 0.0
    max: 10000.0
    unit: ''
    description: Horizontal position weight.
  MPC_Q_Z:
    type: float
    default: 600.0
    min: 0.0
    max: 10000.0
    unit: ''
    description: Vertical position weight.
  MPC_Q_ATT:
    type: float
    default: 60.0
    min: 0.0
    max: 10000.0
    unit: ''
    description: Attitude weight (each of the four tilt-prioritised entries).
  MPC_Q_VEL:
    type: float
    default: 5.0
    min: 0.0
    max: 1000.0
    unit: ''
    description: Velocity weight.
  MPC_Q_RATE:
    type: float
    default: 1.0
    min: 0.0
    max: 1000.0
    unit: ''
    description: Body-rate weight.
  MPC_Q_THRUST:
    type: float
    default: 1.0
    min: 0.0
    max: 1000.0
    unit: ''
    description: Rotor thrust state weight.
  MPC_R:
    type: float
    default: 1.0
    min: 0.01
    max: 1000.0
    unit: ''
    description: Input (commanded thrust) weight.
  MPC_RATE_XY:
    type: float
    default: 6.0
    min: 0.5
    max: 30.0
    unit: rad/s
    description: Soft bound on the roll and pitch rates.
  MPC_RATE_Z:
    type: float
    default: 20.0
    min: 0.5
    max: 40.0
    unit: rad/s
    description: Soft bound on the yaw rate (dropped after a failure).
  MPC_ODOM_TOUT:
    type: int32
    default: 100
    min: 10
    max: 1000
    unit: ms
    description: Odometry older than this stops the solver and holds the last safe inputs.
  NMPC_DOB_EN:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: >-
      Offset-free NMPC: estimate a constant force and torque disturbance from the odometry and carry
      it in the prediction (1), or fly the model as it is (0).
  NMPC_DOB_TAU:
    type: float
    default: 0.5
    min: 0.05
    max: 10.0
    unit: s
    description: >-
      Time constant of the disturbance estimate. Shorter follows changes faster; the estimate's
      noise grows as mass x velocity noise / tau.
  NMPC_DOB_FMAX:
    type: float
    default: 3.0
    min: 0.0
    max: 10.0
    unit: N
    description: Bound on each world axis of the force disturbance estimate (3 N is about a quarter of the weight).
  NMPC_DOB_TMAX:
    type: float
    default: 0.1
    min: 0.0
    max: 1.0
    unit: N m
    description: >-
      Bound on each body axis of the torque disturbance estimate (a 5 mm CoG offset makes 0.06 N m;
      one rotor at full thrust 0.39 N m in roll or pitch).
  NMPC_SPIN_EST:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: >-
      On three rotors, learn the gyroscopic torque of the body rates across the spin beyond the
      model's (the body's and the rotors' angular momentum nearly cancel, so a 10 % inertia error can
      flip its sign) and fly the relaxed hover on it (1), or trust the model (0).
  NMPC_SPIN_TAU:
    type: float
    default: 2.0
    min: 0.2
    max: 20.0
    unit: s
    description: Forgetting time of the spin-gain fit (recursive least squares).
