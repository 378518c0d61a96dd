// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

#include <filters/LowPassFilter2p.hpp>
#include <vehicle_model/RigidBodyParams.hpp>

namespace rfa::fdd
{

/// The vehicle as the observer models it (rotor inertia: the spin-up reaction and the rotors'
/// gyroscopic torque) and the filter it shares with the sensors.
struct ObserverModel : RigidBodyParams {
	/// Cutoffs of what the sensors publish (SENS_AACC_CUTOFF, SENS_ACC_CUTOFF): the expected
	/// torque and force go through the same filters before they are compared with the measured
	/// ones, or a fast manoeuvre's lag reads as a loss (a yaw step: rotors 0/1 "lost").
	double angular_acceleration_cutoff_hz{30.0};
	double specific_force_cutoff_hz{60.0};
};

/// The airframe's own residual, learnt in steady flight: a real vehicle's CoG offset, mass, thrust
/// and yaw-torque coefficients are not the model's, and the four loss estimates carry that error
/// as a constant (a 2 mm CoG offset alone reads as 10 % of a rotor's hover thrust). Learnt by a
/// first-order filter of time constant `time_constant_s` (0: not learnt) while the detector allows
/// it; when any rotor's index rises above `suspicion` (a partial loss starting) the bias goes back to
/// what it was `rollback_s` earlier and stays until the indices have been quiet that long, so that a
/// loss is never learnt as part of the airframe.
struct BiasSettings {
	double time_constant_s{3.0};
	double suspicion{0.25};
	double rollback_s{1.0};
};

/// One sample of what the observer compares: measured rotor speeds, the filtered IMU (specific force
/// and angular acceleration in the body frame) and the odometry (attitude, velocity, body rates).
struct ObserverSample {
	double dt_s{0.005};
	Eigen::Vector4d rotor_rpm{Eigen::Vector4d::Zero()};
	Eigen::Vector3d specific_force_m_s2{Eigen::Vector3d::Zero()};  ///< body frame
	Eigen::Vector3d angular_acceleration_rad_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d angular_velocity_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d body_velocity_m_s{Eigen::Vector3d::Zero()};  ///< R' v
};

/// The paper's propeller observer (Eqs. 19-21), in the body frame:
///   thrust loss  T_a = (sum T_i - d_z v_bz) - m f_z            (Eq. 19: expected minus measured force along z_B)
///   torque loss  tau_a = tau(T_i) - k_dpsi w_z e_z - I_r sum s_i w_i' e_z - w x h_r - (I alpha + w x I w)   (Eq. 20)
/// with T_i = k_n w_i^2 from the measured speeds. Eq. 19 is taken along z_B (signed) rather than as
/// a norm: a norm cannot tell a loss from a surplus, and the x/y components are drag-model error.
/// The four unknown per-rotor losses t* follow from [T_a; tau_a] = M_t t* by M_t's inverse: M_t of
/// an X quadrotor is square and invertible, so the four equations determine the four losses
/// exactly. The expected force and torque first go through the filters the sensors applied to the
/// measured ones (the same lag on both sides), then both residuals are low-pass filtered. P_i = t*_i / T_i: the lost fraction of the thrust rotor i should make at
/// its measured speed (DESIGN.md section 6).
class ThrustLossObserver
{
public:
	bool configure(const ObserverModel &model, double sample_hz, double cutoff_hz, const BiasSettings &bias = {});
	/// A new start of the filters; the learnt bias (the airframe's) stays.
	void reset();
	/// Forgets the learnt bias too (another airframe, another model).
	void reset_bias();

	/// Adds a sample; returns false (and changes nothing) if any input is not finite. With
	/// `learn_bias` the airframe's residual is learnt from it (steady flight, nothing failed).
	bool update(const ObserverSample &sample, bool learn_bias = false);

	/// The learnt residual of the airframe per rotor [N], taken off thrust_loss_n().
	const Eigen::Vector4d &bias_n() const { return _bias_n; }
	/// Estimated thrust lost per rotor [N] (filtered, the airframe's bias taken off).
	const Eigen::Vector4d &thrust_loss_n() const { return _loss_n; }
	/// P_i = t*_i / (k_n w_i^2), 0 where the rotor is expected to make almost nothing.
	const Eigen::Vector4d &propeller_index() const { return _index; }
	/// The thrust each rotor should make at its measured speed [N].
	const Eigen::Vector4d &expected_thrust_n() const { return _expected_n; }
	/// Measured angular acceleration less the one the measured rotor speeds explain (both through
	/// the sensors' filter) [rad/s^2]: a manoeuvre leaves ~0, a lost rotor its own torque over I.
	const Eigen::Vector3d &unexplained_angular_acceleration() const { return _unexplained_rad_s2; }

private:
	ObserverModel _model;
	Eigen::Matrix4d _effectiveness_inverse{Eigen::Matrix4d::Identity()};
	filters::LowPassFilter2p _force_filter, _torque_filter, _expected_alpha_filter;
	filters::LowPassFilter2p _expected_force_filter, _expected_torque_filter;  ///< the sensors' filters
	Eigen::Vector3d _unexplained_rad_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector4d _previous_rpm{Eigen::Vector4d::Zero()};
	bool _started{false};
	Eigen::Vector4d _loss_n{Eigen::Vector4d::Zero()};
	Eigen::Vector4d _index{Eigen::Vector4d::Zero()};
	Eigen::Vector4d _expected_n{Eigen::Vector4d::Zero()};

	void learn(const Eigen::Vector4d &raw_loss_n, double dt_s);
	static constexpr int kHistory = 4;  ///< bias snapshots over rollback_s
	BiasSettings _bias_settings{};
	Eigen::Vector4d _bias_n{Eigen::Vector4d::Zero()};
	std::array<Eigen::Vector4d, kHistory> _bias_history{};
	double _history_timer_s{0.0};
	double _frozen_s{0.0};  ///< time left before learning resumes after a suspicion
};

}  // namespace rfa::fdd
