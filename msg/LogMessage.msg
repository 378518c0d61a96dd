# A human-readable log line, written to the ULog as a logged string.
uint64 timestamp        # time since boot [us]
uint8 severity          # syslog levels: 0 emergency .. 7 debug
char[127] text          # zero-terminated
uint8 LEVEL_ERROR = 3
uint8 LEVEL_WARNING = 4
uint8 LEVEL_INFO = 6
uint8 LEVEL_DEBUG = 7
uint8 ORB_QUEUE_LENGTH = 8
