// SPDX-License-Identifier: MIT
#pragma once

#include <span>

#include <Eigen/Core>

#include <map/LocalOccupancyGrid.hpp>
#include <minco/ObstaclePlanes.hpp>

namespace rfa::planner
{

/// The obstacle planes of one piece (paper Eq. 35) from its stretch of the guide path: for the
/// occupied cells within `search_radius_m` of the segment a-b, the plane through the cell's point
/// nearest to the segment, facing the segment's nearest point. The segment lies on the free side of
/// each (they separate a convex cell from a segment), so a guide path with C_o of clearance meets
/// every plane's clearance. The nearest cell comes first; a later one is kept only if its normal
/// differs by more than `min_angle_rad` from those kept, so one wall gives one plane, a corridor two.
/// Returns the planes added to `planes` for `piece`.
int add_obstacle_planes(const LocalOccupancyGrid &grid, const Eigen::Vector3d &a_m, const Eigen::Vector3d &b_m, double search_radius_m,
			double min_angle_rad, int piece, ObstaclePlanes &planes);

}  // namespace rfa::planner
