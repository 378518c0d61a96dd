// SPDX-License-Identifier: MIT
#include "QuadrotorModel.hpp"

namespace rfa::nmpc
{

void linearise_step(const StateVector &x, const InputVector &u, double dt_s, int substeps, const ModelParams &m,
		    StateVector &next, StateMatrix &A, InputMatrix &B)
{
	using D = Dual<kNx + kNu>;
	std::array<D, kNx> xd;
	std::array<D, 4> ud;

	for (int i = 0; i < kNx; i++) {
		xd[i] = D(x[i], i);
	}

	for (int i = 0; i < kNu; i++) {
		ud[i] = D(u[i], kNx + i);
	}

	const std::array<D, kNx> out = discrete_step(xd, ud, dt_s, substeps, m);

	for (int i = 0; i < kNx; i++) {
		next[i] = out[i].v;
		A.row(i) = out[i].d.template head<kNx>().transpose();
		B.row(i) = out[i].d.template segment<kNu>(kNx).transpose();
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
