# A packet of up to 96 LiDAR points in the sensor frame.
uint64 timestamp                # time since boot [us]
uint64 timestamp_sample         # instant of the first point [us]
float32[96] x_m                 # sensor frame [m]
float32[96] y_m
float32[96] z_m
uint32[96] time_offset_ns       # point instant minus timestamp_sample [ns]
uint32 frame_index              # 10 Hz frame this packet belongs to
uint8[96] reflectivity
uint8 point_count
uint8 ORB_QUEUE_LENGTH = 32
