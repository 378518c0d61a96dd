// SPDX-License-Identifier: MIT
#include "ObstaclePlaneFinder.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rfa::planner
{
namespace
{

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p)
{
	const Eigen::Vector3d ab = b - a;
	const double length2 = ab.squaredNorm();
	const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
	return a + s * ab;
}

struct Candidate {
	double distance_m;
	ObstaclePlane plane;
};

}  // namespace

int add_obstacle_planes(const LocalOccupancyGrid &grid, const Eigen::Vector3d &a_m, const Eigen::Vector3d &b_m, double search_radius_m,
			double min_angle_rad, int piece, ObstaclePlanes &planes)
{
	const double resolution = grid.settings().resolution_m;
	const double half = 0.5 * resolution;
	const Eigen::Vector3i lo = grid.cell_of(a_m.cwiseMin(b_m) - Eigen::Vector3d::Constant(search_radius_m));
	const Eigen::Vector3i hi = grid.cell_of(a_m.cwiseMax(b_m) + Eigen::Vector3d::Constant(search_radius_m));
	// The nearest few cells, kept sorted: enough to pick kMaxPerPiece planes of distinct directions.
	constexpr int kKept = 64;
	std::array<Candidate, kKept> nearest;
	int count = 0;

	for (int x = lo.x(); x <= hi.x(); x++) {
		for (int y = lo.y(); y <= hi.y(); y++) {
			for (int z = lo.z(); z <= hi.z(); z++) {
				const Eigen::Vector3i cell(x, y, z);

				if (!grid.cell_in_window(cell) || grid.cell_state(cell) != CellState::occupied) {
					continue;
				}

				const Eigen::Vector3d centre = grid.cell_centre(cell);
				const Eigen::Vector3d on_path = closest_on_segment(a_m, b_m, centre);
				// The cell's point nearest to the path: the path point clamped into the cube.
				const Eigen::Vector3d on_cell = on_path.array().max(centre.array() - half).min(centre.array() + half).matrix();
				const Eigen::Vector3d away = on_path - on_cell;
				const double distance = away.norm();

				if (distance > search_radius_m || (count == kKept && distance >= nearest[kKept - 1].distance_m)) {
					continue;
				}

				Candidate c;
				c.distance_m = distance;
				c.plane.point_m = on_cell;
				// A path through the cell itself: push away from the cell's centre instead.
				const Eigen::Vector3d direction = distance > 1e-9 ? away : Eigen::Vector3d(on_path - centre);
				c.plane.normal = direction.norm() > 1e-9 ? direction.normalized() : Eigen::Vector3d::UnitZ();
				int at = std::min(count, kKept - 1);

				while (at > 0 && nearest[at - 1].distance_m > distance) {
					nearest[at] = nearest[at - 1];
					at--;
				}

				nearest[at] = c;
				count = std::min(count + 1, kKept);
			}
		}
	}

	const double cos_min = std::cos(min_angle_rad);
	int added = 0;
	std::array<Eigen::Vector3d, ObstaclePlanes::kMaxPerPiece> normals;

	for (int i = 0; i < count && added < ObstaclePlanes::kMaxPerPiece; i++) {
		const Eigen::Vector3d &n = nearest[i].plane.normal;
		const bool distinct = std::none_of(normals.begin(), normals.begin() + added, [&](const Eigen::Vector3d &m) { return m.dot(n) > cos_min; });

		if (distinct && planes.add(piece, nearest[i].plane)) {
			normals[added++] = n;
		}
	}

	return added;
}

}  // namespace rfa::planner
