// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "DetectionTypes.hpp"
#include "ThrustLossObserver.hpp"

namespace rfa::fdd
{

/// Thresholds and windows (FDD_* parameters; defaults from the paper where it gives them).
struct DetectorSettings {
	double motor_index_threshold{0.2};     ///< gamma_M: M_i = measured / expected speed at or below this
	double motor_min_command_rpm{3000.0};  ///< M_i is evaluated only above this command
	double motor_confirm_s{0.01};
	/// M_i at or below this for response_confirm_s: a freewheeling motor coasts down slowly while
	/// its command rises, long before it reaches gamma_M.
	double response_threshold{0.8};
	double response_confirm_s{0.02};
	double propeller_threshold{0.8};       ///< gamma_P
	double propeller_confirm_s{0.02};
	double degraded_threshold{0.25};       ///< a partial loss: P_i above this for degraded_confirm_s
	double degraded_confirm_s{0.3};
	/// A propeller loss is one rotor's: every other rotor's estimated thrust loss stays within this
	/// fraction of it (1: no such test). A model error in the yaw torque (kappa_t, I_zz, rotor
	/// inertia) maps onto all four rotors alike, and on a rotor turning slowly in a yaw step it
	/// reads as a lost propeller.
	double propeller_isolation{0.5};
	/// A rotor expected to lift less than this at its measured speed is not judged: its loss
	/// fraction is then mostly the model's error (in a 180 deg yaw step the pair spun down to idle
	/// reads as lost: the rotor inertia's reaction, 20 % off, is ten times kappa_t T). A rotor whose
	/// propeller goes is commanded up at once, and judged then.
	double propeller_min_thrust_n{1.4};
	double observer_cutoff_hz{15.0};
	/// The propeller observer learns the airframe's constant residual over this in steady flight
	/// (ThrustLossObserver's BiasSettings; 0: not learnt); changes only at configure.
	double bias_time_constant_s{3.0};
	double takeoff_angular_threshold_rad_s2{9.0};  ///< gamma_Q for alpha_x, alpha_y (at least)
	/// gamma_Q is also at least this fraction of the angular acceleration a rotor lost at the
	/// rotors' mean thrust would cause: a CoG offset tips the airframe with the thrust too (5 mm
	/// makes 45 % of a lost rotor on the reference airframe), and is no failure (0: absolute only).
	double takeoff_relative_threshold{0.5};
	/// gamma_Q for the horizontal acceleration: 6 m/s^2 is a 31 deg tilt, beyond a healthy
	/// liftoff in gusts with a CoG offset and the rotors' vibration in the accelerometer.
	double takeoff_acceleration_threshold_m_s2{6.0};
	double takeoff_confirm_s{0.004};
	double motor_time_constant_s{0.030};
	/// A healthy motor's time constant lies within [sigma / k, sigma * k]: the expected speed is the
	/// slowest such motor's (1: exactly the model's sigma).
	double motor_time_constant_tolerance{1.0};
	double rpm_max{25000.0};

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const;
};

/// The composite detector of the paper (Section IV-B): the motor index for motor failures, the
/// thrust/torque observer for propeller failures and partial losses, and the takeoff index while
/// taking off; plus the motor response for motors that coast instead of stopping. A detection is
/// latched until reset() (the module resets on disarm and on `fdd reset`). After the first failed
/// rotor nothing more is diagnosed: the airframe then spins on purpose, where the observer's
/// assumptions stop holding, and the controller flies on three rotors whatever else happens.
class FailureDetector final : public RotorFailureDetector
{
public:
	bool configure(const DetectorSettings &settings, const ObserverModel &model, double sample_hz);
	void reset() override;
	bool update(const DetectorInput &input) override;

	/// New thresholds and windows from the next update on, keeping the state (latched detections,
	/// filters, timers): for parameter changes in flight. Refused, changing nothing, when invalid
	/// or when the observer cutoff differs (its filters are built by configure()).
	bool set_thresholds(const DetectorSettings &settings, std::string *reason = nullptr);
	const DetectorSettings &settings() const { return _settings; }

	const std::array<RotorReport, 4> &rotors() const override { return _rotors; }
	int failed_rotor() const override { return _failed_rotor; }
	uint32_t rejected_samples() const override { return _rejected; }

private:
	// The phases of update(), in order.
	bool accept(const DetectorInput &in);  ///< finite, normalisable input; counts the rejected
	void update_motor_indices(const DetectorInput &in, const Eigen::Vector4d &command_rpm);
	void update_observer(const DetectorInput &in, const Eigen::Matrix3d &R);
	bool detect_motor_stop(int rotor, const DetectorInput &in, double command_rpm);  ///< M_i <= gamma_M
	bool detect_motor_coasting(int rotor, const DetectorInput &in);                 ///< M_i <= response threshold
	bool detect_propeller_loss(int rotor, const DetectorInput &in, bool airborne);  ///< P_i > gamma_P
	void detect_partial_loss(int rotor, const DetectorInput &in, bool airborne);    ///< P_i > degraded threshold
	bool isolated_loss(int i) const;  ///< rotor i's estimated loss is the only large one
	bool detect_takeoff_failure(const DetectorInput &in, const Eigen::Matrix3d &R); ///< the takeoff index Q_i

	void latch(int rotor, RotorState state, Detector detector, uint64_t time_us);
	bool confirmed(double &timer_s, bool condition, double confirm_s) const;

	DetectorSettings _settings;
	ThrustLossObserver _observer;
	Eigen::Vector2d _arm_over_inertia{Eigen::Vector2d::Zero()};  ///< a / I_xx, a / I_yy [1/(kg m)]
	double _dt_s{0.005};
	std::array<RotorReport, 4> _rotors{};
	Eigen::Vector4d _modelled_rpm{Eigen::Vector4d::Zero()};
	std::array<double, 4> _motor_timer_s{}, _response_timer_s{}, _propeller_timer_s{}, _degraded_timer_s{};
	std::array<double, 4> _takeoff_timer_s{};
	bool _climbing{false};  ///< in the takeoff phase and clear of the ground
	double _takeoff_start_z_m{0.0};
	bool _takeoff_start_known{false};
	int _failed_rotor{-1};
	uint32_t _rejected{0};
};

}  // namespace rfa::fdd
