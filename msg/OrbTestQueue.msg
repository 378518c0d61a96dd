# Bus tests: OrbTest with a queue of 16.
uint64 timestamp        # time since boot [us]
uint64 sequence
uint64 checksum
uint64[5] payload
uint8 ORB_QUEUE_LENGTH = 16
