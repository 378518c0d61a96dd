# Angular acceleration from differentiated, filtered gyro, body frame (FLU).
uint64 timestamp          # time since boot [us]
uint64 timestamp_sample   # instant of the underlying measurement [us]
float32[3] xyz_rad_s2     # [rad/s^2]
