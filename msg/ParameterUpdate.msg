# Published after every parameter change (set, set-default, reset, load).
uint64 timestamp        # time since boot [us]
uint32 instance         # counts changes since boot
uint32 changed_count    # parameters whose value changed in this update
uint32 custom_count     # parameters that differ from their default
