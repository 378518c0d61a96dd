// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "BandedSystem.hpp"

namespace rfa::planner
{

/// Position, velocity and acceleration at one end of a trajectory.
struct BoundaryState {
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d acceleration_m_s2{Eigen::Vector3d::Zero()};
};

/// MINCO for s = 3 (Wang et al., T-RO 2022): the minimum-jerk piecewise quintic through M - 1
/// intermediate waypoints q with durations T, fixed position, velocity and acceleration at both
/// ends, continuous up to snap. c = M(q, T) is one banded solve (bandwidth 6, O(M)); gradients of any
/// cost in c and T become gradients in q and T by one more (transposed) solve.
class MincoJerk
{
public:
	static constexpr int kCoefficients = 6;  ///< per piece and axis, t^0 .. t^5
	using Coefficients = Eigen::Matrix<double, Eigen::Dynamic, 3>;

	explicit MincoJerk(int max_pieces);

	int max_pieces() const { return _max_pieces; }
	int piece_count() const { return _pieces; }

	/// Solves for the coefficients. waypoints: 3 x (M - 1); durations: M, each positive and finite.
	/// False (and nothing usable) for M outside 1..max_pieces, mismatched sizes or bad values.
	bool generate(const BoundaryState &head, const BoundaryState &tail, const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints,
		      std::span<const double> durations_s);

	/// Rows 6i .. 6i+5 are piece i's coefficients of t^0 .. t^5 (t from the piece's start).
	auto coefficients() const { return _coefficients.topRows(kCoefficients * _pieces); }
	Eigen::Matrix<double, kCoefficients, 3> piece(int i) const { return _coefficients.middleRows<kCoefficients>(kCoefficients * i); }
	double duration_s(int i) const { return _durations_s[static_cast<size_t>(i)]; }
	double total_duration_s() const;

	/// Derivative `order` (0 position .. 5) of piece i at t seconds from its start.
	Eigen::Vector3d derivative(int i, double t, int order) const;

	/// J_s = sum of the integrals of |jerk|^2 over the pieces.
	double jerk_energy() const;

	/// Adds dJ_s/dc to grad_coefficients (6M x 3) and dJ_s/dT to grad_durations (M).
	void add_jerk_energy_gradient(Eigen::Ref<Coefficients> grad_coefficients, std::span<double> grad_durations) const;

	/// From the gradient of a cost in (c, T) to its gradient in (q, T): grad_coefficients is used as
	/// work space (overwritten), grad_durations gets the total derivative in T, grad_waypoints (3 x (M - 1))
	/// is written.
	void propagate_gradient(Eigen::Ref<Coefficients> grad_coefficients, std::span<double> grad_durations,
				Eigen::Ref<Eigen::Matrix3Xd> grad_waypoints) const;

private:
	void assemble(const BoundaryState &head, const BoundaryState &tail, const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints);

	int _max_pieces;
	int _pieces{0};
	BandedSystem _system;
	Coefficients _coefficients;
	Coefficients _work;
	std::vector<double> _durations_s;
};

}  // namespace rfa::planner
