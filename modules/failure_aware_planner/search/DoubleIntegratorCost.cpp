// SPDX-License-Identifier: MIT
#include "DoubleIntegratorCost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfa::planner
{

namespace
{

/// The largest real root of y^3 + a y^2 + b y + c (Cardano, or the trigonometric form for
/// three real roots), with two Newton steps for the digits the closed form loses.
double largest_cubic_root(double a, double b, double c)
{
	const double shift = a / 3.0;
	const double p = b - a * shift;
	const double q = 2.0 * shift * shift * shift - b * shift + c;
	const double discriminant = 0.25 * q * q + p * p * p / 27.0;
	double t;

	if (discriminant > 0.0) {
		const double s = std::sqrt(discriminant);
		t = std::cbrt(-0.5 * q + s) + std::cbrt(-0.5 * q - s);
	} else {
		const double m = std::sqrt(std::max(0.0, -p / 3.0));
		const double cos_3theta = m > 0.0 ? std::clamp(-0.5 * q / (m * m * m), -1.0, 1.0) : 0.0;
		t = 2.0 * m * std::cos(std::acos(cos_3theta) / 3.0);
	}

	double y = t - shift;

	for (int i = 0; i < 2; i++) {
		const double f = ((y + a) * y + b) * y + c;
		const double df = (3.0 * y + 2.0 * a) * y + b;

		if (df != 0.0) {
			y -= f / df;
		}
	}

	return y;
}

int solve_quadratic(double b, double c, double *roots)
{
	// t^2 + b t + c = 0
	const double discriminant = b * b - 4.0 * c;

	if (discriminant < 0.0) {
		return 0;
	}

	const double s = std::sqrt(discriminant);
	roots[0] = 0.5 * (-b + s);
	roots[1] = 0.5 * (-b - s);
	return 2;
}

}  // namespace

int solve_depressed_quartic(double p, double q, double r, double roots[4])
{
	int n = 0;

	if (std::abs(q) < 1e-14 * (1.0 + std::abs(p) * std::abs(p) + std::abs(r))) {
		// Biquadratic: t^2 = u with u^2 + p u + r = 0.
		double u[2];

		for (int i = 0, m = solve_quadratic(p, r, u); i < m; i++) {
			if (u[i] >= 0.0) {
				roots[n++] = std::sqrt(u[i]);
				roots[n++] = -std::sqrt(u[i]);
			}
		}
	} else {
		// (t^2 + y)^2 = (2y - p) t^2 - q t + y^2 - r is a square for the resolvent's root y > p / 2.
		const double y = largest_cubic_root(-0.5 * p, -r, 0.5 * p * r - 0.125 * q * q);
		const double s = std::sqrt(std::max(2.0 * y - p, 1e-300));
		n += solve_quadratic(-s, y + 0.5 * q / s, roots);
		n += solve_quadratic(s, y - 0.5 * q / s, roots + n);
	}

	for (int i = 0; i < n; i++) {
		double &t = roots[i];

		for (int k = 0; k < 2; k++) {
			const double f = ((t * t + p) * t + q) * t + r;
			const double df = (4.0 * t * t + 2.0 * p) * t + q;

			if (df != 0.0) {
				t -= f / df;
			}
		}
	}

	return n;
}

CubicSegment connect_states(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
			    const Eigen::Vector3d &v1_m_s, double duration_s)
{
	const double t = duration_s;
	const Eigen::Vector3d dp = p1_m - p0_m - v0_m_s * t;
	const Eigen::Vector3d dv = v1_m_s - v0_m_s;
	CubicSegment s;
	s.p0_m = p0_m;
	s.v0_m_s = v0_m_s;
	s.c2 = (3.0 * dp - dv * t) / (t * t);
	s.c3 = (dv * t - 2.0 * dp) / (t * t * t);
	s.duration_s = t;
	return s;
}

double connection_effort(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
			 const Eigen::Vector3d &v1_m_s, double duration_s)
{
	const double t = duration_s;
	const Eigen::Vector3d dp = p1_m - p0_m;
	const double k = v0_m_s.squaredNorm() + v0_m_s.dot(v1_m_s) + v1_m_s.squaredNorm();
	return 12.0 * dp.squaredNorm() / (t * t * t) - 12.0 * dp.dot(v0_m_s + v1_m_s) / (t * t) + 4.0 * k / t;
}

TimedCost min_time_weighted_cost(const Eigen::Vector3d &p0_m, const Eigen::Vector3d &v0_m_s, const Eigen::Vector3d &p1_m,
				 const Eigen::Vector3d &v1_m_s, double rho, double min_duration_s)
{
	const Eigen::Vector3d dp = p1_m - p0_m;
	const double d = dp.squaredNorm();
	const double m = dp.dot(v0_m_s + v1_m_s);
	const double k = v0_m_s.squaredNorm() + v0_m_s.dot(v1_m_s) + v1_m_s.squaredNorm();

	if (d == 0.0 && k == 0.0) {
		return {0.0, 0.0};
	}

	TimedCost best{std::numeric_limits<double>::infinity(), min_duration_s};
	const auto consider = [&](double t) {
		if (t > 0.0 && t >= min_duration_s) {
			const double cost = connection_effort(p0_m, v0_m_s, p1_m, v1_m_s, t) + rho * t;

			if (cost < best.cost) {
				best = {cost, t};
			}
		}
	};

	double roots[4];
	const int n = solve_depressed_quartic(-4.0 * k / rho, 24.0 * m / rho, -36.0 * d / rho, roots);

	for (int i = 0; i < n; i++) {
		consider(roots[i]);
	}

	consider(std::max(min_duration_s, 1e-6));
	return best;
}

}  // namespace rfa::planner
