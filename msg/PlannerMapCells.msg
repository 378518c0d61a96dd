# Voxels of the planner's global map (OctoMap) whose occupancy changed, for the log and the flight
# report's top view, which replays them in order: new occupied voxels and voxels that flipped.
# Only voxels in the flying band (centre within PLN_Z_MIN - 0.1 .. PLN_Z_MAX - 0.1 m: no floor, no
# ceiling) are sent.
uint64 timestamp            # time since boot [us]
uint32 sequence             # counts the messages; a gap means cells were dropped
float32 resolution_m        # voxel edge
uint16 cell_count           # entries in x_m, y_m, z_m, occupied
float32[64] x_m             # voxel centres, world frame (ENU) [m]
float32[64] y_m
float32[64] z_m
bool[64] occupied           # the voxel's state now: true occupied, false free
uint8 MAX_CELLS = 64
uint8 ORB_QUEUE_LENGTH = 16
