// SPDX-License-Identifier: MIT
#include "FlatReference.hpp"

#include <vehicle_model/RelaxedHover.hpp>

#include <algorithm>

#include <Eigen/Geometry>

namespace rfa::nmpc
{

StageReference flat_reference(const trajectory::FlatState &flat, const ModelParams &m, int failed_rotor, double yaw_rad)
{
	StageReference r;
	r.position = flat.position;
	r.velocity = flat.velocity;
	const Eigen::Vector3d drag(m.drag_kg_s[0], m.drag_kg_s[1], m.drag_kg_s[2]);
	// The estimated disturbance does part of the work: the steady state the cost pulls towards is the
	// one the disturbed model holds (offset-free tracking).
	Eigen::Vector3d force = m.mass_kg * (flat.acceleration + Eigen::Vector3d(0, 0, m.gravity_m_s2)) + drag.cwiseProduct(flat.velocity)
				- m.force_disturbance_n;

	if (force.z() < 0.1 * m.mass_kg * m.gravity_m_s2) {
		force.z() = 0.1 * m.mass_kg * m.gravity_m_s2;  // never ask for an inverted attitude
	}

	const double thrust = force.norm();
	const Eigen::Vector3d z_b = force / thrust;
	const Eigen::Vector3d x_c(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
	Eigen::Vector3d y_b = z_b.cross(x_c);
	y_b = y_b.norm() > 1e-6 ? Eigen::Vector3d(y_b.normalized()) : Eigen::Vector3d::UnitY();
	const Eigen::Vector3d x_b = y_b.cross(z_b);
	Eigen::Matrix3d R;
	R << x_b, y_b, z_b;
	const Eigen::Quaterniond q(R);
	r.attitude = {q.w(), q.x(), q.y(), q.z()};

	// Roll and pitch rates from the jerk (no yaw rate: the heading is held).
	const Eigen::Vector3d h = (m.mass_kg / thrust) * (flat.jerk - z_b.dot(flat.jerk) * z_b);
	r.rate = Eigen::Vector3d(-h.dot(y_b), h.dot(x_b), 0.0);

	if (failed_rotor >= 0 && failed_rotor < 4) {
		// The steady spin of the disturbed model: its rotor thrusts, its body rates and the spin axis
		// the attitude cost holds along the force (the body z axis on a cone round it).
		const RelaxedHover hover = relaxed_hover(m, m.torque_disturbance_n_m, failed_rotor, thrust, 0.6, m.rate_torque_n_m_s);
		r.thrust = hover.thrust_n;
		r.rate = hover.rate_rad_s;
		const Eigen::Vector3d &n = hover.axis;
		const Eigen::Quaterniond turn = Eigen::Quaterniond(1.0 + n.z(), -n.y(), n.x(), 0.0).normalized();
		r.axis = {turn.w(), turn.x(), turn.y(), turn.z()};

	} else {
		// M_t's rows are orthogonal (DESIGN.md section 5): t_i = T/4 + sum_j tau_j s_ij / (4 l_j) for the
		// torque -tau_d that cancels the disturbance, with lever l = a (roll, pitch) or kappa_t (yaw).
		const double a = m.rotor_distance_m * 0.70710678118654752;
		const Eigen::Vector3d cancel = -m.torque_disturbance_n_m;
		const double yaw_lever = m.yaw_torque_coefficient_m > 0.0 ? m.yaw_torque_coefficient_m : 1.0;
		constexpr double roll[4] = {-1, 1, 1, -1}, pitch[4] = {-1, 1, -1, 1}, yaw[4] = {-1, -1, 1, 1};

		for (int i = 0; i < 4; i++) {
			const double t = thrust / 4.0 + (cancel.x() * roll[i] + cancel.y() * pitch[i]) / (4.0 * a)
					 + cancel.z() * yaw[i] / (4.0 * yaw_lever);
			r.thrust[i] = std::clamp(t, 0.0, m.rotor_thrust_max_n);
		}
	}

	r.input = r.thrust;
	return r;
}

}  // namespace rfa::nmpc
