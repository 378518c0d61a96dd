# The ULog logger: which file, how much, and what had to be dropped.
uint64 timestamp          # time since boot [us]
uint64 bytes_written      # into the current file
uint32 dropouts           # episodes of dropped data in the current file
uint32 dropped_messages   # messages dropped in the current file
bool logging              # a file is open
char[160] file            # path of the current (or last) file, zero-terminated
