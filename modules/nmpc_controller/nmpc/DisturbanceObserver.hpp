// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "QuadrotorModel.hpp"

namespace rfa::nmpc
{

/// Gains and bounds of the disturbance observer (NMPC_DOB_*).
struct DisturbanceObserverParams {
	double time_constant_s{0.5};  ///< low-pass of the innovation: noise std ~ m sigma_v / tau
	double force_max_n{3.0};      ///< per world axis
	double torque_max_n_m{0.1};   ///< per body axis
	/// Samples further apart than this (odometry gap) start a new interval instead of an update.
	double max_interval_s{0.05};
	/// Innovation accelerations beyond these are no disturbance a constant term should learn (a contact,
	/// an estimator jump): the sample only starts a new interval. Odometry noise makes ~4 m/s^2 and
	/// ~2 rad/s^2 per 4 ms sample; a lost rotor ~20 rad/s^2.
	double max_residual_m_s2{50.0};
	double max_residual_rad_s2{300.0};
	/// A sudden change: the torque innovation, low-passed over `change_time_constant_s`, beyond
	/// `change_torque_n_m` (a lost propeller makes 0.125 N m within a few ticks; odometry noise
	/// ~0.002 N m through this filter) holds the estimate for up to `change_hold_s`, so that it neither
	/// masks the failure from the detector nor learns the transient before the reconfiguration resets
	/// it. A change that persists beyond the hold is learnt as usual. Forces are left out: their
	/// noise through so short a filter (~0.4 N) would hold the estimate now and then, and each such
	/// skipped sample breaks the cancellation of successive samples' noise.
	double change_time_constant_s{0.03};
	double change_torque_n_m{0.04};
	/// A rotor whose measured thrust stays this far from its command through the same filter (a motor
	/// that lost its drive coasts down while its command rises) holds the estimate too: the model's
	/// yaw torque of that rotor is wrong then, and compensating it would change the other rotors'
	/// commands, which detectors that watch the commanded thrusts read as their failure. The motor
	/// lag makes up to ~1 N in brisk manoeuvres; a hold there only pauses learning.
	double actuator_gap_n{1.0};
	double change_hold_s{0.5};

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const;
};

/// What one update() did with its sample.
enum class DisturbanceUpdate {
	updated,       ///< the estimate moved
	anchored,      ///< first sample, after a reset or a gap: the next interval starts here
	held,          ///< not allowed to learn (on the ground, not flying): the interval moved on
	same_sample,   ///< no new sample: nothing changed
	not_finite,    ///< NaN or Inf somewhere, or no attitude: nothing changed
	outlier,       ///< innovation beyond the plausible: the interval moved on, the estimate did not
	sudden_change, ///< a large torque change or a rotor off its command: the estimate held for a while
};
const char *to_string(DisturbanceUpdate update);

/// Offset-free NMPC's disturbance estimate: the model's v' and w' plus a constant world-frame force
/// d_F and body-frame torque d_tau. Between successive measured states x_{k-1}, x_k (dt apart) the
/// model with the current estimate d^ predicts x^_k from x_{k-1} with the rotor thrusts actually
/// flown (the measured thrust states, their mean over the interval held), and the innovation
///   e_F = m (v_k - v^_k) / dt,   e_tau = I (w_k - w^_k) / dt
/// is what the disturbance did beyond d^. A first-order low-pass d^ += (dt / tau) e, clamped per
/// axis, settles where the disturbed model predicts the measurements, which is the model the NMPC
/// flies. Velocity noise sigma_v enters e as a difference of successive samples, so the filtered sum
/// telescopes: the estimate's noise is about m sigma_v / tau, not m sigma_v / dt. Fixed size, no
/// allocation, no exceptions.
class DisturbanceObserver
{
public:
	/// `model`'s own disturbance is ignored: the estimate starts from zero.
	bool configure(const ModelParams &model, const DisturbanceObserverParams &params);
	/// New gains and bounds, the estimate kept (clamped to the new bounds); refused if invalid.
	bool set_params(const DisturbanceObserverParams &params);
	const DisturbanceObserverParams &params() const { return _params; }

	/// Estimate to zero and no interval (arming).
	void reset();
	/// No interval: the next sample only anchors (the state source changed, estimate kept).
	void restart_interval() { _have_anchor = false; }

	/// Rotor `rotor` failed (-1: none): it lifts nothing whatever its telemetry reads. A change keeps
	/// the force and the roll and pitch torque (the same airframe), drops the yaw torque, and the
	/// next sample only anchors.
	void set_failed_rotor(int rotor);
	/// The learnt roll and pitch torque per body rate the prediction carries (SpinGainEstimator);
	/// ignored if not finite.
	void set_rate_torque(const Eigen::Matrix2d &rate_torque_n_m_s)
	{
		if (rate_torque_n_m_s.allFinite()) {
			_model.rate_torque_n_m_s = rate_torque_n_m_s;
		}
	}
	int failed_rotor() const { return _failed_rotor; }

	/// One measured state (thrust states: measured rotor thrusts [N]) at `sample_us` with the rotor
	/// thrusts commanded over the interval before it [N]; the estimate learns only if `learn`
	/// (flying, clear of the ground). A non-finite command skips the actuator check only.
	DisturbanceUpdate update(uint64_t sample_us, const StateVector &x, const InputVector &commanded_n, bool learn);
	/// The same without commands (no actuator check).
	DisturbanceUpdate update(uint64_t sample_us, const StateVector &x, bool learn)
	{
		return update(sample_us, x, InputVector::Constant(std::numeric_limits<double>::quiet_NaN()), learn);
	}

	const Eigen::Vector3d &force_n() const { return _force_n; }        ///< world frame
	const Eigen::Vector3d &torque_n_m() const { return _torque_n_m; }  ///< body frame
	/// Last accepted single-sample disturbance d^ + e (before the low-pass), for tests and logs.
	const Eigen::Vector3d &raw_force_n() const { return _raw_force_n; }
	const Eigen::Vector3d &raw_torque_n_m() const { return _raw_torque_n_m; }

private:
	void clamp_estimate();
	/// Tracks the innovation's short low-pass; true while a sudden change holds the estimate.
	bool sudden_change(double dt_s, const Eigen::Vector3d &torque_n_m, const Eigen::Vector4d &actuator_gap_n);

	ModelParams _model{};
	DisturbanceObserverParams _params{};
	int _failed_rotor{-1};
	bool _have_anchor{false};
	uint64_t _anchor_us{0};
	StateVector _anchor{StateVector::Zero()};
	Eigen::Vector3d _force_n{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _torque_n_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _raw_force_n{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _raw_torque_n_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _change_torque_n_m{Eigen::Vector3d::Zero()};  ///< torque innovation, short low-pass
	Eigen::Vector4d _actuator_gap_n{Eigen::Vector4d::Zero()};     ///< |command - thrust|, short low-pass
	double _change_held_s{0.0};  ///< how long the current sudden change has held the estimate
};

}  // namespace rfa::nmpc
