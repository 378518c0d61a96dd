# SPDX-License-Identifier: MIT
# Physical parameters of the airframe (DESIGN.md section 5); defaults are those of 4001_rfa250.
group: Vehicle
parameters:
  VEH_MASS:
    type: float
    default: 1.15
    min: 0.1
    max: 20.0
    unit: kg
    description: Take-off mass m0.
    reboot_required: true
  VEH_IXX:
    type: float
    default: 6.862e-3
    min: 1.0e-5
    max: 1.0
    unit: kg m^2
    description: Moment of inertia about body x.
    reboot_required: true
  VEH_IYY:
    type: float
    default: 6.992e-3
    min: 1.0e-5
    max: 1.0
    unit: kg m^2
    description: Moment of inertia about body y.
    reboot_required: true
  VEH_IZZ:
    type: float
    default: 8.650e-3
    min: 1.0e-5
    max: 1.0
    unit: kg m^2
    description: Moment of inertia about body z.
    reboot_required: true
  VEH_ROTOR_RD:
    type: float
    default: 0.063
    min: 0.01
    max: 1.0
    unit: m
    description: Rotor distance r_d of the effectiveness matrix; rotors sit at (+-a, +-a) with a = r_d sqrt(2)/2.
    reboot_required: true
  VEH_KN:
    type: float
    default: 1.41e-8
    min: 1.0e-10
    max: 1.0e-6
    unit: N/rpm^2
    description: Rotor thrust coefficient k_n, T = k_n w^2 with w in rpm.
    reboot_required: true
  VEH_KAPPA_T:
    type: float
    default: 0.0107
    min: 0.0
    max: 0.1
    unit: m
    description: Rotor yaw torque per newton of thrust, kappa_t.
    reboot_required: true
  VEH_KDPSI:
    type: float
    default: 0.011
    min: 0.0
    max: 1.0
    unit: N m s
    description: Yaw damping k_dpsi (anti-torque plates), torque -k_dpsi r.
    reboot_required: true
  VEH_DRAG_X:
    type: float
    default: 0.48
    min: 0.0
    max: 10.0
    unit: kg/s
    description: Rotor drag coefficient along body x (D of R D R^T v).
    reboot_required: true
  VEH_DRAG_Y:
    type: float
    default: 0.50
    min: 0.0
    max: 10.0
    unit: kg/s
    description: Rotor drag coefficient along body y.
    reboot_required: true
  VEH_DRAG_Z:
    type: float
    default: 0.65
    min: 0.0
    max: 10.0
    unit: kg/s
    description: Rotor drag coefficient along body z.
    reboot_required: true
  VEH_MOT_TAU:
    type: float
    default: 0.030
    min: 0.001
    max: 0.5
    unit: s
    description: Motor time constant sigma of the first-order rotor speed response.
    reboot_required: true
  VEH_RPM_MAX:
    type: float
    default: 25000.0
    min: 1000.0
    max: 60000.0
    unit: rpm
    description: Maximum rotor speed; with VEH_KN it sets the maximum rotor thrust.
    reboot_required: true
  VEH_RPM_IDLE:
    type: float
    default: 1500.0
    min: 0.0
    max: 10000.0
    unit: rpm
    description: Lowest speed an armed, spinning motor is driven at.
    reboot_required: true
  VEH_MOT_POLES:
    type: int32
    default: 14
    min: 2
    max: 48
    unit: poles
    description: Magnet poles of the motor; eRPM = rpm x poles / 2 in ESC telemetry.
    reboot_required: true
