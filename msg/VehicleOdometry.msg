# Vehicle state estimate: world frame ENU (z up), body frame FLU, quaternion [w, x, y, z] Hamilton.
uint64 timestamp                # time since boot [us]
uint64 timestamp_sample         # instant the state refers to [us]
float32[3] position_m           # world frame [m]
float32[4] q                    # attitude, body to world
float32[3] velocity_m_s         # world frame [m/s]
float32[3] angular_velocity_rad_s  # body frame [rad/s]
float32[3] position_variance_m2
float32[3] orientation_variance_rad2
float32[3] velocity_variance_m2_s2
bool valid                      # false: the estimator has lost track
# TOPICS vehicle_odometry vehicle_odometry_groundtruth vehicle_odometry_inertial
uint8 ORB_QUEUE_LENGTH = 4
