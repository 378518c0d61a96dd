// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "PolynomialTrajectory.hpp"

namespace rfa::trajectory
{

/// A reference as a function of time, for the commander's modes; published as polynomial windows.
class ReferenceCurve
{
public:
	virtual ~ReferenceCurve() = default;
	/// Position and derivatives at `t_s` seconds after the curve's start.
	virtual FlatState at(double t_s) const = 0;
	virtual double duration_s() const = 0;  ///< after it the end state is held
};

/// Stay at a point.
class HoldCurve final : public ReferenceCurve
{
public:
	HoldCurve(const Eigen::Vector3d &position, double yaw_rad) { _state.position = position; _state.yaw_rad = yaw_rad; }
	FlatState at(double) const override { return _state; }
	double duration_s() const override { return 0.0; }

private:
	FlatState _state;
};

/// From rest to rest along a straight line: s(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7, whose
/// velocity, acceleration and jerk vanish at both ends; the duration gives a peak speed of `speed_max`
/// (2.1875 d / T).
class RestToRestCurve final : public ReferenceCurve
{
public:
	RestToRestCurve(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double speed_max_m_s, double yaw_rad,
			double min_duration_s = 1.0);
	FlatState at(double t_s) const override;
	double duration_s() const override { return _duration_s; }

private:
	Eigen::Vector3d _from, _to;
	double _duration_s;
	double _yaw_rad;
};

/// The paper's figure-eight: centre + (ax sin th, ay sin 2th, az sin th), a 2ax x 2ay x 2az box, at a
/// peak speed of `speed_max`; the phase rate ramps up smoothly over `ramp_s` from rest and the curve
/// runs for `laps` laps, then ramps down and stops at the centre.
class LemniscateCurve final : public ReferenceCurve
{
public:
	LemniscateCurve(const Eigen::Vector3d &centre, double ax, double ay, double az, double speed_max_m_s, double yaw_rad,
			double laps = 1e6, double ramp_s = 3.0);
	FlatState at(double t_s) const override;
	double duration_s() const override { return _duration_s; }
	double omega_rad_s() const { return _omega; }

private:
	double phase(double t_s) const;

	Eigen::Vector3d _centre;
	double _ax, _ay, _az;
	double _omega;
	double _ramp_s;
	double _duration_s;
	double _yaw_rad;
};

/// Fits `pieces` degree-7 pieces of `piece_s` each to `curve` from `t0_s` (curve time), matching
/// position, velocity, acceleration and jerk at every piece boundary (C3). `start_us` is the
/// instant of curve time t0_s.
PolynomialTrajectory fit_window(const ReferenceCurve &curve, double t0_s, uint64_t start_us, int pieces = 8,
				double piece_s = 0.5);

}  // namespace rfa::trajectory
