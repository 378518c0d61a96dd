// SPDX-License-Identifier: MIT
#include "MincoJerk.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::planner
{
namespace
{

constexpr int kBandwidth = 6;

/// d^order/dt^order of t^n: n! / (n - order)! t^(n - order), zero for n < order.
double basis_derivative(int n, int order, double t)
{
	if (n < order) {
		return 0.0;
	}

	double factor = 1.0;

	for (int k = 0; k < order; k++) {
		factor *= n - k;
	}

	return factor * std::pow(t, n - order);
}

}  // namespace

MincoJerk::MincoJerk(int max_pieces)
	: _max_pieces(std::max(1, max_pieces)), _system(kCoefficients * _max_pieces, kBandwidth, kBandwidth)
{
	_coefficients.setZero(kCoefficients * _max_pieces, 3);
	_work.setZero(kCoefficients * _max_pieces, 3);
	_durations_s.resize(static_cast<size_t>(_max_pieces));
}

double MincoJerk::total_duration_s() const
{
	double sum = 0.0;

	for (int i = 0; i < _pieces; i++) {
		sum += _durations_s[static_cast<size_t>(i)];
	}

	return sum;
}

void MincoJerk::assemble(const BoundaryState &head, const BoundaryState &tail, const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints)
{
	const int m = _pieces;
	BandedSystem &a = _system;
	a.reset(kCoefficients * m);
	auto b = _coefficients.topRows(kCoefficients * m);
	b.setZero();

	// Rows 0-2: position, velocity and acceleration at the start of piece 0.
	a(0, 0) = 1.0;
	a(1, 1) = 1.0;
	a(2, 2) = 2.0;
	b.row(0) = head.position_m.transpose();
	b.row(1) = head.velocity_m_s.transpose();
	b.row(2) = head.acceleration_m_s2.transpose();

	for (int i = 0; i < m - 1; i++) {
		const double t = _durations_s[static_cast<size_t>(i)];
		const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
		const int r = kCoefficients * i + 3;
		const int c = kCoefficients * i;
		// Jerk and snap continuous (the optimality conditions of s = 3 at an interior point).
		a(r, c + 3) = 6.0;
		a(r, c + 4) = 24.0 * t;
		a(r, c + 5) = 60.0 * t2;
		a(r, c + 9) = -6.0;
		a(r + 1, c + 4) = 24.0;
		a(r + 1, c + 5) = 120.0 * t;
		a(r + 1, c + 10) = -24.0;
		// The waypoint, then position, velocity and acceleration continuous.
		const double position_row[kCoefficients] = {1.0, t, t2, t3, t4, t5};

		for (int j = 0; j < kCoefficients; j++) {
			a(r + 2, c + j) = position_row[j];
			a(r + 3, c + j) = position_row[j];
		}

		b.row(r + 2) = waypoints.col(i).transpose();
		a(r + 3, c + 6) = -1.0;
		a(r + 4, c + 1) = 1.0;
		a(r + 4, c + 2) = 2.0 * t;
		a(r + 4, c + 3) = 3.0 * t2;
		a(r + 4, c + 4) = 4.0 * t3;
		a(r + 4, c + 5) = 5.0 * t4;
		a(r + 4, c + 7) = -1.0;
		a(r + 5, c + 2) = 2.0;
		a(r + 5, c + 3) = 6.0 * t;
		a(r + 5, c + 4) = 12.0 * t2;
		a(r + 5, c + 5) = 20.0 * t3;
		a(r + 5, c + 8) = -2.0;
	}

	// The last three rows: position, velocity and acceleration at the end of the last piece.
	const double t = _durations_s[static_cast<size_t>(m - 1)];
	const int r = kCoefficients * m - 3;
	const int c = kCoefficients * (m - 1);

	for (int j = 0; j < kCoefficients; j++) {
		a(r, c + j) = basis_derivative(j, 0, t);
		a(r + 1, c + j) = basis_derivative(j, 1, t);
		a(r + 2, c + j) = basis_derivative(j, 2, t);
	}

	b.row(r) = tail.position_m.transpose();
	b.row(r + 1) = tail.velocity_m_s.transpose();
	b.row(r + 2) = tail.acceleration_m_s2.transpose();
}

bool MincoJerk::generate(const BoundaryState &head, const BoundaryState &tail, const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints,
			 std::span<const double> durations_s)
{
	const int m = static_cast<int>(durations_s.size());
	_pieces = 0;

	if (m < 1 || m > _max_pieces || waypoints.cols() != m - 1 || !waypoints.allFinite()) {
		return false;
	}

	for (int i = 0; i < m; i++) {
		const double t = durations_s[static_cast<size_t>(i)];

		if (!(t > 0.0) || !std::isfinite(t)) {
			return false;
		}

		_durations_s[static_cast<size_t>(i)] = t;
	}

	for (const BoundaryState *s : {&head, &tail}) {
		if (!s->position_m.allFinite() || !s->velocity_m_s.allFinite() || !s->acceleration_m_s2.allFinite()) {
			return false;
		}
	}

	_pieces = m;
	assemble(head, tail, waypoints);

	if (!_system.factorise()) {
		_pieces = 0;
		return false;
	}

	auto c = _coefficients.topRows(kCoefficients * m);
	_system.solve(c);

	if (!c.allFinite()) {
		_pieces = 0;
		return false;
	}

	return true;
}

Eigen::Vector3d MincoJerk::derivative(int i, double t, int order) const
{
	Eigen::Vector3d value = Eigen::Vector3d::Zero();

	for (int n = order; n < kCoefficients; n++) {
		value += basis_derivative(n, order, t) * _coefficients.row(kCoefficients * i + n).transpose();
	}

	return value;
}

double MincoJerk::jerk_energy() const
{
	double energy = 0.0;

	for (int i = 0; i < _pieces; i++) {
		const double t = _durations_s[static_cast<size_t>(i)];
		const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
		const auto c3 = _coefficients.row(kCoefficients * i + 3);
		const auto c4 = _coefficients.row(kCoefficients * i + 4);
		const auto c5 = _coefficients.row(kCoefficients * i + 5);
		// The integral of |6 c3 + 24 c4 t + 60 c5 t^2|^2 over [0, T].
		energy += 36.0 * c3.squaredNorm() * t + 144.0 * c3.dot(c4) * t2 + (192.0 * c4.squaredNorm() + 240.0 * c3.dot(c5)) * t3
			  + 720.0 * c4.dot(c5) * t4 + 720.0 * c5.squaredNorm() * t5;
	}

	return energy;
}

void MincoJerk::add_jerk_energy_gradient(Eigen::Ref<Coefficients> grad_coefficients, std::span<double> grad_durations) const
{
	for (int i = 0; i < _pieces; i++) {
		const double t = _durations_s[static_cast<size_t>(i)];
		const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
		const int r = kCoefficients * i;
		const auto c3 = _coefficients.row(r + 3);
		const auto c4 = _coefficients.row(r + 4);
		const auto c5 = _coefficients.row(r + 5);
		grad_coefficients.row(r + 3) += 72.0 * c3 * t + 144.0 * c4 * t2 + 240.0 * c5 * t3;
		grad_coefficients.row(r + 4) += 144.0 * c3 * t2 + 384.0 * c4 * t3 + 720.0 * c5 * t4;
		grad_coefficients.row(r + 5) += 240.0 * c3 * t3 + 720.0 * c4 * t4 + 1440.0 * c5 * t5;
		grad_durations[static_cast<size_t>(i)] += (6.0 * c3 + 24.0 * c4 * t + 60.0 * c5 * t2).squaredNorm();  // |jerk(T)|^2
	}
}

void MincoJerk::propagate_gradient(Eigen::Ref<Coefficients> grad_coefficients, std::span<double> grad_durations,
				   Eigen::Ref<Eigen::Matrix3Xd> grad_waypoints) const
{
	const int m = _pieces;
	// A c = b: with G = A^-T dJ/dc, dJ/db = G and dJ/dT = dJ/dT|_c - G' (dA/dT) c.
	auto g = grad_coefficients.topRows(kCoefficients * m);
	_system.solve_transposed(g);

	for (int i = 0; i < m - 1; i++) {
		grad_waypoints.col(i) = g.row(kCoefficients * i + 5).transpose();
	}

	for (int i = 0; i < m; i++) {
		const double t = _durations_s[static_cast<size_t>(i)];
		const int r = kCoefficients * i;
		const Eigen::Vector3d velocity = derivative(i, t, 1);
		const Eigen::Vector3d acceleration = derivative(i, t, 2);
		const Eigen::Vector3d jerk = derivative(i, t, 3);
		double d = 0.0;

		if (i < m - 1) {
			const Eigen::Vector3d c4 = _coefficients.row(r + 4).transpose();
			const Eigen::Vector3d c5 = _coefficients.row(r + 5).transpose();
			d += g.row(r + 3).dot(24.0 * c4 + 120.0 * t * c5);  // d(jerk(T))/dT = snap(T)
			d += g.row(r + 4).dot(120.0 * c5);
			d += g.row(r + 5).dot(velocity) + g.row(r + 6).dot(velocity);
			d += g.row(r + 7).dot(acceleration);
			d += g.row(r + 8).dot(jerk);
		} else {
			d += g.row(r + 3).dot(velocity) + g.row(r + 4).dot(acceleration) + g.row(r + 5).dot(jerk);
		}

		grad_durations[static_cast<size_t>(i)] -= d;
	}
}

}  // namespace rfa::planner
