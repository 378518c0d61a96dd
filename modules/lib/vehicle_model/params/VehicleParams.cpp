// SPDX-License-Identifier: MIT
#include <param/param.hpp>

#include "VehicleParams.hpp"

namespace rfa
{

VehicleModel vehicle_model_from_params()
{
	using params::ParamId;
	VehicleModel model;
	model.mass_kg = param_get<ParamId::VEH_MASS>();
	model.inertia_xx_kg_m2 = param_get<ParamId::VEH_IXX>();
	model.inertia_yy_kg_m2 = param_get<ParamId::VEH_IYY>();
	model.inertia_zz_kg_m2 = param_get<ParamId::VEH_IZZ>();
	model.rotor_distance_m = param_get<ParamId::VEH_ROTOR_RD>();
	model.thrust_coefficient_n_rpm2 = param_get<ParamId::VEH_KN>();
	model.yaw_torque_coefficient_m = param_get<ParamId::VEH_KAPPA_T>();
	model.yaw_damping_n_m_s = param_get<ParamId::VEH_KDPSI>();
	model.drag_x_kg_s = param_get<ParamId::VEH_DRAG_X>();
	model.drag_y_kg_s = param_get<ParamId::VEH_DRAG_Y>();
	model.drag_z_kg_s = param_get<ParamId::VEH_DRAG_Z>();
	model.motor_time_constant_s = param_get<ParamId::VEH_MOT_TAU>();
	model.rpm_max = param_get<ParamId::VEH_RPM_MAX>();
	model.rpm_idle = param_get<ParamId::VEH_RPM_IDLE>();
	model.motor_pole_count = param_get<ParamId::VEH_MOT_POLES>();
	return model;
}

}  // namespace rfa
