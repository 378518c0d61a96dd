// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <string>

#include <flight/FlightStateMachine.hpp>

namespace rfa::commander
{
namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol_m = 1e-9;
constexpr uint64_t kStart_us = 10000000;  // 10 s after boot

/// A vehicle standing at (1, 2, 0) with fresh odometry, IMU and ESCs, and time that the test steps.
class FlightStateMachineTest : public ::testing::Test
{
protected:
	void SetUp() override
	{
		now_us = kStart_us;
		vehicle.position_m = Eigen::Vector3d(1.0, 2.0, 0.0);
		vehicle.velocity_m_s = Eigen::Vector3d::Zero();
		vehicle.yaw_rad = 0.3;
		vehicle.odometry_valid = true;
		refresh();
	}

	/// All inputs stamped now, as a healthy vehicle publishes them.
	void refresh()
	{
		vehicle.odometry_us = now_us;
		vehicle.imu_us = now_us;
		vehicle.esc_us = now_us;
		vehicle.esc_online_mask = 0x0F;
		vehicle.controller_us = now_us;
		vehicle.failure_detector_us = now_us;
		vehicle.inertial_us = now_us;
	}

	/// Advances time with the vehicle on its inputs' last values (refreshed) and runs update().
	void step(uint64_t dt_us)
	{
		now_us += dt_us;
		refresh();
		fsm.update(vehicle, now_us);
	}

	Refusal send(const FlightCommand &command) { return fsm.handle(command, vehicle, now_us); }

	void expect_state(ArmingState arming, FlightPhase phase, NavState nav)
	{
		EXPECT_EQ(fsm.status().arming, arming);
		EXPECT_EQ(fsm.status().phase, phase);
		EXPECT_EQ(fsm.status().nav, nav);
	}

	void arm() { ASSERT_EQ(send(FlightCommand::arm()), Refusal::none); }

	/// Armed, in the takeoff phase, climbing to `altitude_m`.
	void start_takeoff(double altitude_m = 1.5)
	{
		arm();
		ASSERT_EQ(send(FlightCommand::takeoff(altitude_m)), Refusal::none);
	}

	/// Takeoff finished (the vehicle followed its curve exactly): flying, holding.
	void fly(double altitude_m = 1.5)
	{
		start_takeoff(altitude_m);
		const uint64_t duration_us = static_cast<uint64_t>(std::ceil(fsm.curve()->duration_s() * 1e6));
		vehicle.position_m.z() = altitude_m;
		step(duration_us);
		ASSERT_EQ(fsm.status().phase, FlightPhase::flying);
	}

	/// Flying, then `land`.
	void start_landing()
	{
		fly();
		ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
	}

	Eigen::Vector3d curve_position(uint64_t at_us) const
	{
		return fsm.curve()->at((at_us - fsm.curve_start_us()) * 1e-6).position;
	}

	Eigen::Vector3d curve_end() const { return fsm.curve()->at(fsm.curve()->duration_s() + 1.0).position; }

	FlightStateMachine fsm;
	VehicleInputs vehicle;
	uint64_t now_us{0};
};

// --- initial state, names ---------------------------------------------------------------------

TEST_F(FlightStateMachineTest, StartsDisarmedLandedIdleWithoutCurve)
{
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_FALSE(fsm.status().failsafe);
	EXPECT_EQ(fsm.status().armed_time_us, 0u);
	EXPECT_EQ(fsm.curve(), nullptr);
	EXPECT_EQ(fsm.curve_generation(), 0u);
	// Without a curve the reference is the vehicle.
	EXPECT_TRUE(fsm.reference_position(vehicle, now_us).isApprox(vehicle.position_m));
}

TEST_F(FlightStateMachineTest, RefusalTextsAreTheShellsReasons)
{
	EXPECT_STREQ(to_string(Refusal::none), "");
	EXPECT_STREQ(to_string(Refusal::no_odometry), "no valid odometry");
	EXPECT_STREQ(to_string(Refusal::no_imu), "no IMU data");
	EXPECT_STREQ(to_string(Refusal::esc_offline), "an ESC is offline");
	EXPECT_STREQ(to_string(Refusal::not_armed), "not armed");
	EXPECT_STREQ(to_string(Refusal::not_landed), "not landed");
	EXPECT_STREQ(to_string(Refusal::bad_argument), "bad argument");
	EXPECT_STREQ(to_string(Refusal::already_armed), "already armed");
	EXPECT_STREQ(to_string(Refusal::not_flying), "not flying");
	EXPECT_STREQ(to_string(static_cast<Refusal>(200)), "");
	EXPECT_STREQ(to_string(FlightPhase::landing), "landing");
	EXPECT_STREQ(to_string(NavState::goto_position), "goto");
	EXPECT_STREQ(to_string(NavState::trajectory), "trajectory");
	EXPECT_STREQ(to_string(static_cast<NavState>(9)), "?");
	EXPECT_STREQ(to_string(ArmingState::armed), "armed");
}

// --- arming ------------------------------------------------------------------------------------

TEST_F(FlightStateMachineTest, ArmRefusedWithoutOdometry)
{
	vehicle.odometry_us = 0;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_odometry);
	refresh();
	vehicle.odometry_valid = false;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_odometry);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.curve(), nullptr);
}

TEST_F(FlightStateMachineTest, ArmRefusedWithStaleOdometryAtTheAgeLimit)
{
	const uint64_t max_age_us = fsm.settings().prearm_max_age_us;
	vehicle.odometry_us = now_us - max_age_us - 1;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_odometry);
	vehicle.odometry_us = now_us - max_age_us;  // exactly the limit is still fresh
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::none);
}

TEST_F(FlightStateMachineTest, ArmRefusedWithoutImu)
{
	vehicle.imu_us = 0;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_imu);
	vehicle.imu_us = now_us - fsm.settings().prearm_max_age_us - 1;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_imu);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, ArmRefusedWithAnEscOfflineOrStale)
{
	for (uint8_t mask : {0x0E, 0x0D, 0x0B, 0x07, 0x00}) {
		vehicle.esc_online_mask = mask;
		EXPECT_EQ(send(FlightCommand::arm()), Refusal::esc_offline) << int(mask);
	}

	vehicle.esc_online_mask = 0x0F;
	vehicle.esc_us = 0;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::esc_offline);
	vehicle.esc_us = now_us - fsm.settings().prearm_max_age_us - 1;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::esc_offline);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, ArmRefusedWithAFlightCriticalModuleStopped)
{
	// What each publishes at its rate on the ground too: stale means the module is not running.
	struct Case {
		uint64_t VehicleInputs::*stamp;
		Refusal refusal;
	};

	for (const Case &c : {Case{&VehicleInputs::controller_us, Refusal::no_controller},
			      Case{&VehicleInputs::failure_detector_us, Refusal::no_failure_detector},
			      Case{&VehicleInputs::inertial_us, Refusal::no_inertial_odometry}}) {
		SetUp();
		fsm = FlightStateMachine();
		vehicle.*c.stamp = now_us - fsm.settings().prearm_max_age_us - 1;
		EXPECT_EQ(send(FlightCommand::arm()), c.refusal);
		EXPECT_FALSE(fsm.status().armed());
		EXPECT_NE(std::string(to_string(c.refusal)), "");
		vehicle.*c.stamp = 0;
		EXPECT_EQ(send(FlightCommand::arm()), c.refusal) << "never published";
	}
}

TEST_F(FlightStateMachineTest, ArmChecksOdometryThenImuThenEscs)
{
	vehicle.odometry_us = vehicle.imu_us = vehicle.esc_us = 0;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_odometry);
	vehicle.odometry_us = now_us;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::no_imu);
	vehicle.imu_us = now_us;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::esc_offline);
	vehicle.esc_us = now_us;
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::none);
}

TEST_F(FlightStateMachineTest, ArmHoldsWhereTheVehicleStands)
{
	arm();
	expect_state(ArmingState::armed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().armed_time_us, now_us);
	ASSERT_NE(fsm.curve(), nullptr);
	EXPECT_EQ(fsm.curve_generation(), 1u);
	EXPECT_EQ(fsm.curve_start_us(), now_us);
	EXPECT_TRUE(curve_position(now_us + 5000000).isApprox(vehicle.position_m, kTol_m));
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 0.3);
}

TEST_F(FlightStateMachineTest, ArmRefusedWhenArmed)
{
	arm();
	const uint64_t armed_at_us = now_us;
	step(20000);
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::already_armed);
	EXPECT_EQ(fsm.status().armed_time_us, armed_at_us);
	EXPECT_EQ(fsm.curve_generation(), 1u);
}

// --- disarming ---------------------------------------------------------------------------------

TEST_F(FlightStateMachineTest, DisarmRefusedWhenDisarmed)
{
	EXPECT_EQ(send(FlightCommand::disarm()), Refusal::not_armed);
	EXPECT_EQ(send(FlightCommand::disarm(true)), Refusal::not_armed);
}

TEST_F(FlightStateMachineTest, DisarmOnTheGround)
{
	arm();
	EXPECT_EQ(send(FlightCommand::disarm()), Refusal::none);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().armed_time_us, 0u);
	EXPECT_NE(fsm.curve(), nullptr);  // kept: the last reference stays published
}

TEST_F(FlightStateMachineTest, DisarmInTakeoffRefusedWithoutForce)
{
	start_takeoff();
	EXPECT_EQ(send(FlightCommand::disarm()), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);
	EXPECT_EQ(send(FlightCommand::disarm(true)), Refusal::none);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, DisarmInFlightRefusedWithoutForce)
{
	fly();
	EXPECT_EQ(send(FlightCommand::disarm()), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);
	EXPECT_EQ(send(FlightCommand::disarm(true)), Refusal::none);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().armed_time_us, 0u);
}

TEST_F(FlightStateMachineTest, DisarmWhileLandingRefusedWithoutForce)
{
	start_landing();
	EXPECT_EQ(send(FlightCommand::disarm()), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	EXPECT_EQ(send(FlightCommand::disarm(true)), Refusal::none);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

// --- takeoff -----------------------------------------------------------------------------------

TEST_F(FlightStateMachineTest, TakeoffRefusedWhenNotArmed)
{
	EXPECT_EQ(send(FlightCommand::takeoff(1.5)), Refusal::not_armed);
	EXPECT_EQ(send(FlightCommand::takeoff(100.0)), Refusal::not_armed);  // checked before the altitude
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, TakeoffRefusedWhenNotLanded)
{
	start_takeoff();
	EXPECT_EQ(send(FlightCommand::takeoff(2.0)), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);

	fsm = FlightStateMachine();
	fly();
	EXPECT_EQ(send(FlightCommand::takeoff(2.0)), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);

	ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
	EXPECT_EQ(send(FlightCommand::takeoff(2.0)), Refusal::not_landed);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
}

TEST_F(FlightStateMachineTest, TakeoffAltitudeOutsideTheRangeRefused)
{
	arm();
	const uint32_t generation = fsm.curve_generation();
	EXPECT_EQ(send(FlightCommand::takeoff(0.19)), Refusal::bad_argument);
	EXPECT_EQ(send(FlightCommand::takeoff(20.01)), Refusal::bad_argument);
	expect_state(ArmingState::armed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.curve_generation(), generation);

	EXPECT_EQ(send(FlightCommand::takeoff(20.0)), Refusal::none);
	EXPECT_NEAR(curve_end().z(), 20.0, kTol_m);
}

TEST_F(FlightStateMachineTest, TakeoffToTheLowestAltitudeAccepted)
{
	arm();
	EXPECT_EQ(send(FlightCommand::takeoff(0.2)), Refusal::none);
	EXPECT_NEAR(curve_end().z(), 0.2, kTol_m);
}

TEST_F(FlightStateMachineTest, TakeoffWithoutAltitudeClimbsToTheDefault)
{
	for (double none : {kNaN, 0.0, -3.0}) {
		SetUp();
		fsm = FlightStateMachine();
		start_takeoff(none);
		EXPECT_NEAR(curve_end().z(), fsm.settings().takeoff_altitude_m, kTol_m) << none;
	}
}

TEST_F(FlightStateMachineTest, TakeoffClimbsStraightUpFromTheVehicle)
{
	arm();
	// The vehicle slid on the ground since arming: the climb starts where it is now.
	vehicle.position_m = Eigen::Vector3d(1.2, 1.9, 0.01);
	step(20000);
	ASSERT_EQ(send(FlightCommand::takeoff(1.5)), Refusal::none);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);
	EXPECT_EQ(fsm.curve_generation(), 2u);
	EXPECT_EQ(fsm.curve_start_us(), now_us);
	EXPECT_TRUE(curve_position(now_us).isApprox(vehicle.position_m, kTol_m));
	EXPECT_TRUE(curve_end().isApprox(Eigen::Vector3d(1.2, 1.9, 1.5), kTol_m));
	// Peak speed COM_TKO_SPEED: T = 2.1875 d / v.
	EXPECT_NEAR(fsm.curve()->duration_s(), 2.1875 * 1.49 / 0.5, 1e-9);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(1.0).yaw_rad, 0.3);
}

TEST_F(FlightStateMachineTest, TakeoffEndsWhenTheCurveIsOverAndTheAltitudeReached)
{
	start_takeoff(1.5);
	const uint64_t end_us = fsm.curve_start_us() + static_cast<uint64_t>(std::ceil(fsm.curve()->duration_s() * 1e6));
	const uint32_t generation = fsm.curve_generation();

	// At the altitude before the curve is over: still taking off.
	vehicle.position_m.z() = 1.5;
	step(end_us - now_us - 20000);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);

	// Curve over but outside the tolerance (0.1 m): still taking off.
	vehicle.position_m.z() = 1.39;
	step(20000);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);
	vehicle.position_m.z() = 1.61;
	step(20000);
	expect_state(ArmingState::armed, FlightPhase::takeoff, NavState::takeoff);

	vehicle.position_m.z() = 1.41;
	step(20000);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);
	EXPECT_EQ(fsm.curve_generation(), generation);  // the takeoff curve holds its end point
}

// --- land --------------------------------------------------------------------------------------

TEST_F(FlightStateMachineTest, LandRefusedWhenNotArmedOrOnTheGround)
{
	EXPECT_EQ(send(FlightCommand::land()), Refusal::not_armed);
	arm();
	EXPECT_EQ(send(FlightCommand::land()), Refusal::not_flying);
	expect_state(ArmingState::armed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, LandFromTheReferenceInEachAirbornePhase)
{
	for (int phase = 0; phase < 3; phase++) {
		SCOPED_TRACE(phase);
		SetUp();
		fsm = FlightStateMachine();

		if (phase == 0) {
			start_takeoff();
			step(1000000);

		} else if (phase == 1) {
			fly();

		} else {
			start_landing();
			step(1000000);
		}

		// The vehicle is off its reference: the descent starts from the reference.
		vehicle.position_m += Eigen::Vector3d(0.3, -0.2, 0.1);
		const Eigen::Vector3d reference = fsm.reference_position(vehicle, now_us);
		ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
		expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
		EXPECT_TRUE(curve_position(now_us).isApprox(reference, kTol_m));
		EXPECT_TRUE(curve_end().isApprox(Eigen::Vector3d(reference.x(), reference.y(), -0.1), kTol_m));
		EXPECT_NEAR(fsm.curve()->duration_s(), std::max(1.0, 2.1875 * (reference.z() + 0.1) / 0.4), 1e-9);
	}
}

// --- hold, goto, lemniscate --------------------------------------------------------------------

TEST_F(FlightStateMachineTest, ModesRefusedWhenNotArmedOrOnTheGround)
{
	const FlightCommand modes[] = {FlightCommand::hold(), FlightCommand::go_to(Eigen::Vector3d(2, 1, 1.5)),
				       FlightCommand::lemniscate(3, 1.5, 0.5, 1.0)};

	for (const FlightCommand &mode : modes) {
		EXPECT_EQ(send(mode), Refusal::not_armed);
	}

	arm();

	for (const FlightCommand &mode : modes) {
		EXPECT_EQ(send(mode), Refusal::not_flying);
	}

	expect_state(ArmingState::armed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.curve_generation(), 1u);
}

TEST_F(FlightStateMachineTest, ModesAcceptedInEachAirbornePhaseEndThatPhase)
{
	struct Mode {
		FlightCommand command;
		NavState nav;
	};
	const Mode modes[] = {{FlightCommand::hold(), NavState::hold},
		{FlightCommand::go_to(Eigen::Vector3d(2, 1, 1.5)), NavState::goto_position},
		{FlightCommand::lemniscate(3, 1.5, 0.0, 1.0), NavState::trajectory}};   // flat: in takeoff the reference is low

	for (const Mode &mode : modes) {
		for (int phase = 0; phase < 3; phase++) {
			SCOPED_TRACE(testing::Message() << to_string(mode.nav) << " in phase " << phase);
			SetUp();
			fsm = FlightStateMachine();

			if (phase == 0) {
				start_takeoff();

			} else if (phase == 1) {
				fly();

			} else {
				start_landing();
			}

			step(500000);

			// In takeoff up to 0.3 m, above the lowest goto, which the figure-eight must keep.
			while (phase == 0 && fsm.reference_position(vehicle, now_us).z() < 0.3 && fsm.status().phase == FlightPhase::takeoff) {
				step(100000);
			}

			ASSERT_EQ(fsm.status().phase, phase == 0 ? FlightPhase::takeoff : phase == 1 ? FlightPhase::flying : FlightPhase::landing);
			const Eigen::Vector3d reference = fsm.reference_position(vehicle, now_us);
			const uint32_t generation = fsm.curve_generation();
			ASSERT_EQ(send(mode.command), Refusal::none);
			expect_state(ArmingState::armed, FlightPhase::flying, mode.nav);
			EXPECT_EQ(fsm.curve_generation(), generation + 1);
			EXPECT_EQ(fsm.curve_start_us(), now_us);
			// Every mode starts where the reference was, so the reference does not jump.
			EXPECT_TRUE(curve_position(now_us).isApprox(reference, 1e-6));
		}
	}
}

TEST_F(FlightStateMachineTest, HoldStaysAtTheReference)
{
	fly();
	step(200000);
	const Eigen::Vector3d reference = fsm.reference_position(vehicle, now_us);
	ASSERT_EQ(send(FlightCommand::hold()), Refusal::none);
	EXPECT_EQ(fsm.curve()->duration_s(), 0.0);
	EXPECT_TRUE(curve_position(now_us + 30000000).isApprox(reference, kTol_m));
}

TEST_F(FlightStateMachineTest, MissionNeedsARunningPlannerAndIsLeftWhenItGoesQuiet)
{
	fly();
	EXPECT_EQ(send(FlightCommand::mission()), Refusal::no_planner) << "no planner_status yet";
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);

	vehicle.planner_us = now_us;
	ASSERT_EQ(send(FlightCommand::mission()), Refusal::none);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::mission);

	// The planner flies it: the commander's reference is where the vehicle is.
	vehicle.position_m = Eigen::Vector3d(3.0, 1.0, 1.2);
	vehicle.planner_us = now_us + 400000;
	step(400000);
	EXPECT_EQ(fsm.status().nav, NavState::mission);
	EXPECT_TRUE(fsm.reference_position(vehicle, now_us).isApprox(vehicle.position_m, kTol_m));

	// COM_PLAN_TOUT without a planner_status: hold where the vehicle is.
	step(fsm.settings().planner_timeout_us + 1);
	EXPECT_EQ(fsm.status().nav, NavState::hold);
	EXPECT_TRUE(curve_position(now_us + 5000000).isApprox(vehicle.position_m, kTol_m));
}

TEST_F(FlightStateMachineTest, MissionRefusedOnTheGroundAndLeftByLand)
{
	arm();
	vehicle.planner_us = now_us;
	EXPECT_EQ(send(FlightCommand::mission()), Refusal::not_flying);
	ASSERT_EQ(send(FlightCommand::takeoff(1.5)), Refusal::none);
	vehicle.position_m.z() = 1.5;
	step(static_cast<uint64_t>(std::ceil(fsm.curve()->duration_s() * 1e6)));
	vehicle.planner_us = now_us;
	ASSERT_EQ(send(FlightCommand::mission()), Refusal::none);
	vehicle.position_m = Eigen::Vector3d(2.0, 0.5, 1.4);
	ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
	EXPECT_EQ(fsm.status().nav, NavState::land);
	EXPECT_NEAR(curve_position(now_us).x(), 2.0, kTol_m) << "the landing starts where the vehicle is";
}

TEST_F(FlightStateMachineTest, GotoFliesToTheTargetAtTheGotoSpeed)
{
	fly();
	const Eigen::Vector3d from = fsm.reference_position(vehicle, now_us);
	const Eigen::Vector3d target(4.0, -2.0, 3.0);
	ASSERT_EQ(send(FlightCommand::go_to(target)), Refusal::none);
	EXPECT_TRUE(curve_end().isApprox(target, kTol_m));
	EXPECT_NEAR(fsm.curve()->duration_s(), 2.1875 * (target - from).norm() / 1.0, 1e-9);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 0.3);  // no yaw given: heading kept
}

TEST_F(FlightStateMachineTest, GotoYawBecomesTheHeadingOfLaterModes)
{
	fly();
	ASSERT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(2, 1, 1.5), 1.2)), Refusal::none);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 1.2);
	ASSERT_EQ(send(FlightCommand::hold()), Refusal::none);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 1.2);
	ASSERT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(2, 2, 1.5), kNaN)), Refusal::none);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 1.2);
	ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
	EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 1.2);
}

TEST_F(FlightStateMachineTest, GotoWithABadTargetRefusedAndChangesNothing)
{
	for (int phase = 0; phase < 3; phase++) {
		SCOPED_TRACE(phase);
		SetUp();
		fsm = FlightStateMachine();

		if (phase == 0) {
			start_takeoff();

		} else if (phase == 1) {
			fly();

		} else {
			start_landing();
		}

		const FlightStatus before = fsm.status();
		const uint32_t generation = fsm.curve_generation();
		const Eigen::Vector3d bad[] = {{kNaN, 1, 1.5}, {2, kNaN, 1.5}, {2, 1, kNaN}, {2, 1, 0.09},
			{2, std::numeric_limits<double>::infinity(), 1.5}};

		for (const Eigen::Vector3d &target : bad) {
			EXPECT_EQ(send(FlightCommand::go_to(target, 2.0)), Refusal::bad_argument) << target.transpose();
		}

		EXPECT_EQ(fsm.status().phase, before.phase);
		EXPECT_EQ(fsm.status().nav, before.nav);
		EXPECT_EQ(fsm.curve_generation(), generation);
		EXPECT_DOUBLE_EQ(fsm.curve()->at(0.0).yaw_rad, 0.3);  // the refused yaw was not taken
	}
}

TEST_F(FlightStateMachineTest, GotoToTheLowestAltitudeAccepted)
{
	fly();
	EXPECT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(2, 1, 0.1))), Refusal::none);
	EXPECT_EQ(fsm.status().nav, NavState::goto_position);
}

TEST_F(FlightStateMachineTest, LemniscateWithBadShapeRefused)
{
	fly();
	const uint32_t generation = fsm.curve_generation();
	const FlightCommand bad[] = {
		FlightCommand::lemniscate(0, 1.5, 0.5, 1.0),       // ax > 0
		FlightCommand::lemniscate(3, 0, 0.5, 1.0),         // ay > 0
		FlightCommand::lemniscate(3, 1.5, -0.1, 1.0),      // az >= 0
		FlightCommand::lemniscate(3, 1.5, 0.5, 0.0),       // speed > 0
		FlightCommand::lemniscate(3, 1.5, 0.5, 5.01),      // speed <= COM_LEM_VEL_MAX
		FlightCommand::lemniscate(50.1, 1.5, 0.5, 1.0),    // ax <= COM_LEM_AXY_MAX
		FlightCommand::lemniscate(3, 50.1, 0.5, 1.0),      // ay <= COM_LEM_AXY_MAX
		FlightCommand::lemniscate(3, 1.5, 10.1, 1.0),      // az <= COM_LEM_AZ_MAX
		FlightCommand::lemniscate(kNaN, 1.5, 0.5, 1.0),
		FlightCommand::lemniscate(3, kNaN, 0.5, 1.0),
		FlightCommand::lemniscate(3, 1.5, kNaN, 1.0),
		FlightCommand::lemniscate(3, 1.5, 0.5, kNaN),
	};

	for (const FlightCommand &command : bad) {
		EXPECT_EQ(send(command), Refusal::bad_argument)
				<< command.ax_m << " " << command.ay_m << " " << command.az_m << " " << command.speed_m_s;
	}

	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);
	EXPECT_EQ(fsm.curve_generation(), generation);

	// The limits themselves are accepted (flown from 10.5 m, so that az 10 stays above the lowest
	// goto), and a flat figure-eight (az 0).
	vehicle.position_m.z() = 10.5;
	ASSERT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(0, 0, 10.5))), Refusal::none);
	step(20'000'000);
	EXPECT_EQ(send(FlightCommand::lemniscate(50, 50, 10, 5.0)), Refusal::none);
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 0, 1.0)), Refusal::none);
}

TEST_F(FlightStateMachineTest, LemniscateLapsOrEndless)
{
	fly();
	const double ax = 3, ay = 1.5, az = 0.5, speed = 1.0;
	const double omega_rad_s = speed / std::sqrt(ax * ax + 4 * ay * ay + az * az);
	const double ramp_s = 3.0;

	ASSERT_EQ(send(FlightCommand::lemniscate(ax, ay, az, speed, 2)), Refusal::none);
	EXPECT_NEAR(fsm.curve()->duration_s(), 2 * 2 * M_PI / omega_rad_s + ramp_s, 1e-9);

	ASSERT_EQ(send(FlightCommand::lemniscate(ax, ay, az, speed, 0.0)), Refusal::none);
	EXPECT_NEAR(fsm.curve()->duration_s(), 1e6 * 2 * M_PI / omega_rad_s + ramp_s, 1e-3) << "0: until the next command";

	for (double bad : {-3.0, kNaN, 1e9}) {
		EXPECT_EQ(send(FlightCommand::lemniscate(ax, ay, az, speed, bad)), Refusal::bad_argument) << bad;
	}
}

TEST(FlightStateMachineArguments, RefusalsNameTheRangeAndItsParameters)
{
	const CommanderSettings s;
	std::string reason;
	const auto refused = [&](const FlightCommand &c) { return !FlightStateMachine::arguments_valid(c, s, &reason); };

	EXPECT_TRUE(refused(FlightCommand::takeoff(-1)));
	EXPECT_EQ(reason, "takeoff: altitude -1 m outside [0.2, 20] m (COM_TKO_ALT_MIN, COM_TKO_ALT_MAX)");
	EXPECT_TRUE(refused(FlightCommand::takeoff(0)));
	EXPECT_TRUE(refused(FlightCommand::takeoff(1e39)));
	EXPECT_FALSE(refused(FlightCommand::takeoff())) << "no altitude: COM_TKO_ALT";

	EXPECT_TRUE(refused(FlightCommand::go_to(Eigen::Vector3d(0, 0, 500))));
	EXPECT_EQ(reason, "goto: altitude 500 m outside [0.1, 30] m (COM_GOTO_ALT_MIN, COM_MAX_ALT)");
	EXPECT_TRUE(refused(FlightCommand::go_to(Eigen::Vector3d(100000, 0, 1))));
	EXPECT_EQ(reason, "goto: 100000 m from the origin, beyond the geofence of 100 m (COM_MAX_DIST)");
	EXPECT_TRUE(refused(FlightCommand::go_to(Eigen::Vector3d(1e308, 0, 1))));
	EXPECT_TRUE(refused(FlightCommand::go_to(Eigen::Vector3d(0, 0, 1), 1e308)));
	EXPECT_EQ(reason, "goto: yaw inf deg outside [-360, 360] deg");
	EXPECT_FALSE(refused(FlightCommand::go_to(Eigen::Vector3d(70, 70, 30), -M_PI))) << "99 m away, at the ceiling";

	EXPECT_TRUE(refused(FlightCommand::lemniscate(1e-40, 1.5, 0.5, 1.0)));
	EXPECT_EQ(reason, "lemniscate: --ax 1e-40, --ay 1.5 m outside [0.1, 50] m (COM_LEM_AXY_MAX)");
	EXPECT_TRUE(refused(FlightCommand::lemniscate(3, 1.5, 0.5, 1.0, -3)));
	EXPECT_EQ(reason, "lemniscate: --laps -3 outside [0, 1e6] (0: until the next command)");
}

TEST_F(FlightStateMachineTest, LemniscateLeavingTheGeofenceRefused)
{
	CommanderSettings low;
	low.max_altitude_m = 2.5;
	low.max_distance_m = 6.0;
	ASSERT_TRUE(fsm.set_settings(low));
	fly(1.5);  // at (1, 2): 2.24 m from the origin
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 2.0, 1.0)), Refusal::bad_argument) << "1.5 m + 2 m above the 2.5 m ceiling";
	EXPECT_EQ(send(FlightCommand::lemniscate(4.0, 1.5, 0.5, 1.0)), Refusal::bad_argument) << "2.24 m + 4 m, beyond 6 m";
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 0.5, 1.0)), Refusal::none);
}

TEST_F(FlightStateMachineTest, LemniscateDippingBelowTheLowestGotoRefused)
{
	fly(1.0);
	const double lowest = fsm.settings().goto_altitude_min_m;
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 2.0, 1.0)), Refusal::bad_argument) << "1 m - 2 m is below the ground";
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 1.0 - lowest + 0.01, 1.0)), Refusal::bad_argument);
	EXPECT_EQ(send(FlightCommand::lemniscate(3, 1.5, 1.0 - lowest - 0.01, 1.0)), Refusal::none);
}

TEST_F(FlightStateMachineTest, ArgumentsOnTheBoundsOfTheirRangesAccepted)
{
	// The bounds are float parameters and the values travel as floats: 0.1 m is the lowest goto of
	// COM_GOTO_ALT_MIN 0.1, and +-360 deg the yaw's range.
	CommanderSettings from_params = fsm.settings();
	from_params.goto_altitude_min_m = 0.1f;
	ASSERT_TRUE(fsm.set_settings(from_params));
	fly();
	EXPECT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(0, 0, 0.1))), Refusal::none);
	EXPECT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(0, 0, 1.0), 2.0 * M_PI)), Refusal::none);
	EXPECT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(0, 0, 1.0), static_cast<float>(-2.0 * M_PI))), Refusal::none);
	EXPECT_EQ(send(FlightCommand::go_to(Eigen::Vector3d(0, 0, 1.0), -2.0 * M_PI - 1e-3)), Refusal::bad_argument);
}

// --- odometry-lost failsafe --------------------------------------------------------------------

TEST_F(FlightStateMachineTest, OdometryLossInFlightLandsFromTheReference)
{
	fly();
	const uint64_t last_odometry_us = now_us;
	const uint64_t timeout_us = fsm.settings().odometry_timeout_us;

	// The odometry stops; IMU and ESCs go on. Exactly at the timeout it is still good.
	now_us = last_odometry_us + timeout_us;
	vehicle.odometry_us = last_odometry_us;
	fsm.update(vehicle, now_us);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);
	EXPECT_FALSE(fsm.status().failsafe);

	now_us += 1;
	const Eigen::Vector3d reference = fsm.reference_position(vehicle, now_us);
	fsm.update(vehicle, now_us);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	EXPECT_TRUE(fsm.status().failsafe);
	EXPECT_EQ(fsm.curve_start_us(), now_us);
	EXPECT_TRUE(curve_end().isApprox(Eigen::Vector3d(reference.x(), reference.y(), -0.1), kTol_m));

	// Landing already: no new landing curve on later ticks.
	const uint32_t generation = fsm.curve_generation();
	now_us += 20000;
	fsm.update(vehicle, now_us);
	EXPECT_EQ(fsm.curve_generation(), generation);
}

TEST_F(FlightStateMachineTest, InvalidOdometryDuringTakeoffLands)
{
	start_takeoff();
	step(20000);
	vehicle.odometry_valid = false;
	fsm.update(vehicle, now_us);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	EXPECT_TRUE(fsm.status().failsafe);
}

TEST_F(FlightStateMachineTest, OdometryLossOnTheGroundOrLandingIsNoFailsafe)
{
	arm();
	vehicle.odometry_valid = false;
	fsm.update(vehicle, now_us + 10000000);
	expect_state(ArmingState::armed, FlightPhase::landed, NavState::idle);

	SetUp();
	fsm = FlightStateMachine();
	start_landing();
	const uint32_t generation = fsm.curve_generation();
	vehicle.odometry_valid = false;
	fsm.update(vehicle, now_us + 10000000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	EXPECT_FALSE(fsm.status().failsafe);
	EXPECT_EQ(fsm.curve_generation(), generation);

	SetUp();
	fsm = FlightStateMachine();
	vehicle.odometry_valid = false;
	fsm.update(vehicle, now_us + 10000000);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_FALSE(fsm.status().failsafe);
}

TEST_F(FlightStateMachineTest, FailsafeFlagStaysAfterTheLanding)
{
	fly();
	vehicle.odometry_valid = false;
	step(20000);
	ASSERT_TRUE(fsm.status().failsafe);
	ASSERT_EQ(send(FlightCommand::disarm(true)), Refusal::none);
	vehicle.odometry_valid = true;
	arm();
	EXPECT_TRUE(fsm.status().failsafe);
}

// --- touchdown and the disarm after it ---------------------------------------------------------

TEST_F(FlightStateMachineTest, DisarmsOneSecondAfterTouchdown)
{
	start_landing();
	vehicle.position_m.z() = 0.5;
	step(20000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);

	// On the ground: below 0.05 m, slower than 0.15 m/s.
	vehicle.position_m.z() = 0.04;
	vehicle.velocity_m_s = Eigen::Vector3d(0.1, 0.0, -0.1);
	step(20000);
	const uint64_t touchdown_us = now_us;
	step(fsm.settings().disarm_delay_us);  // exactly one second later: still armed
	EXPECT_EQ(now_us - touchdown_us, 1000000u);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);

	step(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().armed_time_us, 0u);
	EXPECT_FALSE(fsm.status().failsafe);
}

TEST_F(FlightStateMachineTest, TouchdownTimerRestartsWhenTheVehicleLeavesTheGround)
{
	start_landing();
	vehicle.position_m.z() = 0.0;
	vehicle.velocity_m_s.setZero();
	step(20000);
	step(900000);

	// A bounce: above the threshold for one tick restarts the second.
	vehicle.position_m.z() = 0.05;
	step(20000);
	vehicle.position_m.z() = 0.0;
	step(20000);
	const uint64_t touchdown_us = now_us;
	step(500000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);

	// Too fast also counts as not on the ground.
	vehicle.velocity_m_s = Eigen::Vector3d(0, 0, -0.15);
	step(20000);
	vehicle.velocity_m_s.setZero();
	step(20000);
	step(1000000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	step(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_GT(now_us - touchdown_us, 1500000u);
}

TEST_F(FlightStateMachineTest, SpinningOnThreeRotorsTouchesDownByItsVerticalSpeed)
{
	// Low and not sinking, the CoG circling at 0.28 m/s about the spin axis (three rotors, 10 rad/s).
	start_landing();
	vehicle.position_m.z() = 0.007;
	vehicle.velocity_m_s = Eigen::Vector3d(0.28, 0.0, 0.01);
	step(20000);
	step(fsm.settings().disarm_delay_us + 1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

TEST_F(FlightStateMachineTest, SlidingOverTheGroundIsNoTouchdown)
{
	// Low and not sinking, but faster than COM_TD_XY_MAX over the ground.
	start_landing();
	vehicle.position_m.z() = 0.01;
	vehicle.velocity_m_s = Eigen::Vector3d(0.6, 0.0, 0.0);
	step(20000);
	step(2000000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
}

TEST_F(FlightStateMachineTest, NoTouchdownOutsideTheLandingPhase)
{
	// Low and slow, but close below the reference (not held down: that is a crash, see below).
	fly(0.2);
	vehicle.position_m.z() = 0.0;
	vehicle.velocity_m_s.setZero();
	step(20000);
	step(2000000);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);
}

TEST_F(FlightStateMachineTest, HoldDuringLandingStopsTheDisarm)
{
	start_landing();
	vehicle.position_m.z() = 0.0;
	vehicle.velocity_m_s.setZero();
	step(20000);
	step(500000);
	ASSERT_EQ(send(FlightCommand::hold()), Refusal::none);
	step(2000000);
	expect_state(ArmingState::armed, FlightPhase::flying, NavState::hold);

	// A new landing needs its own full second on the ground.
	ASSERT_EQ(send(FlightCommand::land()), Refusal::none);
	step(20000);
	step(1000000);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	step(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
}

// --- settings ----------------------------------------------------------------------------------

TEST_F(FlightStateMachineTest, InvalidSettingsAreNotTaken)
{
	CommanderSettings bad;
	bad.land_speed_m_s = 0.0;
	EXPECT_FALSE(fsm.set_settings(bad));
	EXPECT_EQ(fsm.settings().land_speed_m_s, 0.4);

	const FlightStateMachine constructed(bad);  // an invalid set at construction leaves the defaults
	EXPECT_EQ(constructed.settings().land_speed_m_s, 0.4);
}

TEST_F(FlightStateMachineTest, NewSettingsApplyToTheNextCommandAndKeepTheCurve)
{
	start_takeoff(1.5);
	const double duration_s = fsm.curve()->duration_s();
	CommanderSettings s;
	s.takeoff_speed_m_s = 1.0;
	s.takeoff_altitude_m = 3.0;
	s.odometry_timeout_us = 2000000;
	ASSERT_TRUE(fsm.set_settings(s));
	EXPECT_EQ(fsm.curve()->duration_s(), duration_s);

	// The longer odometry timeout is in force at once.
	vehicle.odometry_us = now_us;
	fsm.update(vehicle, now_us + 1500000);
	EXPECT_EQ(fsm.status().phase, FlightPhase::takeoff);

	ASSERT_EQ(send(FlightCommand::disarm(true)), Refusal::none);
	arm();
	ASSERT_EQ(send(FlightCommand::takeoff()), Refusal::none);
	EXPECT_NEAR(curve_end().z(), 3.0, kTol_m);
	EXPECT_NEAR(fsm.curve()->duration_s(), 2.1875 * 3.0 / 1.0, 1e-9);
}

TEST_F(FlightStateMachineTest, PrearmAgeSettingApplies)
{
	CommanderSettings s;
	s.prearm_max_age_us = 300000;
	ASSERT_TRUE(fsm.set_settings(s));
	vehicle.odometry_us = vehicle.imu_us = vehicle.esc_us = now_us - 250000;
	EXPECT_EQ(fsm.prearm_failure(vehicle, now_us), Refusal::none);
	EXPECT_EQ(send(FlightCommand::arm()), Refusal::none);
}


// --- landing on the IMU alone, crash disarm ------------------------------------------------------

class DeadReckoningLandingTest : public FlightStateMachineTest
{
protected:
	/// Flying at 1.5 m, then the odometry stops and the state comes from the IMU dead reckoning.
	void lose_odometry()
	{
		fly();
		const uint64_t last_odometry_us = now_us;
		vehicle.dead_reckoning = true;
		now_us += fsm.settings().odometry_timeout_us + 1;
		vehicle.odometry_us = last_odometry_us;
		fsm.update(vehicle, now_us);
		ASSERT_EQ(fsm.status().phase, FlightPhase::landing);
	}

	/// Advances with the odometry still lost (only the IMU-derived state moves).
	void step_alone(uint64_t dt_us)
	{
		now_us += dt_us;
		vehicle.imu_us = now_us;
		vehicle.esc_us = now_us;
		fsm.update(vehicle, now_us);
	}
};

TEST_F(DeadReckoningLandingTest, AimsDeeperSoThatAnAltitudeDriftStillEndsInContact)
{
	lose_odometry();
	EXPECT_TRUE(fsm.status().failsafe);
	EXPECT_NEAR(curve_end().z(), -fsm.settings().dead_reckoning_land_depth_m, kTol_m);
}

TEST_F(DeadReckoningLandingTest, TouchdownIsTheGroundHoldingTheVehicleNotALowAltitude)
{
	lose_odometry();
	// Hovering slowly at a (drifted) altitude below the touchdown altitude while the reference is
	// right there: not on the ground.
	const Eigen::Vector3d reference = fsm.reference_position(vehicle, now_us);
	vehicle.position_m = reference;
	vehicle.position_m.z() = 0.0;
	vehicle.velocity_m_s = Eigen::Vector3d(0.0, 0.0, -0.05);
	step_alone(20000);

	for (int i = 0; i < 200; i++) {
		vehicle.position_m.z() = fsm.reference_position(vehicle, now_us).z();  // following it down
		step_alone(20000);
	}

	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);

	// Stopped at 0.4 m (its drifted estimate) while the reference went on below: the ground.
	// Horizontal drift of the estimate does not matter, only the vertical speed.
	const uint64_t end_us = fsm.curve_start_us() + static_cast<uint64_t>(fsm.curve()->duration_s() * 1e6);
	now_us = std::max(now_us, end_us);
	vehicle.position_m.z() = 0.4;
	vehicle.velocity_m_s = Eigen::Vector3d(0.6, -0.4, 0.02);
	step_alone(20000);
	step_alone(fsm.settings().disarm_delay_us);
	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
	step_alone(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().disarm_reason, DisarmReason::landed);
}

TEST_F(DeadReckoningLandingTest, DescendingIsNotTouchdown)
{
	lose_odometry();
	vehicle.velocity_m_s = Eigen::Vector3d(0.0, 0.0, -0.4);  // at the descent speed, lagging behind

	for (int i = 0; i < 500; i++) {
		vehicle.position_m.z() = fsm.reference_position(vehicle, now_us).z() + 0.5;
		step_alone(20000);
	}

	expect_state(ArmingState::armed, FlightPhase::landing, NavState::land);
}

TEST_F(FlightStateMachineTest, TiltedOverForTheCrashTimeDisarms)
{
	fly();
	vehicle.tilt_rad = fsm.settings().crash_tilt_rad + 0.01;
	step(20000);
	step(fsm.settings().crash_time_us - 1);
	ASSERT_EQ(fsm.status().arming, ArmingState::armed);

	// A tilt that recovers restarts the timer.
	vehicle.tilt_rad = 0.2;
	step(20000);
	vehicle.tilt_rad = fsm.settings().crash_tilt_rad + 0.01;
	step(20000);
	step(fsm.settings().crash_time_us - 1);
	ASSERT_EQ(fsm.status().arming, ArmingState::armed);
	step(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().disarm_reason, DisarmReason::crash_tilt);
}

TEST_F(FlightStateMachineTest, NoAttitudeIsNoCrash)
{
	fly();
	vehicle.tilt_rad = kNaN;
	step(10 * fsm.settings().crash_time_us);
	EXPECT_EQ(fsm.status().arming, ArmingState::armed);
}

TEST_F(FlightStateMachineTest, FlyingYetHeldOnTheGroundBelowTheReferenceDisarms)
{
	fly(1.5);
	// It came down and lies still at 0 m while the reference holds 1.5 m.
	vehicle.position_m.z() = 0.0;
	vehicle.velocity_m_s.setZero();
	step(20000);
	step(fsm.settings().crash_time_us - 1);
	ASSERT_EQ(fsm.status().arming, ArmingState::armed);
	step(1);
	expect_state(ArmingState::disarmed, FlightPhase::landed, NavState::idle);
	EXPECT_EQ(fsm.status().disarm_reason, DisarmReason::crash_ground);
}

TEST_F(FlightStateMachineTest, TakeoffFromTheGroundIsNoCrash)
{
	start_takeoff(1.5);
	vehicle.position_m.z() = 0.0;  // still on the skids while the curve rises

	for (int i = 0; i < 100; i++) {
		step(20000);
	}

	EXPECT_EQ(fsm.status().arming, ArmingState::armed);
	EXPECT_EQ(fsm.status().phase, FlightPhase::takeoff);
}

TEST_F(FlightStateMachineTest, ArmingClearsTheLastDisarmReason)
{
	arm();
	ASSERT_EQ(send(FlightCommand::disarm()), Refusal::none);
	EXPECT_EQ(fsm.status().disarm_reason, DisarmReason::command);
	arm();
	EXPECT_EQ(fsm.status().disarm_reason, DisarmReason::none);
}

}  // namespace
}  // namespace rfa::commander
