# SPDX-License-Identifier: MIT
# Failure detection (paper Section IV-B); thresholds default to the paper's.
group: Failure detection
parameters:
  FDD_GAMMA_M:
    type: float
    default: 0.2
    min: 0.01
    max: 1.0
    unit: ''
    description: Motor index threshold gamma_M; a motor whose measured speed over the speed it should have reached (the command through the motor lag) stays at or below it has failed.
  FDD_MOT_MINRPM:
    type: float
    default: 3000.0
    min: 0.0
    max: 30000.0
    unit: rpm
    description: The motor index is evaluated only above this commanded speed.
  FDD_MOT_CONF:
    type: float
    default: 0.01
    min: 0.0
    max: 1.0
    unit: s
    description: How long the motor index must stay below FDD_GAMMA_M.
  FDD_RESP_GAMMA:
    type: float
    default: 0.8
    min: 0.01
    max: 1.0
    unit: ''
    description: Motor response threshold; a motor index at or below it for FDD_RESP_CONF also means a failed motor (finds a coasting motor long before it reaches FDD_GAMMA_M).
  FDD_RESP_CONF:
    type: float
    default: 0.02
    min: 0.0
    max: 1.0
    unit: s
    description: How long the motor response must stay below FDD_RESP_GAMMA.
  FDD_MOT_TAU_TOL:
    type: float
    default: 1.6
    min: 1.0
    max: 10.0
    unit: ''
    description: "Motor time constant tolerance k: a healthy motor's lag lies within [VEH_MOT_TAU / k, VEH_MOT_TAU * k], and the motor index and response compare with the slowest such motor (1: the model exactly; 1.6 covers a real motor 35 % off its identified lag)."
  FDD_GAMMA_P:
    type: float
    default: 0.8
    min: 0.05
    max: 1.0
    unit: ''
    description: Propeller index threshold gamma_P; P_i is the lost fraction of the thrust rotor i should make at its measured speed.
  FDD_PROP_ISO:
    type: float
    default: 0.5
    min: 0.05
    max: 1.0
    unit: ''
    description: "Propeller isolation: a propeller loss (or partial loss) of rotor i is declared only while every other rotor's estimated thrust loss stays within this fraction of rotor i's. A model error in the yaw torque spreads over all four rotors alike (1: no isolation test)."
  FDD_PROP_MIN_T:
    type: float
    default: 1.4
    min: 0.0
    max: 8.0
    unit: N
    description: "A rotor expected to lift less than this at its measured speed is not judged by the propeller observer (half a rotor's hover thrust): its loss fraction is then mostly model error, and a 180 deg yaw step that spins a pair down to idle read as a lost propeller. A rotor whose propeller goes is commanded up at once and judged then (0: every rotor judged)."
  FDD_PROP_CONF:
    type: float
    default: 0.02
    min: 0.0
    max: 1.0
    unit: s
    description: How long P_i must stay above FDD_GAMMA_P.
  FDD_DEGR_GAMMA:
    type: float
    default: 0.25
    min: 0.01
    max: 1.0
    unit: ''
    description: A rotor whose P_i stays above this (and below FDD_GAMMA_P) for FDD_DEGR_CONF is reported degraded.
  FDD_DEGR_CONF:
    type: float
    default: 0.3
    min: 0.0
    max: 5.0
    unit: s
    description: How long P_i must stay above FDD_DEGR_GAMMA.
  FDD_OBS_CUTOFF:
    type: float
    default: 15.0
    min: 1.0
    max: 90.0
    unit: Hz
    description: Low-pass cutoff of the thrust and torque residuals of the propeller observer.
    reboot_required: true
  FDD_BIAS_TAU:
    type: float
    default: 3.0
    min: 0.0
    max: 60.0
    unit: s
    description: "Time constant over which the propeller observer learns the airframe's constant residual in steady flight (CoG, mass and coefficient errors read as a few tenths of a rotor's thrust), taken off every rotor's loss estimate; a rise above FDD_DEGR_GAMMA rolls it back 1 s and freezes it (0: not learnt)."
    reboot_required: true
  FDD_TKO_ALPHA:
    type: float
    default: 9.0
    min: 0.5
    max: 500.0
    unit: rad/s^2
    description: Takeoff index threshold on the roll and pitch angular accelerations the measured rotor speeds do not explain (at least; see FDD_TKO_REL).
  FDD_TKO_REL:
    type: float
    default: 0.5
    min: 0.0
    max: 1.0
    unit: ''
    description: "The takeoff index threshold on the angular accelerations is also at least this fraction of what a lost rotor at the rotors' mean measured thrust would cause: a centre-of-gravity offset tips the airframe in proportion to the thrust too, 5 mm by 45 % of a lost rotor on the reference airframe (0: FDD_TKO_ALPHA alone)."
  FDD_TKO_ACC:
    type: float
    default: 6.0
    min: 0.1
    max: 50.0
    unit: m/s^2
    description: "Takeoff index threshold on the horizontal accelerations (heading frame): 6 m/s^2 is a 31 deg tilt, beyond a healthy liftoff in gusts with a centre-of-gravity offset and the rotors' vibration in the accelerometer (3 raised false alarms there)."
  FDD_TKO_CONF:
    type: float
    default: 0.004
    min: 0.0
    max: 1.0
    unit: s
    description: How long the takeoff index must name the same rotor.
  FDD_METHOD:
    type: int32
    default: 0
    min: 0
    max: 2
    unit: ''
    description: "Detection method: 0 composite (motor index, motor response, propeller observer, takeoff index), 1 FixedA baseline (fixed-time fault observer on commanded thrusts; benchmarking only), 2 oracle (SITL only: the simulator's rotor_failure_oracle passed on, for controller tests without detection delay)."
    reboot_required: true
  FDD_FXT_BW:
    type: float
    default: 25.0
    min: 1.0
    max: 80.0
    unit: rad/s
    description: FixedA baseline only; bandwidth of the fixed-time observer.
    reboot_required: true
