// SPDX-License-Identifier: MIT
#include "MovingObstacleTracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfa::planner
{

namespace
{
constexpr double kMaxStep_s = 0.5;
}  // namespace

bool MovingObstacleSettings::valid() const
{
	const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
	return positive(cell_m) && cells_per_side >= 8 && cells_per_side <= 1024 && std::isfinite(band_below_m) && std::isfinite(band_above_m)
	       && band_above_m > -band_below_m && std::isfinite(z_floor_m) && positive(max_size_m) && min_points >= 1 && positive(map_cell_m)
	       && max_size_m / map_cell_m <= 64.0 && positive(gate_m) && positive(min_speed_m_s) && std::isfinite(min_travel_m)
	       && min_travel_m >= 0.0
	       && min_frames >= 2 && min_frames <= MovingObstacleTracker::kHistory && max_missed_frames >= 0
	       && max_coast_frames >= max_missed_frames && std::isfinite(coast_gate_growth_m) && coast_gate_growth_m >= 0.0 && positive(max_speed_m_s)
	       && max_tracks >= 1 && max_tracks <= 1024;
}

bool MovingObstacleTracker::configure(const MovingObstacleSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	const size_t cells = static_cast<size_t>(settings.cells_per_side) * static_cast<size_t>(settings.cells_per_side);
	_cell_points.assign(cells, 0);
	_cell_z_min.assign(cells, 0.f);
	_cell_z_max.assign(cells, 0.f);
	_cell_sum.assign(cells, Eigen::Vector2f::Zero());
	_cell_cluster.assign(cells, -1);
	_occupied_cells.clear();
	_occupied_cells.reserve(cells);
	_stack.clear();
	_map_side = 2 * static_cast<int>(std::ceil(settings.max_size_m / settings.map_cell_m)) + 3;
	const size_t map_cells = static_cast<size_t>(_map_side) * static_cast<size_t>(_map_side);
	_stack.reserve(std::max(cells, map_cells));
	_map_visited.assign(map_cells, 0);
	_clusters.assign(cells / 2 + 1, Cluster{});   // 8-connected clusters of distinct cells: at most half of them
	_tracks.assign(static_cast<size_t>(settings.max_tracks), TrackedObstacle{});
	_assigned.assign(static_cast<size_t>(settings.max_tracks), -1);
	_pairs.clear();
	_pairs.reserve(static_cast<size_t>(settings.max_tracks) * _clusters.size());
	_history.assign(static_cast<size_t>(settings.max_tracks), History{});
	clear();
	return true;
}

void MovingObstacleTracker::clear()
{
	_track_count = 0;
	_cluster_count = 0;
	_last_time_us = 0;
	_previous_s = 0.0;
}

int MovingObstacleTracker::moving_count() const
{
	return static_cast<int>(std::count_if(_tracks.begin(), _tracks.begin() + static_cast<std::ptrdiff_t>(_track_count),
					      [](const TrackedObstacle &t) { return t.moving; }));
}

void MovingObstacleTracker::update(uint64_t time_us, std::span<const Eigen::Vector3f> points_m, const Eigen::Vector3d &centre_m, ColumnQuery map)
{
	if ((_last_time_us != 0 && time_us <= _last_time_us) || !centre_m.allFinite() || centre_m.cwiseAbs().maxCoeff() > 1e6) {
		return;
	}

	_last_time_us = time_us;
	const int n = _settings.cells_per_side;
	const double inverse_cell = 1.0 / _settings.cell_m;
	_origin_cell = Eigen::Vector2i(static_cast<int>(std::floor(centre_m.x() * inverse_cell)) - n / 2,
				       static_cast<int>(std::floor(centre_m.y() * inverse_cell)) - n / 2);

	// Only the cells of the last frame were written: reset those.
	for (const uint32_t c : _occupied_cells) {
		_cell_points[c] = 0;
		_cell_cluster[c] = -1;
	}

	_occupied_cells.clear();
	const float z_lo = static_cast<float>(std::max(centre_m.z() - _settings.band_below_m, _settings.z_floor_m));
	const float z_hi = static_cast<float>(centre_m.z() + _settings.band_above_m);

	for (const Eigen::Vector3f &p : points_m) {
		if (!p.allFinite() || p.z() < z_lo || p.z() > z_hi) {
			continue;
		}

		const double fx = std::floor(p.x() * inverse_cell) - _origin_cell.x();
		const double fy = std::floor(p.y() * inverse_cell) - _origin_cell.y();

		if (fx < 0.0 || fy < 0.0 || fx >= n || fy >= n) {
			continue;
		}

		const uint32_t c = static_cast<uint32_t>(fy) * static_cast<uint32_t>(n) + static_cast<uint32_t>(fx);

		if (_cell_points[c] == 0) {
			_occupied_cells.push_back(c);
			_cell_sum[c].setZero();
			_cell_z_min[c] = p.z();
			_cell_z_max[c] = p.z();
		}

		if (_cell_points[c] < std::numeric_limits<uint16_t>::max()) {
			_cell_points[c]++;
			_cell_sum[c] += p.head<2>();
			_cell_z_min[c] = std::min(_cell_z_min[c], p.z());
			_cell_z_max[c] = std::max(_cell_z_max[c], p.z());
		}
	}

	find_clusters();
	const double cell = _settings.cell_m;

	for (size_t k = 0; k < _cluster_count; k++) {
		Cluster &c = _clusters[k];
		const Eigen::Vector2i extent = c.hi - c.lo + Eigen::Vector2i::Ones();
		c.candidate = c.points >= _settings.min_points && extent.maxCoeff() * cell <= _settings.max_size_m;
	}

	const double time_s = static_cast<double>(time_us) * 1e-6;
	associate(time_s, map);
	_previous_s = time_s;
}

void MovingObstacleTracker::find_clusters()
{
	const int n = _settings.cells_per_side;
	_cluster_count = 0;

	for (const uint32_t seed : _occupied_cells) {
		if (_cell_cluster[seed] >= 0) {
			continue;
		}

		const int32_t label = static_cast<int32_t>(_cluster_count++);
		Cluster &cluster = _clusters[static_cast<size_t>(label)];
		cluster = Cluster{};
		cluster.lo = cluster.hi = Eigen::Vector2i(static_cast<int>(seed % n), static_cast<int>(seed / n));
		cluster.z_min_m = std::numeric_limits<float>::infinity();
		cluster.z_max_m = -std::numeric_limits<float>::infinity();
		_cell_cluster[seed] = label;
		_stack.clear();
		_stack.push_back(seed);

		while (!_stack.empty()) {
			const uint32_t c = _stack.back();
			_stack.pop_back();
			const int x = static_cast<int>(c % n);
			const int y = static_cast<int>(c / n);
			cluster.sum_m += _cell_sum[c].cast<double>();
			cluster.points += _cell_points[c];
			cluster.lo = cluster.lo.cwiseMin(Eigen::Vector2i(x, y));
			cluster.hi = cluster.hi.cwiseMax(Eigen::Vector2i(x, y));
			cluster.z_min_m = std::min(cluster.z_min_m, _cell_z_min[c]);
			cluster.z_max_m = std::max(cluster.z_max_m, _cell_z_max[c]);

			for (int dy = -1; dy <= 1; dy++) {
				for (int dx = -1; dx <= 1; dx++) {
					const int nx = x + dx;
					const int ny = y + dy;

					if (nx < 0 || ny < 0 || nx >= n || ny >= n) {
						continue;
					}

					const uint32_t next = static_cast<uint32_t>(ny * n + nx);

					if (_cell_points[next] > 0 && _cell_cluster[next] < 0) {
						_cell_cluster[next] = label;
						_stack.push_back(next);
					}
				}
			}
		}
	}
}

bool MovingObstacleTracker::part_of_structure(int32_t label, ColumnQuery map, const History *corridor, double corridor_radius_m)
{
	// A square of map columns round the cluster's centroid, wide enough that a region reaching
	// its border is wider than max_size_m.
	const Cluster &c = _clusters[static_cast<size_t>(label)];
	const double res = _settings.map_cell_m;
	const int side = _map_side;
	const Eigen::Vector2d centroid = c.sum_m / c.points;
	const Eigen::Vector2i corner(static_cast<int>(std::floor(centroid.x() / res)) - side / 2,
				     static_cast<int>(std::floor(centroid.y() / res)) - side / 2);
	const auto column_centre = [&](int i, int j) {
		return Eigen::Vector2d((corner.x() + i + 0.5) * res, (corner.y() + j + 0.5) * res);
	};
	// Where the track was: its wake, which the map clears only once the sensor sees it again
	// (from behind a person walking towards the vehicle, not for seconds).
	const double corridor2 = corridor_radius_m * corridor_radius_m;
	const auto in_corridor = [&](const Eigen::Vector2d &at) {
		if (corridor == nullptr) {
			return false;
		}

		for (int k = 0; k < corridor->count; k++) {
			if ((corridor->position_m[k] - at).squaredNorm() <= corridor2) {
				return true;
			}
		}

		return false;
	};
	std::fill(_map_visited.begin(), _map_visited.end(), uint8_t{0});
	_stack.clear();
	Eigen::Vector2i lo(side, side), hi(-1, -1);

	// Seeds: the map's columns under the cluster's cells (their points' mean).
	for (const uint32_t cell : _occupied_cells) {
		if (_cell_cluster[cell] != label) {
			continue;
		}

		const Eigen::Vector2f mean = _cell_sum[cell] / static_cast<float>(_cell_points[cell]);
		const int i = static_cast<int>(std::floor(mean.x() / res)) - corner.x();
		const int j = static_cast<int>(std::floor(mean.y() / res)) - corner.y();

		if (i < 0 || j < 0 || i >= side || j >= side) {
			return true;   // the cluster itself spans the square
		}

		uint8_t &visited = _map_visited[static_cast<size_t>(j * side + i)];
		const Eigen::Vector2d at = column_centre(i, j);

		if (visited == 0 && map(at.x(), at.y())) {
			visited = 1;
			_stack.push_back(static_cast<uint32_t>(j * side + i));
		}
	}

	while (!_stack.empty()) {
		const int i = static_cast<int>(_stack.back() % static_cast<uint32_t>(side));
		const int j = static_cast<int>(_stack.back() / static_cast<uint32_t>(side));
		_stack.pop_back();
		lo = lo.cwiseMin(Eigen::Vector2i(i, j));
		hi = hi.cwiseMax(Eigen::Vector2i(i, j));

		if ((hi - lo + Eigen::Vector2i::Ones()).maxCoeff() * res > _settings.max_size_m) {
			return true;
		}

		for (int dj = -1; dj <= 1; dj++) {
			for (int di = -1; di <= 1; di++) {
				const int ni = i + di;
				const int nj = j + dj;

				if (ni < 0 || nj < 0 || ni >= side || nj >= side) {
					return true;   // unreachable while the extent test holds; a guard all the same
				}

				uint8_t &visited = _map_visited[static_cast<size_t>(nj * side + ni)];

				if (visited == 0) {
					visited = 1;
					const Eigen::Vector2d at = column_centre(ni, nj);

					if (!in_corridor(at) && map(at.x(), at.y())) {
						_stack.push_back(static_cast<uint32_t>(nj * side + ni));
					}
				}
			}
		}
	}

	return false;
}

bool MovingObstacleTracker::measure_near(const Eigen::Vector2d &predicted_m, double radius_m, Cluster &measured) const
{
	// The cells round the prediction, whatever cluster they belong to: a person next to a pillar
	// or a table joins it into one cluster, but is still where it was going.
	const double reach2 = (radius_m + _settings.cell_m) * (radius_m + _settings.cell_m);
	const int n = _settings.cells_per_side;
	measured = Cluster{};
	measured.lo = Eigen::Vector2i::Constant(n);
	measured.hi = Eigen::Vector2i::Constant(-1);
	measured.z_min_m = std::numeric_limits<float>::infinity();
	measured.z_max_m = -std::numeric_limits<float>::infinity();

	for (const uint32_t c : _occupied_cells) {
		const Eigen::Vector2d mean = (_cell_sum[c] / static_cast<float>(_cell_points[c])).cast<double>();

		if ((mean - predicted_m).squaredNorm() > reach2) {
			continue;
		}

		const Eigen::Vector2i xy(static_cast<int>(c % static_cast<uint32_t>(n)), static_cast<int>(c / static_cast<uint32_t>(n)));
		measured.sum_m += _cell_sum[c].cast<double>();
		measured.points += _cell_points[c];
		measured.lo = measured.lo.cwiseMin(xy);
		measured.hi = measured.hi.cwiseMax(xy);
		measured.z_min_m = std::min(measured.z_min_m, _cell_z_min[c]);
		measured.z_max_m = std::max(measured.z_max_m, _cell_z_max[c]);
	}

	const Eigen::Vector2i extent = measured.hi - measured.lo + Eigen::Vector2i::Ones();
	return measured.points >= _settings.min_points && extent.maxCoeff() * _settings.cell_m <= _settings.max_size_m;
}

void MovingObstacleTracker::associate(double time_s, ColumnQuery map)
{
	const double cell = _settings.cell_m;
	// A gap in the frames is bridged by at most kMaxStep_s of the velocity.
	const double step_s = std::min(time_s - _previous_s, kMaxStep_s);
	const auto predicted_of = [&](const TrackedObstacle &track) -> Eigen::Vector2d { return track.position_m + track.velocity_m_s * step_s; };

	// Every track and compact cluster within the track's gate, nearest first: a coasting track's
	// gate has grown, and taking clusters track by track let it take a pillar's from the pillar's
	// own track (which then starved), when the person it follows had turned away unseen.
	_pairs.clear();

	for (size_t i = 0; i < _track_count; i++) {
		const TrackedObstacle &track = _tracks[i];
		const Eigen::Vector2d predicted = predicted_of(track);
		const double gate_m = _settings.gate_m + 0.5 * track.radius_m + track.missed * _settings.coast_gate_growth_m;

		for (size_t k = 0; k < _cluster_count; k++) {
			const Cluster &c = _clusters[k];
			const double d = (c.sum_m / c.points - predicted).norm();

			if (c.candidate && d < gate_m) {
				_pairs.push_back({d, static_cast<uint32_t>(i), static_cast<uint32_t>(k)});
			}
		}
	}

	std::sort(_pairs.begin(), _pairs.end(), [](const Pair &a, const Pair &b) {
		return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && (a.track < b.track || (a.track == b.track && a.cluster < b.cluster)));
	});
	constexpr int32_t kNone = -1;
	constexpr int32_t kStructure = -2;   // its nearest cluster is structure: coasts, no points round its prediction
	std::fill(_assigned.begin(), _assigned.begin() + static_cast<std::ptrdiff_t>(_track_count), kNone);

	for (const Pair &pair : _pairs) {
		Cluster &c = _clusters[pair.cluster];

		if (_assigned[pair.track] != kNone || c.taken) {
			continue;
		}

		const TrackedObstacle &track = _tracks[pair.track];

		// Unless the map joins the cluster to structure beyond the track's own wake.
		if (map && part_of_structure(static_cast<int32_t>(pair.cluster), map, &_history[pair.track], track.radius_m + _settings.map_cell_m)) {
			c.taken = true;   // no new track from it either
			_assigned[pair.track] = kStructure;
			continue;
		}

		c.taken = true;
		_assigned[pair.track] = static_cast<int32_t>(pair.cluster);
	}

	for (size_t i = 0; i < _track_count; i++) {
		TrackedObstacle &track = _tracks[i];
		const Eigen::Vector2d predicted = predicted_of(track);
		Cluster measured;

		if (_assigned[i] >= 0) {
			measured = _clusters[static_cast<size_t>(_assigned[i])];
		} else if (_assigned[i] == kStructure || !track.moving || !measure_near(predicted, track.radius_m, measured)) {
			track.missed++;
			track.position_m = predicted;   // coasts: a person passing behind a pillar keeps going
			continue;
		}

		const Cluster &c = measured;
		History &h = _history[i];
		track.position_m = c.sum_m / c.points;
		const Eigen::Vector2i extent = c.hi - c.lo + Eigen::Vector2i::Ones();
		track.radius_m = 0.5 * extent.maxCoeff() * cell;
		track.z_min_m = c.z_min_m;
		track.z_max_m = c.z_max_m;
		track.frames++;
		track.missed = 0;
		h.time_s[h.next] = time_s;
		h.position_m[h.next] = track.position_m;
		h.next = (h.next + 1) % kHistory;
		h.count = std::min(h.count + 1, kHistory);
		fit(track, h);
	}

	// Lost tracks go; the survivors keep their histories in step.
	size_t kept = 0;

	for (size_t i = 0; i < _track_count; i++) {
		if (_tracks[i].missed > (_tracks[i].moving ? _settings.max_coast_frames : _settings.max_missed_frames)) {
			continue;
		}

		if (kept != i) {
			_tracks[kept] = _tracks[i];
			_history[kept] = _history[i];
		}

		kept++;
	}

	_track_count = kept;

	for (size_t k = 0; k < _cluster_count && _track_count < _tracks.size(); k++) {
		const Cluster &c = _clusters[k];

		if (c.taken || !c.candidate || (map && part_of_structure(static_cast<int32_t>(k), map, nullptr, 0.0))) {
			continue;
		}

		TrackedObstacle &track = _tracks[_track_count];
		History &h = _history[_track_count];
		_track_count++;
		track = TrackedObstacle{};
		track.id = _next_id++;
		track.position_m = c.sum_m / c.points;
		track.first_seen_m = track.position_m;
		const Eigen::Vector2i extent = c.hi - c.lo + Eigen::Vector2i::Ones();
		track.radius_m = 0.5 * extent.maxCoeff() * cell;
		track.z_min_m = c.z_min_m;
		track.z_max_m = c.z_max_m;
		track.frames = 1;
		h = History{};
		h.time_s[0] = time_s;
		h.position_m[0] = track.position_m;
		h.count = 1;
		h.next = 1;
	}
}

void MovingObstacleTracker::fit(TrackedObstacle &track, const History &h) const
{
	if (h.count < 2) {
		return;
	}

	// Least squares x(t) = a + v t over the history, t relative to its mean.
	double mean_t = 0.0;
	Eigen::Vector2d mean_p = Eigen::Vector2d::Zero();

	for (int i = 0; i < h.count; i++) {
		mean_t += h.time_s[i];
		mean_p += h.position_m[i];
	}

	mean_t /= h.count;
	mean_p /= h.count;
	double stt = 0.0;
	Eigen::Vector2d stp = Eigen::Vector2d::Zero();

	for (int i = 0; i < h.count; i++) {
		const double dt = h.time_s[i] - mean_t;
		stt += dt * dt;
		stp += dt * (h.position_m[i] - mean_p);
	}

	if (stt <= 1e-9) {
		return;
	}

	const Eigen::Vector2d velocity = stp / stt;
	const double speed = velocity.norm();

	if (speed > _settings.max_speed_m_s) {
		track.velocity_m_s.setZero();
		track.moving = false;
		return;
	}

	track.velocity_m_s = velocity;
	track.travelled = track.travelled || (track.position_m - track.first_seen_m).norm() >= _settings.min_travel_m;
	const bool counts = h.count >= _settings.min_frames && track.travelled;
	track.moving = counts && speed >= (track.moving ? 0.5 : 1.0) * _settings.min_speed_m_s;
}

}  // namespace rfa::planner
