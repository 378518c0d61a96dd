# Result of a vehicle_command.
uint64 timestamp        # time since boot [us]
uint32 command          # the VEHICLE_CMD_* being answered
uint32 command_sequence # sequence of that vehicle_command
uint8 result            # one of RESULT_*
uint8 reason            # REASON_*: why it was denied
int32 result_param1     # detail of the reason, e.g. the index of a refused waypoint
uint8 RESULT_ACCEPTED = 0
uint8 RESULT_DENIED = 1
uint8 RESULT_FAILED = 2
uint8 RESULT_UNSUPPORTED = 3
uint8 ORB_QUEUE_LENGTH = 8
uint8 REASON_NONE = 0
uint8 REASON_NO_ODOMETRY = 1
uint8 REASON_NO_IMU = 2
uint8 REASON_ESC_OFFLINE = 3
uint8 REASON_NOT_ARMED = 4
uint8 REASON_NOT_LANDED = 5
uint8 REASON_BAD_ARGUMENT = 6
uint8 REASON_ALREADY_ARMED = 7
uint8 REASON_NOT_FLYING = 8
uint8 REASON_NO_CONTROLLER = 9
uint8 REASON_NO_FAILURE_DETECTOR = 10
uint8 REASON_NO_INERTIAL_ODOMETRY = 11
uint8 REASON_NO_PLANNER = 12
uint8 REASON_WAYPOINT_BLOCKED = 13
uint8 REASON_UNKNOWN_MISSION = 14
