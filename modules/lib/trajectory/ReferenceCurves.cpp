// SPDX-License-Identifier: MIT
#include "ReferenceCurves.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace rfa::trajectory
{

RestToRestCurve::RestToRestCurve(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double speed_max_m_s,
				 double yaw_rad, double min_duration_s) :
	_from(from), _to(to), _duration_s(std::max(min_duration_s, 2.1875 * (to - from).norm() / std::max(speed_max_m_s, 0.05))),
	_yaw_rad(yaw_rad)
{
}

FlatState RestToRestCurve::at(double t_s) const
{
	FlatState out;
	out.yaw_rad = _yaw_rad;
	const double T = _duration_s;
	const double tau = std::clamp(t_s / T, 0.0, 1.0);
	const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau, t6 = t5 * tau, t7 = t6 * tau;
	const double s = 35 * t4 - 84 * t5 + 70 * t6 - 20 * t7;
	const double ds = (140 * t3 - 420 * t4 + 420 * t5 - 140 * t6) / T;
	const double dds = (420 * t2 - 1680 * t3 + 2100 * t4 - 840 * t5) / (T * T);
	const double ddds = (840 * tau - 5040 * t2 + 8400 * t3 - 4200 * t4) / (T * T * T);
	const Eigen::Vector3d d = _to - _from;
	out.position = _from + s * d;

	if (t_s > 0.0 && t_s < T) {
		out.velocity = ds * d;
		out.acceleration = dds * d;
		out.jerk = ddds * d;
	}

	return out;
}

LemniscateCurve::LemniscateCurve(const Eigen::Vector3d &centre, double ax, double ay, double az, double speed_max_m_s,
				 double yaw_rad, double laps, double ramp_s) :
	_centre(centre), _ax(ax), _ay(ay), _az(az), _ramp_s(ramp_s), _yaw_rad(yaw_rad)
{
	// The peak speed is at th = 0: |(ax, 2 ay, az)| w.
	_omega = speed_max_m_s / std::sqrt(ax * ax + 4 * ay * ay + az * az);
	// Ramp up, whole laps, ramp down: the phase at the end is a whole number of turns.
	const double cruise_s = std::max(0.0, laps * 2.0 * M_PI / _omega - ramp_s);
	_duration_s = cruise_s + 2.0 * ramp_s;
}

double LemniscateCurve::phase(double t_s) const
{
	// Phase rate w * r(t) with r a cubic smoothstep up over the ramp and down at the end: the
	// integral of 3x^2 - 2x^3 is x^3 - x^4 / 2.
	const double R = _ramp_s;
	auto ramp_integral = [R](double t) {
		const double x = std::clamp(t / R, 0.0, 1.0);
		return R * (x * x * x - 0.5 * x * x * x * x) + std::max(0.0, t - R);
	};
	const double t = std::clamp(t_s, 0.0, _duration_s);
	const double up = ramp_integral(t);
	const double down = ramp_integral(t - (_duration_s - R));  // the same ramp, subtracted at the end
	return _omega * (up - down);
}

FlatState LemniscateCurve::at(double t_s) const
{
	// Derivatives by central differences of the exact phase: smooth, and accurate to ~1e-6.
	auto position = [this](double t) {
		const double th = phase(t);
		return Eigen::Vector3d(_centre + Eigen::Vector3d(_ax * std::sin(th), _ay * std::sin(2 * th), _az * std::sin(th)));
	};
	const double h = 1e-3;
	const Eigen::Vector3d pm2 = position(t_s - 2 * h), pm1 = position(t_s - h), p0 = position(t_s), pp1 = position(t_s + h),
			      pp2 = position(t_s + 2 * h);
	FlatState out;
	out.yaw_rad = _yaw_rad;
	out.position = p0;
	out.velocity = (pp1 - pm1) / (2 * h);
	out.acceleration = (pp1 - 2 * p0 + pm1) / (h * h);
	out.jerk = (pp2 - 2 * pp1 + 2 * pm1 - pm2) / (2 * h * h * h);
	return out;
}

PolynomialTrajectory fit_window(const ReferenceCurve &curve, double t0_s, uint64_t start_us, int pieces, double piece_s)
{
	PolynomialTrajectory out;
	out.start_us = start_us;
	out.piece_count = std::clamp(pieces, 1, PolynomialTrajectory::kMaxPieces);
	out.yaw_rad = curve.at(t0_s).yaw_rad;

	// Hermite conditions: p, p', p'', p''' at t = 0 and t = T for c0..c7.
	const double T = piece_s;
	Eigen::Matrix<double, 8, 8> M = Eigen::Matrix<double, 8, 8>::Zero();

	for (int end = 0; end < 2; end++) {
		const double t = end * T;

		for (int derivative = 0; derivative < 4; derivative++) {
			for (int n = derivative; n < 8; n++) {
				double factor = 1.0;

				for (int k = 0; k < derivative; k++) {
					factor *= (n - k);
				}

				M(4 * end + derivative, n) = factor * std::pow(t, n - derivative);
			}
		}
	}

	const Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu(M);

	for (int k = 0; k < out.piece_count; k++) {
		out.duration_s[k] = T;
		const FlatState a = curve.at(t0_s + k * T);
		const FlatState b = curve.at(t0_s + (k + 1) * T);

		for (int axis = 0; axis < 3; axis++) {
			Eigen::Matrix<double, 8, 1> rhs;
			rhs << a.position[axis], a.velocity[axis], a.acceleration[axis], a.jerk[axis], b.position[axis], b.velocity[axis],
			    b.acceleration[axis], b.jerk[axis];
			const Eigen::Matrix<double, 8, 1> c = lu.solve(rhs);

			for (int n = 0; n < 8; n++) {
				out.coefficients[k][axis][n] = c[n];
			}
		}
	}

	return out;
}

}  // namespace rfa::trajectory
