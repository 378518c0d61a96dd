// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include <filters/LowPassFilter2p.hpp>

namespace
{

using rfa::filters::LowPassFilter2p;

double gain_at(double frequency_hz, double sample_hz, double cutoff_hz)
{
	LowPassFilter2p filter;
	filter.configure(sample_hz, cutoff_hz);
	filter.reset(Eigen::Vector3d::Zero());
	double peak = 0.0;

	for (int k = 0; k < 20000; k++) {
		const double y = filter.apply(Eigen::Vector3d::Constant(std::sin(2 * M_PI * frequency_hz * k / sample_hz))).x();

		if (k > 10000) {
			peak = std::max(peak, std::abs(y));
		}
	}

	return peak;
}

TEST(LowPassFilter2p, ButterworthResponse)
{
	EXPECT_NEAR(gain_at(0.5, 1000, 50), 1.0, 0.01) << "pass band";
	EXPECT_NEAR(gain_at(50, 1000, 50), std::sqrt(0.5), 0.02) << "-3 dB at the cutoff";
	EXPECT_LT(gain_at(400, 1000, 50), 0.02) << "stop band";
	EXPECT_FALSE(LowPassFilter2p::valid(333, 200)) << "above Nyquist";
}

TEST(LowPassFilter2p, CutoffChangeWhileRunningContinuesFromTheLastOutput)
{
	LowPassFilter2p filter;
	filter.configure(1000, 50);
	filter.reset(Eigen::Vector3d::Constant(2.0));
	Eigen::Vector3d y = Eigen::Vector3d::Zero();

	for (int k = 0; k < 10; k++) {
		y = filter.apply(Eigen::Vector3d::Constant(3.0));  // part way through a step from 2 to 3
	}

	filter.change_cutoff(1000, 10);
	const Eigen::Vector3d next = filter.apply(Eigen::Vector3d::Constant(3.0));
	EXPECT_GE(next.x(), y.x() - 1e-12) << "no jump back";
	EXPECT_LT(next.x() - y.x(), 0.05) << "and no jump ahead: the new, slower filter moves on slowly";
}

}  // namespace
