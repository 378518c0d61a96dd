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

}  // namespace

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

template <class F> bool World::any_static(F f) const
{
	for (uint32_t i = 0; i < _boxes.size(); i++) {
		if (f(Ref{Kind::box, i, 0.f, 0.f})) {
			return true;
		}
	}

	for (uint32_t i = 0; i < _cylinders.size(); i++) {
		if (f(Ref{Kind::cylinder, i, 0.f, 0.f})) {
			return true;
		}
	}

	for (uint32_t i = 0; i < _spheres.size(); i++) {
		if (f(Ref{Kind::sphere, i, 0.f, 0.f})) {
			return true;
		}
	}

	return false;
}

void World::cast_static(const Ref &ref, const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
			Nearest &nearest) const
{
	Eigen::Vector3d normal;

	switch (ref.kind) {
	case Kind::box: {
			const Box &box = _boxes[ref.index];
			nearest.offer(ray_box(box, origin, direction, normal, nearest.range_m), normal, box.reflectivity);
			break;
		}

	case Kind::cylinder: {
			const Cylinder &cylinder = _cylinders[ref.index];
			nearest.offer(ray_cylinder(cylinder, origin, direction, normal, nearest.range_m), normal, cylinder.reflectivity);
			break;
		}

	case Kind::sphere: {
			const Sphere &sphere = _spheres[ref.index];
			nearest.offer(ray_sphere(sphere, origin, direction, normal, nearest.range_m), normal, sphere.reflectivity);
			break;
		}
	}
}

bool World::raycast(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, double max_range_m, double time_s,
		    RayHit &hit) const
{
	Nearest nearest{max_range_m, hit};
	Eigen::Vector3d normal;

	if (_ground) {
		nearest.offer(ray_ground(origin, direction, normal, nearest.range_m), normal, _ground_reflectivity);
	}

	for (const MovingBox &m : _moving) {
		nearest.offer(ray_moving_box(m, time_s, origin, direction, normal, nearest.range_m), normal, m.reflectivity);
	}

	if (_dirty) {
		// Not built (a world being assembled): test everything.
		any_static([&](const Ref & ref) {
			cast_static(ref, origin, direction, nearest);
			return false;
		});

	} else {
		cast_grid(origin, direction, nearest);
	}

	return nearest.found;
}

void World::cast_grid(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, Nearest &nearest) const
{
	if (_cell_refs.empty()) {
		return;
	}

	// Clip the ray's ground track to the grid, then walk the cells in order.
	const Eigen::Vector2d o = origin.head<2>();
	const Eigen::Vector2d d = direction.head<2>();
	const Eigen::Vector2d grid_max = _grid_min + Eigen::Vector2d(_nx * _cell_m, _ny * _cell_m);
	double t_enter = 0.0;
	double t_exit = nearest.range_m;

	for (int axis = 0; axis < 2; axis++) {
		if (std::abs(d[axis]) < 1e-12) {
			if (o[axis] < _grid_min[axis] || o[axis] > grid_max[axis]) {
				return;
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
		return;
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
		const double z_b = origin.z() + direction.z() * std::min(cell_exit, nearest.range_m);
		const float z_low = static_cast<float>(std::min(z_a, z_b) - 1e-4);
		const float z_high = static_cast<float>(std::max(z_a, z_b) + 1e-4);

		for (uint32_t r = _cell_start[cell]; r < _cell_start[cell + 1]; r++) {
			const Ref &ref = _cell_refs[r];

			if (ref.z_max_m >= z_low && ref.z_min_m <= z_high) {
				cast_static(ref, origin, direction, nearest);
			}
		}

		cell_enter = cell_exit;

		if (nearest.range_m <= cell_exit || cell_exit > t_exit) {
			return;
		}

		if (t_max_x < t_max_y) {
			x += step_x;
			t_max_x += delta_x;

		} else {
			y += step_y;
			t_max_y += delta_y;
		}

		if (x < 0 || x >= _nx || y < 0 || y >= _ny) {
			return;
		}
	}
}

bool World::touches_static(const Ref &ref, const Eigen::Vector3d &centre_m, double radius_m) const
{
	switch (ref.kind) {
	case Kind::box: return touches_box(_boxes[ref.index], centre_m, radius_m);

	case Kind::cylinder: return touches_cylinder(_cylinders[ref.index], centre_m, radius_m);

	case Kind::sphere: return touches_sphere(_spheres[ref.index], centre_m, radius_m);
	}

	return false;
}

bool World::touches_obstacle(const Eigen::Vector3d &p, double radius_m, double time_s) const
{
	for (const MovingBox &m : _moving) {
		if (touches_moving_box(m, time_s, p, radius_m)) {
			return true;
		}
	}

	auto touches = [&](const Ref & ref) { return touches_static(ref, p, radius_m); };

	if (_dirty) {
		return any_static(touches);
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

double World::clearance(const Eigen::Vector3d &centre_m, double radius_m, double max_gap_m, double time_s) const
{
	if (touches_obstacle(centre_m, radius_m, time_s)) {
		return 0.0;
	}

	if (!touches_obstacle(centre_m, radius_m + max_gap_m, time_s)) {
		return std::numeric_limits<double>::infinity();
	}

	double free = 0.0, touching = max_gap_m;

	while (touching - free > 0.005) {
		const double mid = 0.5 * (free + touching);
		(touches_obstacle(centre_m, radius_m + mid, time_s) ? touching : free) = mid;
	}

	return free;
}

}  // namespace rfa::sim
