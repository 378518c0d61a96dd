// SPDX-License-Identifier: MIT
#pragma once

#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace rfa::planner
{

/// What the tracker may ask the map: whether the column at (x, y) holds an occupied cell near the
/// vehicle's height. A non-owning reference to a callable `bool(double x_m, double y_m)`; empty
/// when there is no map.
class ColumnQuery
{
public:
	ColumnQuery() = default;
	template <class F>
		requires(!std::same_as<std::remove_cvref_t<F>, ColumnQuery> && std::is_invocable_r_v<bool, const F &, double, double>)
	ColumnQuery(const F &f) : _callable(static_cast<const void *>(std::addressof(f))), _call(&call<F>)
	{
	}

	explicit operator bool() const { return _call != nullptr; }
	bool operator()(double x_m, double y_m) const { return _call(_callable, x_m, y_m); }

private:
	template <class F> static bool call(const void *callable, double x_m, double y_m) { return (*static_cast<const F *>(callable))(x_m, y_m); }

	const void *_callable{nullptr};
	bool (*_call)(const void *, double, double){nullptr};
};

struct MovingObstacleSettings {
	/// Footprint cells: the frame's points in the band, seen from above, joined 8-connected into
	/// clusters. 0.2 m joins the surface points of one object and keeps two objects 0.3 m apart
	/// (a person next to a pillar) mostly apart.
	double cell_m{0.2};
	int cells_per_side{64};      ///< the footprint window, centred on the vehicle (12.8 m at 0.2 m)
	/// The band of points, round the vehicle's height: what it could fly into. Points of a ceiling
	/// would join every object under them into one cluster seen from above: little above the
	/// vehicle (a plan over the furniture climbs to 2.5 m under a 3 m ceiling), the height of a
	/// person below it.
	double band_below_m{2.0};
	double band_above_m{0.2};
	double z_floor_m{0.25};      ///< and above the ground
	/// A cluster wider than this in x or y is structure (a wall, a table, a row of trees) and is
	/// never tracked: what moves among the obstacles of a room or a forest is about a person's size.
	double max_size_m{1.2};
	int min_points{5};           ///< fewer points are noise, or an object too far to track
	/// A frame shows only what is in view: a patch of a wall between two pieces of furniture is
	/// as small as a person, and slides along the wall as the vehicle moves. With a map, a
	/// cluster is joined to the map's occupied columns round it (8-connected, this resolution),
	/// and is structure when that grows beyond max_size_m.
	double map_cell_m{0.1};
	double gate_m{0.5};          ///< a cluster belongs to a track within this of its prediction
	/// A track moves when its fitted speed exceeds this (and stops below half of it): above the
	/// drift of a static object's visible centroid as the vehicle flies past it (< 0.1 m/s).
	double min_speed_m_s{0.25};
	int min_frames{4};           ///< frames of a track before its velocity counts
	/// ... and the distance it must have gone from where it was first seen: the centroid of a
	/// crate jitters by a decimetre as the scan pattern samples other parts of it, which a fit
	/// over 0.7 s reads as 0.3 m/s, but it stays where it is.
	double min_travel_m{0.3};
	int max_missed_frames{5};    ///< frames a track coasts on its velocity without a cluster
	/// The same for a track that moves (2 s at 10 Hz): a person walking past a pillar joins it
	/// into one cluster larger than a person for up to a second, and keeps walking meanwhile.
	int max_coast_frames{20};
	/// A coasting track's gate grows by this a frame: a person turns a corner meanwhile.
	double coast_gate_growth_m{0.05};
	double max_speed_m_s{3.0};   ///< a faster fit is two objects confused, not a motion
	int max_tracks{64};

	bool valid() const;
};

/// One tracked object: the centroid of its points, its velocity fitted over the last frames,
/// and its extent.
struct TrackedObstacle {
	uint32_t id{0};
	Eigen::Vector2d position_m{Eigen::Vector2d::Zero()};   ///< x, y of the centroid at the last update
	Eigen::Vector2d velocity_m_s{Eigen::Vector2d::Zero()};
	double radius_m{0.0};            ///< half the larger side of the footprint cells it covers
	double z_min_m{0.0}, z_max_m{0.0};
	int frames{0};                   ///< frames it was seen in
	int missed{0};                   ///< frames since it was last seen
	Eigen::Vector2d first_seen_m{Eigen::Vector2d::Zero()};
	bool travelled{false};           ///< has been min_travel_m from first_seen_m
	bool moving{false};
};

/// Objects that move among the obstacles (a walking person), found in each LiDAR frame and
/// followed from frame to frame, so that the planner can keep out of where they are going and not
/// only of where the map saw them. The map alone cannot: its cells follow a person 0.5 s late, and
/// a plan through the cells ahead of it is free until the person is there.
///
/// Each frame: the points in the band are binned into footprint cells round the vehicle; clusters
/// (8-connected) no larger than max_size_m are candidates; tracks and candidates within the gate
/// of a track's prediction are paired nearest first (a moving track left without one takes the
/// points round its prediction), the other candidates start tracks. A track's velocity is the least-
/// squares slope of its last kHistory centroids. No allocation after configure().
class MovingObstacleTracker
{
public:
	static constexpr int kHistory = 8;   ///< 0.7 s of frames at 10 Hz

	explicit MovingObstacleTracker(const MovingObstacleSettings &settings = {}) { configure(settings); }

	/// Sizes the work space and forgets every track; false, and nothing changed, if invalid.
	bool configure(const MovingObstacleSettings &settings);
	void clear();

	/// One frame of world-frame points taken around `time_us`, the footprint and the band centred
	/// on `centre_m` (the vehicle). Non-finite points are skipped; a time not after the last
	/// frame's is ignored.
	/// `map`, if given, tells structure from objects (see map_cell_m); the map should hold this
	/// frame already, and nothing predicted.
	void update(uint64_t time_us, std::span<const Eigen::Vector3f> points_m, const Eigen::Vector3d &centre_m, ColumnQuery map = {});

	std::span<const TrackedObstacle> tracks() const { return {_tracks.data(), _track_count}; }
	int moving_count() const;
	const MovingObstacleSettings &settings() const { return _settings; }

private:
	struct Cluster {
		Eigen::Vector2d sum_m{Eigen::Vector2d::Zero()};
		Eigen::Vector2i lo{0, 0}, hi{0, 0};    ///< footprint cell bounds
		int points{0};
		float z_min_m{0.f}, z_max_m{0.f};
		bool taken{false};
		bool candidate{false};   ///< compact in the frame
	};
	/// A track and a cluster within its gate (associate()).
	struct Pair {
		double distance_m;
		uint32_t track;
		uint32_t cluster;
	};
	struct History {
		double time_s[kHistory];
		Eigen::Vector2d position_m[kHistory];
		int count{0};
		int next{0};
	};

	void find_clusters();
	/// Whether the map's occupied columns joined to cluster `label` extend beyond max_size_m.
	/// Columns within corridor_radius_m of the corridor's positions (a track's history) are left out.
	bool part_of_structure(int32_t label, ColumnQuery map, const History *corridor, double corridor_radius_m);
	void associate(double time_s, ColumnQuery map);
	/// The frame's points within radius_m (and a cell) of a moving track's prediction, as one cluster.
	bool measure_near(const Eigen::Vector2d &predicted_m, double radius_m, Cluster &measured) const;
	void fit(TrackedObstacle &track, const History &history) const;

	MovingObstacleSettings _settings;
	std::vector<uint16_t> _cell_points;   ///< per footprint cell: points in it this frame
	std::vector<float> _cell_z_min, _cell_z_max;
	std::vector<Eigen::Vector2f> _cell_sum;
	std::vector<int32_t> _cell_cluster;   ///< -1: none
	std::vector<uint32_t> _occupied_cells;
	std::vector<uint32_t> _stack;
	std::vector<uint8_t> _map_visited;    ///< part_of_structure()'s square of columns round a cluster
	int _map_side{0};
	std::vector<Cluster> _clusters;
	size_t _cluster_count{0};
	Eigen::Vector2i _origin_cell{0, 0};   ///< world footprint cell of the window's corner
	std::vector<TrackedObstacle> _tracks;
	std::vector<History> _history;
	std::vector<Pair> _pairs;          ///< capacity: every track with every cluster
	std::vector<int32_t> _assigned;    ///< per track, this frame: its cluster, or none
	size_t _track_count{0};
	uint32_t _next_id{1};
	uint64_t _last_time_us{0};
	double _previous_s{0.0};   ///< the last frame's time
};

}  // namespace rfa::planner
