# A path of the planner, for the log and the flight report: the guide path of each published plan
# (planner_guide_path) and the global path on the OctoMap to a goal beyond the local map
# (planner_global_path). Longer paths are thinned to MAX_POINTS, first and last kept.
# TOPICS planner_guide_path planner_global_path
uint64 timestamp            # time since boot [us]
uint32 sequence             # counts the paths of this topic
uint16 point_count          # points in x_m, y_m, z_m
uint16 original_count       # points before thinning
float32[64] x_m             # world frame (ENU) [m]
float32[64] y_m
float32[64] z_m
uint8 MAX_POINTS = 64
uint8 ORB_QUEUE_LENGTH = 4
