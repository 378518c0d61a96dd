// SPDX-License-Identifier: MIT
#include "GlobalOctoMap.hpp"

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
	       && occupancy_threshold < clamp_max;
}

GlobalOctoMap::GlobalOctoMap(const GlobalOctoMapSettings &settings) : _cloud(std::make_unique<octomap::Pointcloud>())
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
	_tree->setProbHit(settings.prob_hit);
	_tree->setProbMiss(settings.prob_miss);
	_tree->setClampingThresMin(settings.clamp_min);
	_tree->setClampingThresMax(settings.clamp_max);
	_tree->setOccupancyThres(settings.occupancy_threshold);
	return true;
}

void GlobalOctoMap::clear()
{
	_tree->clear();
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
	_tree->insertPointCloud(*_cloud, origin, _settings.max_range_m);
	return result;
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

	tree->setProbHit(_settings.prob_hit);
	tree->setProbMiss(_settings.prob_miss);
	tree->setClampingThresMin(_settings.clamp_min);
	tree->setClampingThresMax(_settings.clamp_max);
	tree->setOccupancyThres(_settings.occupancy_threshold);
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
