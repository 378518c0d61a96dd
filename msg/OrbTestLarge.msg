# Bus tests and benchmarks: a 1 KiB message.
uint64 timestamp        # time since boot [us]
uint64 sequence
uint64 checksum
uint64[125] payload
uint8 ORB_QUEUE_LENGTH = 4
