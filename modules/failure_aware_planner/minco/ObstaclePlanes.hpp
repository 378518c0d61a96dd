// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace rfa::planner
{

/// An obstacle's face as the collision cost sees it (paper Eq. 35): the points x with
/// (x - point)' normal = 0, the unit normal pointing to free space.
struct ObstaclePlane {
	Eigen::Vector3d point_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d normal{Eigen::Vector3d::UnitX()};
};

/// The planes each piece of a trajectory keeps its distance from, taken from the guide path: a
/// fixed number per piece, allocated once.
class ObstaclePlanes
{
public:
	static constexpr int kMaxPerPiece = 8;

	explicit ObstaclePlanes(int max_pieces)
		: _planes(static_cast<size_t>(max_pieces) * kMaxPerPiece), _counts(static_cast<size_t>(max_pieces), 0)
	{
	}

	void clear() { std::fill(_counts.begin(), _counts.end(), 0); }

	/// False when the piece is out of range, full, or the normal is not a unit vector.
	bool add(int piece, const ObstaclePlane &plane)
	{
		if (piece < 0 || piece >= max_pieces() || _counts[static_cast<size_t>(piece)] >= kMaxPerPiece || !plane.point_m.allFinite()
		    || !plane.normal.allFinite() || std::abs(plane.normal.norm() - 1.0) > 1e-6) {
			return false;
		}

		_planes[static_cast<size_t>(piece) * kMaxPerPiece + static_cast<size_t>(_counts[static_cast<size_t>(piece)]++)] = plane;
		return true;
	}

	std::span<const ObstaclePlane> of_piece(int piece) const
	{
		return {_planes.data() + static_cast<size_t>(piece) * kMaxPerPiece, static_cast<size_t>(_counts[static_cast<size_t>(piece)])};
	}

	int max_pieces() const { return static_cast<int>(_counts.size()); }

private:
	std::vector<ObstaclePlane> _planes;
	std::vector<int> _counts;
};

}  // namespace rfa::planner
