// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "World.hpp"

namespace rfa::sim
{

/// World files: one directive per line, '#' comments, lengths in metres, angles in degrees,
/// reflectivity 0-255 (optional, last), lengths and coordinates within +-500 m, forests of at most
/// 2000 trees in all. See ROMFS/worlds/README.md.
///
///   ground on|off
///   box CX CY CZ SX SY SZ [YAW_DEG [REFL]]          centre and full sizes
///   wall X0 Y0 X1 Y1 HEIGHT [THICKNESS [REFL]]       a box standing on the ground along a segment
///   cylinder CX CY RADIUS Z_MIN Z_MAX [REFL]         vertical
///   sphere CX CY CZ RADIUS [REFL]
///   moving_box SX SY SZ SPEED X0 Y0 Z0 X1 Y1 Z1 ...  closed loop through >= 2 waypoints [m/s]
///   forest X_MIN Y_MIN X_MAX Y_MAX DENSITY SEED [MIN_GAP]   trees per m^2, generated from SEED
struct WorldLoad {
	bool ok{false};
	std::string error{};  ///< "FILE:LINE: what"
};

/// Adds the file's obstacles to `world` and builds it. On error `world` is left empty.
WorldLoad load_world_file(const std::string &path, World &world);

/// The same from text (`name` labels errors).
WorldLoad load_world_text(const std::string &text, const std::string &name, World &world);

/// Trees in a rectangle: trunks of radius 0.08-0.20 m and 4-8 m height, placed by dart throwing
/// with at least `min_gap_m` between trunk surfaces; about half carry a canopy sphere whose
/// bottom stays above 2.5 m. Deterministic in `seed`.
void generate_forest(World &world, const Eigen::Vector2d &min_m, const Eigen::Vector2d &max_m, double density_per_m2,
		     uint64_t seed, double min_gap_m = 0.6);

}  // namespace rfa::sim
