// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <dshot/DShot.hpp>
#include <processing/EscTelemetryDecoder.hpp>
#include <processing/ImuProcessor.hpp>

namespace
{

using rfa::sensors::EscTelemetryDecoder;
using rfa::sensors::ImuOutput;
using rfa::sensors::ImuProcessor;
using rfa::sensors::ImuProcessorParams;
using rfa::sensors::ImuReject;

TEST(ImuProcessor, RefusedSamplesAreCountedAndNeverPropagated)
{
	ImuProcessor imu;
	ImuOutput out{};
	const Eigen::Vector3d g(0, 0, 9.81);
	ASSERT_EQ(imu.update(3000, g, Eigen::Vector3d::Zero(), out), ImuReject::none);
	const double nan = std::numeric_limits<double>::quiet_NaN();

	ImuOutput untouched = out;
	EXPECT_EQ(imu.update(6000, Eigen::Vector3d(nan, 0, 9.81), Eigen::Vector3d::Zero(), out), ImuReject::not_finite);
	EXPECT_EQ(imu.update(6000, g, Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0), out), ImuReject::not_finite);
	EXPECT_EQ(imu.update(6000, Eigen::Vector3d(0, 0, 500), Eigen::Vector3d::Zero(), out), ImuReject::out_of_range);
	EXPECT_EQ(imu.update(6000, g, Eigen::Vector3d(40, 0, 0), out), ImuReject::out_of_range);
	EXPECT_EQ(imu.update(3000, g, Eigen::Vector3d::Zero(), out), ImuReject::not_newer);
	EXPECT_EQ(out.accel_m_s2, untouched.accel_m_s2) << "output untouched";
	EXPECT_EQ(imu.rejected_count(), 5u);

	ASSERT_EQ(imu.update(6000, g, Eigen::Vector3d::Zero(), out), ImuReject::none);
	EXPECT_NEAR(out.accel_m_s2.z(), 9.81, 1e-9) << "the filter state was not disturbed";
	EXPECT_TRUE(out.angular_acceleration_rad_s2.allFinite());
}

TEST(ImuProcessor, AngularAccelerationOfAGyroRamp)
{
	ImuProcessor imu;
	ImuOutput out{};
	const double slope = 20.0;  // rad/s^2

	for (int k = 0; k < 1000; k++) {
		const double t = k * 0.003;
		imu.update(3000 + k * 3000, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d(0, 0, slope * t), out);
	}

	EXPECT_NEAR(out.angular_acceleration_rad_s2.z(), slope, 0.01 * slope);
	EXPECT_NEAR(out.angular_acceleration_rad_s2.x(), 0.0, 1e-9);
}

TEST(EscTelemetryDecoder, FourRotorsStoppedValueAndCorruptFrames)
{
	EscTelemetryDecoder decoder(14, 20000);
	const double speeds[4] = {14000, 9000, 0, 21000};

	for (int i = 0; i < 4; i++) {
		decoder.update(i, dshot::encode_rpm(speeds[i], 7), 1000);
	}

	for (int i = 0; i < 4; i++) {
		EXPECT_NEAR(decoder.rpm(i), speeds[i], 0.004 * speeds[i] + 1e-9) << i;
	}

	EXPECT_EQ(decoder.rpm(2), 0.0) << "stopped reads 0 rpm";
	EXPECT_EQ(decoder.online_mask(1000), 0x0F);

	decoder.update(0, dshot::encode_rpm(3000, 7) ^ 0x0001, 2000);  // CRC broken
	EXPECT_EQ(decoder.error_count(0), 1u);
	EXPECT_NEAR(decoder.rpm(0), 14000, 60) << "a corrupt word changes nothing";
	EXPECT_EQ(decoder.last_sample_us(0), 1000u);

	EXPECT_EQ(decoder.online_mask(21000), 0x0F);
	EXPECT_EQ(decoder.online_mask(21001), 0x00) << "timed out";
	decoder.update(3, dshot::encode_rpm(21000, 7), 21000);
	EXPECT_EQ(decoder.online_mask(21001), 0x08);
}


TEST(ImuProcessor, CutoffsChangeLiveWithoutARestartOfTheFilters)
{
	ImuProcessor imu;
	ImuOutput out{};
	const Eigen::Vector3d g(0, 0, 9.81);
	uint64_t t_us = 3000;

	for (int k = 0; k < 200; k++, t_us += 3000) {
		ASSERT_EQ(imu.update(t_us, g, Eigen::Vector3d::Zero(), out), ImuReject::none);
	}

	ImuProcessorParams lower = imu.params();
	lower.accel_cutoff_hz = 20.0;
	std::string reason;
	ASSERT_TRUE(imu.set_params(lower, &reason)) << reason;
	EXPECT_DOUBLE_EQ(imu.params().accel_cutoff_hz, 20.0);
	// A step after the change: the filter continues from its settled state (a restart would
	// start from the step itself and show it at once).
	ASSERT_EQ(imu.update(t_us, g + Eigen::Vector3d(0, 0, 10), Eigen::Vector3d::Zero(), out), ImuReject::none);
	EXPECT_LT(out.accel_m_s2.z(), 9.81 + 1.0);
	EXPECT_GT(out.accel_m_s2.z(), 9.81 - 1e-9);
}

TEST(ImuProcessor, RefusedParamsAreNamedAndChangeNothing)
{
	ImuProcessor imu;
	const ImuProcessorParams before = imu.params();
	std::string reason;

	ImuProcessorParams above_nyquist = before;
	above_nyquist.gyro_cutoff_hz = 200.0;  // 333 Hz IMU: Nyquist 166 Hz
	EXPECT_FALSE(imu.set_params(above_nyquist, &reason));
	EXPECT_EQ(reason, "every filter cutoff must be positive and below half the IMU rate");

	ImuProcessorParams other_rate = before;
	other_rate.sample_rate_hz = 500.0;
	EXPECT_FALSE(imu.set_params(other_rate, &reason));
	EXPECT_EQ(reason, "the IMU rate changes only at configure (start)");
	EXPECT_DOUBLE_EQ(imu.params().gyro_cutoff_hz, before.gyro_cutoff_hz);
	EXPECT_DOUBLE_EQ(imu.params().sample_rate_hz, before.sample_rate_hz);
}

TEST(EscTelemetryDecoder, AnyTimeoutKeepsAFreshAnswerOnline)
{
	// A timeout near the top of the clock must not wrap round to "timed out at once".
	const uint64_t forever = std::numeric_limits<uint64_t>::max();
	rfa::sensors::EscTelemetryDecoder decoder(14, forever);
	decoder.update(0, dshot::encode_rpm(10000, 7), 5000);
	EXPECT_EQ(decoder.online_mask(5000), 0x01);
	EXPECT_EQ(decoder.online_mask(forever), 0x01);
	decoder.configure(14, forever - 100);
	EXPECT_EQ(decoder.online_mask(6000), 0x01);
}

}  // namespace
