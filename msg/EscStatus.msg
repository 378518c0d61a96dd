# Telemetry of the four ESCs (bidirectional DShot eRPM decoded to mechanical rpm).
uint64 timestamp                # time since boot [us]
uint64[4] timestamp_sample      # instant each rotor's telemetry frame was received [us]
float32[4] rpm                  # measured rotor speed [rpm]; 0 when the ESC reports "stopped"
uint32[4] frame_error_count     # telemetry frames rejected (CRC, framing) since boot
uint8 online_mask               # bit i set: ESC i answered within its timeout
uint8 esc_count
# 1 kHz in SITL: the logger (200 Hz) reads 5 per run, and 16 leave it 16 ms of scheduling slack
uint8 ORB_QUEUE_LENGTH = 16
