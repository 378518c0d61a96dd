# State of the SITL plant (ground truth, contact, injected failures), 10 Hz and on change.
uint64 timestamp                # time since boot [us] (= sim time)
float64 sim_time_s
float64 last_failure_time_s     # sim time the last failure took effect, -1 if none [s]
float32 realtime_factor         # simulated seconds per host second
float32[3] position_m           # world frame [m]
float32[3] velocity_m_s         # world frame [m/s]
float32 yaw_rate_rad_s          # body z rate [rad/s]
float32 impact_speed_m_s        # speed at the last ground contact [m/s]
float32 obstacle_clearance_m    # smallest gap of the body sphere to an obstacle since the last status, sampled at 100 Hz; inf beyond 2 m [m]
float32[4] rotor_rpm            # true rotor speeds [rpm]
float32[4] thrust_loss          # propeller damage, 0..1 (1: propeller gone)
uint32 failures_injected
uint32 failures_pending       # scheduled with -t, not acted yet
uint8[4] motor_failure          # MOTOR_*
uint8 contact                   # CONTACT_*
uint8 crash_reason              # CRASH_*
uint8 last_failure_unit         # vehicle_command FAILURE_UNIT_*
uint8 last_failure_type         # vehicle_command FAILURE_TYPE_*
uint8 last_failure_rotor
uint8 MOTOR_OK = 0
uint8 MOTOR_STOPPED = 1
uint8 MOTOR_FREEWHEEL = 2
uint8 MOTOR_JAMMED = 3
uint8 CONTACT_AIRBORNE = 0
uint8 CONTACT_ON_GROUND = 1
uint8 CONTACT_CRASHED = 2
uint8 CRASH_NONE = 0
uint8 CRASH_IMPACT_SPEED = 1
uint8 CRASH_TILT = 2
uint8 CRASH_OBSTACLE = 3
