// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <Eigen/Core>

#include <filters/LowPassFilter2p.hpp>
#include <vehicle_model/RigidBodyParams.hpp>

namespace rfa::ftc
{

/// The vehicle and the gains of the passive controller.
struct PassiveParams : RigidBodyParams {
	double position_gain{4.0};      ///< [1/s^2]
	double velocity_gain{3.5};      ///< [1/s]
	double integral_gain{1.5};      ///< position error integral [1/s^3]: the spin's tilt bias
	double integral_limit_m_s2{3.0};
	double attitude_gain{8.0};      ///< reduced attitude: desired tilt rate per rad of axis error [1/s]
	double rate_gain{40.0};         ///< desired angular acceleration per rad/s of rate error [1/s]
	double tilt_max_rad{0.7};
	double filter_cutoff_hz{30.0};  ///< the incremental loops' filter of the measured thrusts

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const
	{
		if (!RigidBodyParams::valid(reason)) {
			return false;
		}

		if (reason != nullptr) {
			*reason = "gains, tilt limit and filter cutoff must be positive";
		}

		return position_gain > 0
		       && velocity_gain > 0 && attitude_gain > 0 && rate_gain > 0 && tilt_max_rad > 0 && filter_cutoff_hz > 0;
	}
};

/// One control sample: state (world ENU, body FLU), measurements, reference.
struct PassiveInput {
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector4d attitude{1, 0, 0, 0};  ///< body to world, w x y z
	Eigen::Vector3d angular_velocity_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d angular_acceleration_rad_s2{Eigen::Vector3d::Zero()};  ///< filtered
	Eigen::Vector3d specific_force_m_s2{Eigen::Vector3d::Zero()};         ///< filtered, body
	Eigen::Vector4d measured_thrust_n{Eigen::Vector4d::Zero()};           ///< k_n w^2 from telemetry
	Eigen::Vector3d reference_position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d reference_velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d reference_acceleration_m_s2{Eigen::Vector3d::Zero()};
};

/// The UnifP baseline of the paper's benchmark: a passive fault-tolerant controller that never
/// knows which rotor failed (Ke, Cai, Quan, T-RO 2023). The original equations are not available
/// here; this is reconstructed from the stated method: position PD to a desired acceleration,
/// reduced-attitude control of the thrust axis only (yaw is never controlled), and incremental
/// (INDI-type) inner loops that act as disturbance observers: each tick's torque and thrust
/// commands are the ones the measured rotor speeds produce plus the increment that closes the gap
/// between the desired and the measured angular and linear acceleration. A lost rotor's missing
/// torque shows up in the measured angular acceleration and is made up by the others; the yaw
/// torque is left to whatever the minimum-norm allocation gives, so the vehicle spins after a
/// failure. Fixed-size, no allocation.
class PassiveController
{
public:
	bool configure(const PassiveParams &params, double sample_hz);
	void reset();

	/// Rotor thrust commands [N], each within [0, rotor_thrust_max_n]. Non-finite input: the last output.
	Eigen::Vector4d update(const PassiveInput &input);

private:
	PassiveParams _params;
	filters::LowPassFilter2p _torque_filter, _force_filter;
	bool _started{false};
	double _dt_s{0.005};
	Eigen::Vector3d _integral_m_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector4d _last_output{Eigen::Vector4d::Zero()};
};

}  // namespace rfa::ftc
