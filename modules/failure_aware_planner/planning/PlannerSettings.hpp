// SPDX-License-Identifier: MIT
#pragma once

#include <minco/TrajectoryObjective.hpp>
#include <optim/Minimizer.hpp>
#include <search/KinodynamicAstar.hpp>

namespace rfa::planner
{

enum class OptimiserBackend : uint8_t { lewis_overton = 0, nlopt = 1 };

/// The guide path's search: the paper's kinodynamic A* from the vehicle's state (falling back to
/// the geometric A* when it finds nothing), or the geometric A* alone.
enum class FrontEnd : uint8_t { kinodynamic = 0, geometric = 1 };

/// Everything one local plan needs besides the map and the request.
struct LocalPlannerSettings {
	TrajectoryCostSettings cost;         ///< lambda, C_o, samples; its limits are replaced per request
	/// Stops at a 0.1 % decrease over three iterations: 0.001 % took 2.2 times the evaluations in
	/// the forest (bench_planner) for a 3 % lower median cost, and the missions flew no better.
	LbfgsSettings lbfgs{.memory = 8, .max_iterations = 150, .max_evaluations = 600, .gradient_tolerance = 1e-5,
			    .relative_decrease = 1e-3, .past = 3};
	OptimiserBackend backend{OptimiserBackend::lewis_overton};
	FrontEnd front_end{FrontEnd::kinodynamic};
	KinodynamicAstarSettings kinodynamic{};
	double guide_edge_max_m{3.0};        ///< the kinodynamic path is shortened to free chords at most this long
	double horizon_m{6.0};               ///< a goal farther away is approached by a local target this far along the guide path
	double piece_length_m{1.0};          ///< guide path length per MINCO piece (at most 8 pieces)
	double initial_speed_fraction{0.7};  ///< the first guess flies the guide path at this fraction of v_max
	double check_step_s{0.02};           ///< the final collision check's sampling
	double min_clearance_m{0.15};        ///< the final check: no sample nearer an occupied cell than this
	double tube_clearance_m{0.25};       ///< replan once an obstacle comes this near the trajectory being flown
	double limit_tolerance{1.15};        ///< the final check: v and a at most this times their limits
	/// The optimiser aims at this fraction of the limits: its penalties are soft, and the trajectory
	/// overshoots a limit it aims at by up to 20 % where the time cost pulls.
	double limit_margin{1.0};

	bool valid() const
	{
		return cost.valid() && lbfgs.valid() && kinodynamic.valid() && guide_edge_max_m > 0.1 && horizon_m > 0.5 && piece_length_m > 0.1 && initial_speed_fraction > 0.0
		       && initial_speed_fraction <= 1.0 && check_step_s > 0.0 && min_clearance_m >= 0.0 && min_clearance_m <= tube_clearance_m
		       && tube_clearance_m <= cost.clearance_m
		       && limit_tolerance >= 1.0 && limit_margin > 0.0 && limit_margin <= 1.0;
	}
};

}  // namespace rfa::planner
