# One planning cycle of failure_aware_planner.
uint64 timestamp            # time since boot [us]
uint32 mission_id           # the mission followed, 0: none
uint8 state                 # STATE_*
uint8 waypoint_index        # the waypoint flown to
uint8 waypoints_reached
uint8 waypoint_count
bool failure_mode           # a rotor failure is reported: post-failure limits
uint8 replan_reason         # REPLAN_*: why the last plan was made
uint8 front_end_result      # the last search's result (SearchResult)
uint8 optimiser_result      # the last optimisation's result (MinimizeResult)
uint32 replans              # plans made since start
uint32 rejected_plans       # plans that failed the final collision check
float32 mission_time_s      # from the mission's start to its last waypoint (0 until then)
float32 time_map_us         # wall time of the last map update [us]
float32 time_front_end_us   # of the last plan's search [us]
float32 time_back_end_us    # of the last plan's optimisation [us]
float32 time_check_us       # of the last plan's collision check [us]
float32 cost_time           # weighted terms of the last plan's cost
float32 cost_smoothness
float32 cost_dynamics
float32 cost_collision
uint16 iterations           # optimiser iterations of the last plan
uint16 evaluations          # cost evaluations of the last plan
float32 v_max_m_s           # limits in force
float32 a_max_m_s2
float32 plan_clearance_m    # the last published plan's smallest distance to an occupied cell
float32 tube_clearance_m    # the rest of the trajectory being flown, against the map of the last frame (up to C_o)
uint32 occupied_cells       # in the local grid
uint32 octomap_leaves       # in the global OctoMap
uint32 octomap_frames       # frames inserted into the OctoMap
float32 time_octomap_us     # wall time of the last OctoMap insertion (low-priority queue) [us]
float32 time_global_search_us  # of the last global path search on the OctoMap [us]
uint8 global_search_result  # its SearchResult
uint16 global_path_points   # of the global path in use, 0: none (the goal is near or no path)
uint8 front_end             # FRONT_END_*: which search gave the last guide path
uint8 tracked_obstacles     # compact objects followed from frame to frame
uint8 moving_obstacles      # of them, those that move: their sweep over PLN_MOV_HORIZON counts as occupied
uint32 predicted_cells      # cells of the local grid occupied by those sweeps
float32 time_tracking_us    # wall time of the last frame's tracking and marking [us]
uint8 FRONT_END_KINODYNAMIC = 0
uint8 FRONT_END_GEOMETRIC = 1
uint8 STATE_IDLE = 0        # no mission
uint8 STATE_FLYING = 1      # following a plan to the current waypoint
uint8 STATE_BRAKING = 2     # no safe plan found: stopping and hovering
uint8 STATE_COMPLETE = 3    # every waypoint reached, hovering at the last
uint8 REPLAN_NONE = 0
uint8 REPLAN_NEW_GOAL = 1
uint8 REPLAN_OBSTACLE = 2   # an obstacle entered the trajectory's tube
uint8 REPLAN_FAILURE = 3    # a rotor failure was reported
uint8 REPLAN_HORIZON = 4    # the planned trajectory runs short
uint8 REPLAN_WAYPOINT = 5   # the next waypoint
