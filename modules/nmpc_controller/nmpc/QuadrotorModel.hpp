// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Core>

#include <vehicle_model/RigidBodyParams.hpp>

#include "Dual.hpp"

namespace rfa::nmpc
{

using std::sqrt;

inline constexpr int kNx = 17;  ///< [p(3), q(4: w x y z), v(3), w_B(3), t(4)]
inline constexpr int kNu = 4;   ///< commanded rotor thrusts [N]

namespace idx
{
inline constexpr int p = 0, q = 3, v = 7, w = 10, t = 13;
}

using StateVector = Eigen::Matrix<double, kNx, 1>;
using InputVector = Eigen::Matrix<double, kNu, 1>;
using StateMatrix = Eigen::Matrix<double, kNx, kNx>;
using InputMatrix = Eigen::Matrix<double, kNx, kNu>;

/// The controller's model of the vehicle (paper Eqs. 1-6 plus the rotors' gyroscopic torque): no ground.
/// The disturbance is what the plant does beyond the model (DisturbanceObserver.hpp), held constant
/// over the horizon: it adds to v' and w' and so leaves every Jacobian as it is.
struct ModelParams : RigidBodyParams {
	ModelParams() = default;
	/// Implicit: the airframe's rigid body is the model with no disturbance.
	ModelParams(const RigidBodyParams &rigid) : RigidBodyParams(rigid) {}

	Eigen::Vector3d force_disturbance_n{Eigen::Vector3d::Zero()};     ///< world frame
	Eigen::Vector3d torque_disturbance_n_m{Eigen::Vector3d::Zero()};  ///< body frame
	/// Roll and pitch torque per roll and pitch rate beyond the model's gyroscopic torque [N m s],
	/// learnt on three rotors (SpinGainEstimator.hpp): torque_xy += K w_xy.
	Eigen::Matrix2d rate_torque_n_m_s{Eigen::Matrix2d::Zero()};

	/// The rigid body's invariants and finite disturbances.
	bool valid(std::string *reason = nullptr) const
	{
		if (!RigidBodyParams::valid(reason)) {
			return false;
		}

		if (!force_disturbance_n.allFinite() || !torque_disturbance_n_m.allFinite() || !rate_torque_n_m_s.allFinite()) {
			if (reason != nullptr) {
				*reason = "the disturbance must be finite";
			}

			return false;
		}

		return true;
	}
};

/// Continuous-time derivative of the rigid-body part (p, q, v, w) for given rotor thrusts and
/// their rates; the thrust entries of the result are left 0 (the motor lag is integrated exactly).
template<typename S>
std::array<S, kNx> rigid_body_derivative(const std::array<S, kNx> &x, const std::array<S, 4> &thrust,
		const std::array<S, 4> &thrust_rate, const ModelParams &m)
{
	std::array<S, kNx> dx{};
	const S &qw = x[idx::q], &qx = x[idx::q + 1], &qy = x[idx::q + 2], &qz = x[idx::q + 3];
	const S &wx = x[idx::w], &wy = x[idx::w + 1], &wz = x[idx::w + 2];

	// Rotation body -> world from the (unit) quaternion.
	const S r00 = 1.0 - 2.0 * (qy * qy + qz * qz), r01 = 2.0 * (qx * qy - qw * qz), r02 = 2.0 * (qx * qz + qw * qy);
	const S r10 = 2.0 * (qx * qy + qw * qz), r11 = 1.0 - 2.0 * (qx * qx + qz * qz), r12 = 2.0 * (qy * qz - qw * qx);
	const S r20 = 2.0 * (qx * qz - qw * qy), r21 = 2.0 * (qy * qz + qw * qx), r22 = 1.0 - 2.0 * (qx * qx + qy * qy);

	const S &vx = x[idx::v], &vy = x[idx::v + 1], &vz = x[idx::v + 2];
	// Rotor drag R D R^T v: body velocity, scaled per axis, back to the world frame.
	const S bx = (r00 * vx + r10 * vy + r20 * vz) * m.drag_kg_s[0];
	const S by = (r01 * vx + r11 * vy + r21 * vz) * m.drag_kg_s[1];
	const S bz = (r02 * vx + r12 * vy + r22 * vz) * m.drag_kg_s[2];
	const S total = thrust[0] + thrust[1] + thrust[2] + thrust[3];
	const double inv_m = 1.0 / m.mass_kg;

	dx[idx::p] = vx;
	dx[idx::p + 1] = vy;
	dx[idx::p + 2] = vz;
	dx[idx::q] = 0.5 * (-qx * wx - qy * wy - qz * wz);
	dx[idx::q + 1] = 0.5 * (qw * wx + qy * wz - qz * wy);
	dx[idx::q + 2] = 0.5 * (qw * wy - qx * wz + qz * wx);
	dx[idx::q + 3] = 0.5 * (qw * wz + qx * wy - qy * wx);
	const Eigen::Vector3d &force_d = m.force_disturbance_n;
	dx[idx::v] = (r02 * total - (r00 * bx + r01 * by + r02 * bz) + force_d[0]) * inv_m;
	dx[idx::v + 1] = (r12 * total - (r10 * bx + r11 * by + r12 * bz) + force_d[1]) * inv_m;
	dx[idx::v + 2] = (r22 * total - (r20 * bx + r21 * by + r22 * bz) + force_d[2]) * inv_m - m.gravity_m_s2;

	// M_t (DESIGN.md section 5): rotor i at (+-a, +-a), yaw torque -+kappa_t per newton.
	const double a = m.rotor_distance_m * 0.70710678118654752;
	const double k = m.yaw_torque_coefficient_m;
	const Eigen::Vector3d &torque_d = m.torque_disturbance_n_m;
	const S tau_x = a * (-thrust[0] + thrust[1] + thrust[2] - thrust[3]) + torque_d[0];
	const S tau_y = a * (-thrust[0] + thrust[1] - thrust[2] + thrust[3]) + torque_d[1];
	const S tau_z = k * (-thrust[0] - thrust[1] + thrust[2] + thrust[3]) - m.yaw_damping_n_m_s * wz + torque_d[2];
	const double ixx = m.inertia_kg_m2[0], iyy = m.inertia_kg_m2[1], izz = m.inertia_kg_m2[2];
	// Rotor angular momentum along z_B: rotors 0, 1 spin about +z, rotors 2, 3 about -z; the speed
	// follows from the thrust state (w = sqrt(t / k_n) rpm).
	// Spinning a rotor up or down pushes the body the other way: -I_r w_i' about z_B.
	S h_z = S(0.0);
	S reaction_z = S(0.0);

	if (m.rotor_inertia_kg_m2 > 0.0) {
		const double scale = m.rotor_inertia_kg_m2 * (2.0 * 3.14159265358979323846 / 60.0) / std::sqrt(m.thrust_coefficient_n_rpm2);
		const double spin[4] = {1.0, 1.0, -1.0, -1.0};

		for (int i = 0; i < 4; i++) {
			if (value_of(thrust[i]) > 1e-6) {
				const S root = sqrt(thrust[i]);
				h_z = h_z + spin[i] * scale * root;
				reaction_z = reaction_z - spin[i] * scale * thrust_rate[i] / (2.0 * root);
			}
		}
	}

	// Euler: I w' = tau - w x I w - w x h (+ K w_xy, the learnt rest)
	const Eigen::Matrix2d &K = m.rate_torque_n_m_s;
	dx[idx::w] = (tau_x + (iyy - izz) * wy * wz - wy * h_z + K(0, 0) * wx + K(0, 1) * wy) / ixx;
	dx[idx::w + 1] = (tau_y + (izz - ixx) * wz * wx + wx * h_z + K(1, 0) * wx + K(1, 1) * wy) / iyy;
	dx[idx::w + 2] = (tau_z + (ixx - iyy) * wx * wy + reaction_z) / izz;
	return dx;
}

/// One discretisation step of `dt_s` in `substeps` RK4 sub-steps. The motor lag t' = (u - t)/sigma
/// is solved exactly (t(tau) = u + (t0 - u) e^(-tau/sigma)) and fed to the RK4 stages at their
/// instants: sigma = 30 ms against dt = 50 ms is too stiff for RK4 alone. q is renormalised.
template<typename S>
std::array<S, kNx> discrete_step(const std::array<S, kNx> &x0, const std::array<S, 4> &u, double dt_s, int substeps,
				 const ModelParams &m)
{
	std::array<S, kNx> x = x0;
	const double h = dt_s / substeps;
	const double decay_half = std::exp(-0.5 * h / m.motor_time_constant_s);
	const double decay_full = decay_half * decay_half;

	for (int s = 0; s < substeps; s++) {
		std::array<S, 4> t0, t_half, t_full, rate0, rate_half, rate_full;
		const double inv_sigma = 1.0 / m.motor_time_constant_s;

		for (int i = 0; i < 4; i++) {
			t0[i] = x[idx::t + i];
			t_half[i] = u[i] + (t0[i] - u[i]) * decay_half;
			t_full[i] = u[i] + (t0[i] - u[i]) * decay_full;
			rate0[i] = (u[i] - t0[i]) * inv_sigma;
			rate_half[i] = (u[i] - t_half[i]) * inv_sigma;
			rate_full[i] = (u[i] - t_full[i]) * inv_sigma;
		}

		auto stage = [&](const std::array<S, kNx> &k, double scale) {
			std::array<S, kNx> out = x;

			for (int i = 0; i < idx::t; i++) {
				out[i] = x[i] + k[i] * scale;
			}

			return out;
		};

		const std::array<S, kNx> k1 = rigid_body_derivative(x, t0, rate0, m);
		const std::array<S, kNx> k2 = rigid_body_derivative(stage(k1, 0.5 * h), t_half, rate_half, m);
		const std::array<S, kNx> k3 = rigid_body_derivative(stage(k2, 0.5 * h), t_half, rate_half, m);
		const std::array<S, kNx> k4 = rigid_body_derivative(stage(k3, h), t_full, rate_full, m);

		for (int i = 0; i < idx::t; i++) {
			x[i] = x[i] + (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) * (h / 6.0);
		}

		for (int i = 0; i < 4; i++) {
			x[idx::t + i] = t_full[i];
		}

		const S norm = sqrt(x[idx::q] * x[idx::q] + x[idx::q + 1] * x[idx::q + 1] + x[idx::q + 2] * x[idx::q + 2]
				    + x[idx::q + 3] * x[idx::q + 3]);

		for (int i = 0; i < 4; i++) {
			x[idx::q + i] = x[idx::q + i] / norm;
		}
	}

	return x;
}

/// x_{k+1} = F(x_k, u_k) and its Jacobians A = dF/dx, B = dF/du: the stage Jacobians derived by
/// hand and chained through RK4 (the solver's path, QuadrotorLinearisation.cpp).
void linearise_step(const StateVector &x, const InputVector &u, double dt_s, int substeps, const ModelParams &m,
		    StateVector &next, StateMatrix &A, InputMatrix &B);

/// The same by forward-mode AD through discrete_step(): slower, and the reference the hand-derived
/// Jacobians are tested against.
void linearise_step_autodiff(const StateVector &x, const InputVector &u, double dt_s, int substeps,
			     const ModelParams &m, StateVector &next, StateMatrix &A, InputMatrix &B);

/// x_{k+1} = F(x_k, u_k) only.
StateVector step(const StateVector &x, const InputVector &u, double dt_s, int substeps, const ModelParams &m);

}  // namespace rfa::nmpc
