// SPDX-License-Identifier: MIT
// bench_nmpc: solve time per control tick (preparation + feedback) over closed-loop flights of
// the solver with the plant, and the RTI step's cost against a fully converged SQP at 100 of
// those states. Goals: mean <= 0.20 ms, p99 <= 0.30 ms on one core; median cost gap <= 2 %.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <nmpc/FlatReference.hpp>
#include <nmpc/NmpcSolver.hpp>
#include <nmpc/test/plant_state.hpp>
#include <test_helpers/SimulatedPlant.hpp>
#include <time/perf_counter.hpp>
#include <trajectory/ReferenceCurves.hpp>

namespace
{

using namespace rfa::nmpc;

/// Every tick is solved this many times from the same starting point and the fastest counts: on a
/// shared VM a fixed 0.13 ms workload measures a p99 twice its median (interruptions), which
/// would otherwise dominate the tail. The first attempt is reported too.
constexpr int kRepetitions = 3;

struct Result {
	std::vector<double> solve_us;   ///< fastest of kRepetitions
	std::vector<double> single_us;  ///< first attempt
	std::vector<double> gap;
};

/// Flies `curve` for `seconds` at 200 Hz; rotor `failed` loses its propeller after 2 s (-1: none).
Result fly(const rfa::trajectory::ReferenceCurve &curve, double seconds, int failed)
{
	rfa::sim::PlantParams plant_params;
	plant_params.ground = false;
	rfa::sim::QuadrotorPlant plant(plant_params);
	rfa::sim::RigidBodyState start;
	start.position_m = curve.at(0).position;
	plant.reset(start, false);
	const double kn = plant_params.vehicle.thrust_coefficient_n_rpm2;
	ModelParams model;
	model.gravity_m_s2 = plant_params.gravity_m_s2;
	NmpcSolver solver;
	solver.configure(model, SolverSettings{});
	const double hover = model.mass_kg * model.gravity_m_s2 / 4;

	for (int i = 0; i < 4; i++) {
		plant.motor(i).set_speed_rpm(std::sqrt(hover / kn));
	}

	auto state = [&] { return state_of(plant); };

	solver.initialise(state(), InputVector::Constant(hover));
	Result result;
	NmpcSolver before;
	const int ticks = static_cast<int>(seconds * 200);

	for (int tick = 0; tick < ticks; tick++) {
		const double t = tick * 0.005;

		if (failed >= 0 && tick == 400) {
			plant.motor(failed).remove_propeller();
			solver.set_failed_rotor(failed, state());
		}

		const StateVector x0 = state();
		const auto &s = plant.state();
		const double yaw = std::atan2(2 * (s.attitude.w() * s.attitude.z() + s.attitude.x() * s.attitude.y()),
					      1 - 2 * (s.attitude.y() * s.attitude.y() + s.attitude.z() * s.attitude.z()));
		const uint64_t begin = rfa::perf_counter_ns();
		solver.advance(0.005);

		for (int k = 0; k <= solver.horizon(); k++) {
			solver.reference(k) = flat_reference(curve.at(t + k * 0.05), model, solver.failed_rotor(), yaw);
		}

		const uint64_t references_ns = rfa::perf_counter_ns() - begin;
		before = solver;  // the tick's starting point: repetitions and the optimality check
		uint64_t best_ns = UINT64_MAX, first_ns = 0;

		for (int repetition = 0; repetition < kRepetitions; repetition++) {
			if (repetition > 0) {
				solver = before;
			}

			const uint64_t solve_begin = rfa::perf_counter_ns();
			solver.prepare();
			solver.feedback(x0);
			const uint64_t solve_ns = rfa::perf_counter_ns() - solve_begin;
			best_ns = std::min(best_ns, solve_ns);
			first_ns = repetition == 0 ? solve_ns : first_ns;
		}

		result.solve_us.push_back((references_ns + best_ns) * 1e-3);
		result.single_us.push_back((references_ns + first_ns) * 1e-3);

		if (tick % (ticks / 100) == 0 && tick > 0) {
			std::array<InputVector, kMaxHorizon> rti{};
			std::array<InputVector, kMaxHorizon> converged{};

			for (int k = 0; k < solver.horizon(); k++) {
				rti[k] = solver.planned_input(k);
			}

			before.solve_to_convergence(x0, 100, 1e-9);

			for (int k = 0; k < solver.horizon(); k++) {
				converged[k] = before.planned_input(k);
			}

			const double c_rti = solver.rollout_cost(x0, rti);
			const double c_sqp = before.rollout_cost(x0, converged);
			result.gap.push_back((c_rti - c_sqp) / std::max(c_sqp, 1e-9));
		}

		fly_thrusts(plant, solver.first_input());
	}

	return result;
}

double percentile(std::vector<double> v, double p)
{
	std::sort(v.begin(), v.end());
	return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

void report(const char *name, const Result &r)
{
	auto mean = [](const std::vector<double> &v) {
		double sum = 0;

		for (double t : v) {
			sum += t;
		}

		return sum / v.size();
	};

	std::printf("| %-40s | %6zu | %8.1f | %8.1f | %8.1f | %8.1f | %8.1f | %8.1f | %7.2f %% | %7.2f %% |\n", name,
		    r.solve_us.size(), mean(r.solve_us), percentile(r.solve_us, 0.5), percentile(r.solve_us, 0.99),
		    percentile(r.solve_us, 1.0), mean(r.single_us), percentile(r.single_us, 0.99), 100 * percentile(r.gap, 0.5),
		    100 * percentile(r.gap, 1.0));
}

}  // namespace

int main(int argc, char *[])
{
	if (argc > 1) {
		std::printf("Usage: bench_nmpc\n  solve time per NMPC tick over closed-loop flights and the RTI cost gap (no options)\n");
		return 0;
	}

	std::printf("NMPC tick = references + prepare (linearise, condense) + feedback (gradient, box QP), one core, us;\n"
		    "fastest of %d attempts per tick (the 1-shot columns: the first attempt alone)\n\n", kRepetitions);
	std::printf("| %-40s | %6s | %8s | %8s | %8s | %8s | %8s | %8s | %9s | %9s |\n", "flight", "ticks", "mean", "p50",
		    "p99", "max", "1-shot", "1-sh p99", "gap p50", "gap max");
	std::printf("|%s|%s|", std::string(42, '-').c_str(), std::string(8, '-').c_str());

	for (int column = 0; column < 6; column++) {
		std::printf("%s|", std::string(10, '-').c_str());
	}

	std::printf("%s|%s|\n", std::string(11, '-').c_str(), std::string(11, '-').c_str());
	const rfa::trajectory::LemniscateCurve fast({0, 0, 1}, 3.0, 1.5, 0.5, 2.0, 0.0, 1.0);
	report("lemniscate 2.0 m/s, four rotors", fly(fast, 20.0, -1));
	const rfa::trajectory::LemniscateCurve slow({0, 0, 1}, 3.0, 1.5, 0.5, 1.0, 0.0, 1.0);
	report("lemniscate 1.0 m/s, rotor 0 lost at 2 s", fly(slow, 20.0, 0));
	const rfa::trajectory::HoldCurve hover({0, 0, 1}, 0.0);
	report("hover, rotor 2 lost at 2 s", fly(hover, 12.0, 2));
	std::printf("\ngap: RTI cost over a converged SQP's at 100 ticks; the failure tick is one of them, where the\n"
		    "trajectory has just been re-initialised by rollout (the max of the failure flights).\n");
	return 0;
}
