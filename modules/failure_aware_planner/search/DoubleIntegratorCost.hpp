// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "CubicSegment.hpp"

namespace rfa::planner
{

/// The cubic that joins (p0, v0) to (p1, v1) in `duration_s` with the least effort
/// integral of |a|^2 (the double integrator's minimum-energy control).
CubicSegment connect_states(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
			    const Eigen::Vector3d &v1_m_s, double duration_s);

/// Integral of |a|^2 along connect_states(...) in closed form:
/// 12 |dp|^2 / T^3 - 12 dp.(v0 + v1) / T^2 + 4 (|v0|^2 + v0.v1 + |v1|^2) / T, dp = p1 - p0.
double connection_effort(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
			 const Eigen::Vector3d &v1_m_s, double duration_s);

struct TimedCost {
	double cost;
	double duration_s;
};

/// Kinodynamic A*'s heuristic (Zhou et al., RA-L 2019, after Mueller et al.): the least
/// J(T) = effort(T) + rho T over T >= min_duration_s. dJ/dT = 0 is the quartic
/// rho T^4 - 4 (|v0|^2 + v0.v1 + |v1|^2) T^2 + 24 dp.(v0 + v1) T - 36 |dp|^2 = 0, already without
/// its cubic term, solved in closed form (Ferrari); its positive roots and min_duration_s are the
/// candidates. Returns {0, 0} when the states are equal.
TimedCost min_time_weighted_cost(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
				 const Eigen::Vector3d &v1_m_s, double rho, double min_duration_s);

/// Real roots of t^4 + p t^2 + q t + r (Ferrari through the resolvent cubic), polished by Newton
/// steps; returns how many were written (at most 4, repeated roots may appear twice).
int solve_depressed_quartic(double p, double q, double r, double roots[4]);

}  // namespace rfa::planner
