# A command to a module: arm, takeoff, land, goto, failure injection, ...
uint64 timestamp        # time since boot [us]
float64 param5          # e.g. x [m] of a goto
float64 param6          # e.g. y [m]
float32 param1
float32 param2
float32 param3
float32 param4
float32 param7          # e.g. z [m]
uint32 command          # one of VEHICLE_CMD_*
uint32 sequence         # sender's running number, echoed by the ack
uint16 source_component
uint8 VEHICLE_CMD_COMPONENT_ARM_DISARM = 1
uint8 VEHICLE_CMD_NAV_TAKEOFF = 2
uint8 VEHICLE_CMD_NAV_LAND = 3
uint8 VEHICLE_CMD_NAV_HOLD = 4
uint8 VEHICLE_CMD_NAV_GOTO = 5
uint8 VEHICLE_CMD_NAV_LEMNISCATE = 6
uint8 VEHICLE_CMD_NAV_MISSION = 8          # param1 mission id (planner_mission): commander flies it by the planner
uint8 VEHICLE_CMD_MISSION_CHECK = 9        # param1 mission id: the planner says whether it can fly it
uint8 VEHICLE_CMD_INJECT_FAILURE = 7       # param1 unit, param2 type, param3 rotor (PX4), param4 jam duration [s], param5 sim time [s] (<0: now), param7 lost thrust fraction of a partial loss
uint8 FAILURE_UNIT_MOTOR = 1
uint8 FAILURE_UNIT_PROPELLER = 2
uint8 FAILURE_TYPE_OK = 0
uint8 FAILURE_TYPE_OFF = 1
uint8 FAILURE_TYPE_FREEWHEEL = 2
uint8 FAILURE_TYPE_JAM = 3
uint8 FAILURE_TYPE_PARTIAL = 4
uint8 ORB_QUEUE_LENGTH = 8
