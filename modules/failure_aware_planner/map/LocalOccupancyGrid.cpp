// SPDX-License-Identifier: MIT
#include "LocalOccupancyGrid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "VoxelTraversal.hpp"

namespace rfa::planner
{

namespace
{

/// Grid coordinates of window cells stay far inside int range: +-1e6 m at 1 mm is 1e9 cells.
constexpr double kMaxCoordinate_m = 1e6;

bool fits_milli(float log_odds)
{
	return std::isfinite(log_odds) && std::abs(log_odds) <= 30.0f;
}

int milli(float log_odds)
{
	return static_cast<int>(std::lround(log_odds * 1000.0f));
}
/// Rays are clipped this far (in cells) inside the window so that floor() lands in it.
constexpr double kWindowInset = 1e-6;

/// floor() of finite coordinates within int range: std::floor() is a library call on x86-64.
Eigen::Vector3i floor_cell(const Eigen::Vector3d &g)
{
	const Eigen::Vector3i cell(static_cast<int>(g.x()), static_cast<int>(g.y()), static_cast<int>(g.z()));
	return cell - (g.array() < cell.cast<double>().array()).cast<int>().matrix();
}

}  // namespace

bool LocalOccupancyGridSettings::valid() const
{
	const auto power_of_two = [](int n) { return n >= 8 && n <= 1024 && std::has_single_bit(static_cast<unsigned>(n)); };
	const double ball_cells = inflation_radius_m / resolution_m;
	const int64_t cells = static_cast<int64_t>(size_cells.x()) * size_cells.y() * size_cells.z();
	return std::isfinite(resolution_m) && resolution_m >= 1e-3 && power_of_two(size_cells.x()) && power_of_two(size_cells.y())
	       && power_of_two(size_cells.z()) && cells <= (int64_t{1} << 27) && fits_milli(log_odds_hit) && milli(log_odds_hit) > 0
	       && fits_milli(log_odds_miss) && milli(log_odds_miss) < 0 && fits_milli(log_odds_min) && fits_milli(log_odds_max)
	       && fits_milli(log_odds_occupied) && milli(log_odds_min) < milli(log_odds_occupied)
	       && milli(log_odds_occupied) < milli(log_odds_max) && std::isfinite(max_ray_range_m)
	       && max_ray_range_m > 0.0 && std::isfinite(inflation_radius_m) && inflation_radius_m >= 0.0 && ball_cells <= 16.0
	       && 2.0 * ball_cells < size_cells.minCoeff() && ray_block_cells >= 1 && ray_block_cells <= 8
	       && std::has_single_bit(static_cast<unsigned>(ray_block_cells)) && std::isfinite(stop_near_sensor_m)
	       && stop_near_sensor_m >= 0.0 && std::isfinite(wide_blocks_beyond_m) && wide_blocks_beyond_m >= 0.0
	       && max_sorted_rays <= (1u << 22);
}

bool LocalOccupancyGrid::configure(const LocalOccupancyGridSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	_inverse_resolution = 1.0 / settings.resolution_m;
	_size = settings.size_cells;
	_mask = _size - Eigen::Vector3i::Ones();
	// Inside a brick x fastest, then y, z (6 bits); the bricks likewise above them.
	constexpr int kBrick = 1 << kBrickShift;
	const Eigen::Vector3i bricks = _size / kBrick;
	const uint32_t brick_cells = kBrick * kBrick * kBrick;
	const uint32_t inner_stride[3] = {1, kBrick, kBrick * kBrick};
	const uint32_t brick_stride[3] = {brick_cells, brick_cells * static_cast<uint32_t>(bricks.x()),
					  brick_cells * static_cast<uint32_t>(bricks.x() * bricks.y())};
	std::vector<uint32_t> *const offsets[3] = {&_offset_x, &_offset_y, &_offset_z};

	for (int axis = 0; axis < 3; axis++) {
		offsets[axis]->resize(static_cast<size_t>(_size[axis]));

		for (uint32_t i = 0; i < static_cast<uint32_t>(_size[axis]); i++) {
			(*offsets[axis])[i] = (i & (kBrick - 1)) * inner_stride[axis] + (i >> kBrickShift) * brick_stride[axis];
		}

		offsets[axis]->shrink_to_fit();
	}

	_hit_milli = milli(settings.log_odds_hit);
	_miss_milli = milli(settings.log_odds_miss);
	_min_milli = milli(settings.log_odds_min);
	_max_milli = milli(settings.log_odds_max);
	_occupied_milli = milli(settings.log_odds_occupied);
	const size_t cells = static_cast<size_t>(_size.x()) * _size.y() * _size.z();
	_cells.assign(cells, Cell{});
	_cells.shrink_to_fit();
	_inflation.assign(cells, 0);
	_inflation.shrink_to_fit();
	_block_shift = std::countr_zero(static_cast<unsigned>(settings.ray_block_cells));
	const Eigen::Vector3i blocks = (_size.array() / settings.ray_block_cells).max(1).matrix();
	_block_shift_y = std::countr_zero(static_cast<unsigned>(blocks.x()));
	_block_shift_z = _block_shift_y + std::countr_zero(static_cast<unsigned>(blocks.y()));
	_ray_cast.assign((static_cast<size_t>(blocks.x()) * blocks.y() * blocks.z() + 63) / 64, 0);
	_ray_cast.shrink_to_fit();
	_seen.assign(cells / 64, 0);
	_seen.shrink_to_fit();
	_predicted.assign(cells / 64, 0);
	_predicted.shrink_to_fit();
	_predicted_addresses.clear();
	_predicted_addresses.reserve(kMaxPredictedCells);
	_hit.assign(settings.stop_near_sensor_m > 0.0 ? cells / 64 : 0, 0);   // only the stopping rays ask
	_hit.shrink_to_fit();
	const Eigen::Vector3i regions = _size / 8;
	_region_stride = {1, regions.x(), regions.x() * regions.y()};
	_region_count.assign(static_cast<size_t>(regions.prod()), 0);
	const size_t rays = settings.sort_rays ? settings.max_sorted_rays : 0;
	_ray_from.assign(rays, Eigen::Vector3d::Zero());
	_ray_to.assign(rays, Eigen::Vector3d::Zero());
	_ray_key.assign(rays, 0);
	_ray_order.assign(rays, 0);

	// Offsets whose cell centre lies within the radius of the centre cell's, as rows along x
	// (the ball is symmetric, so each row is centred).
	const double radius_cells = settings.inflation_radius_m * _inverse_resolution;
	_ball_radius_cells = static_cast<int>(std::floor(radius_cells + 1e-9));
	_ball_rows.clear();

	for (int k = -_ball_radius_cells; k <= _ball_radius_cells; k++) {
		for (int j = -_ball_radius_cells; j <= _ball_radius_cells; j++) {
			int half_width = -1;

			for (int i = 0; i <= _ball_radius_cells; i++) {
				if (i * i + j * j + k * k <= radius_cells * radius_cells + 1e-9) {
					half_width = i;
				}
			}

			if (half_width >= 0) {
				_ball_rows.push_back({j, k, half_width});
			}
		}
	}

	_ball_rows.shrink_to_fit();
	_walk_offset.assign(2 * static_cast<size_t>(_size.sum()), 0);
	_walk_offset.shrink_to_fit();
	_ray_cells.assign(3 * static_cast<size_t>(_size.maxCoeff()) + 3, 0);   // up to 3 cells a slab
	_ray_cells.shrink_to_fit();
	_min_cell = -_size / 2;
	update_walk_offsets();
	clear();
	return true;
}

void LocalOccupancyGrid::forget_all()
{
	std::fill(_cells.begin(), _cells.end(), Cell{});
	std::fill(_inflation.begin(), _inflation.end(), uint16_t{0});
	std::fill(_predicted.begin(), _predicted.end(), uint64_t{0});
	_predicted_addresses.clear();
}

void LocalOccupancyGrid::update_walk_offsets()
{
	// Per axis the offsets of the window's cells from its lowest (forward) and from its highest
	// (backward), so that a ray's walked coordinate indexes them whatever its direction.
	const int sections = _size.sum();
	int base = 0;

	for (int axis = 0; axis < 3; axis++) {
		const std::vector<uint32_t> &offsets = axis == 0 ? _offset_x : axis == 1 ? _offset_y : _offset_z;
		const int n = _size[axis];

		for (int l = 0; l < n; l++) {
			const uint32_t o = offsets[static_cast<size_t>((_min_cell[axis] + l) & _mask[axis])];
			_walk_offset[static_cast<size_t>(base + l)] = o;
			_walk_offset[static_cast<size_t>(sections + base + n - 1 - l)] = o;
		}

		base += n;
	}
}

void LocalOccupancyGrid::clear()
{
	forget_all();
}

bool LocalOccupancyGrid::cell_in_window(const Eigen::Vector3i &cell) const
{
	// One unsigned comparison per axis: below the window wraps to a huge value.
	return static_cast<uint32_t>(cell.x() - _min_cell.x()) < static_cast<uint32_t>(_size.x())
	       && static_cast<uint32_t>(cell.y() - _min_cell.y()) < static_cast<uint32_t>(_size.y())
	       && static_cast<uint32_t>(cell.z() - _min_cell.z()) < static_cast<uint32_t>(_size.z());
}

Eigen::Vector3i LocalOccupancyGrid::cell_of(const Eigen::Vector3d &point_m) const
{
	Eigen::Vector3i cell;

	for (int i = 0; i < 3; i++) {
		// Written so that NaN lands far outside any window instead of in an undefined cast.
		const double g = point_m[i] * _inverse_resolution;
		cell[i] = g > -2e9 ? (g < 2e9 ? static_cast<int>(std::floor(g)) : 2000000000) : -2000000000;
	}

	return cell;
}

Eigen::Vector3d LocalOccupancyGrid::cell_centre(const Eigen::Vector3i &cell) const
{
	return (cell.cast<double>() + Eigen::Vector3d::Constant(0.5)) * _settings.resolution_m;
}

CellState LocalOccupancyGrid::cell_state(const Eigen::Vector3i &cell) const
{
	if (!cell_in_window(cell)) {
		return CellState::unknown;
	}

	const size_t a = address(cell);
	return occupied_at(a) ? CellState::occupied : _cells[a].log_odds != kUnknown ? CellState::free : CellState::unknown;
}

bool LocalOccupancyGrid::cell_inflated(const Eigen::Vector3i &cell) const
{
	return cell_in_window(cell) && _inflation[address(cell)] > 0;
}

float LocalOccupancyGrid::cell_log_odds(const Eigen::Vector3i &cell) const
{
	if (!cell_in_window(cell) || _cells[address(cell)].log_odds == kUnknown) {
		return 0.0f;
	}

	return static_cast<float>(_cells[address(cell)].log_odds) * 1e-3f;
}

CellState LocalOccupancyGrid::state(const Eigen::Vector3d &point_m) const
{
	return point_m.allFinite() ? cell_state(cell_of(point_m)) : CellState::unknown;
}

bool LocalOccupancyGrid::occupied_inflated(const Eigen::Vector3d &point_m) const
{
	return point_m.allFinite() && cell_inflated(cell_of(point_m));
}

void LocalOccupancyGrid::inflate_around(const Eigen::Vector3i &cell, int delta)
{
	inflate_within(cell, delta, _min_cell, _min_cell + _size);
}

void LocalOccupancyGrid::inflate_within(const Eigen::Vector3i &cell, int delta, const Eigen::Vector3i &lo, const Eigen::Vector3i &hi)
{
	// The ball as rows along x, each row clipped to the box: one y-z offset a row, and the x
	// offsets looked up once.
	uint16_t *const inflation = _inflation.data();
	const int r = _ball_radius_cells;
	uint32_t along_x[2 * kMaxBallRadius + 1];

	for (int i = -r; i <= r; i++) {
		along_x[i + r] = _offset_x[static_cast<size_t>((cell.x() + i) & _mask.x())];
	}

	for (const BallRow &row : _ball_rows) {
		const int y = cell.y() + row.dy;
		const int z = cell.z() + row.dz;

		if (y < lo.y() || y >= hi.y() || z < lo.z() || z >= hi.z()) {
			continue;
		}

		const uint32_t yz = _offset_y[static_cast<size_t>(y & _mask.y())] + _offset_z[static_cast<size_t>(z & _mask.z())];
		const int first = std::max(-row.half_width, lo.x() - cell.x());
		const int last = std::min(row.half_width, hi.x() - 1 - cell.x());

		for (int i = first; i <= last; i++) {
			uint16_t &count = inflation[yz + along_x[i + r]];
			count = static_cast<uint16_t>(count + delta);
		}
	}
}

void LocalOccupancyGrid::clear_ray_stopping_near_sensor(const Eigen::Vector3d &from, const Eigen::Vector3d &to, RayPass &pass)
{
	// In the order of the ray, since it may stop.
	traverse_voxels(from, to, [&](const Eigen::Vector3i &cell) {
		const size_t a = address(cell);
		const uint64_t bit = uint64_t{1} << (a & 63);
		pass.traversed++;

		if ((_seen[a >> 6] & bit) == 0) {
			_seen[a >> 6] |= bit;
			Cell &c = _cells[a];
			const int log_odds = c.log_odds;
			c.log_odds = static_cast<int16_t>(std::clamp((log_odds == kUnknown ? 0 : log_odds) + _miss_milli, _min_milli, _max_milli));
			pass.cleared++;

			if (log_odds > _occupied_milli && !is_occupied(c)) {
				pass.flips++;
				inflate_around(cell, -1);
			}

			return true;
		}

		// Fast-Planner's raycast cache near the sensor: another ray of the frame went on from here.
		return (_hit[a >> 6] & bit) != 0 || (cell - pass.origin_cell).squaredNorm() > pass.stop_squared;
	});
}

Eigen::Vector3i LocalOccupancyGrid::cell_at(uint32_t address) const
{
	// address() backwards: the brick's cell, the brick, then the world cell of that storage.
	constexpr int kBrick = 1 << kBrickShift;
	const uint32_t inner = address & (kBrick * kBrick * kBrick - 1);
	const uint32_t brick = address >> (3 * kBrickShift);
	const Eigen::Vector3i bricks = _size / kBrick;
	const Eigen::Vector3i storage(static_cast<int>((brick % bricks.x()) * kBrick + (inner & (kBrick - 1))),
				      static_cast<int>((brick / bricks.x() % bricks.y()) * kBrick + ((inner >> kBrickShift) & (kBrick - 1))),
				      static_cast<int>((brick / (bricks.x() * bricks.y())) * kBrick + (inner >> (2 * kBrickShift))));
	const Eigen::Vector3i from_min = storage - _min_cell;
	return _min_cell + Eigen::Vector3i(from_min.x() & _mask.x(), from_min.y() & _mask.y(), from_min.z() & _mask.z());
}

void LocalOccupancyGrid::clear_ray_by_slabs(const Eigen::Vector3d &from, const Eigen::Vector3d &to, RayPass &pass)
{
	// The cells of traverse_voxels(), in the same order, found slab by slab of the ray's main
	// axis: each slab holds one to three of them, worked out without a branch from where the
	// ray enters and leaves it, so the loop-carried work is two additions a slab instead of
	// Amanatides-Woo's choice of axis per cell. The minor coordinates are fixed point with
	// kFraction bits, every axis mirrored to run forwards and offset to index _walk_offset
	// (see update_walk_offsets()): the two walks differ only where the ray passes within about
	// 2^-kFraction cells of an edge, as at a sensor on a cell corner (test_planner_map).
	constexpr int kFraction = 31;   // 2^31 x the clip's 1e-6 inset: 2000 units of rounding to spare
	constexpr double kOne = static_cast<double>(int64_t{1} << kFraction);
	// Every value rounded is positive: cheaper than llround(), a library call.
	const auto fixed = [&](double cells) { return static_cast<int64_t>(cells * kOne + 0.5); };
	const Eigen::Vector3d lo = _min_cell.cast<double>();
	const int sections = _size.sum();
	double start[3];
	double end[3];
	double span[3];
	int first_cell[3];   // table indices of the cells of `from` and `to`
	int last_cell[3];
	int backward[3];
	int base = 0;

	for (int i = 0; i < 3; i++) {
		const double f = from[i] - lo[i];
		const double t = to[i] - lo[i];
		const int n = _size[i];
		const int offset = base + (t < f ? sections : 0);
		backward[i] = t < f;
		start[i] = (backward[i] ? n - f : f) + offset;
		end[i] = (backward[i] ? n - t : t) + offset;
		span[i] = end[i] - start[i];
		first_cell[i] = (backward[i] ? n - 1 - static_cast<int>(f) : static_cast<int>(f)) + offset;
		last_cell[i] = (backward[i] ? n - 1 - static_cast<int>(t) : static_cast<int>(t)) + offset;
		base += n;
	}

	const int m = span[0] >= span[1] ? (span[0] >= span[2] ? 0 : 2) : (span[1] >= span[2] ? 1 : 2);
	const int a = m == 0 ? 1 : 0;
	const int b = m == 2 ? 1 : 2;
	const uint32_t *const table = _walk_offset.data();
	uint32_t *const out = _ray_cells.data();
	uint32_t n = 0;
	const double slope_a = span[m] > 0.0 ? span[a] / span[m] : 0.0;
	const double slope_b = span[m] > 0.0 ? span[b] / span[m] : 0.0;
	// The steps unrounded, and the boundaries summed in double: rounding each step to the fixed
	// point would put a ray that grazes a cell face over hundreds of slabs on its wrong side.
	const double step_a = slope_a * kOne;
	const double step_b = slope_b * kOne;

	// A slab's cells: (major, ia, ib) where the ray enters it, (major, ja, jb) where it leaves,
	// and between them, if both minor axes change, the one whose boundary is nearer first
	// (neither on a tie: the axes step together). Written whether they exist or not; n counts.
	const auto emit = [&](uint32_t major, int64_t ia, int64_t ja, int64_t ib, int64_t jb, int64_t a_in, int64_t b_in) {
		const uint32_t oa_in = table[ia], oa_out = table[ja], ob_in = table[ib], ob_out = table[jb];
		const bool cross_a = ja != ia;
		const bool cross_b = jb != ib;
		// Distance to the next boundary along the main axis, times both slopes.
		const double to_a = static_cast<double>(((ia + 1) << kFraction) - a_in) * step_b;
		const double to_b = static_cast<double>(((ib + 1) << kFraction) - b_in) * step_a;
		out[n] = major + oa_in + ob_in;
		out[n + 1] = to_a < to_b ? major + oa_out + ob_in : major + oa_in + ob_out;
		const uint32_t middle = cross_a & cross_b & (to_a != to_b);
		out[n + 1 + middle] = major + oa_out + ob_out;
		n += 1 + middle + (cross_a | cross_b);
	};
	const auto inner = [&](int k, int64_t a_in, int64_t a_out, int64_t b_in, int64_t b_out) {
		// The cell just after the entry and just before the exit.
		const int64_t ia = a_in >> kFraction;
		const int64_t ib = b_in >> kFraction;
		emit(table[k], ia, std::max((a_out - 1) >> kFraction, ia), ib, std::max((b_out - 1) >> kFraction, ib), a_in, b_in);
	};

	// At the ray's ends the cells of `from` and `to`, where traverse_voxels() starts and ends.
	// The boundary next to the sensor is placed from the sensor's end, so that a sensor on a
	// boundary meets it exactly (traverse_voxels() steps the axes together there).
	const int k0 = first_cell[m];
	const int k1 = last_cell[m];
	const int64_t a0 = fixed(start[a]);
	const int64_t b0 = fixed(start[b]);

	if (k0 == k1) {
		emit(table[k0], first_cell[a], std::max(last_cell[a], first_cell[a]), first_cell[b], std::max(last_cell[b], first_cell[b]), a0, b0);
	} else {
		const double to_last = end[m] - static_cast<double>(k1);   // 0 if `to` lies on the boundary
		const int64_t a_last = fixed(end[a] - slope_a * to_last);
		const int64_t b_last = fixed(end[b] - slope_b * to_last);
		double a_sum = static_cast<double>(a_last) + 0.5;   // +0.5: the casts below round
		double b_sum = static_cast<double>(b_last) + 0.5;

		if (k1 > k0 + 1) {
			const double first = static_cast<double>(k0 + 1) - start[m];   // 0 if `from` lies on the boundary
			a_sum = (start[a] + slope_a * first) * kOne + 0.5;
			b_sum = (start[b] + slope_b * first) * kOne + 0.5;
		}

		int64_t a_at = static_cast<int64_t>(a_sum);
		int64_t b_at = static_cast<int64_t>(b_sum);

		emit(table[k0], first_cell[a], std::max((a_at - 1) >> kFraction, int64_t{first_cell[a]}), first_cell[b],
		     std::max((b_at - 1) >> kFraction, int64_t{first_cell[b]}), a0, b0);

		for (int k = k0 + 1; k < k1 - 1; k++) {
			a_sum += step_a;
			b_sum += step_b;
			const int64_t a_out = static_cast<int64_t>(a_sum);
			const int64_t b_out = static_cast<int64_t>(b_sum);
			inner(k, a_at, a_out, b_at, b_out);
			a_at = a_out;
			b_at = b_out;
		}

		if (k1 > k0 + 1) {
			inner(k1 - 1, a_at, a_last, b_at, b_last);
		}

		emit(table[k1], std::min(a_last >> kFraction, int64_t{last_cell[a]}), last_cell[a], std::min(b_last >> kFraction, int64_t{last_cell[b]}),
		     last_cell[b], a_last, b_last);
	}

	// The misses, each cell once a frame. First which of the ray's cells no ray of the frame
	// updated yet: a ray's cells are distinct, so the bits as they were before it decide, read
	// without a branch (near the sensor, where the rays converge, most are set already) and
	// without waiting on stores. Then those cells, packed to the front.
	Cell *const cells = _cells.data();
	uint64_t *const seen = _seen.data();
	uint32_t fresh = 0;

	for (uint32_t i = 0; i < n; i++) {
		const uint32_t address = out[i];
		out[fresh] = address;
		fresh += static_cast<uint32_t>(~seen[address >> 6] >> (address & 63)) & 1u;
	}

	const int miss = _miss_milli;
	const int lowest = _min_milli;
	const int highest = _max_milli;
	const int occupied = _occupied_milli;

	for (uint32_t i = 0; i < fresh; i++) {
		const uint32_t address = out[i];
		seen[address >> 6] |= uint64_t{1} << (address & 63);
		Cell &c = cells[address];
		const int log_odds = c.log_odds;
		const int after = std::clamp((log_odds == kUnknown ? 0 : log_odds) + miss, lowest, highest);
		c.log_odds = static_cast<int16_t>(after);

		if (log_odds > occupied && after <= occupied) [[unlikely]] {
			pass.flips++;
			inflate_around(cell_at(address), -1);
		}
	}

	pass.traversed += n;
	pass.cleared += fresh;
}

FrameUpdate LocalOccupancyGrid::insert_frame(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m)
{
	FrameUpdate update;
	update.points = static_cast<uint32_t>(points_m.size());

	if (!sensor_origin_m.allFinite() || sensor_origin_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
		update.origin_valid = false;
		update.invalid_points = update.points;
		_invalid_points_total += points_m.size();
		_rejected_frames++;
		return update;
	}

	// 128 kB each at the defaults: cheaper to clear than per-cell frame stamps are to carry.
	std::fill(_seen.begin(), _seen.end(), uint64_t{0});
	std::fill(_hit.begin(), _hit.end(), uint64_t{0});
	std::fill(_ray_cast.begin(), _ray_cast.end(), uint64_t{0});
	const double max_range_m = _settings.max_ray_range_m;
	const Eigen::Vector3d window_lo = _min_cell.cast<double>() + Eigen::Vector3d::Constant(kWindowInset);
	const Eigen::Vector3d window_hi = (_min_cell + _size).cast<double>() - Eigen::Vector3d::Constant(kWindowInset);
	const Eigen::Vector3d origin_cells = sensor_origin_m * _inverse_resolution;
	const auto inside = [&](const Eigen::Vector3d &p) { return (p.array() >= window_lo.array()).all() && (p.array() <= window_hi.array()).all(); };
	const bool origin_inside = inside(origin_cells);

	// Pass 1: the end cells, each hit once however many points fall into it. The scan pattern
	// scatters consecutive points, so their cells are cache misses: found a chunk at a time and
	// prefetched, then updated without a branch on whether a point's cell was hit already
	// (most are, unpredictably), so that the misses overlap.
	Cell *const cells = _cells.data();
	uint64_t *const seen = _seen.data();
	uint64_t *const hit = _hit.empty() ? nullptr : _hit.data();
	const int hit_milli = _hit_milli;
	const int lowest = _min_milli;
	const int highest = _max_milli;
	const int occupied = _occupied_milli;
	constexpr size_t kChunk = 64;
	uint32_t chunk[kChunk];

	for (size_t first = 0; first < points_m.size(); first += kChunk) {
		const size_t last = std::min(first + kChunk, points_m.size());
		uint32_t in_chunk = 0;

		for (size_t i = first; i < last; i++) {
			const Eigen::Vector3f &p = points_m[i];

			if (!p.allFinite()) {
				update.invalid_points++;
				continue;
			}

			const Eigen::Vector3d end_m = p.cast<double>();

			if ((end_m - sensor_origin_m).squaredNorm() > max_range_m * max_range_m) {
				update.beyond_range++;
				continue;
			}

			// Within the range of a valid origin: in int range.
			const Eigen::Vector3i cell = floor_cell(end_m * _inverse_resolution);

			if (!cell_in_window(cell)) {
				update.end_outside++;
				continue;
			}

			const uint32_t a = static_cast<uint32_t>(address(cell));
			__builtin_prefetch(seen + (a >> 6), 1);
			__builtin_prefetch(cells + a, 1);
			chunk[in_chunk++] = a;
		}

		for (uint32_t i = 0; i < in_chunk; i++) {
			const uint32_t a = chunk[i];
			const uint64_t bit = uint64_t{1} << (a & 63);
			const uint64_t word = seen[a >> 6];
			const bool fresh = (word & bit) == 0;
			seen[a >> 6] = word | bit;

			if (hit != nullptr) {
				hit[a >> 6] |= bit;
			}
			update.hit_cells += fresh;
			const int log_odds = cells[a].log_odds;
			const int after = fresh ? std::clamp((log_odds == kUnknown ? 0 : log_odds) + hit_milli, lowest, highest) : log_odds;
			cells[a].log_odds = static_cast<int16_t>(after);

			if (log_odds <= occupied && after > occupied) [[unlikely]] {   // kUnknown is below every threshold
				update.flips++;
				inflate_around(cell_at(a), +1);
			}
		}
	}

	// Pass 2: the rays, from their end back to the sensor; cells hit in this frame stay as they are.
	const RayCasting mode = _settings.ray_casting;
	RayPass pass;
	pass.origin_cell = cell_of(sensor_origin_m);
	const double stop_cells = _settings.stop_near_sensor_m * _inverse_resolution;
	pass.stop_squared = static_cast<int>(std::min(stop_cells * stop_cells, 1e9));
	const auto cast = [&](const Eigen::Vector3d &from, const Eigen::Vector3d &to) {
		if (pass.stop_squared > 0) {
			clear_ray_stopping_near_sensor(from, to, pass);
		} else {
			clear_ray_by_slabs(from, to, pass);
		}
	};

	uint32_t queued = 0;
	const bool one_per_block = mode == RayCasting::one_per_end_block;
	const double wide_squared = _settings.wide_blocks_beyond_m > 0.0 ? _settings.wide_blocks_beyond_m * _settings.wide_blocks_beyond_m
									 : std::numeric_limits<double>::infinity();
	const auto block_bit = [&](const Eigen::Vector3i &from_corner, bool wide) {
		// Counted from the window's corner, so that no two blocks of the window share a bit; a
		// wide block is 2^3 blocks, represented by the bit of its lowest.
		const int shift = _block_shift;
		const size_t keep = wide ? ~size_t{1} : ~size_t{0};
		return ((static_cast<size_t>(from_corner.z() >> shift) & keep) << _block_shift_z)
		       | ((static_cast<size_t>(from_corner.y() >> shift) & keep) << _block_shift_y) | (static_cast<size_t>(from_corner.x() >> shift) & keep);
	};

	for (const Eigen::Vector3f &p : points_m) {
		if (!p.allFinite()) {
			continue;
		}

		const Eigen::Vector3d end_m = p.cast<double>();
		Eigen::Vector3d ray_m = end_m - sensor_origin_m;
		const double range_squared = ray_m.squaredNorm();
		const bool wide = range_squared > wide_squared;
		Eigen::Vector3d from;

		if (range_squared > max_range_m * max_range_m) {
			from = origin_cells + ray_m * (max_range_m / std::sqrt(range_squared) * _inverse_resolution);
		} else {
			from = end_m * _inverse_resolution;   // the cell pass 1 hit

			if (one_per_block) {
				// Most points end in a block a ray was cast to already: found before any clipping.
				const Eigen::Vector3i cell = floor_cell(from);

				if (cell_in_window(cell)) {
					const size_t block = block_bit(cell - _min_cell, wide);

					if (_ray_cast[block >> 6] & (uint64_t{1} << (block & 63))) {
						continue;
					}
				}
			}
		}

		Eigen::Vector3d to = origin_cells;

		// Most rays lie inside the window: the clipping divides.
		if (!(origin_inside && inside(from)) && !clip_segment_to_box(from, to, window_lo, window_hi)) {
			continue;
		}

		// Counted from the window's corner, so that no two blocks or regions of the window share a bit.
		const Eigen::Vector3d in_window = from - _min_cell.cast<double>();

		if (one_per_block) {
			// The block of the ray's first cell in the window (its end cell if inside).
			const size_t block = block_bit(in_window.cast<int>(), wide);
			const uint64_t bit = uint64_t{1} << (block & 63);

			if (_ray_cast[block >> 6] & bit) {
				continue;
			}

			_ray_cast[block >> 6] |= bit;
		}

		update.rays_cast++;

		if (!_settings.sort_rays || queued == _ray_from.size()) {
			cast(from, to);
			continue;
		}

		// Queued by the coarse region (8^3 cells) of their first cell in the window.
		const uint32_t key = (static_cast<uint32_t>(in_window.z()) >> 3) * _region_stride.z()
				     + (static_cast<uint32_t>(in_window.y()) >> 3) * _region_stride.y() + (static_cast<uint32_t>(in_window.x()) >> 3);
		_ray_from[queued] = from;
		_ray_to[queued] = to;
		_ray_key[queued] = key;
		_region_count[key]++;
		queued++;
	}

	if (queued > 0) {
		// Counting sort: rays ending near each other run nearly parallel into the sensor, so cast
		// one after the other they find each other's cells in cache (the scan pattern scatters
		// consecutive points over the field of view on purpose).
		uint32_t sum = 0;

		for (uint32_t &count : _region_count) {
			const uint32_t n = count;
			count = sum;
			sum += n;
		}

		for (uint32_t i = 0; i < queued; i++) {
			_ray_order[_region_count[_ray_key[i]]++] = i;
		}

		std::fill(_region_count.begin(), _region_count.end(), 0u);

		for (uint32_t i = 0; i < queued; i++) {
			const uint32_t ray = _ray_order[i];
			cast(_ray_from[ray], _ray_to[ray]);
		}
	}

	update.cells_traversed = pass.traversed;
	update.cells_cleared = pass.cleared;
	update.flips += pass.flips;
	_invalid_points_total += update.invalid_points;
	return update;
}

template <class F> void LocalOccupancyGrid::for_each_cell(Eigen::Vector3i lo, Eigen::Vector3i hi, F f) const
{
	lo = lo.cwiseMax(_min_cell);
	hi = hi.cwiseMin(_min_cell + _size);
	Eigen::Vector3i cell;

	// x fastest, as the bricks run; address() a row at a time.
	for (cell.z() = lo.z(); cell.z() < hi.z(); cell.z()++) {
		for (cell.y() = lo.y(); cell.y() < hi.y(); cell.y()++) {
			const size_t row = static_cast<size_t>(_offset_y[static_cast<size_t>(cell.y() & _mask.y())])
					   + _offset_z[static_cast<size_t>(cell.z() & _mask.z())];

			for (cell.x() = lo.x(); cell.x() < hi.x(); cell.x()++) {
				f(static_cast<const Eigen::Vector3i &>(cell), row + _offset_x[static_cast<size_t>(cell.x() & _mask.x())]);
			}
		}
	}
}

void LocalOccupancyGrid::move_to(const Eigen::Vector3d &centre_m)
{
	if (!centre_m.allFinite() || centre_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
		return;
	}

	const Eigen::Vector3i target = cell_of(centre_m) - _size / 2;
	const Eigen::Vector3i shift = target - _min_cell;

	if (shift != Eigen::Vector3i::Zero()) {
		clear_predicted();   // the slabs that leave take only observed cells' inflation with them
	}

	if ((shift.cwiseAbs().array() >= _size.array()).any()) {
		// Nothing stays: clearing is cheaper than walking slabs.
		forget_all();
		_min_cell = target;
		update_walk_offsets();
		return;
	}

	for (int axis = 0; axis < 3; axis++) {
		if (shift[axis] != 0) {
			shift_window(axis, shift[axis]);
		}
	}

	if (shift != Eigen::Vector3i::Zero()) {
		update_walk_offsets();
	}
}

void LocalOccupancyGrid::shift_window(int axis, int shift)
{
	const int n = _size[axis];

	// The slab that leaves: its occupied cells stop inflating the cells that stay, then it is cleared.
	Eigen::Vector3i leave_lo = _min_cell;
	Eigen::Vector3i leave_hi = _min_cell + _size;

	if (shift > 0) {
		leave_hi[axis] = _min_cell[axis] + shift;
	} else {
		leave_lo[axis] = _min_cell[axis] + n + shift;
	}

	for_each_cell(leave_lo, leave_hi, [&](const Eigen::Vector3i &cell, size_t a) {
		if (is_occupied(_cells[a])) {
			inflate_around(cell, -1);
		}
	});
	for_each_cell(leave_lo, leave_hi, [&](const Eigen::Vector3i &, size_t a) {
		_cells[a] = Cell{};
		_inflation[a] = 0;
	});

	// The same storage is now the slab that enters; the occupied cells next to it inflate it.
	_min_cell[axis] += shift;
	const int enter_lo = shift > 0 ? _min_cell[axis] + n - shift : _min_cell[axis];
	const int enter_hi = shift > 0 ? _min_cell[axis] + n : _min_cell[axis] - shift;
	Eigen::Vector3i enter_box_lo = _min_cell;
	Eigen::Vector3i enter_box_hi = _min_cell + _size;
	enter_box_lo[axis] = enter_lo;
	enter_box_hi[axis] = enter_hi;
	const auto inflate_entering = [&](const Eigen::Vector3i &cell, size_t a) {
		if (is_occupied(_cells[a])) {
			inflate_within(cell, +1, enter_box_lo, enter_box_hi);
		}
	};

	Eigen::Vector3i band_lo = _min_cell;
	Eigen::Vector3i band_hi = _min_cell + _size;
	band_lo[axis] = enter_lo - _ball_radius_cells;
	band_hi[axis] = enter_lo;
	for_each_cell(band_lo, band_hi, inflate_entering);
	band_lo[axis] = enter_hi;
	band_hi[axis] = enter_hi + _ball_radius_cells;
	for_each_cell(band_lo, band_hi, inflate_entering);
}

bool LocalOccupancyGrid::blocks(const Eigen::Vector3i &cell, const SegmentCheck &check) const
{
	if (!cell_in_window(cell)) {
		return check.unknown_blocks;
	}

	const size_t a = address(cell);

	if (check.inflated ? _inflation[a] > 0 : occupied_at(a)) {
		return true;
	}

	return check.unknown_blocks && _cells[a].log_odds == kUnknown;
}

bool LocalOccupancyGrid::segment_collides(const Eigen::Vector3d &a_m, const Eigen::Vector3d &b_m, const SegmentCheck &check) const
{
	if (!a_m.allFinite() || !b_m.allFinite() || a_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m
	    || b_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
		return true;
	}

	Eigen::Vector3d from = a_m * _inverse_resolution;
	Eigen::Vector3d to = b_m * _inverse_resolution;
	const Eigen::Vector3d window_lo = _min_cell.cast<double>() + Eigen::Vector3d::Constant(kWindowInset);
	const Eigen::Vector3d window_hi = (_min_cell + _size).cast<double>() - Eigen::Vector3d::Constant(kWindowInset);
	const bool inside = cell_in_window(cell_of(a_m)) && cell_in_window(cell_of(b_m));

	if (!inside && check.unknown_blocks) {
		return true;
	}

	if (!inside && !clip_segment_to_box(from, to, window_lo, window_hi)) {
		return false;
	}

	bool collides = false;
	traverse_voxels(from, to, [&](const Eigen::Vector3i &cell) {
		collides = blocks(cell, check);
		return !collides;
	});
	return collides;
}

double LocalOccupancyGrid::nearest_occupied_distance(const Eigen::Vector3d &point_m, double search_radius_m, bool observed_only) const
{
	if (!point_m.allFinite() || point_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
		return 0.0;
	}

	const double radius_m = std::clamp(search_radius_m, 0.0, 0.5 * _size.minCoeff() * _settings.resolution_m);
	const Eigen::Vector3i lo = cell_of(point_m - Eigen::Vector3d::Constant(radius_m));
	const Eigen::Vector3i hi = cell_of(point_m + Eigen::Vector3d::Constant(radius_m)) + Eigen::Vector3i::Ones();
	double nearest_m = std::numeric_limits<double>::infinity();
	const double res = _settings.resolution_m;

	for_each_cell(lo, hi, [&](const Eigen::Vector3i &cell, size_t a) {
		if (observed_only ? is_occupied(_cells[a]) : occupied_at(a)) {
			const Eigen::Vector3d cell_lo = cell.cast<double>() * res;
			const Eigen::Vector3d outside = (cell_lo - point_m).cwiseMax(point_m - cell_lo - Eigen::Vector3d::Constant(res)).cwiseMax(0.0);
			nearest_m = std::min(nearest_m, outside.norm());
		}
	});

	return nearest_m <= radius_m ? nearest_m : std::numeric_limits<double>::infinity();
}

size_t LocalOccupancyGrid::occupied_cell_centres(std::vector<Eigen::Vector3f> &centres_m) const
{
	centres_m.clear();
	for_each_cell(_min_cell, _min_cell + _size, [&](const Eigen::Vector3i &cell, size_t a) {
		if (is_occupied(_cells[a])) {
			centres_m.push_back(cell_centre(cell).cast<float>());
		}
	});
	return centres_m.size();
}

void LocalOccupancyGrid::clear_predicted()
{
	for (const uint32_t marked : _predicted_addresses) {
		const uint32_t a = marked & ~kInteriorBit;
		_predicted[a >> 6] &= ~(uint64_t{1} << (a & 63));

		if ((marked & kInteriorBit) != 0) {
			_inflation[a]--;
		} else {
			inflate_around(cell_at(a), -1);
		}
	}

	_predicted_addresses.clear();
}

uint32_t LocalOccupancyGrid::set_predicted(std::span<const PredictedObstacle> obstacles)
{
	clear_predicted();
	const double res = _settings.resolution_m;

	for (const PredictedObstacle &o : obstacles) {
		const bool finite = o.from_m.allFinite() && o.to_m.allFinite() && std::isfinite(o.radius_m) && std::isfinite(o.z_min_m)
				    && std::isfinite(o.z_max_m);

		if (!finite || o.radius_m < 0.0 || o.z_max_m < o.z_min_m) {
			continue;
		}

		// A sweep longer than a quarter of the window is cut there: beyond, the window moves first.
		const double max_length_m = 0.25 * std::min(_size.x(), _size.y()) * res;
		const Eigen::Vector2d sweep = o.to_m - o.from_m;
		const Eigen::Vector2d to_m = sweep.norm() > max_length_m ? Eigen::Vector2d(o.from_m + sweep * (max_length_m / sweep.norm())) : o.to_m;
		const Eigen::Vector2d lo2 = o.from_m.cwiseMin(to_m) - Eigen::Vector2d::Constant(o.radius_m);
		const Eigen::Vector2d hi2 = o.from_m.cwiseMax(to_m) + Eigen::Vector2d::Constant(o.radius_m);
		const Eigen::Vector3i lo = cell_of(Eigen::Vector3d(lo2.x(), lo2.y(), o.z_min_m));
		const Eigen::Vector3i hi = cell_of(Eigen::Vector3d(hi2.x(), hi2.y(), o.z_max_m)) + Eigen::Vector3i::Ones();
		const Eigen::Vector2d along = to_m - o.from_m;
		const double length2 = along.squaredNorm();
		const double radius2 = o.radius_m * o.radius_m;
		const auto inside_xy = [&](int x, int y) {
			const Eigen::Vector2d centre = (Eigen::Vector2d(x, y) + Eigen::Vector2d::Constant(0.5)) * res;
			const double s = length2 > 0.0 ? std::clamp((centre - o.from_m).dot(along) / length2, 0.0, 1.0) : 0.0;
			return (o.from_m + s * along - centre).squaredNorm() <= radius2;
		};
		// A cell whose 26 neighbours all belong to the obstacle is within C_o only of what its
		// surface cells' balls cover already: it counts itself, not a ball. A person's column,
		// up to the highest flight altitude, is mostly inside.
		const auto interior = [&](const Eigen::Vector3i &cell) {
			if (cell.z() <= lo.z() || cell.z() + 1 >= hi.z() || !cell_in_window(cell - Eigen::Vector3i::Ones())
			    || !cell_in_window(cell + Eigen::Vector3i::Ones())) {
				return false;
			}

			for (int dy = -1; dy <= 1; dy++) {
				for (int dx = -1; dx <= 1; dx++) {
					if ((dx != 0 || dy != 0) && !inside_xy(cell.x() + dx, cell.y() + dy)) {
						return false;
					}
				}
			}

			return true;
		};

		for_each_cell(lo, hi, [&](const Eigen::Vector3i &cell, size_t a) {
			if (_predicted_addresses.size() >= kMaxPredictedCells || is_predicted(a) || !inside_xy(cell.x(), cell.y())) {
				return;
			}

			_predicted[a >> 6] |= uint64_t{1} << (a & 63);

			if (interior(cell)) {
				_predicted_addresses.push_back(static_cast<uint32_t>(a) | kInteriorBit);
				_inflation[a]++;
			} else {
				_predicted_addresses.push_back(static_cast<uint32_t>(a));
				inflate_around(cell, +1);
			}
		});
	}

	return predicted_cell_count();
}

}  // namespace rfa::planner
