// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include <search/BlockedQuery.hpp>

namespace rfa::planner
{

/// Whether the straight segment a-b stays off blocked points, tested every step_m.
bool segment_free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double step_m, BlockedQuery blocked);

/// A dense path (the kinodynamic search's samples) as few straight edges as line of sight allows:
/// from each kept sample, the farthest later one whose chord is free (and at most max_edge_m
/// long) is kept next. The first and the last sample are always kept. Writes the kept samples'
/// indices, at most out.size(), and returns how many.
size_t shorten_to_edges(std::span<const Eigen::Vector3d> samples, double step_m, double max_edge_m, BlockedQuery blocked,
			std::span<size_t> out);

}  // namespace rfa::planner
