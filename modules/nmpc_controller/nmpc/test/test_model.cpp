// SPDX-License-Identifier: MIT
// The controller's model: AD sensitivities against finite differences, agreement with the plant,
// and the tilt-prioritised attitude error.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <nmpc/AttitudeError.hpp>
#include <nmpc/NmpcSolver.hpp>
#include <nmpc/QuadrotorModel.hpp>
#include <test_helpers/SimulatedPlant.hpp>

namespace
{

using namespace rfa::nmpc;

StateVector flying_state()
{
	StateVector x = StateVector::Zero();
	x.segment<3>(idx::p) << 0.3, -0.2, 1.1;
	const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
	x.segment<4>(idx::q) << q.w(), q.x(), q.y(), q.z();
	x.segment<3>(idx::v) << 1.0, -0.5, 0.2;
	x.segment<3>(idx::w) << 0.5, -1.0, 8.0;
	x.segment<4>(idx::t) << 2.5, 3.0, 2.8, 3.2;
	return x;
}

TEST(NmpcModel, SensitivitiesMatchFiniteDifferences)
{
	ModelParams m;
	const StateVector x = flying_state();
	InputVector u;
	u << 3.0, 2.0, 4.0, 2.5;
	StateVector next;
	StateMatrix A;
	InputMatrix B;
	A.setConstant(std::nan(""));
	B.setConstant(std::nan(""));
	linearise_step(x, u, 0.05, 2, m, next, A, B);
	EXPECT_TRUE((next - step(x, u, 0.05, 2, m)).isZero(1e-14));

	const double h = 1e-6;

	for (int i = 0; i < kNx; i++) {
		StateVector plus = x, minus = x;
		plus[i] += h;
		minus[i] -= h;
		const StateVector column = (step(plus, u, 0.05, 2, m) - step(minus, u, 0.05, 2, m)) / (2 * h);
		EXPECT_LT((A.col(i) - column).lpNorm<Eigen::Infinity>(), 1e-6) << "state " << i;
	}

	for (int i = 0; i < kNu; i++) {
		InputVector plus = u, minus = u;
		plus[i] += h;
		minus[i] -= h;
		const StateVector column = (step(x, plus, 0.05, 2, m) - step(x, minus, 0.05, 2, m)) / (2 * h);
		EXPECT_LT((B.col(i) - column).lpNorm<Eigen::Infinity>(), 1e-6) << "input " << i;
	}
}

TEST(NmpcModel, HandDerivedSensitivitiesEqualAutodiff)
{
	ModelParams m;
	StateVector spinning = flying_state();
	spinning.segment<3>(idx::w) << 1.5, -2.0, 11.0;
	spinning[idx::t] = 0.0;  // a rotor without its propeller: no momentum term, no reaction
	StateVector hover = StateVector::Zero();
	hover[idx::q] = 1.0;
	hover.segment<4>(idx::t).setConstant(2.82);
	InputVector u;
	u << 3.0, 2.0, 4.0, 2.5;
	InputVector u_failed = u;
	u_failed[0] = 0.0;

	struct Case {
		StateVector x;
		InputVector u;
		int substeps;
	};
	const Case cases[] = {{flying_state(), u, 1}, {flying_state(), u, 3}, {spinning, u_failed, 1}, {hover, u, 2}};

	// With a learnt rate torque too (three rotors, SpinGainEstimator).
	ModelParams learnt = m;
	learnt.rate_torque_n_m_s << 0.001, -0.004, 0.003, 0.002;

	for (const ModelParams &model : {m, learnt}) {
		for (const Case &c : cases) {
			StateVector next_hand, next_ad;
			StateMatrix A_hand, A_ad;
			InputMatrix B_hand, B_ad;
			linearise_step(c.x, c.u, 0.05, c.substeps, model, next_hand, A_hand, B_hand);
			linearise_step_autodiff(c.x, c.u, 0.05, c.substeps, model, next_ad, A_ad, B_ad);
			EXPECT_LT((next_hand - next_ad).lpNorm<Eigen::Infinity>(), 1e-13);
			EXPECT_LT((A_hand - A_ad).lpNorm<Eigen::Infinity>(), 1e-11) << "substeps " << c.substeps;
			EXPECT_LT((B_hand - B_ad).lpNorm<Eigen::Infinity>(), 1e-11) << "substeps " << c.substeps;
		}
	}
}

TEST(NmpcModel, JacobianStructureTheCondensingRelies)
{
	ModelParams m;
	InputVector u;
	u << 3.0, 2.0, 4.0, 2.5;
	StateVector next;
	StateMatrix A;
	InputMatrix B;
	linearise_step(flying_state(), u, 0.05, 1, m, next, A, B);
	EXPECT_TRUE((A.block<3, 3>(0, 0).isIdentity(0.0))) << "position feeds only itself";
	EXPECT_TRUE((A.block<kNx - 3, 3>(3, 0).isZero(0.0)));
	EXPECT_TRUE((A.block<4, kNx - 4>(idx::t, 0).isZero(0.0))) << "thrust states depend on themselves";
	EXPECT_TRUE((A.block<4, 4>(idx::t, idx::t).isDiagonal(0.0)));
}

TEST(NmpcModel, AgreesWithThePlant)
{
	rfa::sim::PlantParams plant_params;
	plant_params.ground = false;
	rfa::sim::QuadrotorPlant plant(plant_params);
	const StateVector x = flying_state();
	rfa::sim::RigidBodyState s;
	s.position_m = x.segment<3>(idx::p);
	s.attitude = Eigen::Quaterniond(x[idx::q], x[idx::q + 1], x[idx::q + 2], x[idx::q + 3]);
	s.velocity_m_s = x.segment<3>(idx::v);
	s.angular_velocity_rad_s = x.segment<3>(idx::w);
	plant.reset(s, false);
	const double kn = plant_params.vehicle.thrust_coefficient_n_rpm2;
	InputVector u;
	u << 3.0, 2.0, 4.0, 2.5;
	std::array<double, 4> rpm;

	for (int i = 0; i < 4; i++) {
		plant.motor(i).set_speed_rpm(std::sqrt(x[idx::t + i] / kn));
		rpm[i] = std::sqrt(u[i] / kn);
	}

	for (int k = 0; k < 50; k++) {
		plant.step(0.001, rpm);
	}

	ModelParams m;
	m.gravity_m_s2 = plant_params.gravity_m_s2;
	m.rotor_inertia_kg_m2 = plant_params.motor.rotor_inertia_kg_m2;
	const StateVector predicted = step(x, u, 0.05, 4, m);
	// The plant lags the rotor speed (DESIGN.md), the model the thrust (paper Eq. 6): over 50 ms
	// they differ by a few percent of the thrust step, and the states by what that thrust moves.
	EXPECT_LT((predicted.segment<3>(idx::p) - plant.state().position_m).norm(), 2e-4);
	EXPECT_LT((predicted.segment<3>(idx::v) - plant.state().velocity_m_s).norm(), 5e-3);
	EXPECT_LT((predicted.segment<3>(idx::w) - plant.state().angular_velocity_rad_s).norm(), 2e-2);

	for (int i = 0; i < 4; i++) {
		EXPECT_NEAR(predicted[idx::t + i], plant.motor(i).thrust_n(), 0.05 * std::abs(u[i] - x[idx::t + i])) << i;
	}
}

TEST(NmpcModel, TiltPrioritisedErrorSeparatesTiltAndYaw)
{
	auto quat = [](const Eigen::Quaterniond & q) { return std::array<double, 4> {q.w(), q.x(), q.y(), q.z()}; };
	const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();

	// A pure yaw error shows only in the yaw entry.
	const auto yaw_only = attitude_residual(quat(level), quat(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()))));
	EXPECT_NEAR(yaw_only[0], 0.0, 1e-12);
	EXPECT_NEAR(yaw_only[1], 0.0, 1e-12);
	EXPECT_NEAR(yaw_only[2], 0.0, 1e-12);
	EXPECT_NEAR(yaw_only[3], std::sin(0.5), 1e-12);

	// A pure tilt shows only in the tilt entries, whatever the heading.
	for (double yaw : {0.0, 1.0, 2.5, -3.0}) {
		const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
		const Eigen::Quaterniond q_ref = q * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
		const auto r = attitude_residual(quat(q), quat(q_ref));
		EXPECT_NEAR(r[0], std::sin(0.15), 1e-12) << yaw;
		EXPECT_NEAR(r[1], 0.0, 1e-12);
		EXPECT_NEAR(r[3], 0.0, 1e-12);
	}

	// Upside down: finite, no yaw.
	const auto flipped = attitude_residual(quat(level), quat(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))));

	for (double v : flipped) {
		EXPECT_TRUE(std::isfinite(v));
	}

	EXPECT_NEAR(flipped[0], 1.0, 1e-12);
	EXPECT_NEAR(flipped[3], 0.0, 1e-12);
}

TEST(NmpcModel, AnAxisTurnComparesThatAxisWithTheReference)
{
	auto quat = [](const Eigen::Quaterniond & q) { return std::array<double, 4> {q.w(), q.x(), q.y(), q.z()}; };
	// The body tilted 20 deg with its spin axis n (20 deg from z_B) vertical: no tilt error through the
	// turn that takes z_B to n, whatever the heading; 20 deg of it without.
	const Eigen::Vector3d n = Eigen::AngleAxisd(0.35, Eigen::Vector3d(1, 1, 0).normalized()) * Eigen::Vector3d::UnitZ();
	const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n);

	for (double yaw : {0.0, 1.0, -2.0}) {
		const Eigen::Quaterniond body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
						* Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ());
		ASSERT_TRUE((body * n).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
		const auto turned = attitude_residual(compose(quat(body), quat(turn)), quat(Eigen::Quaterniond::Identity()));
		EXPECT_NEAR(turned[0], 0.0, 1e-12) << yaw;
		EXPECT_NEAR(turned[1], 0.0, 1e-12) << yaw;
		EXPECT_NEAR(turned[2], 0.0, 1e-12) << yaw;
		const auto plain = attitude_residual(quat(body), quat(Eigen::Quaterniond::Identity()));
		EXPECT_NEAR(std::hypot(plain[0], plain[1]), std::sin(0.35 / 2), 1e-12) << yaw;
	}
}

TEST(NmpcModel, AttitudeJacobianMatchesFiniteDifferences)
{
	const std::array<double, 4> q_ref{0.9, 0.1, -0.3, 0.2};
	const double norm = std::sqrt(0.81 + 0.01 + 0.09 + 0.04);
	const std::array<double, 4> ref{q_ref[0] / norm, q_ref[1] / norm, q_ref[2] / norm, q_ref[3] / norm};
	const StateVector x = flying_state();
	using D4 = Dual<4>;
	std::array<D4, 4> q;

	for (int i = 0; i < 4; i++) {
		q[i] = D4(x[idx::q + i], i);
	}

	const auto r = attitude_residual(q, ref);

	for (int j = 0; j < 4; j++) {
		std::array<double, 4> plus, minus;

		for (int i = 0; i < 4; i++) {
			plus[i] = minus[i] = x[idx::q + i];
		}

		plus[j] += 1e-7;
		minus[j] -= 1e-7;
		const auto rp = attitude_residual(plus, ref);
		const auto rm = attitude_residual(minus, ref);

		for (int i = 0; i < 4; i++) {
			EXPECT_NEAR(r[i].d[j], (rp[i] - rm[i]) / 2e-7, 1e-6) << i << "," << j;
		}
	}
}

}  // namespace

namespace
{

TEST(NmpcSolver, InputsAreDefinedBeforeTheFirstSolve)
{
	rfa::nmpc::NmpcSolver solver;
	EXPECT_TRUE(solver.first_input().isZero(0.0));
	EXPECT_EQ(solver.feedback(rfa::nmpc::StateVector::Zero()).result, rfa::nmpc::SolveResult::not_initialised);
}

}  // namespace
