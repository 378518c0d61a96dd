# Per-rotor failure detection result, latched until disarm or `fdd reset`. rotor_failure_status is
# published by fdd alone; rotor_failure_oracle is the simulator's truth (SITL), which fdd passes on
# as its result with FDD_METHOD 2.
# TOPICS rotor_failure_status rotor_failure_oracle
uint64 timestamp                # time since boot [us]
uint64 timestamp_sample         # newest IMU sample the result is based on [us]
uint64[4] detection_time_us     # instant of detection, 0 if none [us]
float32[4] motor_index          # M_i = measured / commanded rotor speed
float32[4] propeller_index      # P_i = lost fraction of the thrust expected at the measured speed
float32[4] thrust_loss_estimate # estimated fraction of thrust lost, 0..1
uint8[4] state                  # STATE_*
uint8[4] detector               # DETECTOR_* that fired
uint8 failed_rotor              # index of the first failed rotor, NO_ROTOR if none
uint8 method                    # METHOD_*
uint8 STATE_OK = 0
uint8 STATE_MOTOR_FAILED = 1
uint8 STATE_PROPELLER_FAILED = 2
uint8 STATE_DEGRADED = 3
uint8 STATE_ESC_OFFLINE = 4
uint8 DETECTOR_NONE = 0
uint8 DETECTOR_MOTOR_INDEX = 1
uint8 DETECTOR_PROPELLER_OBSERVER = 2
uint8 DETECTOR_TAKEOFF = 3
uint8 DETECTOR_ORACLE = 4
uint8 DETECTOR_MOTOR_RESPONSE = 5
uint8 DETECTOR_FIXED_TIME_OBSERVER = 6
uint8 METHOD_COMPOSITE = 0
uint8 METHOD_FIXED_TIME_OBSERVER = 1
uint8 METHOD_PASSIVE = 2
uint8 METHOD_ORACLE = 3
uint8 NO_ROTOR = 255
