// SPDX-License-Identifier: MIT
#include "Shapes.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::sim
{

namespace
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::Vector3d rotate_z(const Eigen::Vector3d &v, double angle)
{
	const double c = std::cos(angle);
	const double s = std::sin(angle);
	return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

}  // namespace

Eigen::Vector3d MovingBox::centre_at(double time_s) const
{
	if (waypoints_m.size() < 2 || speed_m_s <= 0.0) {
		return waypoints_m.empty() ? Eigen::Vector3d::Zero() : waypoints_m.front();
	}

	double loop = 0.0;

	for (size_t i = 0; i < waypoints_m.size(); i++) {
		loop += (waypoints_m[(i + 1) % waypoints_m.size()] - waypoints_m[i]).norm();
	}

	double s = std::fmod(speed_m_s * std::max(time_s, 0.0), loop);

	for (size_t i = 0; i < waypoints_m.size(); i++) {
		const Eigen::Vector3d &a = waypoints_m[i];
		const Eigen::Vector3d &b = waypoints_m[(i + 1) % waypoints_m.size()];
		const double length = (b - a).norm();

		if (s <= length && length > 0.0) {
			return a + (b - a) * (s / length);
		}

		s -= length;
	}

	return waypoints_m.front();
}

double ray_ground(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal,
		  double max_range_m)
{
	if (direction.z() < 0.0 && origin.z() > 0.0) {
		const double t = -origin.z() / direction.z();

		if (t < max_range_m) {
			normal = Eigen::Vector3d::UnitZ();
			return t;
		}
	}

	return kNoHit;
}

double ray_box(const Box &box, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal,
	       double max_range_m)
{
	const Eigen::Vector3d o = rotate_z(origin - box.centre_m, -box.yaw_rad);
	const Eigen::Vector3d d = rotate_z(direction, -box.yaw_rad);
	const Eigen::Vector3d half = box.size_m / 2;
	double t_near = -kInfinity;
	double t_far = kInfinity;
	int axis_near = -1;

	for (int axis = 0; axis < 3; axis++) {
		if (std::abs(d[axis]) < 1e-300) {
			if (std::abs(o[axis]) > half[axis]) {
				return kNoHit;
			}

			continue;
		}

		double t0 = (-half[axis] - o[axis]) / d[axis];
		double t1 = (half[axis] - o[axis]) / d[axis];

		if (t0 > t1) {
			std::swap(t0, t1);
		}

		if (t0 > t_near) {
			t_near = t0;
			axis_near = axis;
		}

		t_far = std::min(t_far, t1);

		if (t_near > t_far) {
			return kNoHit;
		}
	}

	if (t_near < 0.0 || axis_near < 0) {
		return kNoHit;  // behind, or the origin is inside
	}

	if (!(t_near < max_range_m)) {
		return kNoHit;
	}

	Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
	local_normal[axis_near] = d[axis_near] > 0 ? -1.0 : 1.0;
	normal = rotate_z(local_normal, box.yaw_rad);
	return t_near;
}

double ray_cylinder(const Cylinder &c, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		    Eigen::Vector3d &normal, double max_range_m)
{
	// Starting from the range and keeping only closer hits returns what the nearest of all hits
	// would be, cut off at the range.
	double best = max_range_m;
	const Eigen::Vector2d o = origin.head<2>() - c.centre_m;
	const Eigen::Vector2d d = direction.head<2>();
	const double a = d.squaredNorm();

	if (a > 1e-300) {
		const double b = o.dot(d);
		const double disc = b * b - a * (o.squaredNorm() - c.radius_m * c.radius_m);

		if (disc >= 0.0) {
			const double t = (-b - std::sqrt(disc)) / a;
			const double z = origin.z() + t * direction.z();

			if (t >= 0.0 && t < best && z >= c.z_min_m && z <= c.z_max_m) {
				best = t;
				const Eigen::Vector2d n = (o + t * d) / c.radius_m;
				normal = {n.x(), n.y(), 0.0};
			}
		}
	}

	// End caps.
	for (const double z_cap : {c.z_min_m, c.z_max_m}) {
		if (std::abs(direction.z()) < 1e-300) {
			break;
		}

		const double t = (z_cap - origin.z()) / direction.z();
		const bool facing = (z_cap == c.z_max_m) ? direction.z() < 0 : direction.z() > 0;

		if (facing && t >= 0.0 && t < best && (o + t * d).squaredNorm() <= c.radius_m * c.radius_m) {
			best = t;
			normal = {0.0, 0.0, z_cap == c.z_max_m ? 1.0 : -1.0};
		}
	}

	return best < max_range_m ? best : kNoHit;
}

double ray_sphere(const Sphere &s, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
		  Eigen::Vector3d &normal, double max_range_m)
{
	const Eigen::Vector3d o = origin - s.centre_m;
	const double b = o.dot(direction);
	const double disc = b * b - (o.squaredNorm() - s.radius_m * s.radius_m);

	if (disc < 0.0) {
		return kNoHit;
	}

	const double t = -b - std::sqrt(disc);

	if (!(t >= 0.0 && t < max_range_m)) {
		return kNoHit;
	}

	normal = (o + t * direction) / s.radius_m;
	return t;
}

double ray_moving_box(const MovingBox &box, double time_s, const Eigen::Vector3d &origin,
		      const Eigen::Vector3d &direction, Eigen::Vector3d &normal, double max_range_m)
{
	return ray_box(box.box_at(time_s), origin, direction, normal, max_range_m);
}

bool touches_box(const Box &box, const Eigen::Vector3d &centre_m, double radius_m)
{
	const Eigen::Vector3d local = rotate_z(centre_m - box.centre_m, -box.yaw_rad);
	const Eigen::Vector3d half = box.size_m / 2;
	return (local.cwiseAbs() - half).cwiseMax(0.0).norm() <= radius_m;
}

bool touches_cylinder(const Cylinder &c, const Eigen::Vector3d &centre_m, double radius_m)
{
	const double dxy = std::max(0.0, (centre_m.head<2>() - c.centre_m).norm() - c.radius_m);
	const double dz = std::max({0.0, c.z_min_m - centre_m.z(), centre_m.z() - c.z_max_m});
	return std::hypot(dxy, dz) <= radius_m;
}

bool touches_sphere(const Sphere &sphere, const Eigen::Vector3d &centre_m, double radius_m)
{
	return (centre_m - sphere.centre_m).norm() <= sphere.radius_m + radius_m;
}

bool touches_moving_box(const MovingBox &box, double time_s, const Eigen::Vector3d &centre_m, double radius_m)
{
	return touches_box(box.box_at(time_s), centre_m, radius_m);
}

}  // namespace rfa::sim
