// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "CellState.hpp"

namespace rfa::planner
{

/// How many rays a frame casts. Measured in bench_planner_map (room and forest flights, 20 000
/// points a frame): every point walks 1.2-1.3 M cells a frame; one ray per end cell 0.9 M for
/// 99.7-99.9 % of the exact map; one per 2^3 block 0.36-0.41 M for 96.5-99.0 % of it (the rest
/// mostly cells left unknown, 0.003 % phantom obstacles), at the price of clearing a cell an
/// obstacle left a few frames later (4 frames in test_planner_map's close-range case).
enum class RayCasting : uint8_t {
	/// One ray per point: exact; the cost is the sum of the ray lengths.
	every_point,
	/// One ray per block of ray_block_cells^3 cells holding ray ends (OctoMap's "discretize" for
	/// a block of one cell): the rays to a block's other points differ from the one cast by less
	/// than a block near it and converge towards the sensor, and the first point of a block
	/// changes from frame to frame with the scan pattern. Every point still marks its end cell.
	one_per_end_block,
};

struct LocalOccupancyGridSettings {
	double resolution_m{0.1};
	/// Cells per axis, each a power of two (the ring buffer wraps with a mask). 128 x 128 x 64 at
	/// 0.1 m is 12.8 x 12.8 x 6.4 m: +-6.4 m around the vehicle covers EGO-Planner's local update
	/// range (+-5.5 m) plus the inflation, about 3 s of flight at 2 m/s; +-3.2 m in height holds a
	/// 3 m room or the forest below its canopy from any flying height. 4.1 bytes a cell: 4.3 MB.
	Eigen::Vector3i size_cells{128, 128, 64};
	/// Log-odds of one observation (OctoMap's defaults: hit p = 0.7, miss p = 0.4), so the local
	/// grid and the global OctoMap agree on a cell seen once. Stored in thousandths: |values| <= 30.
	float log_odds_hit{0.85f};
	float log_odds_miss{-0.4f};
	/// Clamping: the upper bound is lower than OctoMap's 3.5 so that a cell a walking person
	/// left is free again after 5 frames (0.5 s at 10 Hz) instead of 10.
	float log_odds_min{-2.0f};
	float log_odds_max{2.0f};
	float log_odds_occupied{0.0f};   ///< occupied above this (p = 0.5): one hit in unknown space
	double max_ray_range_m{10.0};    ///< farther points clear their ray up to this range, no hit
	double inflation_radius_m{0.3};  ///< C_o: cells whose centres lie within this of an occupied one's
	RayCasting ray_casting{RayCasting::one_per_end_block};
	int ray_block_cells{2};            ///< a power of two, at most 8
	/// one_per_end_block: points farther than this from the sensor share a ray per block of
	/// 2 ray_block_cells per axis, where the rays are long and few points share a block. 0: off.
	/// Measured at 4 m (bench_planner_map): 0.16-0.17 M cells walked instead of 0.36-0.40 M, 97 %
	/// of the exact map in the room and 84 % in the forest (the far free space between the rays
	/// left unknown), twice the phantoms (0.006 %); the planner's room missions then fell short of
	/// their clearance 3 more times in 72 flights (the walking person met later). Hence off.
	double wide_blocks_beyond_m{0.0};
	/// Within this distance of the sensor a ray stops at the first cell another ray of the frame
	/// already cleared (Fast-Planner's raycast cache, limited to where rays are dense). 0: off.
	/// Measured: on the flights of bench_planner_map 2 m walks 40 % fewer cells for 99.96 % of
	/// the exact map, but near the sensor it misses cells systematically (a ray that stops leaves
	/// the cells between the rays that went on): an obstacle that left 1 m away stayed 8 frames
	/// longer than the 5 its log-odds need, and stopping everywhere left 40 % of a wall's free
	/// space uncleared. Hence off by default.
	double stop_near_sensor_m{0.0};
	/// Casts the rays grouped by where they end, so that neighbouring rays share the cache; up to
	/// max_sorted_rays of a frame (storage allocated in configure()), the rest in input order.
	bool sort_rays{true};
	uint32_t max_sorted_rays{32768};

	bool valid() const;
};

/// What one insert_frame() did.
struct FrameUpdate {
	bool origin_valid{true};       ///< false: the whole frame was skipped (NaN origin)
	uint32_t points{0};            ///< points given
	uint32_t invalid_points{0};    ///< non-finite points, skipped
	uint32_t beyond_range{0};      ///< points beyond max_ray_range_m: cleared up to the range, no hit
	uint32_t end_outside{0};       ///< in-range points whose end cell lies outside the window
	uint32_t hit_cells{0};         ///< distinct end cells (each updated once per frame)
	uint32_t rays_cast{0};         ///< rays walked (fewer than points with one_per_end_block)
	uint32_t cells_traversed{0};   ///< cells the rays walked through
	uint32_t cells_cleared{0};     ///< miss updates (each cell at most once per frame)
	uint32_t flips{0};             ///< cells that became occupied or stopped being occupied
};

/// Where a moving obstacle is expected to be (its sweep over the planner's look-ahead): the disc
/// of radius_m swept from `from_m` to `to_m` (x, y), between z_min_m and z_max_m.
struct PredictedObstacle {
	Eigen::Vector2d from_m{Eigen::Vector2d::Zero()};
	Eigen::Vector2d to_m{Eigen::Vector2d::Zero()};
	double radius_m{0.0};
	double z_min_m{0.0}, z_max_m{0.0};
};

/// How segment_collides() treats cells.
struct SegmentCheck {
	bool inflated{true};        ///< test the inflated view (clearance C_o) instead of the raw cells
	bool unknown_blocks{false}; ///< unknown cells (and everything outside the window) count as blocked
};

/// A dense 3-D log-odds grid around the vehicle, stored as a ring buffer: cell (i, j, k) of the
/// world lives at storage (i mod Nx, j mod Ny, k mod Nz), so move_to() only clears the slabs that
/// leave the window instead of copying the grid.
///
/// A ray clears the cells of traverse_voxels() (Amanatides-Woo), found slab by slab along its
/// main axis without a branch. Within a frame every cell is updated at most once, and a hit wins
/// over a miss (as OctoMap's insertPointCloud does), with a bitmap of the cells updated in the
/// frame instead of OctoMap's key sets: a ray's cells near the sensor, where the rays converge,
/// were mostly updated by another ray already and cost a bit test.
///
/// Inflation: each cell counts the occupied cells within C_o of it (inside the window), updated
/// when a cell flips state, so occupied_inflated() is one lookup, which the searches call for
/// every neighbour. The price is a ball of about 4/3 pi (C_o / res)^3 (123 at the defaults)
/// increments per flip: a first frame flipping 10 000 cells costs about 1.2 M of them, a steady
/// frame only the few cells that changed. A lazy per-frame dilation would cost a pass over the
/// whole window every frame instead.
///
/// Memory is allocated in configure() only; insert_frame(), move_to() and the queries allocate
/// nothing. Outside the window everything is unknown; what unknown means for planning is the
/// caller's policy.
class LocalOccupancyGrid
{
public:
	explicit LocalOccupancyGrid(const LocalOccupancyGridSettings &settings = {}) { configure(settings); }
	/// Empties the grid (window at the origin) and sizes it; false, and nothing changed, if invalid.
	bool configure(const LocalOccupancyGridSettings &settings);
	/// Forgets every cell; the window stays where it is.
	void clear();

	/// Moves the window so that `centre_m` lies in its middle; the cells that leave it are cleared.
	void move_to(const Eigen::Vector3d &centre_m);

	/// Casts one frame of world-frame points from `sensor_origin_m`: the cells along each ray
	/// become freer, the end cells more occupied. Non-finite points are skipped and counted; a
	/// non-finite origin skips the frame.
	FrameUpdate insert_frame(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m);

	CellState state(const Eigen::Vector3d &point_m) const;
	bool occupied(const Eigen::Vector3d &point_m) const { return state(point_m) == CellState::occupied; }
	bool known(const Eigen::Vector3d &point_m) const { return state(point_m) != CellState::unknown; }
	/// Within C_o of an occupied cell (false for unknown space, which no occupied cell is near).
	bool occupied_inflated(const Eigen::Vector3d &point_m) const;

	/// Whether the segment a-b passes through a blocked cell. Exact: it walks every cell the
	/// segment crosses (no sampling gaps). Non-finite ends collide.
	bool segment_collides(const Eigen::Vector3d &a_m, const Eigen::Vector3d &b_m, const SegmentCheck &check = {}) const;

	/// Distance from `point_m` to the closest point of the nearest occupied cell, searching the
	/// cells within `search_radius_m`; infinity if there is none. `observed_only` leaves the
	/// predicted cells out.
	double nearest_occupied_distance(const Eigen::Vector3d &point_m, double search_radius_m, bool observed_only = false) const;

	/// Marks the cells of `obstacles` occupied besides what the frames observed, until the next
	/// call, a move_to() that moves the window, or clear(): the queries and the inflation count them like observed cells;
	/// the log-odds, and so the frames' updates, do not. At most kMaxPredictedCells cells, the
	/// obstacles given first first; returns how many were marked. Non-finite obstacles are skipped;
	/// a sweep longer than a quarter of the window is cut to that length.
	uint32_t set_predicted(std::span<const PredictedObstacle> obstacles);
	uint32_t predicted_cell_count() const { return static_cast<uint32_t>(_predicted_addresses.size()); }
	static constexpr size_t kMaxPredictedCells = 65536;

	/// Centres of every observed occupied cell of the window (flight report, top view). Allocates.
	size_t occupied_cell_centres(std::vector<Eigen::Vector3f> &centres_m) const;

	/// Cell-level access, in world cell indices (floor(point / resolution)).
	Eigen::Vector3i cell_of(const Eigen::Vector3d &point_m) const;
	Eigen::Vector3d cell_centre(const Eigen::Vector3i &cell) const;
	bool cell_in_window(const Eigen::Vector3i &cell) const;
	CellState cell_state(const Eigen::Vector3i &cell) const;
	bool cell_inflated(const Eigen::Vector3i &cell) const;
	float cell_log_odds(const Eigen::Vector3i &cell) const;

	Eigen::Vector3i window_min_cell() const { return _min_cell; }
	Eigen::Vector3d window_min_m() const { return _min_cell.cast<double>() * _settings.resolution_m; }
	Eigen::Vector3d window_max_m() const { return (_min_cell + _size).cast<double>() * _settings.resolution_m; }

	uint64_t invalid_points_total() const { return _invalid_points_total; }
	uint64_t rejected_frames() const { return _rejected_frames; }
	size_t memory_bytes() const
	{
		return _cells.capacity() * sizeof(Cell) + _inflation.capacity() * sizeof(uint16_t)
		       + (_seen.capacity() + _hit.capacity() + _ray_cast.capacity()) * sizeof(uint64_t)
		       + (_offset_x.capacity() + _offset_y.capacity() + _offset_z.capacity() + _walk_offset.capacity() + _ray_cells.capacity()) * sizeof(uint32_t)
		       + _ball_rows.capacity() * sizeof(BallRow) + (_ray_from.capacity() + _ray_to.capacity()) * sizeof(Eigen::Vector3d)
		       + (_ray_key.capacity() + _ray_order.capacity() + _region_count.capacity()) * sizeof(uint32_t)
		       + _predicted.capacity() * sizeof(uint64_t) + _predicted_addresses.capacity() * sizeof(uint32_t);
	}
	const LocalOccupancyGridSettings &settings() const { return _settings; }

private:
	/// Log-odds in thousandths (kUnknown: never observed). 2 bytes, so that the rays' walk
	/// through the window stays in cache; what a frame did to a cell is kept in bitmaps.
	struct Cell {
		int16_t log_odds{kUnknown};
	};
	static constexpr int16_t kUnknown = INT16_MIN;
	/// Storage is in bricks of 4^3 cells (a brick is 128 bytes of Cell and one 64-bit word of a
	/// bitmap), the bricks x fastest: a ray, whatever its direction, finds a few of its next
	/// cells in the cache lines of its last one. Row-major storage (x fastest) lets a ray along
	/// y or z touch a new cache line every cell.
	static constexpr int kBrickShift = 2;

	/// Storage index of a world cell: separable by axis, so a table per axis.
	size_t address(const Eigen::Vector3i &cell) const
	{
		return static_cast<size_t>(_offset_x[static_cast<size_t>(cell.x() & _mask.x())])
		       + _offset_y[static_cast<size_t>(cell.y() & _mask.y())] + _offset_z[static_cast<size_t>(cell.z() & _mask.z())];
	}

	bool is_occupied(const Cell &cell) const { return cell.log_odds > _occupied_milli; }
	bool is_predicted(size_t address) const { return ((_predicted[address >> 6] >> (address & 63)) & 1u) != 0; }
	/// Observed or predicted: what the queries count as occupied.
	bool occupied_at(size_t address) const { return is_occupied(_cells[address]) || is_predicted(address); }
	void clear_predicted();
	/// What the rays of one frame share, and what they did.
	struct RayPass {
		Eigen::Vector3i origin_cell{0, 0, 0};
		int stop_squared{0};   ///< stop_near_sensor_m in cells, squared; 0: off
		uint32_t traversed{0};
		uint32_t cleared{0};
		uint32_t flips{0};
	};
	/// Walks one ray clipped to the window from its end `from` to `to` (cells), each cell not yet
	/// updated this frame one miss.
	void clear_ray_by_slabs(const Eigen::Vector3d &from, const Eigen::Vector3d &to, RayPass &pass);
	/// The same for stop_near_sensor_m > 0: the ray may stop before `to`.
	void clear_ray_stopping_near_sensor(const Eigen::Vector3d &from, const Eigen::Vector3d &to, RayPass &pass);
	/// The world cell stored at `address` (the inverse of address()).
	Eigen::Vector3i cell_at(uint32_t address) const;
	/// Adds `delta` to the inflation count of every window cell within C_o of `cell`.
	void inflate_around(const Eigen::Vector3i &cell, int delta);
	/// The same for the cells within C_o of `cell` with lo <= cell < hi (inside the window).
	void inflate_within(const Eigen::Vector3i &cell, int delta, const Eigen::Vector3i &lo, const Eigen::Vector3i &hi);
	/// Moves the window by `shift` cells along `axis` (|shift| < size).
	void shift_window(int axis, int shift);
	/// Calls f(cell, address(cell)) for the window cells with lo <= cell < hi (world indices,
	/// clipped to the window).
	template <class F> void for_each_cell(Eigen::Vector3i lo, Eigen::Vector3i hi, F f) const;
	/// Whether a cell stops a segment under `check`; cells outside the window are unknown.
	bool blocks(const Eigen::Vector3i &cell, const SegmentCheck &check) const;
	void forget_all();
	/// Fills _walk_offset for the window's position.
	void update_walk_offsets();

	LocalOccupancyGridSettings _settings;
	double _inverse_resolution{10.0};
	int _hit_milli{0}, _miss_milli{0}, _min_milli{0}, _max_milli{0}, _occupied_milli{0};
	Eigen::Vector3i _size{0, 0, 0};
	Eigen::Vector3i _mask{0, 0, 0};
	std::vector<uint32_t> _offset_x;      ///< per storage index along each axis: its part of address()
	std::vector<uint32_t> _offset_y;
	std::vector<uint32_t> _offset_z;
	Eigen::Vector3i _min_cell{0, 0, 0};   ///< world index of the window's lowest corner cell
	/// The rays' address tables (see clear_ray_by_slabs()): address() of the window's cells per
	/// axis from its lowest cell, x, y, z, then the same from its highest, rebuilt when it moves.
	std::vector<uint32_t> _walk_offset;
	std::vector<uint32_t> _ray_cells;     ///< one ray's cells (clear_ray_by_slabs()), by address
	std::vector<Cell> _cells;
	std::vector<uint16_t> _inflation;     ///< per cell: occupied cells of the window within C_o
	/// Per cell, one bit per brick's cell (address() / 64, address() % 64), this frame only:
	/// updated already (hits and misses alike: one update a frame, hits win), and hit (kept for
	/// stop_near_sensor_m only).
	std::vector<uint64_t> _seen;
	std::vector<uint64_t> _hit;
	std::vector<uint64_t> _ray_cast;      ///< per ray block, this frame only: a ray was cast to it
	std::vector<uint64_t> _predicted;     ///< per cell, as _seen: marked by set_predicted()
	std::vector<uint32_t> _predicted_addresses;   ///< by address(), kInteriorBit: counted without a ball
	static constexpr uint32_t kInteriorBit = 1u << 31;   ///< above any address: a window has < 2^31 cells
	std::vector<Eigen::Vector3d> _ray_from;   ///< the frame's queued rays (sort_rays), in cells
	std::vector<Eigen::Vector3d> _ray_to;
	std::vector<uint32_t> _ray_key;           ///< their region
	std::vector<uint32_t> _ray_order;
	std::vector<uint32_t> _region_count;      ///< per region of 8^3 cells (counting sort)
	Eigen::Vector3i _region_stride{0, 0, 0};
	int _block_shift{1};
	int _block_shift_y{0};
	int _block_shift_z{0};
	/// The offsets within the inflation radius (centre included), as rows along x.
	struct BallRow {
		int dy, dz;
		int half_width;   ///< the row's x offsets are -half_width .. half_width
	};
	std::vector<BallRow> _ball_rows;
	static constexpr int kMaxBallRadius = 16;   ///< inflation_radius_m / resolution_m, see valid()
	int _ball_radius_cells{0};
	uint64_t _invalid_points_total{0};
	uint64_t _rejected_frames{0};
};

}  // namespace rfa::planner
