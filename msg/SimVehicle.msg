# The airframe the SITL plant flies, as drawn for this run (SIM_UNCERTAINTY, SIM_SEED and the SIM_*_SCL
# deviations applied to the VEH_* model); published when the simulator starts.
uint64 timestamp                        # time since boot [us]
uint64 seed                             # SIM_SEED
float32 uncertainty                     # SIM_UNCERTAINTY
bool exact                              # true: the plant is the controller's model
float32 mass_kg
float32[3] cog_offset_m                 # CoG from the rotors' centre, body frame FLU [m]
float32[3] inertia_kg_m2                # principal moments xx, yy, zz [kg m^2]
float32[4] thrust_coefficient_n_rpm2    # k_n per rotor [N/rpm^2]
float32[4] yaw_torque_coefficient_m     # kappa_t per rotor [m]
float32[4] motor_time_constant_s        # sigma per rotor [s]
float32[4] rpm_max                      # maximum speed per rotor [rpm]
float32[3] drag_kg_s                    # body-frame drag coefficients [kg/s]
float32 yaw_damping_n_m_s               # k_dpsi [N m s]
float32 rotor_inertia_kg_m2             # propeller and bell [kg m^2]
float32[3] imu_misalignment_rad         # rotation vector, body to sensor axes [rad]
float32[3] accel_scale
float32[3] gyro_scale
float32[4] three_rotor_cone_rad           # relaxed hover with rotor i lost: the body's cone round the spin axis [rad]; NaN: none exists
