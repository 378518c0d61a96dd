# Raw IMU sample in the body frame (FLU), as the driver or simulator delivers it. sensor_imu is the
# flight controller's IMU, sensor_imu_lidar the LiDAR's own (the MID-360's ICM-40609, 200 Hz).
# TOPICS sensor_imu sensor_imu_lidar
uint64 timestamp          # time since boot [us]
uint64 timestamp_sample   # instant of the measurement [us]
uint32 device_id
float32[3] accel_m_s2     # specific force, body frame [m/s^2]
float32[3] gyro_rad_s     # angular rate, body frame [rad/s]
float32 temperature_degc
uint32 error_count
uint8 ORB_QUEUE_LENGTH = 4
