// SPDX-License-Identifier: MIT
// Settings that change in flight, refused settings with their reasons, and the phase times of a tick.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nmpc/NmpcSolver.hpp>

namespace
{

using namespace rfa::nmpc;

StateVector hover_state(const ModelParams &m)
{
	StateVector x = StateVector::Zero();
	x[idx::q] = 1.0;
	x[idx::p + 2] = 1.0;
	x.segment<4>(idx::t).setConstant(m.mass_kg * m.gravity_m_s2 / 4);
	return x;
}

struct Hovering {
	ModelParams model;
	NmpcSolver solver;
	StateVector x0;

	Hovering()
	{
		EXPECT_TRUE(solver.configure(model, SolverSettings{}));
		x0 = hover_state(model);
		solver.initialise(x0, x0.segment<4>(idx::t));

		for (int k = 0; k <= solver.horizon(); k++) {
			solver.reference(k).position = Eigen::Vector3d(0, 0, 1);
			solver.reference(k).thrust = x0.segment<4>(idx::t);
			solver.reference(k).input = x0.segment<4>(idx::t);
		}
	}

	SolveStatus tick(const StateVector &x)
	{
		solver.prepare();
		return solver.feedback(x);
	}
};

TEST(SolverSettings, EachInvalidSettingIsNamed)
{
	std::string reason;
	SolverSettings s;
	EXPECT_TRUE(s.valid(&reason));

	s = {};
	s.horizon = 21;
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, "the horizon must have 2 to 20 nodes");

	s = {};
	s.weights.attitude.yaw = -1.0;
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, "state weights must be finite and not negative");

	s = {};
	s.weights.position[2] = std::nan("");
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, "state weights must be finite and not negative");

	s = {};
	s.weights.input[1] = 0.0;
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, "input weights must be positive (they keep the QP strictly convex)");

	s = {};
	s.rate_max_rad_s[2] = 0.0;
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, "body-rate bounds must be positive");
}

TEST(NmpcSolver, WeightsChangedInFlightActFromTheNextTick)
{
	Hovering h;
	StateVector displaced = h.x0;
	displaced[idx::p + 0] = 0.5;  // half a metre off in x
	ASSERT_EQ(h.tick(displaced).result, SolveResult::ok);

	// Two copies at the same linearisation point: one keeps its weights, one gets ten times the
	// position weights, as a `param set MPC_Q_XY` in flight would.
	NmpcSolver unchanged = h.solver;
	NmpcSolver changed = h.solver;
	SolverSettings heavier = h.solver.settings();
	heavier.weights.position = {1000, 1000, 6000};
	std::string reason;
	ASSERT_TRUE(changed.update_settings(heavier, &reason)) << reason;
	EXPECT_EQ(changed.settings().weights.position[0], 1000.0);

	unchanged.prepare();
	changed.prepare();
	const SolveStatus a = unchanged.feedback(displaced);
	const SolveStatus b = changed.feedback(displaced);
	ASSERT_EQ(a.result, SolveResult::ok);
	ASSERT_EQ(b.result, SolveResult::ok);
	EXPECT_GT(b.cost, 5.0 * a.cost) << "the position error weighs ten times more from this tick on";
	EXPECT_GT((changed.first_input() - unchanged.first_input()).norm(), 1e-3) << "and the controller acts on it";
}

TEST(NmpcSolver, WeightsChangedAfterAFailureKeepTheFailure)
{
	Hovering h;
	ASSERT_EQ(h.tick(h.x0).result, SolveResult::ok);
	h.solver.set_failed_rotor(2, h.x0);
	SolverSettings softer = h.solver.settings();
	softer.weights.velocity = {1, 1, 1};
	ASSERT_TRUE(h.solver.update_settings(softer));
	ASSERT_EQ(h.tick(h.x0).result, SolveResult::ok);
	EXPECT_EQ(h.solver.failed_rotor(), 2);
	EXPECT_EQ(h.solver.first_input()[2], 0.0) << "the failed rotor's input stays fixed at 0";
}

TEST(NmpcSolver, RefusedSettingsChangeNothing)
{
	Hovering h;
	const SolverSettings before = h.solver.settings();
	std::string reason;

	SolverSettings longer = before;
	longer.horizon = 10;
	EXPECT_FALSE(h.solver.update_settings(longer, &reason));
	EXPECT_EQ(reason, "horizon, node interval, substeps and thrust bound change only at configure (start)");

	SolverSettings negative = before;
	negative.weights.velocity[0] = -5.0;
	EXPECT_FALSE(h.solver.update_settings(negative, &reason));
	EXPECT_EQ(reason, "state weights must be finite and not negative");

	EXPECT_EQ(h.solver.settings().horizon, before.horizon);
	EXPECT_EQ(h.solver.settings().weights.velocity[0], before.weights.velocity[0]);
	EXPECT_EQ(h.tick(h.x0).result, SolveResult::ok);
}

uint64_t g_fake_ns = 0;

uint64_t fake_clock()
{
	g_fake_ns += 1000;  // every reading 1 us after the previous one
	return g_fake_ns;
}

TEST(NmpcSolver, PhaseTimesComeFromTheInjectedClock)
{
	Hovering h;
	const SolveStatus untimed = h.tick(h.x0);
	EXPECT_EQ(untimed.times.linearise_us, 0.0) << "no clock, no times";
	EXPECT_EQ(untimed.times.qp_us, 0.0);

	h.solver.set_phase_clock(&fake_clock);
	const SolveStatus timed = h.tick(h.x0);
	EXPECT_DOUBLE_EQ(timed.times.linearise_us, 1.0);
	EXPECT_DOUBLE_EQ(timed.times.costs_us, 1.0);
	EXPECT_DOUBLE_EQ(timed.times.condense_us, 1.0);
	EXPECT_DOUBLE_EQ(timed.times.hessian_us, 1.0);
	EXPECT_DOUBLE_EQ(timed.times.qp_us, 1.0);
}

}  // namespace
