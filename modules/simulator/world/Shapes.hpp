// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace rfa::sim
{

/// A box turned by `yaw_rad` about its vertical axis; `size_m` are full edge lengths. Walls are boxes.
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

/// An axis-aligned box going round a closed loop of waypoints at a constant speed (a walking person).
struct MovingBox {
	Eigen::Vector3d size_m;
	double speed_m_s;
	std::vector<Eigen::Vector3d> waypoints_m;
	uint8_t reflectivity{150};

	Eigen::Vector3d centre_at(double time_s) const;

	/// Where the box is at `time_s`, as a static (never turned) box.
	Box box_at(double time_s) const { return {centre_at(time_s), size_m, 0.0, reflectivity}; }
};

/// Returned by the ray queries for a miss.
inline constexpr double kNoHit = -1.0;
inline constexpr double kUnlimitedRange_m = std::numeric_limits<double>::infinity();

// Ray queries: the distance t along origin + t * direction (unit) to the first surface the ray enters,
// with 0 <= t < max_range_m, else kNoHit; `normal` (unit, facing the ray origin) is written only on a
// hit. Surfaces are seen from outside: a ray starting inside a shape does not hit it. A ray grazing a
// surface (tangent to it, or running along a face) hits it.

/// The ground plane z = 0. Closed form t = -z0 / dz; only its upper side exists, so a ray starting on
/// or below the ground, or running level, never hits it.
double ray_ground(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal,
		  double max_range_m = kUnlimitedRange_m);

/// Slab test in the box's own frame: three divisions, exact, but a cos/sin pair per call instead of a
/// rotation stored with the box, which keeps Box plain data. A ray parallel to a face is decided apart
/// (inside its slab or not) since its slab distances would be infinite.
double ray_box(const Box &box, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal,
	       double max_range_m = kUnlimitedRange_m);

/// The side from the quadratic in the ground plane (its nearer root only), then each end cap as a plane
/// where it faces the ray: exact, with no bounding test first since the world's grid has already
/// filtered by height. A vertical ray sees only the caps.
double ray_cylinder(const Cylinder &cylinder, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		    Eigen::Vector3d &normal, double max_range_m = kUnlimitedRange_m);

/// Half-b quadratic with a = 1: one division fewer, valid only for a unit direction; nearer root only.
double ray_sphere(const Sphere &sphere, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		  Eigen::Vector3d &normal, double max_range_m = kUnlimitedRange_m);

/// The moving box frozen at `time_s` (ray_box): exact for a ray that is instantaneous compared with the
/// box's motion, which holds for light.
double ray_moving_box(const MovingBox &box, double time_s, const Eigen::Vector3d &origin,
		      const Eigen::Vector3d &direction, Eigen::Vector3d &normal, double max_range_m = kUnlimitedRange_m);

// Contact queries: true if a ball of `radius_m` around `centre_m` touches or overlaps the shape.

/// Distance to the box clamped per axis in its own frame: exact, a cos/sin pair per call.
bool touches_box(const Box &box, const Eigen::Vector3d &centre_m, double radius_m);

/// Radial and vertical excess combined with hypot: exact, and zero inside the cylinder.
bool touches_cylinder(const Cylinder &cylinder, const Eigen::Vector3d &centre_m, double radius_m);

/// Centre distance against the sum of the radii.
bool touches_sphere(const Sphere &sphere, const Eigen::Vector3d &centre_m, double radius_m);

/// The moving box frozen at `time_s` (touches_box).
bool touches_moving_box(const MovingBox &box, double time_s, const Eigen::Vector3d &centre_m, double radius_m);

}  // namespace rfa::sim
