// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <inertial/InertialOdometry.hpp>

using rfa::inertial::InertialOdometry;
using rfa::inertial::InertialOdometrySettings;

namespace
{

constexpr double kGravity = 9.81;
constexpr double kImuDt_s = 0.003;  // 333 Hz

/// A vehicle flying a smooth figure (position analytic, attitude integrated from a body rate),
/// measured by an IMU with constant biases and white noise, and by a delayed odometry source.
struct Flight {
	double spin_rad_s{0.0};
	double amplitude_m{1.0};
	Eigen::Vector3d accel_bias_m_s2{0.05, -0.04, 0.08};
	Eigen::Vector3d gyro_bias_rad_s{0.004, -0.003, 0.002};
	Eigen::Vector3d lever_arm_m{0.0, 0.0, 0.0};
	double accel_noise_m_s2{0.02};
	double gyro_noise_rad_s{0.002};
	uint64_t odometry_interval_us{10000};
	uint64_t odometry_latency_us{20000};

	double t_s{0.0};
	Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
	std::mt19937_64 random{7};

	Eigen::Vector3d position(double t) const
	{
		return amplitude_m * Eigen::Vector3d(std::sin(0.5 * t), std::sin(0.3 * t), 0.3 * std::sin(0.7 * t)) + Eigen::Vector3d(0, 0, 2);
	}
	Eigen::Vector3d velocity(double t) const
	{
		return amplitude_m * Eigen::Vector3d(0.5 * std::cos(0.5 * t), 0.3 * std::cos(0.3 * t), 0.21 * std::cos(0.7 * t));
	}
	Eigen::Vector3d acceleration(double t) const
	{
		return amplitude_m * Eigen::Vector3d(-0.25 * std::sin(0.5 * t), -0.09 * std::sin(0.3 * t), -0.147 * std::sin(0.7 * t));
	}
	Eigen::Vector3d body_rate(double t) const
	{
		return Eigen::Vector3d(0.2 * std::sin(1.1 * t), 0.15 * std::cos(0.9 * t), spin_rad_s + 0.1 * std::sin(0.4 * t));
	}

	Eigen::Vector3d noise(double std)
	{
		std::normal_distribution<double> n(0.0, std);
		return Eigen::Vector3d(n(random), n(random), n(random));
	}

	/// Advances the truth by one IMU interval (fine steps) and measures at its end.
	void step(Eigen::Vector3d &accel, Eigen::Vector3d &gyro)
	{
		constexpr int kSubsteps = 30;
		const double h = kImuDt_s / kSubsteps;

		for (int i = 0; i < kSubsteps; i++) {
			const Eigen::Vector3d w = body_rate(t_s + 0.5 * h);
			attitude = (attitude * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * h, w.normalized()))).normalized();
			t_s += h;
		}

		const Eigen::Vector3d w = body_rate(t_s);
		const Eigen::Vector3d centripetal = w.cross(w.cross(lever_arm_m));
		accel = attitude.conjugate() * (acceleration(t_s) + Eigen::Vector3d(0, 0, kGravity)) + centripetal + accel_bias_m_s2
			+ noise(accel_noise_m_s2);
		gyro = w + gyro_bias_rad_s + noise(gyro_noise_rad_s);
	}
};

uint64_t us(double t_s)
{
	return static_cast<uint64_t>(std::llround(t_s * 1e6));
}

/// Flies `seconds` with odometry (or without), feeding the filter the way the module does.
/// Returns the largest position error over the last second flown.
struct Runner {
	Flight &flight;
	InertialOdometry &filter;
	std::vector<std::pair<double, Eigen::Quaterniond>> attitude_history{};

	void fly(double seconds, bool with_odometry)
	{
		const double end = flight.t_s + seconds;
		uint64_t next_odometry_us = us(flight.t_s);

		while (flight.t_s < end - 1e-9) {
			Eigen::Vector3d accel, gyro;
			flight.step(accel, gyro);
			const uint64_t now = us(flight.t_s);
			attitude_history.emplace_back(flight.t_s, flight.attitude);

			if (with_odometry && now >= next_odometry_us + flight.odometry_latency_us) {
				const double sample_t = next_odometry_us * 1e-6;
				filter.correct(next_odometry_us, flight.position(sample_t), flight.velocity(sample_t), attitude_at(sample_t));
				next_odometry_us += flight.odometry_interval_us;
			}

			filter.predict(now, kImuDt_s, accel, gyro);
		}
	}

	Eigen::Quaterniond attitude_at(double t) const
	{
		for (auto it = attitude_history.rbegin(); it != attitude_history.rend(); ++it) {
			if (it->first <= t + 1e-9) {
				return it->second;
			}
		}

		return attitude_history.front().second;
	}

	double position_error() const { return (filter.state().position_m - flight.position(flight.t_s)).norm(); }
	double velocity_error() const { return (filter.state().velocity_m_s - flight.velocity(flight.t_s)).norm(); }
	double attitude_error_rad() const { return filter.state().attitude.angularDistance(flight.attitude); }
};

void start(Runner &runner)
{
	runner.attitude_history.emplace_back(0.0, runner.flight.attitude);
	runner.filter.correct(0, runner.flight.position(0), runner.flight.velocity(0), runner.flight.attitude);
}

}  // namespace

TEST(InertialOdometry, LearnsTheBiasesWhileOdometryArrives)
{
	Flight flight;
	InertialOdometry filter;
	Runner runner{flight, filter};
	start(runner);
	runner.fly(60.0, true);

	EXPECT_LT((filter.gyro_bias_rad_s() - flight.gyro_bias_rad_s).norm(), 0.1 * flight.gyro_bias_rad_s.norm());
	EXPECT_LT((filter.accel_bias_m_s2() - flight.accel_bias_m_s2).norm(), 0.1 * flight.accel_bias_m_s2.norm());
	EXPECT_LT(runner.position_error(), 0.01);
	EXPECT_LT(runner.attitude_error_rad(), 0.002);
}

TEST(InertialOdometry, CarriesOnAloneForTenSecondsWithinDecimetres)
{
	Flight flight;
	InertialOdometry filter;
	Runner runner{flight, filter};
	start(runner);
	runner.fly(60.0, true);
	runner.fly(10.0, false);

	// A residual bias of 5 mm/s^2 alone is 0.25 m after 10 s: the learnt biases make this hold.
	EXPECT_LT(runner.position_error(), 0.25);
	EXPECT_LT(runner.velocity_error(), 0.05);
	EXPECT_LT(runner.attitude_error_rad(), 0.01);
	EXPECT_NEAR(filter.dead_reckoning_s(us(flight.t_s)), 10.0 + flight.odometry_latency_us * 1e-6, 0.02);
	EXPECT_TRUE(filter.valid(us(flight.t_s)));
}

TEST(InertialOdometry, WithoutBiasLearningTheSameFlightDriftsFarther)
{
	// The learnt biases are what keeps the previous test within decimetres.
	Flight flight;
	InertialOdometry filter;
	Runner runner{flight, filter};
	start(runner);
	runner.fly(0.5, true);
	runner.fly(10.0, false);
	EXPECT_GT(runner.position_error(), 1.0);
}

/// 30 s spinning at 11 rad/s with the IMU 1 cm and 2 cm off the centre of gravity (1.2 m/s^2 of
/// centripetal acceleration), then `alone_s` without odometry, the spin stopped for the last part
/// (on the ground after the landing). Returns the position error at the end.
double spin_then_alone(bool imu_position_known, double alone_s, double stopped_s, Runner **out = nullptr)
{
	static Flight flight;
	static InertialOdometry filter;
	static Runner runner{flight, filter};
	flight = Flight{};
	flight.spin_rad_s = 11.0;
	flight.amplitude_m = 0.3;
	flight.lever_arm_m = Eigen::Vector3d(0.01, 0.0, 0.02);
	// A horizontal body-frame bias averages out over each turn, so the spin leaves it unlearnt;
	// this flight has none, to isolate the centripetal term.
	flight.accel_bias_m_s2 = Eigen::Vector3d(0.0, 0.0, 0.08);
	InertialOdometrySettings settings;
	settings.imu_position_m = imu_position_known ? flight.lever_arm_m : Eigen::Vector3d::Zero();
	filter = InertialOdometry(settings);
	runner.attitude_history.clear();
	start(runner);
	runner.fly(30.0, true);
	runner.fly(alone_s - stopped_s, false);
	flight.spin_rad_s = 0.0;
	runner.fly(stopped_s, false);

	if (out != nullptr) {
		*out = &runner;
	}

	return runner.position_error();
}

TEST(InertialOdometry, SpinningAfterARotorFailureWithTheImuOffTheCentre)
{
	Runner *runner = nullptr;
	EXPECT_LT(spin_then_alone(true, 5.0, 0.0, &runner), 0.1);
	EXPECT_LT(runner->velocity_error(), 0.05);
	EXPECT_LT(runner->attitude_error_rad(), 0.01);
}

TEST(InertialOdometry, TheSpinStoppingLeavesNoCentripetalTermBehind)
{
	// Without the IMU position the centripetal term is partly learnt as "bias", which is wrong
	// the moment the spin stops: the reason the IMU position is a setting.
	const double known = spin_then_alone(true, 5.0, 3.0);
	const double unknown = spin_then_alone(false, 5.0, 3.0);
	EXPECT_LT(known, 0.25);
	EXPECT_GT(unknown, 3.0 * known);
}

TEST(InertialOdometry, OdometryBackAfterAnOutageReanchors)
{
	Flight flight;
	InertialOdometry filter;
	Runner runner{flight, filter};
	start(runner);
	runner.fly(0.5, true);
	runner.fly(10.0, false);
	ASSERT_GT(runner.position_error(), 1.0);
	runner.fly(0.2, true);
	EXPECT_LT(runner.position_error(), 0.05);
	EXPECT_LT(filter.dead_reckoning_s(us(flight.t_s)), 0.05);
}

TEST(InertialOdometry, InvalidAfterTheLongestDeadReckoning)
{
	InertialOdometrySettings settings;
	settings.max_dead_reckoning_s = 2.0;
	Flight flight;
	InertialOdometry filter(settings);
	Runner runner{flight, filter};
	start(runner);
	runner.fly(1.0, true);
	runner.fly(1.9, false);
	EXPECT_TRUE(filter.valid(us(flight.t_s)));
	runner.fly(0.2, false);
	EXPECT_FALSE(filter.valid(us(flight.t_s)));
}

TEST(InertialOdometry, RefusesBadInputAndChangesNothing)
{
	InertialOdometry filter;
	const double nan = std::numeric_limits<double>::quiet_NaN();
	const Eigen::Vector3d hover_accel(0, 0, kGravity);
	EXPECT_FALSE(filter.predict(1000, kImuDt_s, hover_accel, Eigen::Vector3d::Zero()));  // nothing to carry yet
	EXPECT_FALSE(filter.valid(1000));
	EXPECT_FALSE(filter.correct(0, Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));
	EXPECT_FALSE(filter.correct(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)));
	ASSERT_TRUE(filter.correct(0, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));

	const auto before = filter.state();
	EXPECT_FALSE(filter.predict(3000, kImuDt_s, Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero()));
	EXPECT_FALSE(filter.predict(3000, kImuDt_s, hover_accel, Eigen::Vector3d(0, INFINITY, 0)));
	EXPECT_FALSE(filter.predict(3000, 0.0, hover_accel, Eigen::Vector3d::Zero()));
	EXPECT_FALSE(filter.predict(3000, 0.5, hover_accel, Eigen::Vector3d::Zero()));
	EXPECT_FALSE(filter.predict(0, kImuDt_s, hover_accel, Eigen::Vector3d::Zero()));  // not forward in time
	EXPECT_FALSE(filter.correct(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));  // not newer
	EXPECT_EQ(filter.state().position_m, before.position_m);
	EXPECT_EQ(filter.state().time_us, before.time_us);

	// Hovering on the accelerometer alone stays where it is.
	for (uint64_t t = 3000; t <= 1000000; t += 3000) {
		ASSERT_TRUE(filter.predict(t, kImuDt_s, hover_accel, Eigen::Vector3d::Zero()));
	}

	EXPECT_NEAR((filter.state().position_m - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-9);
}

TEST(InertialOdometry, SettingsOutOfRangeAreRefused)
{
	InertialOdometrySettings settings;
	std::string reason;
	EXPECT_TRUE(settings.valid(&reason));
	settings.position_bandwidth_rad_s = 0.0;
	EXPECT_FALSE(settings.valid(&reason));
	EXPECT_NE(reason.find("position bandwidth"), std::string::npos);

	InertialOdometry filter;
	EXPECT_FALSE(filter.configure(settings));
	EXPECT_DOUBLE_EQ(filter.settings().position_bandwidth_rad_s, InertialOdometrySettings{}.position_bandwidth_rad_s);
	settings = {};
	settings.max_dead_reckoning_s = std::numeric_limits<double>::quiet_NaN();
	EXPECT_FALSE(settings.valid(&reason));
}
