// SPDX-License-Identifier: MIT
// Offset-free NMPC: the disturbance observer on its own (convergence, noise, NaN, bounds, resets),
// the disturbed model's sensitivities, and the solver flying a vehicle that is not its model, with
// and without the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <nmpc/DisturbanceObserver.hpp>
#include <nmpc/FlatReference.hpp>
#include <nmpc/NmpcSolver.hpp>

namespace
{

using namespace rfa::nmpc;

constexpr uint64_t kTick_us = 5000;  // 200 Hz, as the module
constexpr double kTick_s = 5e-3;

/// The vehicle as it really is: the controller's model with other mass and inertia, per-rotor thrust
/// coefficients (the telemetry's thrust states k_n w^2 assume the nominal one) and a CoG away from
/// the rotors' centre, whose torque about the CoG is -r_c x T z_B. Stepped at 1 ms.
struct TrueVehicle {
	ModelParams params;
	Eigen::Vector4d thrust_scale{Eigen::Vector4d::Ones()};  ///< real thrust / thrust state
	Eigen::Vector3d cog_offset_m{Eigen::Vector3d::Zero()};  ///< body frame
	StateVector x{StateVector::Zero()};                     ///< thrust states: what telemetry reads

	void step_1ms(const InputVector &u)
	{
		constexpr double dt = 1e-3;
		ModelParams m = params;
		StateVector real = x;
		InputVector u_real = u;

		for (int i = 0; i < 4; i++) {
			real[idx::t + i] *= thrust_scale[i];
			u_real[i] *= thrust_scale[i];
		}

		const double total = real.segment<4>(idx::t).sum();
		m.torque_disturbance_n_m += Eigen::Vector3d(-cog_offset_m.y() * total, cog_offset_m.x() * total, 0.0);
		const StateVector next = step(real, u_real, dt, 1, m);
		const double decay = std::exp(-dt / params.motor_time_constant_s);
		const Eigen::Vector4d t = x.segment<4>(idx::t);
		x = next;
		x.segment<4>(idx::t) = u + (t - u) * decay;  // the rotor's own lag, propeller or not
	}
};

/// The perturbations of the task: mass +10 %, inertia +15 %, rotor 2's k_n -8 %, CoG 5 mm forward.
TrueVehicle perturbed_vehicle()
{
	TrueVehicle v;
	const ModelParams nominal;
	v.params.mass_kg = 1.10 * nominal.mass_kg;
	v.params.inertia_kg_m2 = 1.15 * nominal.inertia_kg_m2;
	v.thrust_scale[2] = 0.92;
	v.cog_offset_m = {0.005, 0.0, 0.0};
	return v;
}

/// Odometry noise of the SITL (position 3 mm, velocity 0.01 m/s, attitude 3 mrad, rates 0.005 rad/s).
struct OdometryNoise {
	std::mt19937 rng{7};
	std::normal_distribution<double> n{0.0, 1.0};

	StateVector apply(const StateVector &x)
	{
		StateVector y = x;

		for (int i = 0; i < 3; i++) {
			y[idx::p + i] += 0.003 * n(rng);
			y[idx::v + i] += 0.01 * n(rng);
			y[idx::w + i] += 0.005 * n(rng);
		}

		const Eigen::Vector3d tilt(0.003 * n(rng), 0.003 * n(rng), 0.003 * n(rng));
		const Eigen::Quaterniond q(x[idx::q], x[idx::q + 1], x[idx::q + 2], x[idx::q + 3]);
		const Eigen::Quaterniond noisy = q * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()));
		y.segment<4>(idx::q) << noisy.w(), noisy.x(), noisy.y(), noisy.z();
		return y;
	}
};

/// The solver (and, if enabled, the observer) flying a TrueVehicle at 200 Hz on its measured state,
/// references by flat_reference() from the solver's disturbed model, as the module does.
struct OffsetFreeLoop {
	TrueVehicle vehicle;
	NmpcSolver solver;
	DisturbanceObserver observer;
	ModelParams model;
	bool use_estimate;
	bool noisy{false};
	OdometryNoise noise;
	uint64_t time_us{0};

	OffsetFreeLoop(const TrueVehicle &truth, bool estimate, const Eigen::Vector3d &start) : vehicle(truth), use_estimate(estimate)
	{
		SolverSettings settings;
		EXPECT_TRUE(solver.configure(model, settings));
		EXPECT_TRUE(observer.configure(model, DisturbanceObserverParams{}));
		const double hover = model.mass_kg * model.gravity_m_s2 / 4;
		vehicle.x[idx::q] = 1.0;
		vehicle.x.segment<3>(idx::p) = start;
		vehicle.x.segment<4>(idx::t).setConstant(hover);
		solver.initialise(vehicle.x, InputVector::Constant(hover));
	}

	void fail_rotor(int rotor)
	{
		vehicle.thrust_scale[rotor] = 0.0;
		solver.set_failed_rotor(rotor, measured());
		observer.set_failed_rotor(rotor);
	}

	StateVector measured() { return noisy ? noise.apply(vehicle.x) : vehicle.x; }

	/// Flies `seconds`; returns the mean and the largest position error over the last `window_s`.
	bool fly(double seconds, const Eigen::Vector3d &target, double window_s, double &mean_error_m, double &max_error_m)
	{
		const int ticks = static_cast<int>(seconds / kTick_s);
		const int window_ticks = static_cast<int>(window_s / kTick_s);
		mean_error_m = 0.0;
		max_error_m = 0.0;

		for (int tick = 0; tick < ticks; tick++) {
			const StateVector x0 = measured();

			if (use_estimate) {
				observer.update(time_us, x0, true);
				EXPECT_TRUE(solver.set_disturbance(observer.force_n(), observer.torque_n_m()));
			}

			rfa::trajectory::FlatState flat;
			flat.position = target;
			const double yaw = std::atan2(2.0 * (x0[3] * x0[6] + x0[4] * x0[5]), 1.0 - 2.0 * (x0[5] * x0[5] + x0[6] * x0[6]));

			for (int k = 0; k <= solver.horizon(); k++) {
				solver.reference(k) = flat_reference(flat, solver.model(), solver.failed_rotor(), solver.failed_rotor() >= 0 ? yaw : 0.0);
			}

			solver.advance(kTick_s);
			solver.prepare();
			const SolveStatus status = solver.feedback(x0);

			if (status.result != SolveResult::ok) {
				ADD_FAILURE() << to_string(status.result) << " at tick " << tick;
				return false;
			}

			for (int k = 0; k < 5; k++) {
				vehicle.step_1ms(solver.first_input());
			}

			time_us += kTick_us;

			if (tick >= ticks - window_ticks) {
				const double error = (vehicle.x.segment<3>(idx::p) - target).norm();
				mean_error_m += error / window_ticks;
				max_error_m = std::max(max_error_m, error);
			}
		}

		return true;
	}
};

/// What the undisturbed model misses at a state the vehicle holds still (hover): m v' and I w'.
void disturbance_at_rest(const ModelParams &model, const StateVector &x, Eigen::Vector3d &force_n, Eigen::Vector3d &torque_n_m)
{
	std::array<double, kNx> xa;
	std::array<double, 4> t, rate{0, 0, 0, 0};

	for (int i = 0; i < kNx; i++) {
		xa[i] = x[i];
	}

	for (int i = 0; i < 4; i++) {
		t[i] = x[idx::t + i];
	}

	const std::array<double, kNx> dx = rigid_body_derivative(xa, t, rate, model);
	force_n = -model.mass_kg * Eigen::Vector3d(dx[idx::v], dx[idx::v + 1], dx[idx::v + 2]);
	torque_n_m = -model.inertia_kg_m2.cwiseProduct(Eigen::Vector3d(dx[idx::w], dx[idx::w + 1], dx[idx::w + 2]));
}

TEST(DisturbedModel, SensitivitiesStillMatchAutodiffAndTheDisturbanceOnlyShiftsTheStep)
{
	ModelParams m;
	m.force_disturbance_n << 0.8, -0.4, 1.2;
	m.torque_disturbance_n_m << 0.03, -0.02, 0.01;
	StateVector x = StateVector::Zero();
	const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
	x.segment<4>(idx::q) << q.w(), q.x(), q.y(), q.z();
	x.segment<3>(idx::v) << 1.0, -0.5, 0.2;
	x.segment<3>(idx::w) << 0.5, -1.0, 8.0;
	x.segment<4>(idx::t) << 2.5, 3.0, 2.8, 3.2;
	InputVector u;
	u << 3.0, 2.0, 4.0, 2.5;

	StateVector next_hand, next_ad;
	StateMatrix A_hand, A_ad;
	InputMatrix B_hand, B_ad;
	A_hand.setConstant(std::nan(""));
	B_hand.setConstant(std::nan(""));
	linearise_step(x, u, 0.05, 2, m, next_hand, A_hand, B_hand);
	linearise_step_autodiff(x, u, 0.05, 2, m, next_ad, A_ad, B_ad);
	EXPECT_LT((next_hand - next_ad).lpNorm<Eigen::Infinity>(), 1e-13);
	EXPECT_LT((A_hand - A_ad).lpNorm<Eigen::Infinity>(), 1e-11);
	EXPECT_LT((B_hand - B_ad).lpNorm<Eigen::Infinity>(), 1e-11);

	// Over a short step the disturbance adds d dt / m to v and I^-1 d dt to w.
	ModelParams nominal;
	const double dt = 1e-3;
	const StateVector with = step(x, u, dt, 1, m), without = step(x, u, dt, 1, nominal);
	const Eigen::Vector3d dv = (with - without).segment<3>(idx::v), dw = (with - without).segment<3>(idx::w);
	EXPECT_LT((dv - m.force_disturbance_n * dt / m.mass_kg).norm(), 1e-3 * dv.norm());
	EXPECT_LT((dw - m.torque_disturbance_n_m.cwiseQuotient(m.inertia_kg_m2) * dt).norm(), 2e-2 * dw.norm());
}

TEST(DisturbanceObserver, ParamsValidity)
{
	DisturbanceObserverParams p;
	EXPECT_TRUE(p.valid());
	std::string reason;
	p.time_constant_s = 0.0;
	EXPECT_FALSE(p.valid(&reason));
	EXPECT_FALSE(reason.empty());
	p = {};
	p.force_max_n = std::nan("");
	EXPECT_FALSE(p.valid());
	p = {};
	p.torque_max_n_m = -1.0;
	EXPECT_FALSE(p.valid());

	DisturbanceObserver observer;
	EXPECT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));
	p = {};
	p.time_constant_s = std::numeric_limits<double>::infinity();
	EXPECT_FALSE(observer.set_params(p));
	EXPECT_DOUBLE_EQ(observer.params().time_constant_s, DisturbanceObserverParams{}.time_constant_s);
}

TEST(OffsetFreeNmpc, HoversOnAPerturbedVehicleWithoutOffset)
{
	const Eigen::Vector3d target(0, 0, 1);
	double mean_with = 0, max_with = 0, mean_without = 0, max_without = 0;

	OffsetFreeLoop without(perturbed_vehicle(), false, target);
	ASSERT_TRUE(without.fly(8.0, target, 2.0, mean_without, max_without));
	OffsetFreeLoop with(perturbed_vehicle(), true, target);
	ASSERT_TRUE(with.fly(8.0, target, 2.0, mean_with, max_with));
	std::printf("steady hover error over the last 2 of 8 s: without estimate mean %.2f mm max %.2f mm, "
		    "with estimate mean %.3f mm max %.3f mm\n", 1e3 * mean_without, 1e3 * max_without, 1e3 * mean_with, 1e3 * max_with);
	const Eigen::Vector3d offset = without.vehicle.x.segment<3>(idx::p) - target;
	std::printf("offset without estimate: %.1f %.1f %.1f mm\n", 1e3 * offset.x(), 1e3 * offset.y(), 1e3 * offset.z());

	// 2 cm: a tenth of the lemniscate's RMSE bound, and ten times the noise-free solver's hover error.
	EXPECT_LT(max_with, 0.02);
	EXPECT_GT(mean_without, 5.0 * mean_with) << "the estimate must remove most of the offset";
	EXPECT_GT(mean_without, 0.02) << "the perturbations are large enough to show an offset";
}

TEST(OffsetFreeNmpc, EstimateConvergesToTheTrueDisturbance)
{
	const Eigen::Vector3d target(0, 0, 1);
	OffsetFreeLoop loop(perturbed_vehicle(), true, target);
	double mean = 0, max = 0;
	ASSERT_TRUE(loop.fly(8.0, target, 1.0, mean, max));
	Eigen::Vector3d force_true, torque_true;
	disturbance_at_rest(loop.model, loop.vehicle.x, force_true, torque_true);
	const Eigen::Vector3d force = loop.observer.force_n(), torque = loop.observer.torque_n_m();
	std::printf("force estimate %.4f %.4f %.4f N, true %.4f %.4f %.4f N\n", force.x(), force.y(), force.z(), force_true.x(),
		    force_true.y(), force_true.z());
	std::printf("torque estimate %.5f %.5f %.5f N m, true %.5f %.5f %.5f N m\n", torque.x(), torque.y(), torque.z(),
		    torque_true.x(), torque_true.y(), torque_true.z());

	// The hand calculation: -0.1 m0 g = -1.13 N from the extra mass, and -0.30 N that the weak
	// rotor 2's thrust state overstates (8 % of the 3.75 N it reads, loaded for the CoG's pitch
	// torque 5 mm x 12.4 N = 0.062 N m); that overstatement is also a_r 0.30 N = 0.013 N m in roll
	// and pitch, kappa_t 0.30 N = 0.003 N m in yaw.
	EXPECT_NEAR(force_true.z(), -1.43, 0.02);
	EXPECT_NEAR(torque_true.x(), -0.0134, 0.001);
	EXPECT_NEAR(torque_true.y(), 0.062 + 0.0134, 0.002);
	EXPECT_NEAR(torque_true.z(), -0.0032, 0.0005);
	EXPECT_LT((force - force_true).lpNorm<Eigen::Infinity>(), 0.02);
	EXPECT_LT((torque - torque_true).lpNorm<Eigen::Infinity>(), 5e-4);
}

TEST(OffsetFreeNmpc, OdometryNoiseKeepsTheEstimateSteady)
{
	const Eigen::Vector3d target(0, 0, 1);
	OffsetFreeLoop loop(perturbed_vehicle(), true, target);
	loop.noisy = true;
	double mean = 0, max = 0;
	ASSERT_TRUE(loop.fly(6.0, target, 1.0, mean, max));
	// Spread of the estimate over 2 s of noisy flight, against what a single residual sample carries.
	Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), force_sq = Eigen::Vector3d::Zero(), raw_sq = Eigen::Vector3d::Zero();
	Eigen::Vector3d torque_sum = Eigen::Vector3d::Zero(), torque_sq = Eigen::Vector3d::Zero();
	const int samples = 400;

	for (int i = 0; i < samples; i++) {
		double m = 0, x = 0;
		ASSERT_TRUE(loop.fly(kTick_s, target, kTick_s, m, x));
		force_sum += loop.observer.force_n();
		force_sq += loop.observer.force_n().cwiseAbs2();
		torque_sum += loop.observer.torque_n_m();
		torque_sq += loop.observer.torque_n_m().cwiseAbs2();
		raw_sq += loop.observer.raw_force_n().cwiseAbs2();
	}

	const Eigen::Vector3d force_mean = force_sum / samples, torque_mean = torque_sum / samples;
	const Eigen::Vector3d force_std = (force_sq / samples - force_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
	const Eigen::Vector3d torque_std = (torque_sq / samples - torque_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
	const double raw_rms = std::sqrt(raw_sq.maxCoeff() / samples);
	std::printf("noisy odometry: force estimate std %.4f %.4f %.4f N (raw residual rms up to %.2f N), "
		    "torque std %.6f %.6f %.6f N m, hover error mean %.4f m\n", force_std.x(), force_std.y(), force_std.z(),
		    raw_rms, torque_std.x(), torque_std.y(), torque_std.z(), mean);

	// m sigma_v / tau = 0.023 N; a 5 mm CoG error is 0.06 N m.
	EXPECT_LT(force_std.maxCoeff(), 0.06);
	EXPECT_LT(torque_std.maxCoeff(), 2e-3);
	EXPECT_GT(raw_rms, 1.0) << "a single sample is far noisier than the estimate";
	EXPECT_LT(mean, 0.03);
}

/// A vehicle held still on its model by thrusts that balance a known disturbance: the observer
/// alone has to learn it.
struct OpenLoop {
	ModelParams truth;
	StateVector x{StateVector::Zero()};
	uint64_t time_us{0};

	OpenLoop()
	{
		truth.force_disturbance_n << 0.4, -0.3, -0.8;
		truth.torque_disturbance_n_m << 0.002, -0.001, 0.003;
		rfa::trajectory::FlatState hover;
		hover.position << 0, 0, 1;
		const StageReference balance = flat_reference(hover, truth, -1, 0.0);
		x[idx::q] = 1.0;
		x.segment<3>(idx::p) = hover.position;
		x.segment<4>(idx::q) << balance.attitude[0], balance.attitude[1], balance.attitude[2], balance.attitude[3];
		x.segment<4>(idx::t) = balance.thrust;
	}

	/// One 200 Hz tick of the vehicle.
	void next()
	{
		for (int k = 0; k < 5; k++) {
			x = step(x, x.segment<4>(idx::t), 1e-3, 1, truth);
		}

		time_us += kTick_us;
	}

	/// One tick, then its sample to `observer`.
	DisturbanceUpdate feed(DisturbanceObserver &observer, bool learn = true)
	{
		next();
		return observer.update(time_us, x, learn);
	}
};

TEST(DisturbanceObserver, HeldVehicleStaysStill)
{
	OpenLoop plant;
	const StateVector start = plant.x;

	for (int i = 0; i < 200; i++) {
		plant.next();
	}

	EXPECT_LT((plant.x - start).lpNorm<Eigen::Infinity>(), 1e-6) << "the balancing thrusts hold the disturbed model";
}

TEST(DisturbanceObserver, NanAndInfChangeNothing)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	ASSERT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));

	for (int i = 0; i < 200; i++) {
		ASSERT_NE(plant.feed(observer), DisturbanceUpdate::outlier);
	}

	const Eigen::Vector3d force = observer.force_n(), torque = observer.torque_n_m();
	ASSERT_GT(force.norm(), 0.1);
	plant.next();
	const double values[] = {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

	for (double v : values) {
		for (int i = 0; i < kNx; i++) {
			StateVector x = plant.x;
			x[i] = v;
			EXPECT_EQ(observer.update(plant.time_us, x, true), DisturbanceUpdate::not_finite) << "state " << i;
			EXPECT_EQ(observer.force_n(), force);
			EXPECT_EQ(observer.torque_n_m(), torque);
		}
	}

	StateVector no_attitude = plant.x;
	no_attitude.segment<4>(idx::q).setZero();
	EXPECT_EQ(observer.update(plant.time_us, no_attitude, true), DisturbanceUpdate::not_finite);
	EXPECT_EQ(observer.force_n(), force);

	// The next good sample spans the interval since the last good one and learns as usual.
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::updated);
	EXPECT_TRUE(observer.force_n().allFinite() && observer.torque_n_m().allFinite());
	EXPECT_LT((observer.force_n() - force).norm(), 0.05);
}

TEST(DisturbanceObserver, ConvergesOnTheModelAndStaysWithinItsBounds)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	DisturbanceObserverParams params;
	ASSERT_TRUE(observer.configure(ModelParams{}, params));

	for (int i = 0; i < 1200; i++) {  // 6 s = 12 tau
		plant.feed(observer);
	}

	EXPECT_LT((observer.force_n() - plant.truth.force_disturbance_n).lpNorm<Eigen::Infinity>(), 1e-3)
		<< observer.force_n().transpose() << " / " << observer.torque_n_m().transpose();
	EXPECT_LT((observer.torque_n_m() - plant.truth.torque_disturbance_n_m).lpNorm<Eigen::Infinity>(), 1e-5);

	// Tighter bounds: the estimate sits on them, per axis, and stays finite.
	params.force_max_n = 0.5;
	params.torque_max_n_m = 0.0015;
	ASSERT_TRUE(observer.set_params(params));

	for (int i = 0; i < 400; i++) {
		plant.feed(observer);
		ASSERT_TRUE(observer.force_n().allFinite() && observer.torque_n_m().allFinite());
		ASSERT_LE(observer.force_n().lpNorm<Eigen::Infinity>(), 0.5);
		ASSERT_LE(observer.torque_n_m().lpNorm<Eigen::Infinity>(), 0.0015);
	}

	EXPECT_DOUBLE_EQ(observer.force_n().z(), -0.5);
	EXPECT_NEAR(observer.force_n().x(), 0.4, 1e-3);
	EXPECT_DOUBLE_EQ(observer.torque_n_m().z(), 0.0015);

	// An implausible jump (a contact, an estimator reset) is no disturbance to learn.
	plant.next();
	StateVector jump = plant.x;
	jump[idx::v + 2] += 1.0;  // 200 m/s^2 over one tick
	const Eigen::Vector3d before = observer.force_n();
	EXPECT_EQ(observer.update(plant.time_us, jump, true), DisturbanceUpdate::outlier);
	EXPECT_EQ(observer.force_n(), before);
}

TEST(DisturbanceObserver, HoldsThroughASuddenChangeBeyondItsBounds)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	ASSERT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));

	for (int i = 0; i < 1200; i++) {
		plant.feed(observer);
	}

	const Eigen::Vector3d learnt = observer.torque_n_m();
	// A lost propeller's roll torque, a_r 2.8 N: the failure detector's to find, and its
	// reconfiguration resets the estimate; meanwhile the estimate holds.
	plant.truth.torque_disturbance_n_m.x() += 0.125;
	int held = 0;

	for (int i = 0; i < 100; i++) {  // 0.5 s
		held += plant.feed(observer) == DisturbanceUpdate::sudden_change ? 1 : 0;
	}

	EXPECT_GE(held, 90) << "held from the first few ticks on";
	EXPECT_LT((observer.torque_n_m() - learnt).lpNorm<Eigen::Infinity>(), 0.01) << "a few ticks of dt / tau of the change";

	// Still there after the hold: a real change, learnt up to the bound.
	for (int i = 0; i < 600; i++) {
		plant.feed(observer);
	}

	EXPECT_DOUBLE_EQ(observer.torque_n_m().x(), DisturbanceObserverParams{}.torque_max_n_m);
}

TEST(DisturbanceObserver, HoldsWhileARotorIsOffItsCommand)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	ASSERT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));

	for (int i = 0; i < 200; i++) {
		plant.next();
		ASSERT_NE(observer.update(plant.time_us, plant.x, plant.x.segment<4>(idx::t), true), DisturbanceUpdate::sudden_change);
	}

	// Rotor 1 lost its drive: its command rises while its thrust does not follow. The motion is
	// unchanged here, so only the command gap can hold the estimate.
	const Eigen::Vector3d learnt = observer.force_n();
	int held = 0;

	for (int i = 0; i < 60; i++) {
		plant.next();
		InputVector commanded = plant.x.segment<4>(idx::t);
		commanded[1] += 3.0;
		held += observer.update(plant.time_us, plant.x, commanded, true) == DisturbanceUpdate::sudden_change ? 1 : 0;
	}

	EXPECT_GE(held, 50) << "held once the gap is through the 30 ms filter";
	EXPECT_LT((observer.force_n() - learnt).norm(), 0.05);

	// The failed rotor's command is not checked once the failure is known (the vehicle, with that
	// rotor's thrust gone, tumbles as the model predicts).
	observer.set_failed_rotor(1);
	plant.x[idx::t + 1] = 0.0;
	plant.next();
	observer.update(plant.time_us, plant.x, true);

	for (int i = 0; i < 20; i++) {
		plant.next();
		InputVector commanded = plant.x.segment<4>(idx::t);
		commanded[1] += 3.0;
		EXPECT_NE(observer.update(plant.time_us, plant.x, commanded, true), DisturbanceUpdate::sudden_change);
	}
}

TEST(DisturbanceObserver, ResetsOnArmingKeepsTheAirframeThroughAFailure)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	ASSERT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::anchored);
	EXPECT_EQ(observer.update(plant.time_us, plant.x, true), DisturbanceUpdate::same_sample);

	for (int i = 0; i < 200; i++) {
		EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::updated);
	}

	const Eigen::Vector3d learnt = observer.force_n();
	ASSERT_GT(learnt.norm(), 0.1);

	// The same failure configuration again: nothing happens.
	observer.set_failed_rotor(-1);
	EXPECT_EQ(observer.force_n(), learnt);
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::updated);

	// A new one: the force and the roll and pitch torque stay (the same airframe), the yaw torque
	// goes, and the next sample only anchors.
	const Eigen::Vector3d force_before = observer.force_n(), torque_before = observer.torque_n_m();
	observer.set_failed_rotor(2);
	EXPECT_EQ(observer.failed_rotor(), 2);
	EXPECT_EQ(observer.force_n(), force_before);
	EXPECT_EQ(observer.torque_n_m().head<2>(), torque_before.head<2>());
	EXPECT_EQ(observer.torque_n_m().z(), 0.0);
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::anchored);
	EXPECT_EQ(observer.force_n(), force_before);
	observer.set_failed_rotor(7);  // out of range: none, a change again
	EXPECT_EQ(observer.failed_rotor(), -1);

	for (int i = 0; i < 100; i++) {
		plant.feed(observer);
	}

	ASSERT_GT(observer.force_n().norm(), 0.05);
	observer.reset();  // arming
	EXPECT_TRUE(observer.force_n().isZero(0.0) && observer.torque_n_m().isZero(0.0));
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::anchored);
}

TEST(DisturbanceObserver, LearnsNothingOnTheGroundOrAcrossGaps)
{
	OpenLoop plant;
	DisturbanceObserver observer;
	ASSERT_TRUE(observer.configure(ModelParams{}, DisturbanceObserverParams{}));
	EXPECT_EQ(plant.feed(observer, false), DisturbanceUpdate::anchored);

	for (int i = 0; i < 400; i++) {
		EXPECT_EQ(plant.feed(observer, false), DisturbanceUpdate::held);
	}

	EXPECT_TRUE(observer.force_n().isZero(0.0) && observer.torque_n_m().isZero(0.0));
	// Learning resumes over one tick, not over the 2 s held: one step of dt / tau.
	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::updated);
	EXPECT_LT(observer.force_n().norm(), 0.02);

	// A 100 ms gap in the odometry: the sample starts a new interval.
	for (int i = 0; i < 19; i++) {
		plant.next();
	}

	EXPECT_EQ(plant.feed(observer), DisturbanceUpdate::anchored);
	// Time going backwards (a restarted estimator): anchored too.
	EXPECT_EQ(observer.update(plant.time_us - 2 * kTick_us, plant.x, true), DisturbanceUpdate::anchored);
}

TEST(OffsetFreeNmpc, HoversOnThreeRotorsOfAPerturbedVehicle)
{
	// Spinning, a torque bias matters most: yaw torque coefficient +20 % and yaw damping -30 % on top
	// of the perturbations above (the spin goes from 11 to ~19 rad/s). A rear rotor fails: with the
	// CoG 5 mm forward and the weak rotor 2 in front, losing a front rotor saturates rotor 2, and the
	// vehicle comes down with or without the estimate.
	TrueVehicle truth = perturbed_vehicle();
	truth.params.yaw_torque_coefficient_m *= 1.2;
	truth.params.yaw_damping_n_m_s *= 0.7;
	const Eigen::Vector3d target(0, 0, 1);

	for (int rotor : {1, 3}) {
		double mean[2] = {0, 0}, max[2] = {0, 0}, spin[2] = {0, 0};

		for (int with = 0; with < 2; with++) {
			OffsetFreeLoop loop(truth, with == 1, target);
			double m = 0, x = 0;
			ASSERT_TRUE(loop.fly(3.0, target, 1.0, m, x));
			loop.fail_rotor(rotor);
			ASSERT_TRUE(loop.fly(15.0, target, 5.0, mean[with], max[with])) << "rotor " << rotor << (with ? " with" : " without");
			spin[with] = std::abs(loop.vehicle.x[idx::w + 2]);
		}

		std::printf("rotor %d failed, last 5 of 15 s: without estimate mean %.4f m max %.4f m spin %.1f rad/s, "
			    "with estimate mean %.4f m max %.4f m spin %.1f rad/s\n", rotor, mean[0], max[0], spin[0], mean[1], max[1],
			    spin[1]);
		// 1 cm: the three-rotor hover of the model itself holds ~2 mm (NmpcClosedLoop holds 15 cm on
		// the richer plant with its unmodelled rotor dynamics).
		EXPECT_LT(max[1], 0.01) << "rotor " << rotor;
		EXPECT_GT(mean[0], 5.0 * mean[1]) << "rotor " << rotor;
		EXPECT_GT(spin[1], 11.0) << "rotor " << rotor;
		EXPECT_LT(spin[1], 22.0) << "rotor " << rotor;
	}
}

}  // namespace
