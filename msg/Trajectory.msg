# Piecewise polynomial position reference, world frame ENU.
# Piece k covers [start_time + sum(duration[0..k-1]), + duration[k]); its coefficients are
# coefficients[(k * 3 + axis) * 8 + j] for t^j with t in seconds from the piece start, j = 0..7.
uint64 timestamp        # time since boot [us]
uint64 start_time_us    # instant at which piece 0 starts [us]
float32[192] coefficients   # 8 pieces x 3 axes x 8 coefficients [m/s^j]
float32[8] duration_s   # duration of each piece [s]
float32 yaw_rad         # yaw reference, world frame [rad]
uint8 piece_count       # 1..8
uint8 ORB_QUEUE_LENGTH = 2
