// SPDX-License-Identifier: MIT
#include "WorldFile.hpp"

#include <text/DecimalNumber.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <file/RegularFile.hpp>
#include <plant/Random.hpp>

namespace rfa::sim
{

namespace
{

/// Obstacles stay within this distance of the origin: the world's grid grows with the area
/// (2 m cells), and past it would take gigabytes and overflow its cell indices.
constexpr double kWorldLimit_m = 500.0;
/// Trees of all the file's forests: the generator tests each new trunk against all placed ones
/// (quadratic), so this bounds the time a file takes to load to well under a second.
constexpr int kMaxForestTrees = 2000;

bool parse_numbers(std::istringstream &words, std::vector<double> &out)
{
	std::string word;

	while (words >> word) {
		double value = 0.0;

		if (!parse_decimal(word, value)) {  // the whole word, even past a NUL
			return false;
		}

		out.push_back(value);
	}

	return true;
}

uint8_t reflectivity(const std::vector<double> &v, size_t index, uint8_t fallback)
{
	return v.size() > index ? static_cast<uint8_t>(std::clamp(v[index], 0.0, 255.0)) : fallback;
}

}  // namespace

void generate_forest(World &world, const Eigen::Vector2d &min_m, const Eigen::Vector2d &max_m, double density_per_m2,
		     uint64_t seed, double min_gap_m)
{
	Random random(seed);
	const Eigen::Vector2d size = max_m - min_m;
	const int target = static_cast<int>(std::lround(density_per_m2 * size.x() * size.y()));
	std::vector<Cylinder> trunks;

	for (int attempt = 0; attempt < target * 50 && static_cast<int>(trunks.size()) < target; attempt++) {
		Cylinder trunk{{random.uniform(min_m.x(), max_m.x()), random.uniform(min_m.y(), max_m.y())},
			       random.uniform(0.08, 0.20), 0.0, random.uniform(4.0, 8.0), static_cast<uint8_t>(random.uniform(60, 120))};
		bool free = true;

		for (const Cylinder &other : trunks) {
			if ((trunk.centre_m - other.centre_m).norm() < trunk.radius_m + other.radius_m + min_gap_m) {
				free = false;
				break;
			}
		}

		if (free) {
			trunks.push_back(trunk);
		}
	}

	for (const Cylinder &trunk : trunks) {
		world.add(trunk);

		if (random.uniform() < 0.5) {
			const double radius = random.uniform(0.8, 1.6);
			const double centre_z = std::max(trunk.z_max_m, 2.5 + radius + 0.1);
			world.add(Sphere{{trunk.centre_m.x(), trunk.centre_m.y(), centre_z}, radius, 40});
		}
	}
}

WorldLoad load_world_text(const std::string &text, const std::string &name, World &world)
{
	World loaded;
	std::istringstream lines(text);
	std::string line;
	int line_number = 0;
	double forest_trees = 0.0;

	auto fail = [&](const std::string & what) {
		world = World();
		return WorldLoad{false, name + ":" + std::to_string(line_number) + ": " + what};
	};

	while (std::getline(lines, line)) {
		line_number++;
		const size_t comment = line.find('#');

		if (comment != std::string::npos) {
			line.resize(comment);
		}

		std::istringstream words(line);
		std::string directive;

		if (!(words >> directive)) {
			continue;
		}

		if (directive == "ground") {
			std::string state;
			words >> state;

			if (state != "on" && state != "off") {
				return fail("ground takes 'on' or 'off'");
			}

			loaded.set_ground(state == "on");
			continue;
		}

		std::vector<double> v;

		if (!parse_numbers(words, v)) {
			return fail("'" + directive + "' takes numbers only");
		}

		auto count_between = [&](size_t low, size_t high) { return v.size() >= low && v.size() <= high; };
		// Lengths and coordinates v[first, last) inside the world's limit.
		auto within = [&](size_t first, size_t last) {
			for (size_t i = first; i < std::min(last, v.size()); i++) {
				if (std::abs(v[i]) > kWorldLimit_m) {
					return false;
				}
			}

			return true;
		};
		const std::string limit = " and lengths and coordinates within +-" + std::to_string(static_cast<int>(kWorldLimit_m)) + " m";
		constexpr double kDegree = M_PI / 180.0;

		if (directive == "box") {
			if (!count_between(6, 8) || v[3] <= 0 || v[4] <= 0 || v[5] <= 0 || !within(0, 6)) {
				return fail("box CX CY CZ SX SY SZ [YAW_DEG [REFL]] with positive sizes" + limit);
			}

			loaded.add(Box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v.size() > 6 ? v[6] * kDegree : 0.0, reflectivity(v, 7, 120)});

		} else if (directive == "wall") {
			if (!count_between(5, 7) || v[4] <= 0 || (v.size() > 5 && v[5] <= 0) || !within(0, 6)) {
				return fail("wall X0 Y0 X1 Y1 HEIGHT [THICKNESS [REFL]] with positive height and thickness" + limit);
			}

			const Eigen::Vector2d a(v[0], v[1]);
			const Eigen::Vector2d b(v[2], v[3]);
			const double length = (b - a).norm();

			if (length <= 0.0) {
				return fail("a wall needs two different end points");
			}

			const double thickness = v.size() > 5 ? v[5] : 0.1;
			const Eigen::Vector2d mid = (a + b) / 2;
			loaded.add(Box{{mid.x(), mid.y(), v[4] / 2}, {length, thickness, v[4]}, std::atan2(b.y() - a.y(), b.x() - a.x()),
				       reflectivity(v, 6, 150)});

		} else if (directive == "cylinder") {
			if (!count_between(5, 6) || v[2] <= 0 || v[4] <= v[3] || !within(0, 5)) {
				return fail("cylinder CX CY RADIUS Z_MIN Z_MAX [REFL] with positive radius and Z_MAX > Z_MIN" + limit);
			}

			loaded.add(Cylinder{{v[0], v[1]}, v[2], v[3], v[4], reflectivity(v, 5, 90)});

		} else if (directive == "sphere") {
			if (!count_between(4, 5) || v[3] <= 0 || !within(0, 4)) {
				return fail("sphere CX CY CZ RADIUS [REFL] with positive radius" + limit);
			}

			loaded.add(Sphere{{v[0], v[1], v[2]}, v[3], reflectivity(v, 4, 60)});

		} else if (directive == "moving_box") {
			if (v.size() < 10 || (v.size() - 4) % 3 != 0 || v[0] <= 0 || v[1] <= 0 || v[2] <= 0 || v[3] <= 0 || !within(0, 3)
			    || !within(4, v.size())) {
				return fail("moving_box SX SY SZ SPEED X0 Y0 Z0 X1 Y1 Z1 [...] with positive sizes and speed" + limit);
			}

			MovingBox box{{v[0], v[1], v[2]}, v[3], {}, 150};

			for (size_t i = 4; i < v.size(); i += 3) {
				box.waypoints_m.emplace_back(v[i], v[i + 1], v[i + 2]);
			}

			loaded.add(box);

		} else if (directive == "forest") {
			if (!count_between(6, 7) || v[2] <= v[0] || v[3] <= v[1] || v[4] <= 0 || v[4] > 2 || !within(0, 4) || !within(6, 7)) {
				return fail("forest X_MIN Y_MIN X_MAX Y_MAX DENSITY SEED [MIN_GAP] with a non-empty area and density in (0, 2]" + limit);
			}

			forest_trees += v[4] * (v[2] - v[0]) * (v[3] - v[1]);

			if (forest_trees > kMaxForestTrees) {
				return fail("forests of more than " + std::to_string(kMaxForestTrees) + " trees in all (DENSITY times the area)");
			}

			// Every integer up to 2^53 is a double; past that the seed is not the one written.
			if (v[5] < 0 || v[5] > 9007199254740992.0 || v[5] != std::floor(v[5])) {
				return fail("forest SEED is an integer 0..2^53");
			}

			generate_forest(loaded, {v[0], v[1]}, {v[2], v[3]}, v[4], static_cast<uint64_t>(v[5]), v.size() > 6 ? v[6] : 0.6);

		} else {
			return fail("unknown directive '" + directive + "'");
		}
	}

	loaded.build();
	world = std::move(loaded);
	return {true, {}};
}

WorldLoad load_world_file(const std::string &path, World &world)
{
	// A regular file of at most 1 MiB: a world named /dev/zero or a FIFO would never end or block the boot.
	std::string content;
	std::string error;

	if (!read_regular_file(path, kMaxShellFileBytes, content, error)) {
		world = World();
		return {false, "cannot read world file " + error};
	}

	return load_world_text(content, path, world);
}

}  // namespace rfa::sim
