# One LiDAR sweep of the LiDAR-inertial odometry (lio).
uint64 timestamp          # time since boot [us]
uint64 timestamp_sample   # end of the sweep [us]
float32 time_deskew_us    # wall time of the sweep's phases on the host [us]
float32 time_downsample_us
float32 time_search_us    # nearest neighbours and plane fits, all iterations
float32 time_update_us    # filter iterations
float32 time_map_us       # map insertion and eviction
uint32 points_in
uint32 points_rejected    # not finite or too near
uint32 points_used        # after downsampling
uint32 residuals          # planes in the last iteration
uint32 map_points
uint32 map_voxels
float32 residual_rms_m
float32 min_eigenvalue    # of sum(n n') over the planes: below LIO_DEGEN the sweep is degenerate
uint8 iterations
bool degenerate
bool updated
uint8 state               # STATE_*
uint8 STATE_INITIALISING = 0
uint8 STATE_TRACKING = 1
uint8 STATE_LOST = 2
