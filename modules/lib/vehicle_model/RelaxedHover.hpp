// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "RigidBodyParams.hpp"

namespace rfa
{

/// The steady state of a vehicle flying on three rotors (Mueller & D'Andrea, ICRA 2014, "relaxed
/// hover"): body rates constant in the body frame, the spin axis n along the force the flight
/// needs, the body z axis on a cone round it. The two rotors beside the failed one (a pair about
/// the centre) can only make roll and pitch torque across the line that joins them; the opposite
/// rotor makes it along that line in one direction only. A torque along the line the other way (a
/// centre of gravity a millimetre towards the failed rotor) is held by the gyroscopic torque
/// w x (I w + h) of a body rate across the spin: the cone. Its gain is
/// (I_zz - I_xx) w_z + h_z, where the rotors' angular momentum h_z opposes the spin, so a few
/// millimetres of offset can need a cone of tens of degrees.
struct RelaxedHover {
	Eigen::Vector4d thrust_n{Eigen::Vector4d::Zero()};  ///< per rotor; the failed one 0
	Eigen::Vector3d rate_rad_s{Eigen::Vector3d::Zero()}; ///< body frame
	/// Unit spin axis in the body frame, z > 0: the axis the attitude cost aligns with the force.
	Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
	double cone_rad{0.0};  ///< angle between the body z axis and the spin axis
	/// False when no steady state within `max_cone_rad` holds the torque (or the model has no yaw
	/// damping to set a spin): the result is then the cone capped there, the nearest the vehicle gets.
	bool feasible{true};
};

/// The relaxed hover of `body` under a constant body-frame `torque_n_m` (a disturbance estimate, or
/// a CoG offset's -c x T z_B) with rotor `failed_rotor` lost, for a collective force of `force_n`
/// along the spin axis: the steady state of the Euler equations with the rotors' gyroscopic torque
/// (QuadrotorModel.hpp's), by fixed-point iteration (a few dozen flops each); no allocation.
/// `rate_torque_n_m_s` is what the roll and pitch torque does per roll and pitch rate beyond that
/// gyroscopic torque (learnt in flight; torque_xy += K w_xy).
RelaxedHover relaxed_hover(const RigidBodyParams &body, const Eigen::Vector3d &torque_n_m, int failed_rotor, double force_n,
			   double max_cone_rad = 0.6, const Eigen::Matrix2d &rate_torque_n_m_s = Eigen::Matrix2d::Zero());

/// The unit direction (body x, y) along which the two rotors beside `failed_rotor` make no torque:
/// the line that joins them (and the failed rotor's opposite pushes along it one way only).
Eigen::Vector2d unheld_torque_axis(int failed_rotor);

}  // namespace rfa
