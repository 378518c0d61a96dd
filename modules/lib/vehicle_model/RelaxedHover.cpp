// SPDX-License-Identifier: MIT
#include "RelaxedHover.hpp"

#include <algorithm>
#include <cmath>

#include "RotorGeometry.hpp"

namespace rfa
{

namespace
{

// M_t per newton from DESIGN.md section 5's layout: roll torque y, pitch torque -x (in units of a),
// and each rotor's spin about z_B, against its yaw torque.
double roll_sign(int i) { return RotorGeometry::kPositionSign[i][1]; }
double pitch_sign(int i) { return -RotorGeometry::kPositionSign[i][0]; }
double yaw_sign(int i) { return RotorGeometry::kYawSign[i]; }
double spin_sign(int i) { return -RotorGeometry::kYawSign[i]; }

}  // namespace

Eigen::Vector2d unheld_torque_axis(int failed_rotor)
{
	const int p1 = failed_rotor < 2 ? 2 : 0;
	const Eigen::Vector2d e = Eigen::Vector2d(roll_sign(p1), pitch_sign(p1)).normalized();
	return {-e.y(), e.x()};
}

RelaxedHover relaxed_hover(const RigidBodyParams &m, const Eigen::Vector3d &tau_d, int failed_rotor, double force_n,
			   double max_cone_rad, const Eigen::Matrix2d &rate_torque)
{
	RelaxedHover hover;

	if (failed_rotor < 0 || failed_rotor > 3 || !(force_n > 0.0) || !m.valid() || !tau_d.allFinite() || !rate_torque.allFinite()) {
		hover.feasible = false;
		return hover;
	}

	const int opposite = RotorGeometry::kOpposite[failed_rotor];
	const int p1 = failed_rotor < 2 ? 2 : 0;  // the pair beside the failed rotor
	const int p2 = RotorGeometry::kOpposite[p1];
	const double a = m.rotor_distance_m * 0.70710678118654752;
	const double t_max = m.rotor_thrust_max_n;
	const double kd = m.yaw_damping_n_m_s;
	const double ixx = m.inertia_kg_m2[0], iyy = m.inertia_kg_m2[1], izz = m.inertia_kg_m2[2];

	// The pair's torque direction e (across the line joining it) and the line b; the opposite
	// rotor's torque lies along b.
	const Eigen::Vector2d pair_torque(a * roll_sign(p1), a * pitch_sign(p1));
	const Eigen::Vector2d e = pair_torque.normalized();
	const Eigen::Vector2d b = unheld_torque_axis(failed_rotor);
	const double opposite_lever = a * (roll_sign(opposite) * b.x() + pitch_sign(opposite) * b.y());
	const double tau_b = tau_d.x() * b.x() + tau_d.y() * b.y();
	const double tau_e = tau_d.x() * e.x() + tau_d.y() * e.y();

	const double momentum_scale = m.rotor_inertia_kg_m2 * (2.0 * 3.14159265358979323846 / 60.0)
				      / std::sqrt(m.thrust_coefficient_n_rpm2);
	const double tan_max = std::tan(std::clamp(max_cone_rad, 0.0, 1.4));

	// The opposite rotor holds a torque along b of its own sign: then there is no cone.
	const double opposite_thrust = std::clamp(-tau_b / opposite_lever, 0.0, t_max);

	Eigen::Vector4d t = Eigen::Vector4d::Zero();
	t[opposite] = opposite_thrust;
	t[p1] = t[p2] = 0.5 * std::max(force_n - opposite_thrust, 0.0);
	Eigen::Vector2d w_xy = Eigen::Vector2d::Zero();
	double w_z = 0.0;
	bool capped = false;

	const auto spin_rate = [&]() {
		const double yaw_torque = m.yaw_torque_coefficient_m * (yaw_sign(p1) * (t[p1] + t[p2]) + yaw_sign(opposite) * t[opposite]);
		return (yaw_torque + tau_d.z() + (ixx - iyy) * w_xy.x() * w_xy.y()) / kd;
	};

	if (!(kd > 0.0)) {
		hover.thrust_n = t;
		hover.feasible = false;
		return hover;
	}

	w_z = spin_rate();

	for (int iteration = 0; iteration < 60; iteration++) {
		double h = 0.0;

		for (int i = 0; i < 4; i++) {
			h += t[i] > 0.0 ? spin_sign(i) * momentum_scale * std::sqrt(t[i]) : 0.0;
		}

		// Steady state of the model's Euler equations: tau_x = w_y P, tau_y = -w_x Q.
		const double p = (izz - iyy) * w_z + h, q = (izz - ixx) * w_z + h;
		// Steady state: rotors + tau_d = (G - K) w, G the gyroscopic torque per rate.
		Eigen::Matrix2d gyro;
		gyro << 0.0, p, -q, 0.0;
		gyro -= rate_torque;
		// What the rotors cannot hold along b, the gyroscopic torque must: b^T G w = tau_b (least w).
		const double residual_b = tau_b + opposite_lever * t[opposite];
		const Eigen::Vector2d g = gyro.transpose() * b;
		Eigen::Vector2d w_next = Eigen::Vector2d::Zero();
		capped = false;

		if (std::abs(residual_b) > 1e-12) {
			if (g.squaredNorm() > 1e-18) {
				w_next = g * (residual_b / g.squaredNorm());
			} else {
				capped = true;
			}
		}

		const double w_limit = tan_max * std::abs(w_z);

		if (capped || w_next.norm() > w_limit) {
			w_next = g.squaredNorm() > 1e-18 ? Eigen::Vector2d(g.normalized() * std::copysign(w_limit, residual_b)) : Eigen::Vector2d::Zero();
			capped = true;
		}

		// The pair's difference holds the rest across the line; the collective the force along the axis.
		const double difference = (e.dot(gyro * w_next) - tau_e) / pair_torque.norm();
		const double cos_cone = std::abs(w_z) / std::hypot(std::abs(w_z), w_next.norm());
		const double sum = std::max(force_n / std::max(cos_cone, 1e-3) - t[opposite], 0.0);
		Eigen::Vector4d t_next = t;
		t_next[p1] = std::clamp(0.5 * (sum + difference), 0.0, t_max);
		t_next[p2] = std::clamp(0.5 * (sum - difference), 0.0, t_max);
		capped = capped || t_next[p1] != 0.5 * (sum + difference) || t_next[p2] != 0.5 * (sum - difference);

		// Half steps: the spin and the cone feed each other (more cone, more thrust, more spin).
		const double step = (w_next - w_xy).norm() + (t_next - t).norm();
		const double w_z_old = w_z;
		w_xy = 0.5 * (w_xy + w_next);
		t = 0.5 * (t + t_next);
		w_z = 0.5 * (w_z + spin_rate());

		if (step + std::abs(w_z - w_z_old) < 1e-10) {
			break;
		}
	}

	hover.thrust_n = t;
	hover.rate_rad_s = Eigen::Vector3d(w_xy.x(), w_xy.y(), w_z);
	const double rate = hover.rate_rad_s.norm();

	if (rate > 1e-9) {
		hover.axis = hover.rate_rad_s / rate * (w_z < 0.0 ? -1.0 : 1.0);
	}

	hover.cone_rad = std::acos(std::clamp(hover.axis.z(), -1.0, 1.0));
	hover.feasible = !capped;
	return hover;
}

}  // namespace rfa
