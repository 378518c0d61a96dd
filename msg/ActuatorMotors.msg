# Rotor speed setpoints, rotor numbering of DESIGN.md section 5.
uint64 timestamp          # time since boot [us]
uint64 timestamp_sample   # instant of the state the command was computed from [us]
float32[4] rpm_setpoint   # commanded rotor speed [rpm]; 0 stops the rotor
float32[4] thrust_setpoint_n  # commanded rotor thrust [N], for logs
