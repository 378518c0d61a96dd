// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace rfa::filters
{

/// Second-order Butterworth low-pass (bilinear transform, direct form II), per axis.
/// Trade-off: 2 poles give -40 dB/decade with a group delay of about 1/(2 pi fc) * sqrt(2).
class LowPassFilter2p
{
public:
	/// cutoff_hz must be positive and below sample_hz / 2 (see valid()).
	void configure(double sample_hz, double cutoff_hz);
	static bool valid(double sample_hz, double cutoff_hz) { return cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_hz; }

	/// Starts from a steady state at `value` (no start-up transient).
	void reset(const Eigen::Vector3d &value);
	Eigen::Vector3d apply(const Eigen::Vector3d &sample);

	/// A new cutoff while running: the delay states of direct form II belong to the old
	/// coefficients (keeping them makes the output jump), so the filter restarts from a steady
	/// state at its last output instead.
	void change_cutoff(double sample_hz, double cutoff_hz);

private:
	double _b0{1.0}, _b1{0.0}, _b2{0.0}, _a1{0.0}, _a2{0.0};
	Eigen::Vector3d _delay1{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _delay2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _output{Eigen::Vector3d::Zero()};
};

}  // namespace rfa::filters
