# Waypoints for the planner, uploaded by `commander goal` / `commander mission` before the mode switch.
uint64 timestamp        # time since boot [us]
uint32 mission_id       # new for each upload; the vehicle_commands name it
uint8 waypoint_count    # 1..MAX_WAYPOINTS
float32[32] x_m         # world ENU [m]
float32[32] y_m
float32[32] z_m
uint8 MAX_WAYPOINTS = 32
