// SPDX-License-Identifier: MIT
#include "QuadrotorModel.hpp"

namespace rfa::nmpc
{

void linearise_step_autodiff(const StateVector &x, const InputVector &u, double dt_s, int substeps,
			     const ModelParams &m, StateVector &next, StateMatrix &A, InputMatrix &B)
{
	// Nothing depends on the position, so its columns of A are [I; 0] and need no seeds: 14 state
	// and 4 input directions (18, an even count the dual gradients vectorise over).
	constexpr int kRigidFree = kNx - 3;
	using D = Dual<kRigidFree + kNu>;
	std::array<D, kNx> xd;
	std::array<D, 4> ud;

	for (int i = 0; i < kNx; i++) {
		xd[i] = i < 3 ? D(x[i]) : D(x[i], i - 3);
	}

	for (int i = 0; i < kNu; i++) {
		ud[i] = D(u[i], kRigidFree + i);
	}

	const std::array<D, kNx> out = discrete_step(xd, ud, dt_s, substeps, m);
	A.leftCols<3>().setZero();
	A.block<3, 3>(0, 0).setIdentity();

	for (int i = 0; i < kNx; i++) {
		next[i] = out[i].v;
		A.block<1, kRigidFree>(i, 3) = out[i].d.template head<kRigidFree>().transpose();
		B.row(i) = out[i].d.template segment<kNu>(kRigidFree).transpose();
	}
}

StateVector step(const StateVector &x, const InputVector &u, double dt_s, int substeps, const ModelParams &m)
{
	std::array<double, kNx> xa;
	std::array<double, 4> ua;

	for (int i = 0; i < kNx; i++) {
		xa[i] = x[i];
	}

	for (int i = 0; i < kNu; i++) {
		ua[i] = u[i];
	}

	const std::array<double, kNx> out = discrete_step(xa, ua, dt_s, substeps, m);
	StateVector next;

	for (int i = 0; i < kNx; i++) {
		next[i] = out[i];
	}

	return next;
}

}  // namespace rfa::nmpc
