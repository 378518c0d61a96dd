// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include <timing/SampleTiming.hpp>

namespace
{

using rfa::timing::clamped_dt_s;
using rfa::timing::DtLimits;
using rfa::timing::fresh;

constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();

TEST(Fresh, AgeUpToTheLimitIsFreshOneMicrosecondMoreIsNot)
{
	EXPECT_TRUE(fresh(1'000'000, 1'050'000, 50'000));
	EXPECT_FALSE(fresh(1'000'000, 1'050'001, 50'000));
	EXPECT_TRUE(fresh(1'000'000, 1'000'000, 0)) << "a sample of this instant with no age allowed";
	EXPECT_FALSE(fresh(1'000'000, 1'000'001, 0));
}

TEST(Fresh, NeverPublishedIsNeverFresh)
{
	EXPECT_FALSE(fresh(0, 0, 50'000));
	EXPECT_FALSE(fresh(0, 10, kMax));
}

TEST(Fresh, StampAheadOfNowIsFresh)
{
	EXPECT_TRUE(fresh(2'000'000, 1'000'000, 0));
	EXPECT_TRUE(fresh(kMax, 1, 0)) << "no overflow in stamp + age";
}

TEST(Fresh, ExtremeValuesDoNotWrap)
{
	EXPECT_TRUE(fresh(1, kMax, kMax));
	EXPECT_FALSE(fresh(1, kMax, kMax - 2));
	EXPECT_TRUE(fresh(kMax - 10, kMax, 10));
}

TEST(ClampedDt, MeasuredStepWithinLimitsIsExact)
{
	const DtLimits limits{0.005, 0.001, 0.02};
	ASSERT_TRUE(limits.valid());
	EXPECT_DOUBLE_EQ(clamped_dt_s(1'000'000, 1'005'000, limits), 0.005);
	EXPECT_DOUBLE_EQ(clamped_dt_s(1'000'000, 1'012'345, limits), 0.012345);
}

TEST(ClampedDt, StepsOutsideTheLimitsAreClamped)
{
	const DtLimits limits{0.005, 0.001, 0.02};
	EXPECT_DOUBLE_EQ(clamped_dt_s(1'000'000, 1'000'100, limits), 0.001) << "a burst of runs";
	EXPECT_DOUBLE_EQ(clamped_dt_s(1'000'000, 3'000'000, limits), 0.02) << "a stall of 2 s";
	EXPECT_DOUBLE_EQ(clamped_dt_s(1, kMax, limits), 0.02);
}

TEST(ClampedDt, FirstRunAndTimeNotAdvancingGiveTheNominalStep)
{
	const DtLimits limits{0.005, 0.001, 0.02};
	EXPECT_DOUBLE_EQ(clamped_dt_s(0, 1'000'000, limits), 0.005) << "no previous run";
	EXPECT_DOUBLE_EQ(clamped_dt_s(1'000'000, 1'000'000, limits), 0.005) << "same instant";
	EXPECT_DOUBLE_EQ(clamped_dt_s(2'000'000, 1'000'000, limits), 0.005) << "time went backwards";
}

TEST(DtLimits, InvariantsAreChecked)
{
	EXPECT_TRUE((DtLimits{0.005, 0.001, 0.02}.valid()));
	EXPECT_FALSE((DtLimits{0.005, 0.0, 0.02}.valid())) << "zero minimum";
	EXPECT_FALSE((DtLimits{0.03, 0.001, 0.02}.valid())) << "nominal above max";
	EXPECT_FALSE((DtLimits{0.0005, 0.001, 0.02}.valid())) << "nominal below min";
}

}  // namespace
