# The ULog logger: which file, how much, and what had to be dropped.
uint64 timestamp          # time since boot [us]
uint64 bytes_written      # into the current file
uint32 dropouts           # episodes of dropped data in the current file: the log buffer full, or samples the bus overwrote before the logger read them
uint32 dropped_messages   # messages dropped in the current file (log buffer full, or after a failed write)
uint32 lost_samples       # samples of logged topics the bus overwrote before the logger read them (current file)
bool logging              # a file is open
char[160] file            # path of the current (or last) file, zero-terminated
char[128] error           # why the last file could not be created or written (zero-terminated); empty if none
