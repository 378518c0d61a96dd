// SPDX-License-Identifier: MIT
// The solver flying the plant (truth state, 200 Hz, no bus): hover, a step, and hover on three
// rotors after a propeller loss with failure information at the failure instant.
#include <gtest/gtest.h>

#include <cmath>

#include <nmpc/NmpcSolver.hpp>
#include <nmpc/test/plant_state.hpp>
#include <test_helpers/SimulatedPlant.hpp>

namespace
{

using namespace rfa::nmpc;

struct ClosedLoop {
	rfa::sim::PlantParams plant_params;
	rfa::sim::QuadrotorPlant plant;
	NmpcSolver solver;
	ModelParams model;
	double kn;
	double max_error_after_settle{0.0};

	ClosedLoop(const Eigen::Vector3d &start)
	{
		plant_params.ground = false;
		plant.set_params(plant_params);
		rfa::sim::RigidBodyState s;
		s.position_m = start;
		plant.reset(s, false);
		kn = plant_params.vehicle.thrust_coefficient_n_rpm2;
		model.gravity_m_s2 = plant_params.gravity_m_s2;
		SolverSettings settings;
		EXPECT_TRUE(solver.configure(model, settings));
		const double hover = model.mass_kg * model.gravity_m_s2 / 4;

		for (int i = 0; i < 4; i++) {
			plant.motor(i).set_speed_rpm(std::sqrt(hover / kn));
		}

		solver.initialise(state(), InputVector::Constant(hover));
	}

	StateVector state() const { return state_of(plant); }

	void set_hover_reference(const Eigen::Vector3d &target)
	{
		const double weight = model.mass_kg * model.gravity_m_s2;
		Eigen::Vector4d thrust = Eigen::Vector4d::Constant(weight / 4);

		if (solver.failed_rotor() >= 0) {
			const int failed = solver.failed_rotor();
			const int opposite = rfa::RotorGeometry::kOpposite[failed];

			for (int i = 0; i < 4; i++) {
				thrust[i] = (i == failed || i == opposite) ? 0.0 : weight / 2;
			}
		}

		for (int k = 0; k <= solver.horizon(); k++) {
			StageReference &r = solver.reference(k);
			r.position = target;
			r.velocity.setZero();
			r.thrust = thrust;
			r.input = thrust;
		}
	}

	/// Flies `seconds` at 200 Hz towards `target`; returns false on a failed solve.
	bool fly(double seconds, const Eigen::Vector3d &target, double settle_after_s = 1e9)
	{
		const int ticks = static_cast<int>(seconds * 200);

		for (int tick = 0; tick < ticks; tick++) {
			set_hover_reference(target);
			solver.advance(0.005);
			solver.prepare();
			const SolveStatus status = solver.feedback(state());

			if (status.result != SolveResult::ok) {
				ADD_FAILURE() << to_string(status.result) << " at tick " << tick;
				return false;
			}

			fly_thrusts(plant, solver.first_input());

			if (tick * 0.005 >= settle_after_s) {
				max_error_after_settle = std::max(max_error_after_settle, (plant.state().position_m - target).norm());
			}
		}

		return true;
	}
};

TEST(NmpcClosedLoop, HoldsHoverAndTakesAStep)
{
	ClosedLoop loop({0, 0, 1});
	ASSERT_TRUE(loop.fly(2.0, {0, 0, 1}));
	EXPECT_LT((loop.plant.state().position_m - Eigen::Vector3d(0, 0, 1)).norm(), 0.005);

	ASSERT_TRUE(loop.fly(4.0, {1, -0.5, 1.5}, 3.0));
	EXPECT_LT(loop.max_error_after_settle, 0.02) << "settled within 3 s of a 1.2 m step";
}

TEST(NmpcClosedLoop, HoversOnThreeRotorsAfterAPropellerLoss)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		ClosedLoop loop({0, 0, 1});
		ASSERT_TRUE(loop.fly(1.0, {0, 0, 1}));
		loop.plant.motor(rotor).remove_propeller();
		loop.solver.set_failed_rotor(rotor, loop.state());
		ASSERT_TRUE(loop.fly(10.0, {0, 0, 1}, 5.0)) << "rotor " << rotor;
		const double spin = std::abs(loop.plant.state().angular_velocity_rad_s.z());
		EXPECT_GT(spin, 7.0) << "rotor " << rotor;
		EXPECT_LT(spin, 14.0) << "rotor " << rotor;
		EXPECT_LT(loop.max_error_after_settle, 0.15) << "rotor " << rotor;
	}
}

}  // namespace
