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
/// Frame stamps are 2 frame (+ 1) in 16 bits; the stamps are reset before the counter wraps
/// (every 55 minutes at 10 Hz).
constexpr uint32_t kMaxFrame = (1u << 15) - 1;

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
	       && stop_near_sensor_m >= 0.0 && max_sorted_rays <= (1u << 22);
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
	_shift_y = std::countr_zero(static_cast<unsigned>(_size.x()));
	_shift_z = _shift_y + std::countr_zero(static_cast<unsigned>(_size.y()));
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
	_ray_stamp.assign(static_cast<size_t>(blocks.x()) * blocks.y() * blocks.z(), 0);
	_ray_stamp.shrink_to_fit();
	const Eigen::Vector3i regions = _size / 8;
	_region_stride = {1, regions.x(), regions.x() * regions.y()};
	_region_count.assign(static_cast<size_t>(regions.prod()), 0);
	const size_t rays = settings.sort_rays ? settings.max_sorted_rays : 0;
	_ray_from.assign(rays, Eigen::Vector3d::Zero());
	_ray_to.assign(rays, Eigen::Vector3d::Zero());
	_ray_key.assign(rays, 0);
	_ray_order.assign(rays, 0);

	// Offsets whose cell centre lies within the radius of the centre cell's.
	const double radius_cells = settings.inflation_radius_m * _inverse_resolution;
	_ball_radius_cells = static_cast<int>(std::floor(radius_cells + 1e-9));
	_ball.clear();

	for (int i = -_ball_radius_cells; i <= _ball_radius_cells; i++) {
		for (int j = -_ball_radius_cells; j <= _ball_radius_cells; j++) {
			for (int k = -_ball_radius_cells; k <= _ball_radius_cells; k++) {
				if (i * i + j * j + k * k <= radius_cells * radius_cells + 1e-9) {
					_ball.emplace_back(i, j, k);
				}
			}
		}
	}

	_ball.shrink_to_fit();
	_min_cell = -_size / 2;
	clear();
	return true;
}

void LocalOccupancyGrid::forget_all()
{
	std::fill(_cells.begin(), _cells.end(), Cell{});
	std::fill(_inflation.begin(), _inflation.end(), uint16_t{0});
}

void LocalOccupancyGrid::clear()
{
	forget_all();
	std::fill(_ray_stamp.begin(), _ray_stamp.end(), uint16_t{0});
	_frame = 0;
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

	const Cell &c = _cells[address(cell)];
	return is_occupied(c) ? CellState::occupied : c.log_odds != kUnknown ? CellState::free : CellState::unknown;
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

bool LocalOccupancyGrid::observe(Cell &cell, int delta_milli)
{
	const bool was_occupied = is_occupied(cell);  // kUnknown is below every threshold
	const int before = cell.log_odds == kUnknown ? 0 : cell.log_odds;
	cell.log_odds = static_cast<int16_t>(std::clamp(before + delta_milli, _min_milli, _max_milli));
	return was_occupied != is_occupied(cell);
}

void LocalOccupancyGrid::inflate_around(const Eigen::Vector3i &cell, int delta)
{
	for (const Eigen::Vector3i &offset : _ball) {
		const Eigen::Vector3i neighbour = cell + offset;

		if (cell_in_window(neighbour)) {
			uint16_t &count = _inflation[address(neighbour)];
			count = static_cast<uint16_t>(count + delta);
		}
	}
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

	if (++_frame > kMaxFrame) {
		for (Cell &c : _cells) {
			c.stamp = 0;
		}

		std::fill(_ray_stamp.begin(), _ray_stamp.end(), uint16_t{0});
		_frame = 1;
	}

	const uint16_t frame_stamp = static_cast<uint16_t>(2 * _frame);  // stamps below it are older frames'
	const uint16_t hit_stamp = frame_stamp + kHit;
	const double max_range_m = _settings.max_ray_range_m;
	const Eigen::Vector3d window_lo = _min_cell.cast<double>() + Eigen::Vector3d::Constant(kWindowInset);
	const Eigen::Vector3d window_hi = (_min_cell + _size).cast<double>() - Eigen::Vector3d::Constant(kWindowInset);
	const Eigen::Vector3d origin_cells = sensor_origin_m * _inverse_resolution;

	// Pass 1: the end cells, each hit once however many points fall into it.
	for (const Eigen::Vector3f &p : points_m) {
		if (!p.allFinite()) {
			update.invalid_points++;
			continue;
		}

		const Eigen::Vector3d end_m = p.cast<double>();

		if ((end_m - sensor_origin_m).squaredNorm() > max_range_m * max_range_m) {
			update.beyond_range++;
			continue;
		}

		const Eigen::Vector3i cell = cell_of(end_m);

		if (!cell_in_window(cell)) {
			update.end_outside++;
			continue;
		}

		Cell &c = _cells[address(cell)];

		if (c.stamp != hit_stamp) {
			c.stamp = hit_stamp;
			update.hit_cells++;

			if (observe(c, _hit_milli)) {
				update.flips++;
				inflate_around(cell, +1);
			}
		}
	}

	// Pass 2: the rays, from their end back to the sensor; cells hit in this frame stay as they are.
	const RayCasting mode = _settings.ray_casting;
	uint32_t cleared = 0;
	uint32_t traversed = 0;
	const Eigen::Vector3i origin_cell = cell_of(sensor_origin_m);
	const double stop_cells = _settings.stop_near_sensor_m * _inverse_resolution;
	const int stop_squared = static_cast<int>(std::min(stop_cells * stop_cells, 1e9));
	const auto clear_cell = [&](const Eigen::Vector3i &cell) {
		// Written without a branch on whether the cell was seen this frame, which the walk could
		// not predict: selects let the CPU overlap the cache misses of successive cells.
		traversed++;
		Cell &c = _cells[address(cell)];
		const bool fresh = c.stamp < frame_stamp;  // hit or cleared in this frame: leave it
		const bool cleared_before = c.stamp == frame_stamp + kCleared;
		const int before = c.log_odds == kUnknown ? 0 : c.log_odds;
		const int16_t after = fresh ? static_cast<int16_t>(std::clamp(before + _miss_milli, _min_milli, _max_milli)) : c.log_odds;
		const bool flipped = is_occupied(c) && after <= _occupied_milli;
		c.log_odds = after;
		c.stamp = fresh ? frame_stamp : c.stamp;
		cleared += fresh;

		if (flipped) {
			update.flips++;
			inflate_around(cell, -1);
		}

		return !cleared_before || (cell - origin_cell).squaredNorm() > stop_squared;
	};

	uint32_t queued = 0;

	for (const Eigen::Vector3f &p : points_m) {
		if (!p.allFinite()) {
			continue;
		}

		Eigen::Vector3d ray_m = p.cast<double>() - sensor_origin_m;
		const double range_m = ray_m.norm();

		if (range_m > max_range_m) {
			ray_m *= max_range_m / range_m;
		}

		Eigen::Vector3d from = origin_cells + ray_m * _inverse_resolution;
		Eigen::Vector3d to = origin_cells;

		if (!clip_segment_to_box(from, to, window_lo, window_hi)) {
			continue;
		}

		if (mode == RayCasting::one_per_end_block) {
			// The block of the ray's first cell in the window (its end cell if inside).
			// Counted from the window's corner, so that no two blocks of the window share a stamp.
			const Eigen::Vector3d in_window = from - _min_cell.cast<double>();
			const int shift = _block_shift;
			const size_t bx = static_cast<size_t>(in_window.x()) >> shift;
			const size_t by = static_cast<size_t>(in_window.y()) >> shift;
			const size_t bz = static_cast<size_t>(in_window.z()) >> shift;
			uint16_t &stamp = _ray_stamp[(bz << _block_shift_z) | (by << _block_shift_y) | bx];

			if (stamp == frame_stamp) {
				continue;
			}

			stamp = frame_stamp;
		}

		update.rays_cast++;

		if (!_settings.sort_rays || queued == _ray_from.size()) {
			traverse_voxels(from, to, clear_cell);
			continue;
		}

		// Queued by the coarse region (8^3 cells) of their first cell in the window.
		const Eigen::Vector3d in_window = from - _min_cell.cast<double>();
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
			traverse_voxels(_ray_from[ray], _ray_to[ray], clear_cell);
		}
	}

	update.cells_traversed = traversed;
	update.cells_cleared = cleared;
	_invalid_points_total += update.invalid_points;
	return update;
}

template <class F> void LocalOccupancyGrid::for_each_cell(Eigen::Vector3i lo, Eigen::Vector3i hi, F f) const
{
	lo = lo.cwiseMax(_min_cell);
	hi = hi.cwiseMin(_min_cell + _size);
	Eigen::Vector3i cell;

	// In storage order: x fastest.
	for (cell.z() = lo.z(); cell.z() < hi.z(); cell.z()++) {
		for (cell.y() = lo.y(); cell.y() < hi.y(); cell.y()++) {
			for (cell.x() = lo.x(); cell.x() < hi.x(); cell.x()++) {
				f(static_cast<const Eigen::Vector3i &>(cell));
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

	if ((shift.cwiseAbs().array() >= _size.array()).any()) {
		// Nothing stays: clearing is cheaper than walking slabs.
		forget_all();
		_min_cell = target;
		return;
	}

	for (int axis = 0; axis < 3; axis++) {
		if (shift[axis] != 0) {
			shift_window(axis, shift[axis]);
		}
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

	for_each_cell(leave_lo, leave_hi, [&](const Eigen::Vector3i &cell) {
		if (is_occupied(_cells[address(cell)])) {
			inflate_around(cell, -1);
		}
	});
	for_each_cell(leave_lo, leave_hi, [&](const Eigen::Vector3i &cell) {
		_cells[address(cell)] = Cell{};
		_inflation[address(cell)] = 0;
	});

	// The same storage is now the slab that enters; the occupied cells next to it inflate it.
	_min_cell[axis] += shift;
	const int enter_lo = shift > 0 ? _min_cell[axis] + n - shift : _min_cell[axis];
	const int enter_hi = shift > 0 ? _min_cell[axis] + n : _min_cell[axis] - shift;
	const auto inflate_entering = [&](const Eigen::Vector3i &cell) {
		if (!is_occupied(_cells[address(cell)])) {
			return;
		}

		for (const Eigen::Vector3i &offset : _ball) {
			const Eigen::Vector3i neighbour = cell + offset;

			if (neighbour[axis] >= enter_lo && neighbour[axis] < enter_hi && cell_in_window(neighbour)) {
				_inflation[address(neighbour)]++;
			}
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

	if (check.inflated ? _inflation[a] > 0 : is_occupied(_cells[a])) {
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

double LocalOccupancyGrid::nearest_occupied_distance(const Eigen::Vector3d &point_m, double search_radius_m) const
{
	if (!point_m.allFinite() || point_m.cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
		return 0.0;
	}

	const double radius_m = std::clamp(search_radius_m, 0.0, 0.5 * _size.minCoeff() * _settings.resolution_m);
	const Eigen::Vector3i lo = cell_of(point_m - Eigen::Vector3d::Constant(radius_m));
	const Eigen::Vector3i hi = cell_of(point_m + Eigen::Vector3d::Constant(radius_m)) + Eigen::Vector3i::Ones();
	double nearest_m = std::numeric_limits<double>::infinity();
	const double res = _settings.resolution_m;

	for_each_cell(lo, hi, [&](const Eigen::Vector3i &cell) {
		if (is_occupied(_cells[address(cell)])) {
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
	for_each_cell(_min_cell, _min_cell + _size, [&](const Eigen::Vector3i &cell) {
		if (is_occupied(_cells[address(cell)])) {
			centres_m.push_back(cell_centre(cell).cast<float>());
		}
	});
	return centres_m.size();
}

}  // namespace rfa::planner
