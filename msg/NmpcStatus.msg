# One NMPC control tick.
uint64 timestamp          # time since boot [us]
float32 solve_time_us     # wall time of the solve on the host [us]
float32 time_linearise_us # the solve's phases on the host [us]: RK4 sensitivities
float32 time_costs_us     # residuals and stage Hessians
float32 time_condense_us  # input sensitivities (condensing)
float32 time_hessian_us   # condensed Hessian
float32 time_qp_us        # box QP
float32 cost
float32 residual
uint16 qp_iterations
uint8 mode                # MODE_*
uint8 failed_rotor        # 255: none
uint8 odometry_source     # ODOMETRY_*: the state the tick flew on
bool solve_ok
float32[3] disturbance_force_n     # offset-free NMPC's force disturbance estimate, world frame [N] (0: off)
float32[3] disturbance_torque_n_m  # torque disturbance estimate, body frame [N m]
uint8 disturbance_state            # DISTURBANCE_*
float32 cone_rad                   # on three rotors: the relaxed hover's cone of z_B round the spin axis at the first node [rad]
float32 spin_gain_n_m_s            # on three rotors: the learnt gyroscopic gain across the spin beyond the model's [N m s] (SpinGainEstimator)
uint8 MODE_NOMINAL = 0
uint8 MODE_THREE_ROTORS = 1
uint8 MODE_HOLD_LAST = 2
uint8 ODOMETRY_PRIMARY = 0   # vehicle_odometry
uint8 ODOMETRY_INERTIAL = 1  # vehicle_odometry_inertial: IMU dead reckoning, the odometry is lost
uint8 ODOMETRY_NONE = 2
uint8 DISTURBANCE_OFF = 0       # NMPC_DOB_EN 0
uint8 DISTURBANCE_LEARNING = 1  # the estimate learnt from this tick's odometry
uint8 DISTURBANCE_HELD = 2      # estimate held: low, landed, dead reckoning, or no new sample
