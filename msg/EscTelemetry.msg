# Raw bidirectional-DShot eRPM telemetry words as the ESCs answered (decoded by the sensors module).
uint64 timestamp                # time since boot [us]
uint64[4] timestamp_sample      # when each ESC measured the speed it reports [us]
uint16[4] telemetry_word        # eeem mmmm mmmm cccc (period_us = m << e, CRC inverted)
uint8 received_mask             # bit i: ESC i answered in this sample
uint8 ORB_QUEUE_LENGTH = 4
