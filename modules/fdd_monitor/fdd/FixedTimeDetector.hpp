// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "DetectionTypes.hpp"
#include "ThrustLossObserver.hpp"

namespace rfa::fdd
{

struct FixedTimeSettings {
	double bandwidth_rad_s{25.0};   ///< observer gains from this (linear part: poles at -bandwidth)
	double alpha{0.8};              ///< exponent below 1 of the correction (beta = 2 - alpha above)
	double loss_threshold{0.8};     ///< lost fraction of the commanded thrust
	double confirm_s{0.02};
	double force_cutoff_hz{15.0};   ///< low-pass of the force channel
	double motor_time_constant_s{0.030};
	double min_command_thrust_n{0.3};

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const
	{
		const auto fail = [reason](const char *why) {
			if (reason != nullptr) {
				*reason = why;
			}

			return false;
		};

		if (!(bandwidth_rad_s > 0.0)) {
			return fail("the observer bandwidth must be positive");
		}

		if (!(alpha > 0.5 && alpha < 1.0)) {
			return fail("the fixed-time exponent must be in (0.5, 1)");
		}

		if (!(loss_threshold > 0.0 && loss_threshold <= 1.0)) {
			return fail("the loss threshold must be in (0, 1]");
		}

		if (!(confirm_s >= 0.0 && force_cutoff_hz > 0.0 && motor_time_constant_s > 0.0)) {
			return fail("confirmation window, force cutoff and motor time constant must be positive");
		}

		return true;
	}
};

/// The FixedA baseline of the paper's benchmark: a fixed-time fault observer (Yu et al., JGCD 2023)
/// feeding the same NMPC. The original equations are not available here; this is reconstructed from
/// the stated method. Per body axis, an observer of the angular rate driven by the *commanded*
/// rotor thrusts (through the motor lag) estimates the lumped fault angular acceleration d:
///   e = w - w_hat
///   w_hat' = f(w, T_cmd) + d_hat + k1 sig^a(e) + k2 sig^b(e)
///   d_hat' = k3 sig^(2a-1)(e) + k4 sig^(2b-1)(e),   sig^p(e) = |e|^p sign(e), a < 1 < b = 2 - a,
/// whose two power terms give convergence within a time bounded independently of the initial error
/// (the fixed-time property). The force channel compares the commanded collective thrust with the
/// measured specific force. The thrust, roll and pitch rows of M_t then give each rotor's loss t*_i
/// (yaw left out, see update()), and a rotor whose t*_i exceeds loss_threshold of its commanded
/// thrust for confirm_s has failed. It reads no rotor-speed telemetry, so it cannot tell a motor
/// from a propeller: it reports "motor failed".
class FixedTimeDetector final : public RotorFailureDetector
{
public:
	bool configure(const FixedTimeSettings &settings, const ObserverModel &model, double sample_hz);
	void reset() override;
	bool update(const DetectorInput &input) override;

	const std::array<RotorReport, 4> &rotors() const override { return _rotors; }
	int failed_rotor() const override { return _failed_rotor; }
	uint32_t rejected_samples() const override { return _rejected; }

	/// Estimated fault angular acceleration [rad/s^2] (for tests).
	const Eigen::Vector3d &fault_estimate() const { return _d_hat; }

private:
	FixedTimeSettings _settings;
	ObserverModel _model;
	double _dt_s{0.005};
	filters::LowPassFilter2p _force_filter;
	bool _started{false};
	Eigen::Vector3d _w_hat{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _d_hat{Eigen::Vector3d::Zero()};
	Eigen::Vector4d _lagged_thrust_n{Eigen::Vector4d::Zero()};
	std::array<RotorReport, 4> _rotors{};
	std::array<double, 4> _timer_s{};
	int _failed_rotor{-1};
	uint32_t _rejected{0};
};

}  // namespace rfa::fdd
