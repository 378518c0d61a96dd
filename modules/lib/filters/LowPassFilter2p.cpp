// SPDX-License-Identifier: MIT
#include "LowPassFilter2p.hpp"

namespace rfa::filters
{

void LowPassFilter2p::configure(double sample_hz, double cutoff_hz)
{
	const double ratio = sample_hz / cutoff_hz;
	const double c = std::tan(M_PI / ratio);
	const double q = 2.0 * std::cos(M_PI / 4.0);
	const double a0 = 1.0 + q * c + c * c;
	_b0 = c * c / a0;
	_b1 = 2.0 * _b0;
	_b2 = _b0;
	_a1 = 2.0 * (c * c - 1.0) / a0;
	_a2 = (1.0 - q * c + c * c) / a0;
}

void LowPassFilter2p::reset(const Eigen::Vector3d &value)
{
	const Eigen::Vector3d state = value / (_b0 + _b1 + _b2);
	_delay1 = state;
	_delay2 = state;
	_output = value;
}

void LowPassFilter2p::change_cutoff(double sample_hz, double cutoff_hz)
{
	configure(sample_hz, cutoff_hz);
	reset(_output);
}

Eigen::Vector3d LowPassFilter2p::apply(const Eigen::Vector3d &sample)
{
	const Eigen::Vector3d delay0 = sample - _delay1 * _a1 - _delay2 * _a2;
	const Eigen::Vector3d output = delay0 * _b0 + _delay1 * _b1 + _delay2 * _b2;
	_delay2 = _delay1;
	_delay1 = delay0;
	_output = output;
	return output;
}

}  // namespace rfa::filters
