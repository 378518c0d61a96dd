// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace rfa::trajectory
{

/// Position, velocity, acceleration and jerk of a reference at one instant (world ENU).
struct FlatState {
	Eigen::Vector3d position{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
	Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
	Eigen::Vector3d jerk{Eigen::Vector3d::Zero()};
	double yaw_rad{0.0};
};

/// Up to 8 pieces of degree-7 polynomials per axis (the `trajectory` topic's content). Piece k
/// starts at start + sum of the earlier durations; its coefficients are in t^j with t in seconds
/// from the piece start. Past the end the last position is held; before the start, the first.
struct PolynomialTrajectory {
	static constexpr int kMaxPieces = 8;
	static constexpr int kCoefficients = 8;

	uint64_t start_us{0};
	int piece_count{0};
	std::array<double, kMaxPieces> duration_s{};
	std::array<std::array<std::array<double, kCoefficients>, 3>, kMaxPieces> coefficients{};
	double yaw_rad{0.0};

	bool valid() const;
	double total_duration_s() const;
	FlatState evaluate(uint64_t time_us) const;
};

}  // namespace rfa::trajectory
