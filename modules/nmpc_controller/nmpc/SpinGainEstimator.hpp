// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <Eigen/Core>

namespace rfa::nmpc
{

/// Settings of the spin-gain estimate (NMPC_SPIN_*).
struct SpinGainSettings {
	double forgetting_time_s{2.0};   ///< the recursive least squares forget older samples over this
	double slope_max_n_m_s{0.02};    ///< bound on the learnt gain (the rotors' momentum is 0.025 N m s)
	double prior_std_n_m_s{0.01};    ///< how far from the model the gain is believed to be at first
	double apply_std_n_m_s{0.002};   ///< the gain is flown once its standard deviation is below this
	double noise_std_n_m{0.01};      ///< a single sample's torque noise (gyro noise through I / dt)

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const;
};

/// On three rotors the torque along the line joining the two rotors beside the lost one (b) comes
/// only from the gyroscopic torque of the body rate across the spin, w_perp = b_x w_y - b_y w_x:
/// tau_b = P w_perp, P = (I_zz - I_xx) w_z + h_z. The two terms nearly cancel (the rotors' momentum
/// opposes the spin), so the model's P is off by as much as P itself when the inertias are off by
/// 10 % and the rotor inertia by 20 %, and may have the wrong sign: the relaxed hover's cone, held
/// against the model's P, then grows without end. The disturbance observer's single-sample torque
/// (the model's gain K w_xy added back) is tau_b = c + s w_perp: the constant torque c and the gain
/// error s, fitted by recursive least squares with forgetting while the cone builds up (the rates
/// change). The learnt gain K = s b [-b_y, b_x] goes into the prediction model (torque += K w_xy),
/// so that the observer's constant and the relaxed hover both rest on the airframe's own gain.
/// Fixed size, no allocation.
class SpinGainEstimator
{
public:
	bool configure(const SpinGainSettings &settings);
	const SpinGainSettings &settings() const { return _settings; }

	/// No failure, or a new one: forget everything, K = 0; `failed_rotor` -1 stops learning.
	void start(int failed_rotor);

	/// One accepted sample of the observer: its single-sample torque estimate [N m] (body frame,
	/// computed with the current K in the model), the body rates [rad/s], `dt_s` since the last one.
	/// Non-finite input or no failure changes nothing.
	void update(double dt_s, const Eigen::Vector3d &raw_torque_n_m, const Eigen::Vector3d &rate_rad_s);

	/// The gain flown [N m s] (0 until the estimate is certain enough), and as the model's matrix.
	double gain_n_m_s() const { return _applied; }
	Eigen::Matrix2d rate_torque_n_m_s() const;
	/// The current fit: constant torque along b [N m], gain, and the gain's standard deviation.
	double constant_n_m() const { return _theta[0]; }
	double fitted_gain_n_m_s() const { return _theta[1]; }
	double gain_std_n_m_s() const;

private:
	SpinGainSettings _settings{};
	int _failed_rotor{-1};
	Eigen::Vector2d _axis{Eigen::Vector2d::Zero()};  ///< b
	Eigen::Vector2d _theta{Eigen::Vector2d::Zero()};
	Eigen::Matrix2d _covariance{Eigen::Matrix2d::Zero()};
	double _applied{0.0};
};

}  // namespace rfa::nmpc
