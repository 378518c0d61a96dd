// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rfa::sim
{

/// A box turned by `yaw_rad` about its vertical axis; `size_m` are full edge lengths.
struct Box {
	Eigen::Vector3d centre_m;
	Eigen::Vector3d size_m;
	double yaw_rad{0.0};
	uint8_t reflectivity{120};
};

/// A vertical cylinder (tree trunk, pillar).
struct Cylinder {
	Eigen::Vector2d centre_m;
	double radius_m;
	double z_min_m;
	double z_max_m;
	uint8_t reflectivity{90};
};

struct Sphere {
	Eigen::Vector3d centre_m;
	double radius_m;
	uint8_t reflectivity{60};
};

/// An axis-aligned box going round a closed loop of waypoints at a constant speed.
struct MovingBox {
	Eigen::Vector3d size_m;
	double speed_m_s;
	std::vector<Eigen::Vector3d> waypoints_m;
	uint8_t reflectivity{150};

	Eigen::Vector3d centre_at(double time_s) const;
};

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
	static constexpr double kNoHit = -1.0;

	void add(const Box &box) { _boxes.push_back(box); _dirty = true; }
	void add(const Cylinder &cylinder) { _cylinders.push_back(cylinder); _dirty = true; }
	void add(const Sphere &sphere) { _spheres.push_back(sphere); _dirty = true; }
	void add(const MovingBox &box) { _moving.push_back(box); }
	void set_ground(bool ground, uint8_t reflectivity = 30) { _ground = ground; _ground_reflectivity = reflectivity; }

	/// Builds the grid (2 m cells: measured fastest in the forest, where a cell holds a few trunks).
	/// Queries on a world changed since the last build test every obstacle instead.
	void build(double cell_m = 2.0);

	/// Closest hit along origin + t * direction (unit) with t in [0, max_range_m]; false if none.
	bool raycast(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_range_m, double time_s,
		     RayHit &hit) const;

	/// True if a sphere touches any obstacle (the plant handles the ground itself).
	bool touches_obstacle(const Eigen::Vector3d &centre_m, double radius_m, double time_s) const;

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

	bool hit_static(const Ref &ref, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_t,
			RayHit &hit) const;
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

/// Analytic ray-primitive intersections: distance along a unit direction, World::kNoHit if none.
double ray_box(const Box &box, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal);
double ray_cylinder(const Cylinder &cylinder, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		    Eigen::Vector3d &normal);
double ray_sphere(const Sphere &sphere, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		  Eigen::Vector3d &normal);

}  // namespace rfa::sim
