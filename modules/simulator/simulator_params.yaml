# SPDX-License-Identifier: MIT
# The SITL plant: integration, sensor noise, delays, wind, failure injection.
group: Simulator
parameters:
  SIM_SEED:
    type: int32
    default: 1
    min: 0
    max: 2147483647
    unit: ''
    description: Seed of every random process of the plant (noise, gusts, LiDAR pattern).
    reboot_required: true
  SIM_DT_US:
    type: int32
    default: 1000
    min: 250
    max: 1000
    unit: us
    description: Physics step, a divisor of 1000 (250, 500 or 1000); RK4 at 1 kHz by default. The sensor rates are multiples of it.
    reboot_required: true
  SIM_NOISE:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: Sensor noise on (1) or off (0) for IMU and odometry.
    reboot_required: true
  SIM_GYRO_FX:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: Rotor gyroscopic and reaction torques on the body (effects the controller does not model).
    reboot_required: true
  SIM_IMU_ACC_STD:
    type: float
    default: 0.02
    min: 0.0
    max: 5.0
    unit: m/s^2
    description: Accelerometer white noise per sample.
    reboot_required: true
  SIM_IMU_GYR_STD:
    type: float
    default: 0.002
    min: 0.0
    max: 1.0
    unit: rad/s
    description: Gyroscope white noise per sample.
    reboot_required: true
  SIM_ACC_BIAS_RW:
    type: float
    default: 0.001
    min: 0.0
    max: 1.0
    unit: m/s^2/sqrt(s)
    description: Accelerometer bias random walk.
    reboot_required: true
  SIM_GYR_BIAS_RW:
    type: float
    default: 0.0001
    min: 0.0
    max: 0.1
    unit: rad/s/sqrt(s)
    description: Gyroscope bias random walk.
    reboot_required: true
  SIM_IMU_LEVER_X:
    type: float
    default: 0.01
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position in the body frame, x (the lever arm shows the spin as centripetal acceleration).
    reboot_required: true
  SIM_IMU_LEVER_Y:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position in the body frame, y.
    reboot_required: true
  SIM_IMU_LEVER_Z:
    type: float
    default: 0.02
    min: -0.5
    max: 0.5
    unit: m
    description: IMU position in the body frame, z.
    reboot_required: true
  SIM_VIB_GAIN:
    type: float
    default: 3.4e-6
    min: 0.0
    max: 1.0e-3
    unit: m/s^2/(rad/s)^2
    description: IMU vibration of a damaged propeller per unit of thrust loss and squared rotor speed.
    reboot_required: true
  SIM_ESC_DELAY_US:
    type: int32
    default: 1000
    min: 0
    max: 20000
    unit: us
    description: Delay from the rotor speed to its telemetry frame at the flight controller.
    reboot_required: true
  SIM_ODOM_EN:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: Publish vehicle_odometry from noisy, delayed ground truth, the stand-in for the LiDAR odometry (never while SIM_LIDAR_EN and LIO_EN are both 1, when lio publishes it).
  SIM_LIDAR_BLOCK:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: "1: the LiDAR returns nothing (a blackout, as PX4's SIM_GPS_BLOCK), from the next step on; 0: it sees again."
  SIM_ODOM_P_STD:
    type: float
    default: 0.003
    min: 0.0
    max: 1.0
    unit: m
    description: Ground-truth odometry position noise.
    reboot_required: true
  SIM_ODOM_V_STD:
    type: float
    default: 0.01
    min: 0.0
    max: 1.0
    unit: m/s
    description: Ground-truth odometry velocity noise.
    reboot_required: true
  SIM_ODOM_A_STD:
    type: float
    default: 0.003
    min: 0.0
    max: 0.5
    unit: rad
    description: Ground-truth odometry attitude noise.
    reboot_required: true
  SIM_ODOM_W_STD:
    type: float
    default: 0.005
    min: 0.0
    max: 1.0
    unit: rad/s
    description: Ground-truth odometry body-rate noise.
    reboot_required: true
  SIM_ODOM_LAT_US:
    type: int32
    default: 4000
    min: 0
    max: 200000
    unit: us
    description: Ground-truth odometry latency.
    reboot_required: true
  SIM_WIND_X:
    type: float
    default: 0.0
    min: -20.0
    max: 20.0
    unit: m/s
    description: Mean wind, world x.
    reboot_required: true
  SIM_WIND_Y:
    type: float
    default: 0.0
    min: -20.0
    max: 20.0
    unit: m/s
    description: Mean wind, world y.
    reboot_required: true
  SIM_WIND_Z:
    type: float
    default: 0.0
    min: -5.0
    max: 5.0
    unit: m/s
    description: Mean wind, world z.
    reboot_required: true
  SIM_GUST_STD:
    type: float
    default: 0.0
    min: 0.0
    max: 10.0
    unit: m/s
    description: Gust standard deviation per axis (0 off).
    reboot_required: true
  SIM_GUST_TAU:
    type: float
    default: 2.0
    min: 0.1
    max: 60.0
    unit: s
    description: Gust correlation time.
    reboot_required: true
  SIM_ROTOR_INER:
    type: float
    default: 6.0e-6
    min: 1.0e-7
    max: 1.0e-3
    unit: kg m^2
    description: Rotor inertia of propeller and bell, for the gyroscopic torque and the freewheel coast-down.
    reboot_required: true
  SIM_BRAKE_TAU:
    type: float
    default: 0.006
    min: 0.001
    max: 0.2
    unit: s
    description: Time constant of the ESC's active braking after a motor stop.
    reboot_required: true
  SIM_JAM_TAU:
    type: float
    default: 0.001
    min: 0.0002
    max: 0.05
    unit: s
    description: Time constant of a jammed rotor stopping.
    reboot_required: true
  SIM_UNCERTAINTY:
    type: float
    default: 0.0
    min: 0.0
    max: 2.0
    unit: ''
    description: "Plant versus model: 0 = the plant is the controller's model (exact); 1 = a typical real vehicle: per-seed parameter spreads (mass +-5 %, CoG +-2 mm in the rotor plane and +-5 mm in height, inertia +-15 % common to the axes and +-5 % per axis, per rotor k_n +-8 %, kappa_t +-20 %, sigma +-30 %, max speed +-5 %, drag +-30 %, yaw damping +-30 %, rotor inertia +-20 %, IMU misalignment +-1 deg, accel scale +-2 %, gyro scale +-1 %, uniform) and the unmodelled effects (rotor drag SIM_RDRAG, inflow SIM_INFLOW, ground effect SIM_GND_EFF, battery sag SIM_BAT_R, rotor vibration SIM_VIB_ROTOR); values between scale the spreads, the effects act fully above 0."
    reboot_required: true
  SIM_MASS_SCL:
    type: float
    default: 1.0
    min: 0.5
    max: 2.0
    unit: ''
    description: "Flown mass over the airframe model VEH_MASS (1: as modelled); per-seed draws multiply on top."
    reboot_required: true
  SIM_COG_X:
    type: float
    default: 0.0
    min: -0.05
    max: 0.05
    unit: 'm'
    description: "CoG offset from the rotors' centre, body x (0: as modelled)."
    reboot_required: true
  SIM_COG_Y:
    type: float
    default: 0.0
    min: -0.05
    max: 0.05
    unit: 'm'
    description: "CoG offset from the rotors' centre, body y (0: as modelled)."
    reboot_required: true
  SIM_COG_Z:
    type: float
    default: 0.0
    min: -0.05
    max: 0.05
    unit: 'm'
    description: "CoG offset from the rotors' centre, body z (0: as modelled)."
    reboot_required: true
  SIM_IXX_SCL:
    type: float
    default: 1.0
    min: 0.5
    max: 2.0
    unit: ''
    description: "Flown inertia I_xx over VEH_IXX (1: as modelled)."
    reboot_required: true
  SIM_IYY_SCL:
    type: float
    default: 1.0
    min: 0.5
    max: 2.0
    unit: ''
    description: "Flown inertia I_yy over VEH_IYY (1: as modelled)."
    reboot_required: true
  SIM_IZZ_SCL:
    type: float
    default: 1.0
    min: 0.5
    max: 2.0
    unit: ''
    description: "Flown inertia I_zz over VEH_IZZ (1: as modelled)."
    reboot_required: true
  SIM_KN_SCL0:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 0 thrust coefficient over VEH_KN (1: as modelled)."
    reboot_required: true
  SIM_KN_SCL1:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 1 thrust coefficient over VEH_KN (1: as modelled)."
    reboot_required: true
  SIM_KN_SCL2:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 2 thrust coefficient over VEH_KN (1: as modelled)."
    reboot_required: true
  SIM_KN_SCL3:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 3 thrust coefficient over VEH_KN (1: as modelled)."
    reboot_required: true
  SIM_KT_SCL0:
    type: float
    default: 1.0
    min: 0.3
    max: 2.0
    unit: ''
    description: "Rotor 0 yaw torque coefficient over VEH_KAPPA_T (1: as modelled)."
    reboot_required: true
  SIM_KT_SCL1:
    type: float
    default: 1.0
    min: 0.3
    max: 2.0
    unit: ''
    description: "Rotor 1 yaw torque coefficient over VEH_KAPPA_T (1: as modelled)."
    reboot_required: true
  SIM_KT_SCL2:
    type: float
    default: 1.0
    min: 0.3
    max: 2.0
    unit: ''
    description: "Rotor 2 yaw torque coefficient over VEH_KAPPA_T (1: as modelled)."
    reboot_required: true
  SIM_KT_SCL3:
    type: float
    default: 1.0
    min: 0.3
    max: 2.0
    unit: ''
    description: "Rotor 3 yaw torque coefficient over VEH_KAPPA_T (1: as modelled)."
    reboot_required: true
  SIM_TAU_SCL0:
    type: float
    default: 1.0
    min: 0.3
    max: 3.0
    unit: ''
    description: "Rotor 0 motor time constant over VEH_MOT_TAU (1: as modelled)."
    reboot_required: true
  SIM_TAU_SCL1:
    type: float
    default: 1.0
    min: 0.3
    max: 3.0
    unit: ''
    description: "Rotor 1 motor time constant over VEH_MOT_TAU (1: as modelled)."
    reboot_required: true
  SIM_TAU_SCL2:
    type: float
    default: 1.0
    min: 0.3
    max: 3.0
    unit: ''
    description: "Rotor 2 motor time constant over VEH_MOT_TAU (1: as modelled)."
    reboot_required: true
  SIM_TAU_SCL3:
    type: float
    default: 1.0
    min: 0.3
    max: 3.0
    unit: ''
    description: "Rotor 3 motor time constant over VEH_MOT_TAU (1: as modelled)."
    reboot_required: true
  SIM_RPM_SCL0:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 0 maximum speed over VEH_RPM_MAX (1: as modelled)."
    reboot_required: true
  SIM_RPM_SCL1:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 1 maximum speed over VEH_RPM_MAX (1: as modelled)."
    reboot_required: true
  SIM_RPM_SCL2:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 2 maximum speed over VEH_RPM_MAX (1: as modelled)."
    reboot_required: true
  SIM_RPM_SCL3:
    type: float
    default: 1.0
    min: 0.5
    max: 1.5
    unit: ''
    description: "Rotor 3 maximum speed over VEH_RPM_MAX (1: as modelled)."
    reboot_required: true
  SIM_DRAGX_SCL:
    type: float
    default: 1.0
    min: 0.0
    max: 3.0
    unit: ''
    description: "Flown drag coefficient, body x, over VEH_DRAG_* (1: as modelled)."
    reboot_required: true
  SIM_DRAGY_SCL:
    type: float
    default: 1.0
    min: 0.0
    max: 3.0
    unit: ''
    description: "Flown drag coefficient, body y, over VEH_DRAG_* (1: as modelled)."
    reboot_required: true
  SIM_DRAGZ_SCL:
    type: float
    default: 1.0
    min: 0.0
    max: 3.0
    unit: ''
    description: "Flown drag coefficient, body z, over VEH_DRAG_* (1: as modelled)."
    reboot_required: true
  SIM_KDPSI_SCL:
    type: float
    default: 1.0
    min: 0.0
    max: 3.0
    unit: ''
    description: "Flown yaw damping over VEH_KDPSI (1: as modelled)."
    reboot_required: true
  SIM_IMU_ROT_X:
    type: float
    default: 0.0
    min: -0.2
    max: 0.2
    unit: 'rad'
    description: "IMU misalignment, rotation vector x from the body to the sensor axes (0: aligned)."
    reboot_required: true
  SIM_IMU_ROT_Y:
    type: float
    default: 0.0
    min: -0.2
    max: 0.2
    unit: 'rad'
    description: "IMU misalignment, rotation vector y from the body to the sensor axes (0: aligned)."
    reboot_required: true
  SIM_IMU_ROT_Z:
    type: float
    default: 0.0
    min: -0.2
    max: 0.2
    unit: 'rad'
    description: "IMU misalignment, rotation vector z from the body to the sensor axes (0: aligned)."
    reboot_required: true
  SIM_ACC_SCL:
    type: float
    default: 1.0
    min: 0.8
    max: 1.2
    unit: ''
    description: "Accelerometer scale factor (1: exact)."
    reboot_required: true
  SIM_GYR_SCL:
    type: float
    default: 1.0
    min: 0.8
    max: 1.2
    unit: ''
    description: "Gyroscope scale factor (1: exact)."
    reboot_required: true
  SYS_FAILURE_EN:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: "Allow the failure command to inject failures into the simulator (SITL only)."
  SIM_LIDAR_EN:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: "Simulate the MID-360-like LiDAR (200 000 points/s). With LIO_EN 1 (the default) lio's estimate from it replaces the stand-in odometry: on in a world with something to see (room, forest), off in the empty one, where a LiDAR sees only the ground."
    reboot_required: true
  SIM_LID_POS_X:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: "The LiDAR's origin in the body frame, x (forward)."
    reboot_required: true
  SIM_LID_POS_Y:
    type: float
    default: 0.0
    min: -0.5
    max: 0.5
    unit: m
    description: "The LiDAR's origin in the body frame, y (left)."
    reboot_required: true
  SIM_LID_POS_Z:
    type: float
    default: 0.10
    min: -0.5
    max: 0.5
    unit: m
    description: "The LiDAR's origin in the body frame, z (up): on top, as in the paper's layout."
    reboot_required: true
  SIM_LID_ROLL:
    type: float
    default: 0.0
    min: -180.0
    max: 180.0
    unit: deg
    description: "The LiDAR's mounting roll (LiDAR axes to body axes: roll, then pitch, then yaw)."
    reboot_required: true
  SIM_LID_PITCH:
    type: float
    default: 0.0
    min: -90.0
    max: 90.0
    unit: deg
    description: "The LiDAR's mounting pitch."
    reboot_required: true
  SIM_LID_YAW:
    type: float
    default: 0.0
    min: -180.0
    max: 180.0
    unit: deg
    description: "The LiDAR's mounting yaw."
    reboot_required: true
  SIM_LIDAR_DROP:
    type: float
    default: 0.03
    min: 0.0
    max: 0.9
    unit: ''
    description: Fraction of the LiDAR's returns lost at random (dark or grazing surfaces, a MID-360 loses a few per cent).
    reboot_required: true
  SIM_LIMU_X:
    type: float
    default: 0.011
    min: -0.5
    max: 0.5
    unit: m
    description: "The LiDAR's own IMU (MID-360: ICM-40609) in the body frame, x: Livox's published offset (11.0, 23.29, -44.12) mm from the LiDAR origin, the LiDAR on top."
    reboot_required: true
  SIM_LIMU_Y:
    type: float
    default: 0.0233
    min: -0.5
    max: 0.5
    unit: m
    description: The LiDAR's IMU in the body frame, y.
    reboot_required: true
  SIM_LIMU_Z:
    type: float
    default: 0.0559
    min: -0.5
    max: 0.5
    unit: m
    description: The LiDAR's IMU in the body frame, z.
    reboot_required: true
  SIM_LIMU_ACC_STD:
    type: float
    default: 0.03
    min: 0.0
    max: 2.0
    unit: m/s^2
    description: White noise per sample of the LiDAR's IMU accelerometer (200 Hz).
    reboot_required: true
  SIM_LIMU_GYR_STD:
    type: float
    default: 0.003
    min: 0.0
    max: 0.5
    unit: rad/s
    description: White noise per sample of the LiDAR's IMU gyro (200 Hz).
    reboot_required: true
  SIM_LIMU_DT:
    type: int32
    default: 0
    min: -5000
    max: 5000
    unit: us
    description: "Clock offset of the LiDAR's IMU to the LiDAR: added to its time stamps (a real MID-360's is within about +-1 ms; at 12 rad/s 1 ms is 12 mrad)."
    reboot_required: true
  SIM_LIDAR_STD:
    type: float
    default: 0.02
    min: 0.0
    max: 1.0
    unit: m
    description: LiDAR range noise.
    reboot_required: true
  SIM_ORACLE:
    type: int32
    default: 0
    min: 0
    max: 1
    unit: ''
    description: Tests only. Publish rotor_failure_oracle from the simulator at the instant a failure takes effect (perfect detection; fdd passes it on with FDD_METHOD 2).
  SIM_RDRAG:
    type: float
    default: 3.4e-5
    min: 0.0
    max: 1.0e-3
    unit: N/(rad/s m/s)
    description: Rotor drag (blade flapping) per rotor, F = -k w v_inplane; 3.4e-5 gives 0.2 kg/s of horizontal drag from four rotors at hover speed. Only with SIM_UNCERTAINTY > 0.
    reboot_required: true
  SIM_INFLOW:
    type: float
    default: 7.6e-5
    min: 0.0
    max: 1.0e-3
    unit: N/(rad/s m/s)
    description: Thrust lost to axial inflow per rotor, T = k_n w^2 - k w v_axial; 7.6e-5 loses 8 % at a 2 m/s climb at hover speed. Only with SIM_UNCERTAINTY > 0.
    reboot_required: true
  SIM_GND_EFF:
    type: int32
    default: 1
    min: 0
    max: 1
    unit: ''
    description: Ground effect on the rotor thrust (Cheeseman & Bennett). Only with SIM_UNCERTAINTY > 0.
    reboot_required: true
  SIM_PROP_RAD:
    type: float
    default: 0.0635
    min: 0.01
    max: 0.5
    unit: m
    description: Propeller radius, for the ground effect (0.0635 m, 5-inch).
    reboot_required: true
  SIM_GEAR_HGT:
    type: float
    default: 0.04
    min: 0.0
    max: 0.5
    unit: m
    description: Height of the rotor plane above the ground when the vehicle rests, for the ground effect.
    reboot_required: true
  SIM_BAT_CELLS:
    type: int32
    default: 4
    min: 1
    max: 12
    unit: ''
    description: LiPo cells in series of the simulated battery. Only with SIM_UNCERTAINTY > 0.
    reboot_required: true
  SIM_BAT_CAP:
    type: float
    default: 1.5
    min: 0.05
    max: 100.0
    unit: Ah
    description: Capacity of the simulated battery.
    reboot_required: true
  SIM_BAT_R:
    type: float
    default: 0.04
    min: 0.0
    max: 1.0
    unit: ohm
    description: Internal resistance of the simulated battery pack; its terminal voltage limits the motors' top speed. 0 = ideal supply (the battery effect off).
    reboot_required: true
  SIM_BAT_SOC:
    type: float
    default: 1.0
    min: 0.0
    max: 1.0
    unit: ''
    description: State of charge of the simulated battery at the start.
    reboot_required: true
  SIM_BAT_EFF:
    type: float
    default: 0.7
    min: 0.1
    max: 1.0
    unit: ''
    description: Efficiency of motors and ESCs, shaft power over battery power.
    reboot_required: true
  SIM_BAT_V_REF:
    type: float
    default: 15.2
    min: 1.0
    max: 60.0
    unit: V
    description: Battery terminal voltage at which the airframe's VEH_RPM_MAX holds; the top speed scales with the voltage.
    reboot_required: true
  SIM_VIB_ROTOR:
    type: float
    default: 4.56e-7
    min: 0.0
    max: 1.0e-4
    unit: m/s^2/(rad/s)^2
    description: IMU vibration of each rotor with a propeller (imbalance) per squared rotor speed; 4.56e-7 gives 1 m/s^2 for one rotor at hover speed, half of it at blade pass. Only with SIM_UNCERTAINTY > 0.
    reboot_required: true
  SIM_PROP_BLADES:
    type: int32
    default: 3
    min: 1
    max: 6
    unit: ''
    description: Propeller blades, for the blade-pass harmonic of the IMU vibration.
    reboot_required: true
