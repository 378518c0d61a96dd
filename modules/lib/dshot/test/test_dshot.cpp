// SPDX-License-Identifier: MIT
// Against the vectors of shared/reference/dshot.md.
#include <gtest/gtest.h>

#include <limits>

#include <dshot/DShot.hpp>

namespace
{

TEST(DShot, FrameVectors)
{
	struct Vector {
		uint16_t value;
		bool telemetry;
		uint16_t normal;
		uint16_t bidirectional;
	};
	const Vector vectors[] = {
		{0, false, 0x0000, 0x000F}, {48, false, 0x0606, 0x0609}, {1000, false, 0x7D0A, 0x7D05},
		{1046, true, 0x82D7, 0x82D8}, {2047, false, 0xFFEE, 0xFFE1}, {13, true, 0x01BA, 0x01B5},
	};

	for (const Vector &v : vectors) {
		EXPECT_EQ(dshot::encode_frame(v.value, v.telemetry, false), v.normal) << v.value;
		EXPECT_EQ(dshot::encode_frame(v.value, v.telemetry, true), v.bidirectional) << v.value;
		const auto decoded = dshot::decode_frame(v.bidirectional, true);
		ASSERT_TRUE(decoded);
		EXPECT_EQ(decoded->value, v.value);
		EXPECT_EQ(decoded->telemetry_request, v.telemetry);
		EXPECT_FALSE(dshot::decode_frame(v.bidirectional, false)) << "wrong CRC flavour";
		EXPECT_FALSE(dshot::decode_frame(v.bidirectional ^ 0x0100, true)) << "corrupted bit";
	}
}

TEST(DShot, TelemetryVectorsWithSevenPolePairs)
{
	struct Vector {
		double rpm;
		uint32_t period_us;
		uint16_t value12;
		uint16_t word;
		uint32_t gcr20;
	};
	const Vector vectors[] = {
		{30000, 286, 0x11E, 0x11E1, 0xDEDDB},
		{10000, 856, 0x3AC, 0x3ACA, 0x9ABCA},
		{1000, 8544, 0xB0B, 0xB0BF, 0x5E56F},
		{0, 0, 0xFFF, 0xFFF0, 0x7BDF9},
	};

	for (const Vector &v : vectors) {
		const uint16_t word = dshot::encode_rpm(v.rpm, 7);
		EXPECT_EQ(word, v.word) << v.rpm;
		EXPECT_EQ(dshot::gcr_encode(word), v.gcr20) << v.rpm;
		EXPECT_EQ(dshot::gcr_decode(v.gcr20), v.word);
		EXPECT_EQ(dshot::gcr_decode(dshot::line_decode(dshot::line_encode(v.gcr20))), v.word);
		EXPECT_EQ(dshot::line_decode(~dshot::line_encode(v.gcr20) & 0x1FFFFF), v.gcr20) << "polarity";

		const auto telemetry = dshot::decode_telemetry(v.word);
		ASSERT_TRUE(telemetry);
		EXPECT_EQ(telemetry->value12, v.value12);
		EXPECT_EQ(telemetry->period_us, v.period_us);
	}

	// Quantisation: about 0.4 % at 1000 rpm.
	const double rpm_1000 = dshot::telemetry_rpm(*dshot::decode_telemetry(0xB0BF), 7);
	EXPECT_NEAR(rpm_1000, 1003.2, 0.1);
}

TEST(DShot, StoppedReadsZeroNotOneHundredThirtyOneRpm)
{
	const auto stopped = dshot::decode_telemetry(0xFFF0);
	ASSERT_TRUE(stopped);
	EXPECT_TRUE(stopped->stopped);
	EXPECT_EQ(dshot::telemetry_rpm(*stopped, 7), 0.0);
	EXPECT_EQ(dshot::encode_rpm(10.0, 7), 0xFFF0) << "slower than the slowest period";
	EXPECT_EQ(dshot::encode_rpm(-5.0, 7), 0xFFF0);
}

TEST(DShot, CorruptedTelemetryIsRejected)
{
	EXPECT_FALSE(dshot::decode_telemetry(0x11E0));
	EXPECT_FALSE(dshot::gcr_decode(0x00000)) << "0 is not a GCR code";
}

TEST(DShot, RpmRoundTripWithinQuantisation)
{
	for (double rpm = 1500; rpm <= 30000; rpm += 250) {
		const double decoded = dshot::telemetry_rpm(*dshot::decode_telemetry(dshot::encode_rpm(rpm, 7)), 7);
		EXPECT_NEAR(decoded, rpm, rpm * 0.004) << rpm;
	}
}

TEST(DShot, FasterThanTheShortestPeriodIsNotStopped)
{
	// 7e8 eRPM is a period of 0.09 us: it rounds to 0, which the word would read as "stopped".
	const auto telemetry = dshot::decode_telemetry(dshot::encode_rpm(1e6, 700));
	ASSERT_TRUE(telemetry);
	EXPECT_FALSE(telemetry->stopped);
	EXPECT_EQ(telemetry->period_us, 1u) << "the shortest period the word holds";
	EXPECT_EQ(dshot::telemetry_rpm(*telemetry, 700), 60e6 / 700);
	EXPECT_FALSE(dshot::decode_telemetry(dshot::encode_rpm(std::numeric_limits<double>::infinity(), 7))->stopped);
}

}  // namespace
