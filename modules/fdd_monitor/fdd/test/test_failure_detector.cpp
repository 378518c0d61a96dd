// SPDX-License-Identifier: MIT
// The composite detector on signals from the simulated plant (an independent implementation of
// the physics): the four rotors for each failure, the "stopped" telemetry value, a coasting motor,
// a partial loss, the takeoff index, NaN inputs, and no detection in a large healthy manoeuvre.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <fdd/FailureDetector.hpp>
#include <filters/LowPassFilter2p.hpp>
#include <fdd/FixedTimeDetector.hpp>
#include <fdd/TakeoffDetector.hpp>
#include <test_helpers/SimulatedPlant.hpp>

namespace
{

using namespace rfa::fdd;

constexpr double kRate_hz = 200.0;
constexpr double kHoverRpm = 14142.0;

/// The plant in free air driven by rpm commands, read out as the detector's input every 5 ms.
class PlantFeed
{
public:
	/// `sensor_filters`: the IMU signals go through the sensors module's filters (angular
	/// acceleration 30 Hz, specific force 60 Hz), as on the bus.
	/// `deviation`: how the simulated airframe differs from the detector's model.
	explicit PlantFeed(FlightPhase phase = FlightPhase::flying, bool sensor_filters = false,
			   const rfa::sim::VehicleDeviation &deviation = {}, const DetectorSettings &settings = {})
		: _phase(phase), _sensor_filters(sensor_filters)
	{
		_alpha_filter.configure(kRate_hz, 30.0);
		_force_filter.configure(kRate_hz, 60.0);

		rfa::sim::PlantParams params;
		params.ground = false;
		params.deviation = deviation;
		_plant.set_params(params);
		rfa::sim::RigidBodyState start;
		start.position_m = {0, 0, 5};
		_plant.reset(start, false);

		for (int i = 0; i < 4; i++) {
			_plant.motor(i).set_speed_rpm(kHoverRpm);
		}

		_command.fill(kHoverRpm);
		ObserverModel model;
		EXPECT_TRUE(detector.configure(settings, model, kRate_hz));
		EXPECT_TRUE(fixed_time.configure(FixedTimeSettings{}, model, kRate_hz));
	}

	/// Advances 5 ms with the current commands and updates the detector.
	void tick()
	{
		for (int k = 0; k < 5; k++) {
			_plant.step(0.001, _command);
		}

		DetectorInput in = input();

		if (_sensor_filters) {
			if (!_filters_started) {
				_alpha_filter.reset(in.angular_acceleration_rad_s2);
				_force_filter.reset(in.specific_force_m_s2);
				_filters_started = true;
			}

			in.angular_acceleration_rad_s2 = _alpha_filter.apply(in.angular_acceleration_rad_s2);
			in.specific_force_m_s2 = _force_filter.apply(in.specific_force_m_s2);
		}

		detector.update(in);
		fixed_time.update(in);
	}

	DetectorInput input() const
	{
		const auto &s = _plant.state();
		DetectorInput in;
		in.time_us = static_cast<uint64_t>(std::llround(_plant.time_s() * 1e6));
		in.armed = true;
		in.phase = _phase;

		for (int i = 0; i < 4; i++) {
			in.command_rpm[i] = _command[i];
			in.command_thrust_n[i] = 1.41e-8 * _command[i] * _command[i];
			in.measured_rpm[i] = _plant.motor(i).speed_rpm();
		}

		const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
		in.specific_force_m_s2 = R.transpose() * (_plant.acceleration_m_s2() + Eigen::Vector3d(0, 0, 9.80665));
		in.angular_acceleration_rad_s2 = _plant.angular_acceleration_rad_s2();
		in.angular_velocity_rad_s = s.angular_velocity_rad_s;
		in.attitude << s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z();
		in.velocity_m_s = s.velocity_m_s;
		in.position_z_m = s.position_m.z();
		return in;
	}

	/// Ticks until a detection or `seconds`; returns the time taken [s], or a negative value.
	double run_until_detection(double seconds)
	{
		const double start_s = _plant.time_s();

		while (_plant.time_s() - start_s < seconds) {
			tick();

			if (detector.failed_rotor() >= 0) {
				return _plant.time_s() - start_s;
			}
		}

		return -1.0;
	}

	rfa::sim::QuadrotorPlant &plant() { return _plant; }
	std::array<double, 4> &command() { return _command; }

	FailureDetector detector;
	FixedTimeDetector fixed_time;  ///< the FixedA baseline, fed the same samples

private:
	rfa::sim::QuadrotorPlant _plant;
	std::array<double, 4> _command{};
	FlightPhase _phase;
	bool _sensor_filters{false};
	bool _filters_started{false};
	rfa::filters::LowPassFilter2p _alpha_filter, _force_filter;
};

/// A hover sample as the bus would give it, without the plant.
DetectorInput steady_hover()
{
	DetectorInput in;
	in.armed = true;
	in.phase = FlightPhase::flying;
	in.command_rpm.setConstant(kHoverRpm);
	in.measured_rpm.setConstant(kHoverRpm);
	in.specific_force_m_s2 = {0, 0, 9.80665};
	return in;
}

TEST(FailureDetector, HealthyHoverDetectsNothing)
{
	PlantFeed feed;
	EXPECT_LT(feed.run_until_detection(2.0), 0.0);

	for (const RotorReport &r : feed.detector.rotors()) {
		EXPECT_EQ(r.state, RotorState::ok);
		EXPECT_NEAR(r.motor_index, 1.0, 0.01);
		EXPECT_LT(std::abs(r.propeller_index), 0.05);
	}
}

TEST(FailureDetector, MotorStopOfEachRotorWithin30ms)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		PlantFeed feed;
		feed.run_until_detection(0.2);
		feed.plant().motor(rotor).fail_motor(rfa::sim::MotorFailure::stop);
		const double t = feed.run_until_detection(0.5);
		EXPECT_GT(t, 0.0) << "rotor " << rotor;
		EXPECT_LE(t, 0.03) << "rotor " << rotor;
		ASSERT_EQ(feed.detector.failed_rotor(), rotor);
		EXPECT_EQ(feed.detector.rotors()[rotor].state, RotorState::motor_failed);
		EXPECT_EQ(feed.detector.rotors()[rotor].detector, Detector::motor_index);
	}
}

TEST(FailureDetector, StoppedTelemetryValueReadsAsZeroRpm)
{
	FailureDetector detector;
	ASSERT_TRUE(detector.configure(DetectorSettings{}, ObserverModel{}, kRate_hz));
	DetectorInput in = steady_hover();
	detector.update(in);
	in.measured_rpm[2] = 0.0;  // the decoder's reading of the 0xFFF "stopped" frame

	for (int k = 0; k < 3 && detector.failed_rotor() < 0; k++) {
		in.time_us += 5000;
		detector.update(in);
	}

	EXPECT_EQ(detector.failed_rotor(), 2);
	EXPECT_EQ(detector.rotors()[2].state, RotorState::motor_failed);
	EXPECT_DOUBLE_EQ(detector.rotors()[2].motor_index, 0.0);
}

TEST(FailureDetector, ThresholdsChangeInFlightFromTheNextUpdateWithoutLosingState)
{
	FailureDetector detector;
	ASSERT_TRUE(detector.configure(DetectorSettings{}, ObserverModel{}, kRate_hz));
	DetectorInput in = steady_hover();
	detector.update(in);
	// Rotor 3 at 25 % of its speed: above gamma_M = 0.2, so no motor-index detection yet (the
	// response detector is the slower path and needs 20 ms).
	in.measured_rpm[3] *= 0.25;
	in.time_us += 5000;
	detector.update(in);
	ASSERT_EQ(detector.failed_rotor(), -1);

	DetectorSettings raised = detector.settings();
	raised.motor_index_threshold = 0.3;
	std::string reason;
	ASSERT_TRUE(detector.set_thresholds(raised, &reason)) << reason;
	EXPECT_DOUBLE_EQ(detector.settings().motor_index_threshold, 0.3);
	in.time_us += 5000;
	detector.update(in);
	in.time_us += 5000;
	detector.update(in);
	EXPECT_EQ(detector.failed_rotor(), 3) << "the raised gamma_M names the slow motor";
	EXPECT_EQ(detector.rotors()[3].detector, Detector::motor_index);

	// A later change keeps the latched detection.
	DetectorSettings lowered = detector.settings();
	lowered.motor_index_threshold = 0.1;
	ASSERT_TRUE(detector.set_thresholds(lowered));
	EXPECT_EQ(detector.failed_rotor(), 3);
	EXPECT_EQ(detector.rotors()[3].state, RotorState::motor_failed);
}

TEST(FailureDetector, InvalidThresholdsAreRefusedWithTheReasonAndTheOldOnesKept)
{
	FailureDetector detector;
	ASSERT_TRUE(detector.configure(DetectorSettings{}, ObserverModel{}, kRate_hz));
	const DetectorSettings before = detector.settings();
	std::string reason;

	DetectorSettings crossed = before;
	crossed.degraded_threshold = 0.9;  // above gamma_P = 0.8
	EXPECT_FALSE(detector.set_thresholds(crossed, &reason));
	EXPECT_EQ(reason, "the degraded threshold must stay below gamma_P");

	DetectorSettings negative = before;
	negative.motor_confirm_s = -0.01;
	EXPECT_FALSE(detector.set_thresholds(negative, &reason));
	EXPECT_EQ(reason, "confirmation windows must not be negative");

	DetectorSettings not_a_number = before;
	not_a_number.motor_index_threshold = std::nan("");
	EXPECT_FALSE(detector.set_thresholds(not_a_number, &reason));
	EXPECT_EQ(reason, "motor index thresholds (gamma_M, response) must be in (0, 1]");

	DetectorSettings cutoff = before;
	cutoff.observer_cutoff_hz = 20.0;
	EXPECT_FALSE(detector.set_thresholds(cutoff, &reason));
	EXPECT_EQ(reason, "the observer cutoff and bias time constant change only at configure (start)");

	EXPECT_DOUBLE_EQ(detector.settings().degraded_threshold, before.degraded_threshold);
	EXPECT_DOUBLE_EQ(detector.settings().motor_confirm_s, before.motor_confirm_s);
	EXPECT_DOUBLE_EQ(detector.settings().motor_index_threshold, before.motor_index_threshold);
}

TEST(FailureDetector, OfflineEscIsReportedNotFailed)
{
	FailureDetector detector;
	ASSERT_TRUE(detector.configure(DetectorSettings{}, ObserverModel{}, kRate_hz));
	DetectorInput in = steady_hover();
	in.measured_rpm[1] = 0.0;  // no telemetry at all from ESC 1
	in.esc_online_mask = 0x0D;

	for (int k = 0; k < 10; k++) {
		detector.update(in);
	}

	EXPECT_EQ(detector.rotors()[1].state, RotorState::esc_offline);
	EXPECT_EQ(detector.failed_rotor(), -1);
}

TEST(FailureDetector, PropellerLossOfEachRotorWithin120ms)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		PlantFeed feed;
		feed.run_until_detection(0.2);
		feed.plant().motor(rotor).remove_propeller();
		const double t = feed.run_until_detection(0.5);
		EXPECT_GT(t, 0.0) << "rotor " << rotor;
		EXPECT_LE(t, 0.12) << "rotor " << rotor;
		ASSERT_EQ(feed.detector.failed_rotor(), rotor);
		EXPECT_EQ(feed.detector.rotors()[rotor].state, RotorState::propeller_failed);
		EXPECT_EQ(feed.detector.rotors()[rotor].detector, Detector::propeller_observer);
		EXPECT_GT(feed.detector.rotors()[rotor].propeller_index, 0.8);
	}
}

TEST(FailureDetector, CoastingMotorIsFoundByItsResponseWithin200ms)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		PlantFeed feed;
		feed.run_until_detection(0.2);
		feed.plant().motor(rotor).fail_motor(rfa::sim::MotorFailure::freewheel);
		double t = -1.0;

		// The controller would ask for more from the rotor that sags: so does this command.
		for (int k = 0; k < 40 && t < 0.0; k++) {
			feed.command()[rotor] = std::min(25000.0, feed.command()[rotor] + 150.0);
			t = feed.run_until_detection(0.005) >= 0.0 ? (k + 1) * 0.005 : -1.0;
		}

		EXPECT_GT(t, 0.0) << "rotor " << rotor;
		EXPECT_LE(t, 0.2) << "rotor " << rotor;
		ASSERT_EQ(feed.detector.failed_rotor(), rotor);
		EXPECT_EQ(feed.detector.rotors()[rotor].state, RotorState::motor_failed);
	}
}

TEST(FailureDetector, MotorsSlowerOrFasterThanTheModelAreNoFailure)
{
	// Real motors lag up to about 50 % slower or 35 % faster than the identified sigma: spin-up from rest (arming), then
	// steps up and down of every rotor.
	rfa::sim::VehicleDeviation deviation;
	deviation.time_constant_scale = {1.5, 0.65, 1.3, 0.72};
	const std::array<double, 7> steps_rpm{kHoverRpm, 20000, 8000, 22000, 6000, 18000, kHoverRpm};

	auto detections = [&](double tolerance) {
		DetectorSettings settings;
		settings.motor_time_constant_tolerance = tolerance;
		PlantFeed feed(FlightPhase::flying, false, deviation, settings);

		for (int i = 0; i < 4; i++) {
			feed.plant().motor(i).set_speed_rpm(0.0);
		}

		for (double rpm : steps_rpm) {
			feed.command().fill(rpm);

			if (feed.run_until_detection(0.3) >= 0.0) {
				return feed.detector.failed_rotor();
			}
		}

		return -1;
	};

	EXPECT_EQ(detections(1.6), -1) << "FDD_MOT_TAU_TOL 1.6: a healthy slow motor is no failure";
	EXPECT_GE(detections(1.0), 0) << "the model's sigma alone takes the slow motor for a failed one";

	// The tolerance leaves a real coasting motor found as fast as before.
	DetectorSettings settings;
	settings.motor_time_constant_tolerance = 1.6;
	PlantFeed feed(FlightPhase::flying, false, deviation, settings);
	feed.run_until_detection(0.2);
	feed.plant().motor(0).fail_motor(rfa::sim::MotorFailure::freewheel);
	double t = -1.0;

	for (int k = 0; k < 40 && t < 0.0; k++) {
		feed.command()[0] = std::min(25000.0, feed.command()[0] + 150.0);
		t = feed.run_until_detection(0.005) >= 0.0 ? (k + 1) * 0.005 : -1.0;
	}

	EXPECT_GT(t, 0.0);
	EXPECT_LE(t, 0.2);
	EXPECT_EQ(feed.detector.failed_rotor(), 0);
}

TEST(FailureDetector, PartialLossIsDegradedWithAnEstimate)
{
	PlantFeed feed;
	feed.run_until_detection(0.2);
	feed.plant().motor(1).damage_propeller(0.4);

	for (int k = 0; k < 100; k++) {  // 0.5 s: the plant tips over slowly, open loop
		feed.tick();
	}

	EXPECT_EQ(feed.detector.failed_rotor(), -1);
	EXPECT_EQ(feed.detector.rotors()[1].state, RotorState::degraded);
	EXPECT_NEAR(feed.detector.rotors()[1].thrust_loss, 0.4, 0.08);

	for (int i : {0, 2, 3}) {
		EXPECT_EQ(feed.detector.rotors()[i].state, RotorState::ok);
		EXPECT_LT(std::abs(feed.detector.rotors()[i].propeller_index), 0.1);
	}
}

TEST(TakeoffDetector, SignPatternsFollowTheGeometry)
{
	// Rotor 0 sits front right: losing it drops the nose and the right side (alpha_x, alpha_y > 0)
	// and the vehicle slides forward and right (a_x > 0, a_y < 0): the paper's Q_0.
	EXPECT_EQ(loss_pattern(0).angular_acceleration, (std::array<int, 2>{1, 1}));
	EXPECT_EQ(loss_pattern(0).acceleration, (std::array<int, 2>{1, -1}));

	for (int rotor = 0; rotor < 4; rotor++) {
		const LossPattern p = loss_pattern(rotor);
		const Eigen::Vector2d alpha(20.0 * p.angular_acceleration[0], 20.0 * p.angular_acceleration[1]);
		EXPECT_EQ(takeoff_rotor(alpha, Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(12.0), 2.0), rotor);
		const Eigen::Vector2d accel(3.0 * p.acceleration[0], 3.0 * p.acceleration[1]);
		EXPECT_EQ(takeoff_rotor(Eigen::Vector2d::Zero(), accel, Eigen::Vector2d::Constant(12.0), 2.0), rotor);
	}

	EXPECT_EQ(takeoff_rotor(Eigen::Vector2d(20.0, 5.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(12.0), 2.0), -1) << "one axis is not enough";
}

TEST(FailureDetector, TakeoffIndexNamesEachRotorWithin20ms)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		for (bool motor : {false, true}) {
			PlantFeed feed(FlightPhase::takeoff);
			feed.command().fill(15500.0);  // climbing out at 2 m/s^2
			feed.run_until_detection(0.2);

			if (motor) {
				feed.plant().motor(rotor).fail_motor(rfa::sim::MotorFailure::stop);
			} else {
				feed.plant().motor(rotor).remove_propeller();
			}

			const double t = feed.run_until_detection(0.3);
			EXPECT_GT(t, 0.0) << "rotor " << rotor;
			EXPECT_LE(t, 0.02) << "rotor " << rotor << (motor ? " motor" : " propeller");
			ASSERT_EQ(feed.detector.failed_rotor(), rotor);
			EXPECT_EQ(feed.detector.rotors()[rotor].state, motor ? RotorState::motor_failed : RotorState::propeller_failed);
		}
	}
}

TEST(FailureDetector, TakeoffIndexWaitsUntilClearOfTheGround)
{
	// Not climbing yet (a leg may still touch the ground, whose torque no rotor explains).
	PlantFeed feed(FlightPhase::takeoff);
	feed.run_until_detection(0.1);
	feed.plant().motor(0).remove_propeller();
	EXPECT_LT(feed.run_until_detection(0.05), 0.0);
}

TEST(FailureDetector, TakeoffIndexTakesACentreOfGravityOffsetForNoFailure)
{
	// A CoG 5 mm off on both axes (SIM_UNCERTAINTY 1's largest), towards rotor 0's corner, climbing
	// out level: the rotors on
	// that side push more, as the controller makes them, so the measured rotor speeds explain a
	// torque the body does not feel, 45 % of what a lost rotor makes (rotor 0's pattern). The
	// exact airframe's losses are found as fast as before (TakeoffIndexNamesEachRotorWithin20ms).
	rfa::sim::VehicleDeviation deviation;
	deviation.cog_offset_m = {0.005, -0.005, 0.0};
	const double arm_m = rfa::RigidBodyParams{}.rotor_distance_m * std::sqrt(0.5);
	std::array<double, 4> level_climb_rpm{};

	for (int i = 0; i < 4; i++) {
		const auto &sign = rfa::RotorGeometry::kPositionSign[i];
		const double share = 1.0 + (sign[0] * deviation.cog_offset_m.x() + sign[1] * deviation.cog_offset_m.y()) / arm_m;
		level_climb_rpm[i] = 15500.0 * std::sqrt(share);
	}

	auto climb = [&](double relative_threshold) {
		DetectorSettings settings;
		settings.takeoff_relative_threshold = relative_threshold;
		auto feed = std::make_unique<PlantFeed>(FlightPhase::takeoff, false, deviation, settings);
		feed->command() = level_climb_rpm;
		return feed;
	};

	EXPECT_GE(climb(0.0)->run_until_detection(0.25), 0.0) << "FDD_TKO_ALPHA alone takes the offset for a lost rotor";
	auto feed = climb(DetectorSettings{}.takeoff_relative_threshold);
	EXPECT_LT(feed->run_until_detection(0.25), 0.0);
	const Eigen::Vector3d body_z = feed->plant().state().attitude * Eigen::Vector3d::UnitZ();
	EXPECT_GT(body_z.z(), std::cos(0.1)) << "the climb is level";
}

namespace
{

// An airframe off its model where a thrust loss estimate reads it: the CoG 2 mm towards rotor 0,
// thrust coefficients a few percent off. Commanded level (each rotor's share of the CoG's moment,
// at its own coefficient), the four loss estimates carry a constant of up to a tenth of a rotor.
struct OffModel {
	rfa::sim::VehicleDeviation deviation;
	std::array<double, 4> level_rpm{};

	OffModel()
	{
		deviation.cog_offset_m = {0.0014, -0.0014, 0.0};
		deviation.thrust_coefficient_scale = {0.94, 1.05, 1.0, 0.97};
		const double arm_m = rfa::RigidBodyParams{}.rotor_distance_m * std::sqrt(0.5);

		for (int i = 0; i < 4; i++) {
			const auto &sign = rfa::RotorGeometry::kPositionSign[i];
			const double share = 1.0 + (sign[0] * deviation.cog_offset_m.x() + sign[1] * deviation.cog_offset_m.y()) / arm_m;
			level_rpm[i] = kHoverRpm * std::sqrt(share / deviation.thrust_coefficient_scale[i]);
		}
	}

	std::unique_ptr<PlantFeed> feed(double bias_time_constant_s) const
	{
		DetectorSettings settings;
		settings.bias_time_constant_s = bias_time_constant_s;
		auto f = std::make_unique<PlantFeed>(FlightPhase::flying, true, deviation, settings);
		f->command() = level_rpm;
		return f;
	}
};

double largest_index(const PlantFeed &feed)
{
	double largest = 0.0;

	for (const RotorReport &r : feed.detector.rotors()) {
		largest = std::max(largest, std::abs(r.propeller_index));
	}

	return largest;
}

}  // namespace

TEST(FailureDetector, TheAirframesOwnResidualIsLearntAndALossStandsOutOfIt)
{
	const OffModel airframe;
	auto unlearnt = airframe.feed(0.0);
	auto learnt = airframe.feed(0.5);
	EXPECT_LT(unlearnt->run_until_detection(2.5), 0.0);
	EXPECT_LT(learnt->run_until_detection(2.5), 0.0);
	EXPECT_GT(largest_index(*unlearnt), 0.08) << "the model error, read as losses";
	EXPECT_LT(largest_index(*learnt), 0.02) << "learnt in 5 time constants";
	EXPECT_LT(learnt->detector.rotors()[0].propeller_index, 0.02);

	// Rotor 0 makes 6 % less than modelled and carries more of the CoG: its propeller lost reads
	// short of 1 without the learnt residual, and is found later.
	unlearnt->plant().motor(0).remove_propeller();
	learnt->plant().motor(0).remove_propeller();
	const double t_unlearnt = unlearnt->run_until_detection(0.3);
	const double t_learnt = learnt->run_until_detection(0.3);
	EXPECT_GT(t_learnt, 0.0);
	EXPECT_LE(t_learnt, 0.08);
	EXPECT_EQ(learnt->detector.failed_rotor(), 0);
	EXPECT_TRUE(t_unlearnt < 0.0 || t_learnt <= t_unlearnt);
}

TEST(FailureDetector, APartialLossIsNeverLearntAsTheAirframes)
{
	const OffModel airframe;
	auto feed = airframe.feed(0.5);
	EXPECT_LT(feed->run_until_detection(2.5), 0.0);
	feed->plant().motor(1).damage_propeller(0.4);

	for (int k = 0; k < 100; k++) {  // 0.5 s, a time constant: learnt, it would have gone to 0.25
		feed->tick();
	}

	EXPECT_EQ(feed->detector.rotors()[1].state, RotorState::degraded);
	EXPECT_NEAR(feed->detector.rotors()[1].thrust_loss, 0.4, 0.08) << "the bias rolled back to before the loss";
	EXPECT_NEAR(feed->detector.rotors()[1].propeller_index, 0.4, 0.08);
}

TEST(FailureDetector, NotFiniteInputIsIgnoredAndCounted)
{
	PlantFeed feed;
	feed.run_until_detection(0.1);
	const auto before = feed.detector.rotors();
	DetectorInput in = feed.input();
	in.measured_rpm[0] = std::nan("");
	EXPECT_FALSE(feed.detector.update(in));
	in = feed.input();
	in.angular_acceleration_rad_s2.x() = INFINITY;
	EXPECT_FALSE(feed.detector.update(in));
	EXPECT_EQ(feed.detector.rejected_samples(), 2u);
	EXPECT_EQ(feed.detector.failed_rotor(), -1);

	for (int i = 0; i < 4; i++) {
		EXPECT_EQ(feed.detector.rotors()[i].motor_index, before[i].motor_index);
		EXPECT_EQ(feed.detector.rotors()[i].propeller_index, before[i].propeller_index);
	}
}

TEST(FailureDetector, LargeHealthyManoeuvreDetectsNothing)
{
	// Roll and pitch doublets with +-25 % thrust differences and a collective step: angular
	// accelerations of tens of rad/s^2, everything healthy.
	PlantFeed feed;
	double largest_alpha = 0.0;

	for (int k = 0; k < 120; k++) {
		const double t = k * 0.005;
		const double roll = 0.25 * std::sin(2 * M_PI * 3.0 * t), pitch = 0.25 * std::cos(2 * M_PI * 2.0 * t);
		const double collective = t > 0.3 ? 1.1 : 1.0;
		feed.command() = {kHoverRpm * collective * (1 - roll - pitch), kHoverRpm * collective * (1 + roll + pitch),
				  kHoverRpm * collective * (1 + roll - pitch), kHoverRpm * collective * (1 - roll + pitch)};
		feed.tick();
		largest_alpha = std::max(largest_alpha, feed.plant().angular_acceleration_rad_s2().head<2>().norm());
	}

	EXPECT_GT(largest_alpha, 20.0) << "the manoeuvre is large";
	EXPECT_EQ(feed.detector.failed_rotor(), -1);

	for (const RotorReport &r : feed.detector.rotors()) {
		EXPECT_EQ(r.state, RotorState::ok);
	}
}

TEST(FixedTimeDetector, FindsALostPropellerFromCommandsAlone)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		PlantFeed feed;

		for (int k = 0; k < 40; k++) {
			feed.tick();
		}

		EXPECT_EQ(feed.fixed_time.failed_rotor(), -1);
		feed.plant().motor(rotor).remove_propeller();
		int ticks = 0;

		while (feed.fixed_time.failed_rotor() < 0 && ticks < 60) {
			feed.tick();
			ticks++;
		}

		EXPECT_EQ(feed.fixed_time.failed_rotor(), rotor);
		EXPECT_LE(ticks * 0.005, 0.3) << "rotor " << rotor;
		EXPECT_GT(ticks * 0.005, 0.02) << "slower than the composite detector's observer";
	}
}

TEST(FailureDetector, YawStepsOfEverySizeDetectNothing)
{
	// A yaw step as the NMPC flies it: the rotors of one spin direction down, the others up, the
	// collective kept; the body's yaw acceleration follows the rotors through their lag, and the
	// sensors filter what the IMU measures. The observer compares like with like and stays quiet.
	for (const double step : {0.1, 0.2, 0.3, 0.4, 0.5}) {
		for (const double sign : {1.0, -1.0}) {
			PlantFeed feed(FlightPhase::flying, true);
			double largest_yaw_alpha = 0.0, largest_index = 0.0;

			for (int k = 0; k < 200; k++) {
				const double s = k >= 20 && k < 80 ? sign * step : (k >= 80 && k < 140 ? -sign * step : 0.0);
				const double down = std::sqrt(1.0 - s), up = std::sqrt(1.0 + s);  // thrust -s / +s per rotor
				feed.command() = {kHoverRpm * down, kHoverRpm * down, kHoverRpm * up, kHoverRpm * up};
				feed.tick();
				largest_yaw_alpha = std::max(largest_yaw_alpha, std::abs(feed.plant().angular_acceleration_rad_s2().z()));

				for (const RotorReport &r : feed.detector.rotors()) {
					largest_index = std::max(largest_index, r.propeller_index);
				}
			}

			EXPECT_GT(largest_yaw_alpha, 10.0 * step) << "the step turns the airframe";
			EXPECT_EQ(feed.detector.failed_rotor(), -1) << "yaw step " << sign * step;
			EXPECT_LT(largest_index, DetectorSettings{}.degraded_threshold)
				<< "yaw step " << sign * step << ": P_i stays below even the partial-loss threshold";
		}
	}
}

TEST(FailureDetector, ARotorExpectedToLiftLittleIsJudgedOnceCommandedUp)
{
	// Rotor 0 at idle (its pair spun down in a yaw step) loses its propeller: at its measured speed it
	// should lift 0.03 N, below FDD_PROP_MIN_T, so nothing is said; commanded back to hover thrust it
	// is found within the propeller goal. A yaw step that spins a pair to idle on an airframe off its
	// model (the SITL yaw manoeuvres with SIM_UNCERTAINTY 1) read as a lost propeller before.
	PlantFeed feed(FlightPhase::flying, true);
	feed.run_until_detection(0.2);
	feed.command()[0] = 1500.0;
	feed.run_until_detection(0.1);
	feed.plant().motor(0).remove_propeller();
	EXPECT_LT(feed.run_until_detection(0.1), 0.0) << "a rotor lifting almost nothing is not judged";
	feed.command()[0] = kHoverRpm;
	const double t = feed.run_until_detection(0.3);
	EXPECT_GT(t, 0.0);
	EXPECT_LE(t, 0.12);
	EXPECT_EQ(feed.detector.failed_rotor(), 0);
	EXPECT_EQ(feed.detector.rotors()[0].state, RotorState::propeller_failed);
}

TEST(FailureDetector, YawStepsOnAnAirframeOffItsModelDetectNothing)
{
	// The yaw torque is what a real airframe gets least right: kappa_t 20 % off per rotor, I_zz
	// 15 %, rotor inertia 20 %, and thrust coefficients 5 % off by spin direction (the total thrust
	// is off, the roll and pitch torques are not). The residual spreads over all four rotors alike
	// and reads as a lost propeller on the rotors turning slowly, unless a loss must be one rotor's.
	rfa::sim::VehicleDeviation deviation;
	deviation.yaw_torque_scale = {1.2, 1.2, 0.8, 0.8};
	deviation.inertia_scale = {1.0, 1.0, 1.15};
	deviation.rotor_inertia_scale = 1.2;
	deviation.thrust_coefficient_scale = {0.95, 0.95, 1.05, 1.05};

	auto yaw_steps_detect = [&](double isolation) {
		DetectorSettings settings;
		settings.propeller_isolation = isolation;
		settings.propeller_min_thrust_n = 0.0;  // the isolation test alone: the slow pair judged too

		for (const double step : {0.5, 0.7, 0.9}) {
			for (const double sign : {1.0, -1.0}) {
				PlantFeed feed(FlightPhase::flying, true, deviation, settings);

				for (int k = 0; k < 200; k++) {
					const double s = k >= 20 && k < 80 ? sign * step : (k >= 80 && k < 140 ? -sign * step : 0.0);
					const double down = std::sqrt(1.0 - s), up = std::sqrt(1.0 + s);
					feed.command() = {kHoverRpm * down, kHoverRpm * down, kHoverRpm * up, kHoverRpm * up};
					feed.tick();
				}

				if (feed.detector.failed_rotor() >= 0 || feed.detector.rotors()[0].state != RotorState::ok
				    || feed.detector.rotors()[1].state != RotorState::ok || feed.detector.rotors()[2].state != RotorState::ok
				    || feed.detector.rotors()[3].state != RotorState::ok) {
					return true;
				}
			}
		}

		return false;
	};

	EXPECT_TRUE(yaw_steps_detect(1.0)) << "without the isolation test the yaw model error reads as a loss";
	EXPECT_FALSE(yaw_steps_detect(DetectorSettings{}.propeller_isolation));

	// The isolation test leaves a real loss on the same airframe found as fast as the exact one.
	for (int rotor = 0; rotor < 4; rotor++) {
		PlantFeed feed(FlightPhase::flying, true, deviation);
		feed.run_until_detection(0.2);
		feed.plant().motor(rotor).remove_propeller();
		const double t = feed.run_until_detection(0.3);
		EXPECT_GT(t, 0.0) << "rotor " << rotor;
		EXPECT_LE(t, 0.12) << "rotor " << rotor;
		EXPECT_EQ(feed.detector.failed_rotor(), rotor);
	}
}

TEST(FixedTimeDetector, LargeHealthyManoeuvreDetectsNothing)
{
	PlantFeed feed;

	for (int k = 0; k < 120; k++) {
		const double t = k * 0.005;
		const double roll = 0.25 * std::sin(2 * M_PI * 3.0 * t), pitch = 0.25 * std::cos(2 * M_PI * 2.0 * t);
		feed.command() = {kHoverRpm * (1 - roll - pitch), kHoverRpm * (1 + roll + pitch), kHoverRpm * (1 + roll - pitch),
				  kHoverRpm * (1 - roll + pitch)};
		feed.tick();
	}

	EXPECT_EQ(feed.fixed_time.failed_rotor(), -1);
}

}  // namespace
