# Arming state and flight phase, from commander.
uint64 timestamp        # time since boot [us]
uint64 armed_time_us    # instant of arming, 0 when disarmed [us]
uint8 arming_state      # ARMING_STATE_*
uint8 nav_state         # NAV_STATE_*
uint8 flight_phase      # PHASE_*
bool failsafe
uint8 disarm_reason     # DISARM_REASON_*: why it last disarmed
uint8 ARMING_STATE_DISARMED = 0
uint8 ARMING_STATE_ARMED = 1
uint8 NAV_STATE_IDLE = 0
uint8 NAV_STATE_TAKEOFF = 1
uint8 NAV_STATE_HOLD = 2
uint8 NAV_STATE_GOTO = 3
uint8 NAV_STATE_TRAJECTORY = 4
uint8 NAV_STATE_LAND = 5
uint8 NAV_STATE_MISSION = 6  # following the planner's trajectories
uint8 PHASE_LANDED = 0
uint8 PHASE_TAKEOFF = 1
uint8 PHASE_FLYING = 2
uint8 PHASE_LANDING = 3
uint8 DISARM_REASON_NONE = 0
uint8 DISARM_REASON_COMMAND = 1
uint8 DISARM_REASON_LANDED = 2
uint8 DISARM_REASON_CRASH_TILT = 3
uint8 DISARM_REASON_CRASH_GROUND = 4
