// SPDX-License-Identifier: MIT
#pragma once

#include <limits>

#include <Eigen/Core>

namespace rfa::planner
{

/// The axis-aligned box a search stays in (e.g. the local grid's window). NaN until set.
struct SearchBox {
	Eigen::Vector3d min_m{Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())};
	Eigen::Vector3d max_m{Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())};

	bool valid() const { return min_m.allFinite() && max_m.allFinite() && (max_m.array() > min_m.array()).all(); }
	/// False for NaN.
	bool contains(const Eigen::Vector3d &p) const { return (p.array() >= min_m.array()).all() && (p.array() <= max_m.array()).all(); }
};

}  // namespace rfa::planner
