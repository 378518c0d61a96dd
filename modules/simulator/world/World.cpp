// SPDX-License-Identifier: MIT
#include "World.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

double ray_box(const Box &box, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal)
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
				return World::kNoHit;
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
			return World::kNoHit;
		}
	}

	if (t_near < 0.0 || axis_near < 0) {
		return World::kNoHit;  // behind, or the origin is inside
	}

	Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
	local_normal[axis_near] = d[axis_near] > 0 ? -1.0 : 1.0;
	normal = rotate_z(local_normal, box.yaw_rad);
	return t_near;
}

double ray_cylinder(const Cylinder &c, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal)
{
	double best = kInfinity;
	const Eigen::Vector2d o = origin.head<2>() - c.centre_m;
	const Eigen::Vector2d d = direction.head<2>();
	const double a = d.squaredNorm();

	if (a > 1e-300) {
		const double b = o.dot(d);
		const double disc = b * b - a * (o.squaredNorm() - c.radius_m * c.radius_m);

		if (disc >= 0.0) {
			const double t = (-b - std::sqrt(disc)) / a;
			const double z = origin.z() + t * direction.z();

			if (t >= 0.0 && z >= c.z_min_m && z <= c.z_max_m) {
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

	return best == kInfinity ? World::kNoHit : best;
}

double ray_sphere(const Sphere &s, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Eigen::Vector3d &normal)
{
	const Eigen::Vector3d o = origin - s.centre_m;
	const double b = o.dot(direction);
	const double disc = b * b - (o.squaredNorm() - s.radius_m * s.radius_m);

	if (disc < 0.0) {
		return World::kNoHit;
	}

	const double t = -b - std::sqrt(disc);

	if (t < 0.0) {
		return World::kNoHit;
	}

	normal = (o + t * direction) / s.radius_m;
	return t;
}

void World::build(double cell_m)
{
	_cell_m = cell_m;
	Eigen::Vector2d min = Eigen::Vector2d::Constant(kInfinity);
	Eigen::Vector2d max = Eigen::Vector2d::Constant(-kInfinity);
	std::vector<std::pair<Ref, std::pair<Eigen::Vector2d, Eigen::Vector2d>>> bounds;

	for (uint32_t i = 0; i < _boxes.size(); i++) {
		const Box &b = _boxes[i];
		// Footprint radius of the turned box: conservative and simple.
		const double r = 0.5 * std::hypot(b.size_m.x(), b.size_m.y());
		const float z_half = static_cast<float>(0.5 * b.size_m.z());
		const float z = static_cast<float>(b.centre_m.z());
		bounds.push_back({{Kind::box, i, z - z_half, z + z_half}, {b.centre_m.head<2>().array() - r, b.centre_m.head<2>().array() + r}});
	}

	for (uint32_t i = 0; i < _cylinders.size(); i++) {
		const Cylinder &c = _cylinders[i];
		bounds.push_back({{Kind::cylinder, i, static_cast<float>(c.z_min_m), static_cast<float>(c.z_max_m)},
			{c.centre_m.array() - c.radius_m, c.centre_m.array() + c.radius_m}});
	}

	for (uint32_t i = 0; i < _spheres.size(); i++) {
		const Sphere &s = _spheres[i];
		bounds.push_back({{Kind::sphere, i, static_cast<float>(s.centre_m.z() - s.radius_m), static_cast<float>(s.centre_m.z() + s.radius_m)},
			{s.centre_m.head<2>().array() - s.radius_m, s.centre_m.head<2>().array() + s.radius_m}});
	}

	_z_top_m = 0.0;

	for (const auto &[ref, box] : bounds) {
		min = min.cwiseMin(box.first);
		max = max.cwiseMax(box.second);
		_z_top_m = std::max(_z_top_m, static_cast<double>(ref.z_max_m) + 1e-6);
	}

	if (bounds.empty()) {
		min.setZero();
		max.setZero();
	}

	_grid_min = min;
	_nx = std::max(1, static_cast<int>(std::ceil((max.x() - min.x()) / cell_m)));
	_ny = std::max(1, static_cast<int>(std::ceil((max.y() - min.y()) / cell_m)));

	// Two passes into CSR: count, then fill.
	std::vector<uint32_t> counts(static_cast<size_t>(_nx) * _ny, 0);

	for (const auto &[ref, box] : bounds) {
		for (int y = cell_y(box.first.y()); y <= cell_y(box.second.y()); y++) {
			for (int x = cell_x(box.first.x()); x <= cell_x(box.second.x()); x++) {
				counts[static_cast<size_t>(y) * _nx + x]++;
			}
		}
	}

	_cell_start.assign(counts.size() + 1, 0);

	for (size_t c = 0; c < counts.size(); c++) {
		_cell_start[c + 1] = _cell_start[c] + counts[c];
	}

	_cell_refs.assign(_cell_start.back(), Ref{Kind::box, 0, 0.f, 0.f});
	std::vector<uint32_t> fill(_cell_start.begin(), _cell_start.end() - 1);

	for (const auto &[ref, box] : bounds) {
		for (int y = cell_y(box.first.y()); y <= cell_y(box.second.y()); y++) {
			for (int x = cell_x(box.first.x()); x <= cell_x(box.second.x()); x++) {
				_cell_refs[fill[static_cast<size_t>(y) * _nx + x]++] = ref;
			}
		}
	}

	_dirty = false;
}

int World::cell_x(double x) const
{
	return std::clamp(static_cast<int>(std::floor((x - _grid_min.x()) / _cell_m)), 0, _nx - 1);
}

int World::cell_y(double y) const
{
	return std::clamp(static_cast<int>(std::floor((y - _grid_min.y()) / _cell_m)), 0, _ny - 1);
}

bool World::hit_static(const Ref &ref, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_t,
		       RayHit &hit) const
{
	Eigen::Vector3d normal;
	double t = kNoHit;
	uint8_t reflectivity = 0;

	switch (ref.kind) {
	case Kind::box: t = ray_box(_boxes[ref.index], origin, direction, normal); reflectivity = _boxes[ref.index].reflectivity; break;

	case Kind::cylinder: t = ray_cylinder(_cylinders[ref.index], origin, direction, normal);
		reflectivity = _cylinders[ref.index].reflectivity; break;

	case Kind::sphere: t = ray_sphere(_spheres[ref.index], origin, direction, normal);
		reflectivity = _spheres[ref.index].reflectivity; break;
	}

	if (t >= 0.0 && t < max_t) {
		hit = {t, normal, reflectivity};
		return true;
	}

	return false;
}

bool World::raycast(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_range_m, double time_s,
		    RayHit &hit) const
{
	double best = max_range_m;
	bool found = false;

	if (_ground && direction.z() < 0.0 && origin.z() > 0.0) {
		const double t = -origin.z() / direction.z();

		if (t < best) {
			best = t;
			hit = {t, Eigen::Vector3d::UnitZ(), _ground_reflectivity};
			found = true;
		}
	}

	for (const MovingBox &m : _moving) {
		Box box{m.centre_at(time_s), m.size_m, 0.0, m.reflectivity};
		Eigen::Vector3d normal;
		const double t = ray_box(box, origin, direction, normal);

		if (t >= 0.0 && t < best) {
			best = t;
			hit = {t, normal, m.reflectivity};
			found = true;
		}
	}

	auto test = [&](const Ref & ref) {
		if (hit_static(ref, origin, direction, best, hit)) {
			best = hit.distance_m;
			found = true;
		}
	};

	if (_dirty) {
		// Not built (a world being assembled): test everything.
		for (uint32_t i = 0; i < _boxes.size(); i++) {
			test({Kind::box, i, 0.f, 0.f});
		}

		for (uint32_t i = 0; i < _cylinders.size(); i++) {
			test({Kind::cylinder, i, 0.f, 0.f});
		}

		for (uint32_t i = 0; i < _spheres.size(); i++) {
			test({Kind::sphere, i, 0.f, 0.f});
		}

		return found;
	}

	if (_cell_refs.empty()) {
		return found;
	}

	// Clip the ray's ground track to the grid, then walk the cells in order (Amanatides-Woo).
	const Eigen::Vector2d o = origin.head<2>();
	const Eigen::Vector2d d = direction.head<2>();
	const Eigen::Vector2d grid_max = _grid_min + Eigen::Vector2d(_nx * _cell_m, _ny * _cell_m);
	double t_enter = 0.0;
	double t_exit = best;

	for (int axis = 0; axis < 2; axis++) {
		if (std::abs(d[axis]) < 1e-12) {
			if (o[axis] < _grid_min[axis] || o[axis] > grid_max[axis]) {
				return found;
			}

			continue;
		}

		double t0 = (_grid_min[axis] - o[axis]) / d[axis];
		double t1 = (grid_max[axis] - o[axis]) / d[axis];

		if (t0 > t1) {
			std::swap(t0, t1);
		}

		t_enter = std::max(t_enter, t0);
		t_exit = std::min(t_exit, t1);
	}

	// Above every obstacle and climbing: nothing left to hit.
	if (direction.z() > 1e-12) {
		t_exit = std::min(t_exit, (_z_top_m - origin.z()) / direction.z());
	}

	if (t_enter > t_exit) {
		return found;
	}

	const Eigen::Vector2d start = o + d * t_enter;
	int x = cell_x(start.x());
	int y = cell_y(start.y());
	const int step_x = d.x() > 0 ? 1 : -1;
	const int step_y = d.y() > 0 ? 1 : -1;
	const double delta_x = std::abs(d.x()) > 1e-12 ? _cell_m / std::abs(d.x()) : kInfinity;
	const double delta_y = std::abs(d.y()) > 1e-12 ? _cell_m / std::abs(d.y()) : kInfinity;
	const double next_x_edge = _grid_min.x() + (x + (step_x > 0 ? 1 : 0)) * _cell_m;
	const double next_y_edge = _grid_min.y() + (y + (step_y > 0 ? 1 : 0)) * _cell_m;
	double t_max_x = std::abs(d.x()) > 1e-12 ? (next_x_edge - o.x()) / d.x() : kInfinity;
	double t_max_y = std::abs(d.y()) > 1e-12 ? (next_y_edge - o.y()) / d.y() : kInfinity;

	double cell_enter = t_enter;

	for (;;) {
		const size_t cell = static_cast<size_t>(y) * _nx + x;
		const double cell_exit = std::min(t_max_x, t_max_y);
		// The ray's height range inside this cell.
		const double z_a = origin.z() + direction.z() * cell_enter;
		const double z_b = origin.z() + direction.z() * std::min(cell_exit, best);
		const float z_low = static_cast<float>(std::min(z_a, z_b) - 1e-4);
		const float z_high = static_cast<float>(std::max(z_a, z_b) + 1e-4);

		for (uint32_t r = _cell_start[cell]; r < _cell_start[cell + 1]; r++) {
			const Ref &ref = _cell_refs[r];

			if (ref.z_max_m >= z_low && ref.z_min_m <= z_high) {
				test(ref);
			}
		}

		cell_enter = cell_exit;

		if (best <= cell_exit || cell_exit > t_exit) {
			return found;
		}

		if (t_max_x < t_max_y) {
			x += step_x;
			t_max_x += delta_x;

		} else {
			y += step_y;
			t_max_y += delta_y;
		}

		if (x < 0 || x >= _nx || y < 0 || y >= _ny) {
			return found;
		}
	}
}

bool World::touches_obstacle(const Eigen::Vector3d &p, double radius_m, double time_s) const
{
	auto box_distance = [](const Box & b, const Eigen::Vector3d & point) {
		const Eigen::Vector3d local = rotate_z(point - b.centre_m, -b.yaw_rad);
		const Eigen::Vector3d half = b.size_m / 2;
		return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
	};

	for (const MovingBox &m : _moving) {
		if (box_distance(Box{m.centre_at(time_s), m.size_m, 0.0, 0}, p) <= radius_m) {
			return true;
		}
	}

	auto touches = [&](const Ref & ref) {
		switch (ref.kind) {
		case Kind::box: return box_distance(_boxes[ref.index], p) <= radius_m;

		case Kind::cylinder: {
				const Cylinder &c = _cylinders[ref.index];
				const double dxy = std::max(0.0, (p.head<2>() - c.centre_m).norm() - c.radius_m);
				const double dz = std::max({0.0, c.z_min_m - p.z(), p.z() - c.z_max_m});
				return std::hypot(dxy, dz) <= radius_m;
			}

		case Kind::sphere: return (p - _spheres[ref.index].centre_m).norm() <= _spheres[ref.index].radius_m + radius_m;
		}

		return false;
	};

	if (_dirty) {
		for (uint32_t i = 0; i < _boxes.size(); i++) {
			if (touches({Kind::box, i, 0.f, 0.f})) {
				return true;
			}
		}

		for (uint32_t i = 0; i < _cylinders.size(); i++) {
			if (touches({Kind::cylinder, i, 0.f, 0.f})) {
				return true;
			}
		}

		for (uint32_t i = 0; i < _spheres.size(); i++) {
			if (touches({Kind::sphere, i, 0.f, 0.f})) {
				return true;
			}
		}

		return false;
	}

	if (_cell_refs.empty()) {
		return false;
	}

	for (int y = cell_y(p.y() - radius_m); y <= cell_y(p.y() + radius_m); y++) {
		for (int x = cell_x(p.x() - radius_m); x <= cell_x(p.x() + radius_m); x++) {
			const size_t cell = static_cast<size_t>(y) * _nx + x;

			for (uint32_t r = _cell_start[cell]; r < _cell_start[cell + 1]; r++) {
				if (touches(_cell_refs[r])) {
					return true;
				}
			}
		}
	}

	return false;
}

}  // namespace rfa::sim
