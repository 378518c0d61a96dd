// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace rfa::planner
{

/// One piece of a kinodynamic path: p(t) = p0 + v0 t + c2 t^2 + c3 t^3 for t in [0, duration_s].
/// A motion primitive of constant acceleration a has c2 = a / 2 and c3 = 0; the analytic
/// connection to the goal is a full cubic.
struct CubicSegment {
	Eigen::Vector3d p0_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d v0_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d c2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d c3{Eigen::Vector3d::Zero()};
	double duration_s{0.0};

	Eigen::Vector3d position(double t) const { return p0_m + t * (v0_m_s + t * (c2 + t * c3)); }
	Eigen::Vector3d velocity(double t) const { return v0_m_s + t * (2.0 * c2 + 3.0 * t * c3); }
	Eigen::Vector3d acceleration(double t) const { return 2.0 * c2 + 6.0 * t * c3; }
	bool is_primitive() const { return c3.isZero(0.0); }
};

}  // namespace rfa::planner
