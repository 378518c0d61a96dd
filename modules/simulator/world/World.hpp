// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "Shapes.hpp"

namespace rfa::sim
{

struct RayHit {
	double distance_m;
	Eigen::Vector3d normal;   ///< unit, facing the ray origin
	uint8_t reflectivity;
};

/// Static and moving obstacles over a ground plane at z = 0, with a uniform 2-D grid over the
/// static ones for ray casting and contact tests: a ray walks the cells under its path
/// (Amanatides-Woo) and stops at the first cell boundary beyond its closest hit, so its cost
/// grows with the obstacles near the ray, not with the size of the world.
class World
{
public:
	static constexpr double kNoHit = sim::kNoHit;

	void add(const Box &box) { _boxes.push_back(box); _dirty = true; }
	void add(const Cylinder &cylinder) { _cylinders.push_back(cylinder); _dirty = true; }
	void add(const Sphere &sphere) { _spheres.push_back(sphere); _dirty = true; }
	void add(const MovingBox &box) { _moving.push_back(box); }
	void set_ground(bool ground, uint8_t reflectivity = 30) { _ground = ground; _ground_reflectivity = reflectivity; }

	/// Builds the grid (2 m cells: measured fastest in the forest, where a cell holds a few trunks).
	/// Queries on a world changed since the last build test every obstacle instead.
	void build(double cell_m = 2.0);

	/// Closest hit along origin + t * direction (unit) with t in [0, max_range_m); false if none.
	bool raycast(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_range_m, double time_s,
		     RayHit &hit) const;

	/// True if a sphere touches any obstacle (the plant handles the ground itself).
	bool touches_obstacle(const Eigen::Vector3d &centre_m, double radius_m, double time_s) const;

	/// The gap between a sphere and the nearest obstacle (0 when they touch), found by bisection on
	/// touches_obstacle to within 5 mm; infinity when none lies within max_gap_m.
	double clearance(const Eigen::Vector3d &centre_m, double radius_m, double max_gap_m, double time_s) const;

	size_t obstacle_count() const { return _boxes.size() + _cylinders.size() + _spheres.size() + _moving.size(); }
	const std::vector<Box> &boxes() const { return _boxes; }
	const std::vector<Cylinder> &cylinders() const { return _cylinders; }
	const std::vector<Sphere> &spheres() const { return _spheres; }
	const std::vector<MovingBox> &moving_boxes() const { return _moving; }

private:
	enum class Kind : uint8_t { box, cylinder, sphere };
	struct Ref {
		Kind kind;
		uint32_t index;
		float z_min_m;  ///< vertical extent, to skip obstacles the ray passes over or under
		float z_max_m;
	};

	/// The nearest hit so far: each shape is cut off at its distance.
	struct Nearest {
		double range_m;
		RayHit &hit;
		bool found{false};

		void offer(double t, const Eigen::Vector3d &normal, uint8_t reflectivity)
		{
			if (t >= 0.0) {
				range_m = t;
				hit = {t, normal, reflectivity};
				found = true;
			}
		}
	};

	/// Calls `f(ref)` for every static obstacle, boxes then cylinders then spheres, until it returns true.
	template <class F> bool any_static(F f) const;
	void cast_static(const Ref &ref, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Nearest &nearest) const;
	/// The cells under the ray in order (Amanatides-Woo), up to the first boundary beyond the nearest hit.
	void cast_grid(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Nearest &nearest) const;
	bool touches_static(const Ref &ref, const Eigen::Vector3d &centre_m, double radius_m) const;
	int cell_x(double x) const;
	int cell_y(double y) const;

	std::vector<Box> _boxes;
	std::vector<Cylinder> _cylinders;
	std::vector<Sphere> _spheres;
	std::vector<MovingBox> _moving;
	bool _ground{true};
	uint8_t _ground_reflectivity{30};

	bool _dirty{true};
	double _cell_m{1.0};
	double _z_top_m{0.0};  ///< highest point of any static obstacle
	Eigen::Vector2d _grid_min{0, 0};
	int _nx{0}, _ny{0};
	std::vector<uint32_t> _cell_start;  ///< CSR layout: refs of cell c are _cell_refs[_cell_start[c] .. _cell_start[c+1])
	std::vector<Ref> _cell_refs;
};

}  // namespace rfa::sim
