// SPDX-License-Identifier: MIT
// The spin-gain fit: the gyroscopic gain across the spin and the constant torque recovered from
// noisy single-sample torques while the rates change, nothing flown without excitation, and the
// learnt gain as the model's torque per rate along the unheld axis only.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <nmpc/SpinGainEstimator.hpp>
#include <vehicle_model/RelaxedHover.hpp>

namespace
{

using namespace rfa::nmpc;

/// The rates across the spin that make `w_perp` along rotor `failed`'s unheld axis b, plus some along b.
Eigen::Vector3d rates(int failed, double w_perp, double along_b)
{
	const Eigen::Vector2d b = rfa::unheld_torque_axis(failed);
	const Eigen::Vector2d across(-b.y(), b.x());  // w_perp = b_x w_y - b_y w_x = across . w
	const Eigen::Vector2d w = across * w_perp + b * along_b;
	return {w.x(), w.y(), 11.0};
}

TEST(SpinGainEstimator, RecoversTheGainAndTheConstantWhileTheConeBuildsUp)
{
	for (int failed = 0; failed < 4; failed++) {
		SpinGainEstimator estimator;
		ASSERT_TRUE(estimator.configure({}));
		estimator.start(failed);
		const Eigen::Vector2d b = rfa::unheld_torque_axis(failed);
		const double constant = 0.02, gain = -0.006;  // N m, N m s
		std::mt19937 rng(failed);
		std::normal_distribution<double> noise(0.0, 0.01);

		// 1.5 s at 250 Hz: the cone grows to 4 rad/s across the spin and nutates.
		for (int k = 0; k < 375; k++) {
			const double t = k * 0.004;
			const double w_perp = 4.0 * (1.0 - std::exp(-t / 0.4)) + 0.8 * std::sin(11.0 * t);
			const Eigen::Vector3d w = rates(failed, w_perp, 0.5 * std::cos(11.0 * t));
			// The observer's sample with the gain flown so far in its model: c + (s - s_flown) w_perp along b.
			const double along_b = constant + (gain - estimator.gain_n_m_s()) * w_perp + noise(rng);
			Eigen::Vector3d raw = Eigen::Vector3d::Zero();
			raw.head<2>() = b * along_b + Eigen::Vector2d(-b.y(), b.x()) * 0.03;  // across b: not the fit's
			estimator.update(0.004, raw, w);
		}

		// 0.01 N m of noise per sample (gyro noise through I / dt): the gain within 20 % after 1.5 s,
		// where the model's may be off by all of it.
		EXPECT_NEAR(estimator.fitted_gain_n_m_s(), gain, 0.0012) << "rotor " << failed;
		EXPECT_NEAR(estimator.gain_n_m_s(), gain, 0.0012) << "rotor " << failed;
		EXPECT_NEAR(estimator.constant_n_m(), constant, 0.004) << "rotor " << failed;
		// The model's extra torque K w is s w_perp along b, nothing across it.
		const Eigen::Vector3d w = rates(failed, 2.0, 1.0);
		const Eigen::Vector2d torque = estimator.rate_torque_n_m_s() * w.head<2>();
		EXPECT_NEAR(torque.dot(b), estimator.gain_n_m_s() * 2.0, 1e-12);
		EXPECT_NEAR(torque.dot(Eigen::Vector2d(-b.y(), b.x())), 0.0, 1e-12);
	}
}

TEST(SpinGainEstimator, NothingIsFlownWithoutExcitation)
{
	SpinGainEstimator estimator;
	ASSERT_TRUE(estimator.configure({}));
	estimator.start(0);
	std::mt19937 rng(3);
	std::normal_distribution<double> noise(0.0, 0.01);

	// A steady cone: the gain and the constant cannot be told apart, for 20 s.
	for (int k = 0; k < 5000; k++) {
		Eigen::Vector3d raw = Eigen::Vector3d::Zero();
		raw.head<2>() = rfa::unheld_torque_axis(0) * (0.02 + noise(rng));
		estimator.update(0.004, raw, rates(0, 3.0, 0.0));
	}

	EXPECT_EQ(estimator.gain_n_m_s(), 0.0);
	EXPECT_GT(estimator.gain_std_n_m_s(), estimator.settings().apply_std_n_m_s);
	EXPECT_TRUE(estimator.rate_torque_n_m_s().isZero());
}

TEST(SpinGainEstimator, BadInputAndNoFailureChangeNothing)
{
	SpinGainEstimator estimator;
	ASSERT_TRUE(estimator.configure({}));
	const double std_before = estimator.gain_std_n_m_s();
	estimator.update(0.004, Eigen::Vector3d(0.1, 0.1, 0.0), rates(0, 3.0, 0.0));  // no failure: no fit
	EXPECT_EQ(estimator.fitted_gain_n_m_s(), 0.0);
	estimator.start(2);
	estimator.update(0.004, Eigen::Vector3d(std::nan(""), 0.0, 0.0), rates(2, 3.0, 0.0));
	estimator.update(-1.0, Eigen::Vector3d(0.1, 0.0, 0.0), rates(2, 3.0, 0.0));
	estimator.update(0.004, Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(INFINITY, 0.0, 0.0));
	EXPECT_EQ(estimator.fitted_gain_n_m_s(), 0.0);
	EXPECT_EQ(estimator.constant_n_m(), 0.0);
	EXPECT_EQ(estimator.gain_std_n_m_s(), std_before);
	SpinGainSettings bad;
	bad.forgetting_time_s = 0.0;
	EXPECT_FALSE(estimator.configure(bad));
	EXPECT_EQ(estimator.settings().forgetting_time_s, SpinGainSettings{}.forgetting_time_s);
}

}  // namespace
