# SPDX-License-Identifier: MIT
# Mapping and planning (planner module).
group: Planner
parameters:
  PLN_VEL_MAX:
    type: float
    default: 1.0
    min: 0.1
    max: 5.0
    unit: m/s
    description: "Speed limit v_max of the planned trajectories on four rotors."
    reboot_required: true
  PLN_ACC_MAX:
    type: float
    default: 3.0
    min: 0.2
    max: 10.0
    unit: m/s^2
    description: "Acceleration limit a_max,n on four rotors."
    reboot_required: true
  PLN_JERK_MAX:
    type: float
    default: 20.0
    min: 1.0
    max: 100.0
    unit: m/s^3
    description: "Jerk limit j_max."
    reboot_required: true
  PLN_VEL_MAX_F:
    type: float
    default: 0.8
    min: 0.1
    max: 5.0
    unit: m/s
    description: "Speed limit after a rotor failure is reported (the v_max of Eq. 33's drag)."
    reboot_required: true
  PLN_ACC_GAMMA:
    type: float
    default: 0.2
    min: 0.01
    max: 1.0
    unit: ''
    description: "Safety factor gamma_a,f of Eq. (33): after a failure a_max = min(PLN_ACC_MAX, a_max,f); 0.2 gives 2.3 m/s^2 with the VEH_* defaults."
    reboot_required: true
  PLN_CLEARANCE:
    type: float
    default: 0.4
    min: 0.0
    max: 2.0
    unit: m
    description: "Obstacle clearance C_o of the collision cost and of the inflated grid the guide path keeps to: the paper's 0.3 m plus 0.1 m for the tracking error of a vehicle spinning on three rotors (with 0.3 m a plan over an obstacle left 0.11-0.20 m between the contact sphere and it after a failure)."
    reboot_required: true
  PLN_CHECK_CLR:
    type: float
    default: 0.2
    min: 0.0
    max: 2.0
    unit: m
    description: "The final check: a trajectory passing nearer an occupied cell than this is not published (at most PLN_CLEARANCE)."
    reboot_required: true
  PLN_TUBE_CLR:
    type: float
    default: 0.3
    min: 0.0
    max: 2.0
    unit: m
    description: "Replan at once when an obstacle comes nearer than this to the trajectory being flown (between PLN_CHECK_CLR and PLN_CLEARANCE)."
    reboot_required: true
  PLN_HORIZON:
    type: float
    default: 6.0
    min: 1.0
    max: 6.0
    unit: m
    description: "A goal farther away is approached by a local target this far along the way (the local grid spans +-6.4 m)."
    reboot_required: true
  PLN_REPLAN_S:
    type: float
    default: 1.0
    min: 0.1
    max: 10.0
    unit: s
    description: "Replan this often while the goal is beyond the horizon; obstacles, failures and new goals replan at once."
    reboot_required: true
  PLN_WP_RADIUS:
    type: float
    default: 0.3
    min: 0.05
    max: 5.0
    unit: m
    description: "A waypoint is reached within this distance (the last one below 0.3 m/s as well)."
    reboot_required: true
  PLN_DEV_MAX:
    type: float
    default: 0.3
    min: 0.05
    max: 5.0
    unit: m
    description: "A replan starts from the reference being flown unless the vehicle is farther than this from it; then from the vehicle."
    reboot_required: true
  PLN_Z_MIN:
    type: float
    default: 0.3
    min: 0.0
    max: 30.0
    unit: m
    description: "Lowest altitude of the guide path."
    reboot_required: true
  PLN_Z_MAX:
    type: float
    default: 3.0
    min: 0.1
    max: 30.0
    unit: m
    description: "Highest altitude of the guide path."
    reboot_required: true
  PLN_OPTIMISER:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: "L-BFGS back end: 0 Lewis-Overton (written here), 1 NLopt's LD_LBFGS."
    reboot_required: true
  PLN_W_TIME:
    type: float
    default: 10.0
    min: 0.0
    max: 1000000.0
    unit: ''
    description: "Weight lambda_t of the total time."
    reboot_required: true
  PLN_W_SMOOTH:
    type: float
    default: 1.0
    min: 0.0
    max: 1000000.0
    unit: ''
    description: "Weight lambda_s of the jerk energy."
    reboot_required: true
  PLN_W_DYN:
    type: float
    default: 10000.0
    min: 0.0
    max: 1000000000.0
    unit: ''
    description: "Weight lambda_d of the velocity, acceleration and jerk penalties."
    reboot_required: true
  PLN_W_COLL:
    type: float
    default: 10000.0
    min: 0.0
    max: 1000000000.0
    unit: ''
    description: "Weight lambda_c of the clearance penalty."
    reboot_required: true
  PLN_FRONT_END:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: "Guide path search: 0 kinodynamic A* from the vehicle's state (geometric A* where it finds nothing), 1 geometric A* only."
    reboot_required: true
  PLN_OCT_PERIOD:
    type: float
    default: 1.0
    min: 0.0
    max: 60.0
    unit: s
    description: "A LiDAR frame goes into the global OctoMap (low-priority queue) at most this often; 0: no global map."
    reboot_required: true
  PLN_MOV_HORIZON:
    type: float
    default: 1.0
    min: 0.0
    max: 3.0
    unit: s
    description: "Look-ahead of a moving obstacle (a walking person, tracked in the LiDAR frames): the cells it sweeps at its speed over this time count as occupied; 0: the map only."
    reboot_required: true
  PLN_MOV_MIN_SPD:
    type: float
    default: 0.25
    min: 0.05
    max: 2.0
    unit: m/s
    description: "A tracked object moves above this speed (and stops below half of it)."
    reboot_required: true
