# Bus tests and benchmarks: a 64-byte message with a checksum over its payload.
uint64 timestamp        # time since boot [us]
uint64 sequence         # publisher's running number
uint64 checksum         # test-defined function of sequence and payload
uint64[5] payload
