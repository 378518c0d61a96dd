# Filtered IMU in the body frame (FLU).
uint64 timestamp          # time since boot [us]
uint64 timestamp_sample   # instant of the underlying measurement [us]
float32[3] accel_m_s2     # filtered specific force [m/s^2]
float32[3] gyro_rad_s     # filtered angular rate [rad/s]
float32 dt_s              # sample interval [s]
uint32 rejected_count     # raw samples refused since boot (NaN, out of range, stale)
uint8 ORB_QUEUE_LENGTH = 4
