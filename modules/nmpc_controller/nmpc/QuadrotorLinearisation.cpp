// SPDX-License-Identifier: MIT
// Hand-derived sensitivities of discrete_step(): the continuous Jacobian of rigid_body_derivative()
// at each RK4 stage, chained through the stages (the RK4 sensitivity recursion) and through the
// exact motor-lag solution. It computes what linearise_step_autodiff() computes, in about a third
// of the time; the model tests hold the two equal to round-off.
#include "QuadrotorModel.hpp"

namespace rfa::nmpc
{

namespace
{

constexpr int kSeeds = kNx - 3 + kNu;  ///< 14 state directions (no position) and 4 inputs
constexpr int kRigid = idx::t;         ///< p, q, v, w rows: integrated by RK4

using Sensitivity = Eigen::Matrix<double, kNx, kSeeds>;  ///< d state / d seeds
using RigidSensitivity = Eigen::Matrix<double, kRigid, kSeeds>;
using RotorSensitivity = Eigen::Matrix<double, 4, kSeeds>;
using Matrix43 = Eigen::Matrix<double, 4, 3>;
using Matrix34 = Eigen::Matrix<double, 3, 4>;

/// Jacobian of rigid_body_derivative() at one point, by blocks (zero blocks left out).
struct StageJacobian {
	Eigen::Matrix4d qq;            ///< q' by q
	Matrix43 qw;                   ///< q' by w
	Matrix34 vq;                   ///< v' by q
	Eigen::Matrix3d vv;            ///< v' by v
	Eigen::Vector3d v_thrust;      ///< v' by each rotor thrust (the same for all four)
	Eigen::Matrix3d ww;            ///< w' by w
	Matrix34 w_thrust;             ///< w' by rotor thrusts
	Eigen::Vector4d wz_thrust_rate; ///< w_z' by rotor thrust rates
};

StageJacobian stage_jacobian(const Eigen::Matrix<double, kRigid, 1> &x, const Eigen::Vector4d &thrust,
			     const Eigen::Vector4d &thrust_rate, const ModelParams &m)
{
	StageJacobian J;
	const double qw = x[idx::q], qx = x[idx::q + 1], qy = x[idx::q + 2], qz = x[idx::q + 3];
	const double wx = x[idx::w], wy = x[idx::w + 1], wz = x[idx::w + 2];
	const Eigen::Vector3d v = x.segment<3>(idx::v);

	J.qq << 0, -wx, -wy, -wz,
	     wx, 0, wz, -wy,
	     wy, -wz, 0, wx,
	     wz, wy, -wx, 0;
	J.qq *= 0.5;
	J.qw << -qx, -qy, -qz,
	     qw, -qz, qy,
	     qz, qw, -qx,
	     -qy, qx, qw;
	J.qw *= 0.5;

	// The same (not renormalised) rotation as rigid_body_derivative(), and its derivative by each
	// quaternion component.
	Eigen::Matrix3d R;
	R << 1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy),
	2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx),
	2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy);
	std::array<Eigen::Matrix3d, 4> dR;
	dR[0] << 0, -qz, qy,
	qz, 0, -qx,
	-qy, qx, 0;
	dR[1] << 0, qy, qz,
	qy, -2 * qx, -qw,
	qz, qw, -2 * qx;
	dR[2] << -2 * qy, qx, qw,
	qx, 0, qz,
	-qw, qz, -2 * qy;
	dR[3] << -2 * qz, -qw, qx,
	qw, -2 * qz, qy,
	qx, qy, 0;

	const Eigen::Vector3d D(m.drag_kg_s[0], m.drag_kg_s[1], m.drag_kg_s[2]);
	const double inv_m = 1.0 / m.mass_kg;
	const double total = thrust.sum();
	// v' = (R (total e_z - D R' v)) / m - g e_z
	const Eigen::Vector3d body_force = Eigen::Vector3d(0, 0, total) - D.cwiseProduct(R.transpose() * v);

	for (int j = 0; j < 4; j++) {
		J.vq.col(j) = 2.0 * inv_m * (dR[j] * body_force - R * D.cwiseProduct(dR[j].transpose() * v));
	}

	J.vv = -inv_m * R * D.asDiagonal() * R.transpose();
	J.v_thrust = inv_m * R.col(2);

	const double ixx = m.inertia_kg_m2[0], iyy = m.inertia_kg_m2[1], izz = m.inertia_kg_m2[2];
	const double a = m.rotor_distance_m * 0.70710678118654752;
	const double k = m.yaw_torque_coefficient_m;
	const double roll[4] = {-1, 1, 1, -1}, pitch[4] = {-1, 1, -1, 1}, yaw[4] = {-1, -1, 1, 1};
	const double spin[4] = {1.0, 1.0, -1.0, -1.0};
	// Rotor momentum h_z = sum spin_i s sqrt(t_i) and the spin-up reaction -sum spin_i s t_i' / (2 sqrt(t_i)).
	double h_z = 0.0;
	Eigen::Vector4d dh_dt = Eigen::Vector4d::Zero(), dreaction_dt = Eigen::Vector4d::Zero();
	J.wz_thrust_rate.setZero();

	if (m.rotor_inertia_kg_m2 > 0.0) {
		const double scale = m.rotor_inertia_kg_m2 * (2.0 * 3.14159265358979323846 / 60.0) / std::sqrt(m.thrust_coefficient_n_rpm2);

		for (int i = 0; i < 4; i++) {
			if (thrust[i] > 1e-6) {
				const double root = std::sqrt(thrust[i]);
				h_z += spin[i] * scale * root;
				dh_dt[i] = spin[i] * scale * 0.5 / root;
				dreaction_dt[i] = spin[i] * scale * thrust_rate[i] * 0.25 / (thrust[i] * root);
				J.wz_thrust_rate[i] = -spin[i] * scale * 0.5 / root / izz;
			}
		}
	}

	const Eigen::Matrix2d &K = m.rate_torque_n_m_s;
	J.ww << K(0, 0) / ixx, ((iyy - izz) * wz - h_z + K(0, 1)) / ixx, (iyy - izz) * wy / ixx,
	     ((izz - ixx) * wz + h_z + K(1, 0)) / iyy, K(1, 1) / iyy, (izz - ixx) * wx / iyy,
	     (ixx - iyy) * wy / izz, (ixx - iyy) * wx / izz, -m.yaw_damping_n_m_s / izz;

	for (int i = 0; i < 4; i++) {
		J.w_thrust(0, i) = (a * roll[i] - wy * dh_dt[i]) / ixx;
		J.w_thrust(1, i) = (a * pitch[i] + wx * dh_dt[i]) / iyy;
		J.w_thrust(2, i) = (k * yaw[i] + dreaction_dt[i]) / izz;
	}

	return J;
}

/// d k / d seeds of one RK4 stage from the stage point's sensitivity and the stage thrusts' and
/// thrust rates' sensitivities.
void stage_sensitivity(const StageJacobian &J, const RigidSensitivity &dx, const RotorSensitivity &dthrust,
		       const RotorSensitivity &dthrust_rate, RigidSensitivity &dk)
{
	dk.middleRows<3>(idx::p) = dx.middleRows<3>(idx::v);
	dk.middleRows<4>(idx::q).noalias() = J.qq.lazyProduct(dx.middleRows<4>(idx::q));
	dk.middleRows<4>(idx::q).noalias() += J.qw.lazyProduct(dx.middleRows<3>(idx::w));
	dk.middleRows<3>(idx::v).noalias() = J.vq.lazyProduct(dx.middleRows<4>(idx::q));
	dk.middleRows<3>(idx::v).noalias() += J.vv.lazyProduct(dx.middleRows<3>(idx::v));
	dk.middleRows<3>(idx::v).noalias() += J.v_thrust * dthrust.colwise().sum();
	dk.middleRows<3>(idx::w).noalias() = J.ww.lazyProduct(dx.middleRows<3>(idx::w));
	dk.middleRows<3>(idx::w).noalias() += J.w_thrust.lazyProduct(dthrust);
	dk.row(idx::w + 2).noalias() += J.wz_thrust_rate.transpose().lazyProduct(dthrust_rate);
}

}  // namespace

void linearise_step(const StateVector &x0, const InputVector &u, double dt_s, int substeps, const ModelParams &m,
		    StateVector &next, StateMatrix &A, InputMatrix &B)
{
	const double h = dt_s / substeps;
	const double inv_sigma = 1.0 / m.motor_time_constant_s;
	const double decay_half = std::exp(-0.5 * h / m.motor_time_constant_s);
	const double decay_full = decay_half * decay_half;

	// Seeds: the 14 non-position states, then the 4 inputs.
	Sensitivity S = Sensitivity::Zero();
	S.bottomRows<kNx - 3>().leftCols<kNx - 3>().setIdentity();
	RotorSensitivity input_seed = RotorSensitivity::Zero();
	input_seed.rightCols<kNu>().setIdentity();

	std::array<double, kNx> x;

	for (int i = 0; i < kNx; i++) {
		x[i] = x0[i];
	}

	const std::array<double, 4> ua{u[0], u[1], u[2], u[3]};

	for (int s = 0; s < substeps; s++) {
		// The stage thrusts t = u + (t0 - u) d and rates (u - t0) d / sigma, d = 1, d_half, d_full.
		const Eigen::Vector4d t0(x[idx::t], x[idx::t + 1], x[idx::t + 2], x[idx::t + 3]);
		const Eigen::Vector4d uv(ua[0], ua[1], ua[2], ua[3]);
		const RotorSensitivity dt0 = S.bottomRows<4>();
		auto thrust_at = [&](double d) -> Eigen::Vector4d { return uv + (t0 - uv) * d; };
		auto rate_at = [&](double d) -> Eigen::Vector4d { return (uv - t0) * (d * inv_sigma); };
		auto dthrust_at = [&](double d) -> RotorSensitivity { return dt0 * d + input_seed * (1.0 - d); };
		auto drate_at = [&](double d) -> RotorSensitivity { return (input_seed - dt0) * (d * inv_sigma); };

		const double decays[4] = {1.0, decay_half, decay_half, decay_full};
		const double stage_scale[4] = {0.0, 0.5 * h, 0.5 * h, h};
		const double weights[4] = {1.0, 2.0, 2.0, 1.0};

		Eigen::Matrix<double, kRigid, 1> x_rigid;

		for (int i = 0; i < kRigid; i++) {
			x_rigid[i] = x[i];
		}

		const RigidSensitivity S_rigid = S.topRows<kRigid>();
		Eigen::Matrix<double, kRigid, 1> k_sum = Eigen::Matrix<double, kRigid, 1>::Zero();
		RigidSensitivity dk_sum = RigidSensitivity::Zero();
		Eigen::Matrix<double, kRigid, 1> k_prev = Eigen::Matrix<double, kRigid, 1>::Zero();
		RigidSensitivity dk_prev = RigidSensitivity::Zero();

		for (int stage = 0; stage < 4; stage++) {
			const Eigen::Matrix<double, kRigid, 1> x_stage = x_rigid + stage_scale[stage] * k_prev;
			const RigidSensitivity dx_stage = S_rigid + stage_scale[stage] * dk_prev;
			const Eigen::Vector4d thrust = thrust_at(decays[stage]);
			const Eigen::Vector4d rate = rate_at(decays[stage]);

			std::array<double, kNx> xs{};
			std::array<double, 4> ts, rs;

			for (int i = 0; i < kRigid; i++) {
				xs[i] = x_stage[i];
			}

			for (int i = 0; i < 4; i++) {
				ts[i] = thrust[i];
				rs[i] = rate[i];
			}

			const std::array<double, kNx> f = rigid_body_derivative(xs, ts, rs, m);
			const StageJacobian J = stage_jacobian(x_stage, thrust, rate, m);

			for (int i = 0; i < kRigid; i++) {
				k_prev[i] = f[i];
			}

			stage_sensitivity(J, dx_stage, dthrust_at(decays[stage]), drate_at(decays[stage]), dk_prev);
			k_sum += weights[stage] * k_prev;
			dk_sum += weights[stage] * dk_prev;
		}

		const Eigen::Matrix<double, kRigid, 1> x_end = x_rigid + (h / 6.0) * k_sum;
		S.topRows<kRigid>() = S_rigid + (h / 6.0) * dk_sum;
		S.bottomRows<4>() = dthrust_at(decay_full);

		// Renormalise q: d(q/|q|) = (I - n n') dq / |q|.
		const Eigen::Vector4d q = x_end.segment<4>(idx::q);
		const double norm = q.norm();
		const Eigen::Vector4d n = q / norm;
		const Eigen::Matrix4d projection = (Eigen::Matrix4d::Identity() - n * n.transpose()) / norm;
		S.middleRows<4>(idx::q) = (projection * S.middleRows<4>(idx::q)).eval();

		for (int i = 0; i < kRigid; i++) {
			x[i] = x_end[i];
		}

		for (int i = 0; i < 4; i++) {
			x[idx::q + i] = n[i];
			x[idx::t + i] = thrust_at(decay_full)[i];
		}
	}

	for (int i = 0; i < kNx; i++) {
		next[i] = x[i];
	}

	A.leftCols<3>().setZero();
	A.block<3, 3>(0, 0).setIdentity();
	A.rightCols<kNx - 3>() = S.leftCols<kNx - 3>();
	B = S.rightCols<kNu>();
}

}  // namespace rfa::nmpc
