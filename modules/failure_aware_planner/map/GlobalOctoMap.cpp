// SPDX-License-Identifier: MIT
#include "GlobalOctoMap.hpp"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

namespace rfa::planner
{

namespace
{

bool probability(double p)
{
	return std::isfinite(p) && p > 0.0 && p < 1.0;
}

/// OctoMap's keys are 16 bits per axis around the origin: +-3276.8 m at 0.1 m.
bool in_key_range(const Eigen::Vector3d &p, double resolution_m)
{
	return p.allFinite() && p.cwiseAbs().maxCoeff() < 32767.0 * resolution_m;
}

}  // namespace

bool GlobalOctoMapSettings::valid() const
{
	return std::isfinite(resolution_m) && resolution_m >= 0.01 && resolution_m <= 10.0 && std::isfinite(max_range_m)
	       && max_range_m > 0.0 && probability(prob_hit) && prob_hit > 0.5 && probability(prob_miss) && prob_miss < 0.5
	       && probability(clamp_min) && probability(clamp_max) && probability(occupancy_threshold) && clamp_min < occupancy_threshold
	       && occupancy_threshold < clamp_max
	       && (rays == OctoMapRays::every_point || rays == OctoMapRays::one_per_end_voxel || rays == OctoMapRays::one_per_end_block)
	       && ray_block_voxels >= 1 && ray_block_voxels <= 8 && std::has_single_bit(static_cast<unsigned>(ray_block_voxels));
}

struct GlobalOctoMap::BlockRays {
	octomap::KeySet free;
	octomap::KeySet occupied;
	octomap::KeySet blocks;   ///< end blocks a ray was cast to, keys shifted down to blocks
	octomap::KeyRay ray;
};

GlobalOctoMap::GlobalOctoMap(const GlobalOctoMapSettings &settings)
	: _cloud(std::make_unique<octomap::Pointcloud>()), _block_rays(std::make_unique<BlockRays>())
{
	if (!configure(settings)) {
		configure(GlobalOctoMapSettings{});
	}
}

GlobalOctoMap::~GlobalOctoMap() = default;

bool GlobalOctoMap::configure(const GlobalOctoMapSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	_tree = std::make_unique<octomap::OcTree>(settings.resolution_m);
	apply_settings(*_tree);
	return true;
}

void GlobalOctoMap::apply_settings(octomap::OcTree &tree) const
{
	tree.setProbHit(_settings.prob_hit);
	tree.setProbMiss(_settings.prob_miss);
	tree.setClampingThresMin(_settings.clamp_min);
	tree.setClampingThresMax(_settings.clamp_max);
	tree.setOccupancyThres(_settings.occupancy_threshold);
	tree.enableChangeDetection(_settings.track_changes);
}

void GlobalOctoMap::clear()
{
	_tree->clear();
	_tree->resetChangeDetection();
}

OctoMapInsert GlobalOctoMap::insert_frame(const Eigen::Vector3d &sensor_origin_m, std::span<const Eigen::Vector3f> points_m)
{
	OctoMapInsert result;
	result.points = static_cast<uint32_t>(points_m.size());
	const double res = _tree->getResolution();

	if (!in_key_range(sensor_origin_m, res)) {
		result.origin_valid = false;
		result.invalid_points = result.points;
		return result;
	}

	_cloud->clear();
	_cloud->reserve(points_m.size());

	for (const Eigen::Vector3f &p : points_m) {
		if (!in_key_range(p.cast<double>(), res)) {
			result.invalid_points++;
			continue;
		}

		_cloud->push_back(p.x(), p.y(), p.z());
	}

	const octomap::point3d origin(static_cast<float>(sensor_origin_m.x()), static_cast<float>(sensor_origin_m.y()),
				      static_cast<float>(sensor_origin_m.z()));
	switch (_settings.rays) {
	case OctoMapRays::every_point:
		_tree->insertPointCloud(*_cloud, origin, _settings.max_range_m);
		break;

	case OctoMapRays::one_per_end_voxel:
		_tree->insertPointCloud(*_cloud, origin, _settings.max_range_m, false, true);
		break;

	case OctoMapRays::one_per_end_block:
		insert_one_per_end_block(sensor_origin_m);
		break;
	}

	return result;
}

void GlobalOctoMap::insert_one_per_end_block(const Eigen::Vector3d &sensor_origin_m)
{
	// OctoMap's computeUpdate() and insertPointCloud(), but for the rays cast.
	BlockRays &w = *_block_rays;
	w.free.clear();
	w.occupied.clear();
	w.blocks.clear();
	const octomap::point3d origin(static_cast<float>(sensor_origin_m.x()), static_cast<float>(sensor_origin_m.y()),
				      static_cast<float>(sensor_origin_m.z()));
	const double max_range_m = _settings.max_range_m;
	const int shift = std::countr_zero(static_cast<unsigned>(_settings.ray_block_voxels));

	for (const octomap::point3d &p : *_cloud) {
		const octomap::point3d ray = p - origin;
		const double range_m = ray.norm();
		octomap::point3d end = p;
		octomap::OcTreeKey key;

		if (range_m > max_range_m) {
			end = origin + ray * static_cast<float>(max_range_m / range_m);   // cleared up to the range, no hit
		} else if (_tree->coordToKeyChecked(p, key)) {
			w.occupied.insert(key);
		}

		if (!_tree->coordToKeyChecked(end, key)) {
			continue;
		}

		const octomap::OcTreeKey block(static_cast<octomap::key_type>(key[0] >> shift), static_cast<octomap::key_type>(key[1] >> shift),
					       static_cast<octomap::key_type>(key[2] >> shift));

		if (w.blocks.insert(block).second && _tree->computeRayKeys(origin, end, w.ray)) {
			w.free.insert(w.ray.begin(), w.ray.end());
		}
	}

	// Hits win within a frame.
	for (const octomap::OcTreeKey &key : w.free) {
		if (w.occupied.find(key) == w.occupied.end()) {
			_tree->updateNode(key, false);
		}
	}

	for (const octomap::OcTreeKey &key : w.occupied) {
		_tree->updateNode(key, true);
	}
}

size_t GlobalOctoMap::drain_changes_to(void (*call)(void *callable, const Eigen::Vector3d &centre_m, bool occupied), void *callable)
{
	size_t calls = 0;

	for (auto it = _tree->changedKeysBegin(); it != _tree->changedKeysEnd(); ++it) {
		// OctoMap marks a key true when it created the leaf, false when the leaf flipped; a leaf
		// may since have been pruned into its parent, which search() then finds.
		const octomap::OcTreeNode *node = _tree->search(it->first);
		const bool occupied = node != nullptr && _tree->isNodeOccupied(node);

		if (occupied || !it->second) {
			const octomap::point3d c = _tree->keyToCoord(it->first);
			call(callable, Eigen::Vector3d(c.x(), c.y(), c.z()), occupied);
			calls++;
		}
	}

	_tree->resetChangeDetection();
	return calls;
}

CellState GlobalOctoMap::state(const Eigen::Vector3d &point_m) const
{
	if (!in_key_range(point_m, _tree->getResolution())) {
		return CellState::unknown;
	}

	const octomap::OcTreeNode *node = _tree->search(point_m.x(), point_m.y(), point_m.z());

	if (node == nullptr) {
		return CellState::unknown;
	}

	return _tree->isNodeOccupied(node) ? CellState::occupied : CellState::free;
}

MapFileResult GlobalOctoMap::save(const std::string &path)
{
	std::ofstream file(path, std::ios::out | std::ios::binary | std::ios::trunc);

	if (!file.is_open()) {
		return {false, "cannot open " + path + " for writing: " + std::strerror(errno)};
	}

	_tree->prune();

	if (!_tree->writeBinaryConst(file)) {
		return {false, "OctoMap could not write " + path};
	}

	file.close();

	if (file.fail()) {
		return {false, "writing " + path + " failed: " + std::strerror(errno)};
	}

	return {true, {}};
}

MapFileResult GlobalOctoMap::load(const std::string &path)
{
	std::ifstream file(path, std::ios::in | std::ios::binary);

	if (!file.is_open()) {
		return {false, "cannot open " + path + " for reading: " + std::strerror(errno)};
	}

	auto tree = std::make_unique<octomap::OcTree>(_settings.resolution_m);

	if (!tree->readBinary(file)) {
		return {false, path + " is not an OctoMap binary (.bt) file"};
	}

	apply_settings(*tree);
	_tree = std::move(tree);
	_settings.resolution_m = _tree->getResolution();
	return {true, {}};
}

size_t GlobalOctoMap::leaf_count() const
{
	return _tree->getNumLeafNodes();
}

size_t GlobalOctoMap::node_count() const
{
	return _tree->size();
}

size_t GlobalOctoMap::memory_bytes() const
{
	return _tree->memoryUsage();
}

double GlobalOctoMap::resolution_m() const
{
	return _tree->getResolution();
}

}  // namespace rfa::planner
