// SPDX-License-Identifier: MIT
#include <param/param.hpp>

#include "simulator_params.hpp"

#include <vehicle_model/params/VehicleParams.hpp>

namespace rfa::sim
{

SimulatorConfig simulator_config_from_params()
{
	using params::ParamId;
	SimulatorConfig c;
	const bool noise = param_get<ParamId::SIM_NOISE>() != 0;
	c.plant.vehicle = vehicle_model_from_params();
	c.plant.gyroscopic_effects = param_get<ParamId::SIM_GYRO_FX>() != 0;
	c.plant.motor.rotor_inertia_kg_m2 = param_get<ParamId::SIM_ROTOR_INER>();
	c.plant.motor.brake_tau_s = param_get<ParamId::SIM_BRAKE_TAU>();
	c.plant.motor.jam_tau_s = param_get<ParamId::SIM_JAM_TAU>();

	c.imu.noise = noise;
	c.imu.accel_noise_m_s2 = param_get<ParamId::SIM_IMU_ACC_STD>();
	c.imu.gyro_noise_rad_s = param_get<ParamId::SIM_IMU_GYR_STD>();
	c.imu.accel_bias_walk_m_s2_sqrt_s = param_get<ParamId::SIM_ACC_BIAS_RW>();
	c.imu.gyro_bias_walk_rad_s_sqrt_s = param_get<ParamId::SIM_GYR_BIAS_RW>();
	c.imu.lever_arm_m = {param_get<ParamId::SIM_IMU_LEVER_X>(), param_get<ParamId::SIM_IMU_LEVER_Y>(),
			     param_get<ParamId::SIM_IMU_LEVER_Z>()};
	c.imu.vibration_gain = param_get<ParamId::SIM_VIB_GAIN>();

	// The LiDAR's IMU: its own noise, the same vibration (it sits on the same frame).
	c.lidar_imu = c.imu;
	c.lidar_imu.accel_noise_m_s2 = param_get<ParamId::SIM_LIMU_ACC_STD>();
	c.lidar_imu.gyro_noise_rad_s = param_get<ParamId::SIM_LIMU_GYR_STD>();
	c.lidar_imu.lever_arm_m = {param_get<ParamId::SIM_LIMU_X>(), param_get<ParamId::SIM_LIMU_Y>(), param_get<ParamId::SIM_LIMU_Z>()};
	c.lidar_imu_clock_offset_us = param_get<ParamId::SIM_LIMU_DT>();

	c.odometry.noise = noise;
	c.odometry.position_std_m = param_get<ParamId::SIM_ODOM_P_STD>();
	c.odometry.velocity_std_m_s = param_get<ParamId::SIM_ODOM_V_STD>();
	c.odometry.attitude_std_rad = param_get<ParamId::SIM_ODOM_A_STD>();
	c.odometry.rate_std_rad_s = param_get<ParamId::SIM_ODOM_W_STD>();

	c.wind.mean_m_s = {param_get<ParamId::SIM_WIND_X>(), param_get<ParamId::SIM_WIND_Y>(), param_get<ParamId::SIM_WIND_Z>()};
	c.wind.gust_std_m_s = param_get<ParamId::SIM_GUST_STD>();
	c.wind.gust_tau_s = param_get<ParamId::SIM_GUST_TAU>();

	c.lidar_enabled = param_get<ParamId::SIM_LIDAR_EN>() != 0;
	c.lidar.noise = noise;
	c.lidar.range_noise_m = param_get<ParamId::SIM_LIDAR_STD>();
	c.lidar.dropout = noise ? param_get<ParamId::SIM_LIDAR_DROP>() : 0.0;
	c.lidar.mount_position_m = {param_get<ParamId::SIM_LID_POS_X>(), param_get<ParamId::SIM_LID_POS_Y>(), param_get<ParamId::SIM_LID_POS_Z>()};
	constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
	c.lidar.mount_rotation = (Eigen::AngleAxisd(param_get<ParamId::SIM_LID_YAW>() * kDegToRad, Eigen::Vector3d::UnitZ())
				  * Eigen::AngleAxisd(param_get<ParamId::SIM_LID_PITCH>() * kDegToRad, Eigen::Vector3d::UnitY())
				  * Eigen::AngleAxisd(param_get<ParamId::SIM_LID_ROLL>() * kDegToRad, Eigen::Vector3d::UnitX()))
					 .toRotationMatrix();

	// The flown airframe's own deviations from the model; the per-seed draw comes on top.
	VehicleDeviation &d = c.plant.deviation;
	d.mass_scale = param_get<ParamId::SIM_MASS_SCL>();
	d.cog_offset_m = {param_get<ParamId::SIM_COG_X>(), param_get<ParamId::SIM_COG_Y>(), param_get<ParamId::SIM_COG_Z>()};
	d.inertia_scale = {param_get<ParamId::SIM_IXX_SCL>(), param_get<ParamId::SIM_IYY_SCL>(), param_get<ParamId::SIM_IZZ_SCL>()};
	d.thrust_coefficient_scale = {param_get<ParamId::SIM_KN_SCL0>(), param_get<ParamId::SIM_KN_SCL1>(),
				      param_get<ParamId::SIM_KN_SCL2>(), param_get<ParamId::SIM_KN_SCL3>()};
	d.yaw_torque_scale = {param_get<ParamId::SIM_KT_SCL0>(), param_get<ParamId::SIM_KT_SCL1>(),
			      param_get<ParamId::SIM_KT_SCL2>(), param_get<ParamId::SIM_KT_SCL3>()};
	d.time_constant_scale = {param_get<ParamId::SIM_TAU_SCL0>(), param_get<ParamId::SIM_TAU_SCL1>(),
				 param_get<ParamId::SIM_TAU_SCL2>(), param_get<ParamId::SIM_TAU_SCL3>()};
	d.rpm_max_scale = {param_get<ParamId::SIM_RPM_SCL0>(), param_get<ParamId::SIM_RPM_SCL1>(),
			   param_get<ParamId::SIM_RPM_SCL2>(), param_get<ParamId::SIM_RPM_SCL3>()};
	d.drag_scale = {param_get<ParamId::SIM_DRAGX_SCL>(), param_get<ParamId::SIM_DRAGY_SCL>(), param_get<ParamId::SIM_DRAGZ_SCL>()};
	d.yaw_damping_scale = param_get<ParamId::SIM_KDPSI_SCL>();
	d.imu_misalignment_rad = {param_get<ParamId::SIM_IMU_ROT_X>(), param_get<ParamId::SIM_IMU_ROT_Y>(),
				  param_get<ParamId::SIM_IMU_ROT_Z>()};
	d.accel_scale = Eigen::Vector3d::Constant(param_get<ParamId::SIM_ACC_SCL>());
	d.gyro_scale = Eigen::Vector3d::Constant(param_get<ParamId::SIM_GYR_SCL>());
	c.uncertainty = param_get<ParamId::SIM_UNCERTAINTY>();

	// Plant versus model: the unmodelled effects act only with SIM_UNCERTAINTY above 0; at 0 the
	// plant is the controller's model and every run is as without them.
	const bool uncertain = param_get<ParamId::SIM_UNCERTAINTY>() > 0.0f;
	UnmodelledEffects &e = c.plant.effects;
	e.enabled = uncertain;
	e.rotor_drag_n_s2_m = param_get<ParamId::SIM_RDRAG>();
	e.inflow_n_s2_m = param_get<ParamId::SIM_INFLOW>();
	e.ground_effect = param_get<ParamId::SIM_GND_EFF>() != 0;
	e.propeller_radius_m = param_get<ParamId::SIM_PROP_RAD>();
	e.gear_height_m = param_get<ParamId::SIM_GEAR_HGT>();
	e.battery.cells = static_cast<int>(param_get<ParamId::SIM_BAT_CELLS>());
	e.battery.capacity_ah = param_get<ParamId::SIM_BAT_CAP>();
	e.battery.resistance_ohm = param_get<ParamId::SIM_BAT_R>();
	e.battery.initial_soc = param_get<ParamId::SIM_BAT_SOC>();
	e.drive_efficiency = param_get<ParamId::SIM_BAT_EFF>();
	e.battery_reference_v = param_get<ParamId::SIM_BAT_V_REF>();
	c.imu.rotor_vibration = uncertain;
	c.imu.rotor_vibration_gain = param_get<ParamId::SIM_VIB_ROTOR>();
	c.imu.propeller_blades = static_cast<int>(param_get<ParamId::SIM_PROP_BLADES>());

	c.seed = static_cast<uint64_t>(param_get<ParamId::SIM_SEED>());
	c.dt_us = static_cast<uint32_t>(param_get<ParamId::SIM_DT_US>());
	c.esc_delay_us = static_cast<uint32_t>(param_get<ParamId::SIM_ESC_DELAY_US>());
	c.odometry_latency_us = static_cast<uint32_t>(param_get<ParamId::SIM_ODOM_LAT_US>());
	return c;
}

}  // namespace rfa::sim
