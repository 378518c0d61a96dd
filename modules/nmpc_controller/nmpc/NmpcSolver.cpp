// SPDX-License-Identifier: MIT
#include "NmpcSolver.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "AttitudeError.hpp"

namespace rfa::nmpc
{

const char *to_string(SolveResult result)
{
	switch (result) {
	case SolveResult::ok: return "ok";

	case SolveResult::qp_failed: return "qp_failed";

	case SolveResult::not_finite: return "not_finite";

	case SolveResult::not_initialised: return "not_initialised";
	}

	return "?";
}

using Sensitivities = Eigen::Matrix<double, kNx, kNz>;

struct NmpcSolver::Workspace {
	std::array<StateMatrix, kMaxHorizon> A;
	std::array<InputMatrix, kMaxHorizon> B;
	std::array<StateVector, kMaxHorizon> defect;
	std::array<StateMatrix, kMaxHorizon + 1> Qt;  ///< C' W C per node
	std::array<StateVector, kMaxHorizon + 1> qt;  ///< C' W r per node
	/// gamma[k] = [d x_k / d u_0 ... d x_k / d u_{k-1}] (condensing sensitivities, 4k columns used).
	std::array<Sensitivities, kMaxHorizon + 1> gamma;
	Sensitivities V;  ///< backward-sweep products of the condensing
	Eigen::Matrix<double, kNz, kNz> H;
	Eigen::Matrix<double, kNz, 1> g, lb, ub, z;
	std::array<StateVector, kMaxHorizon + 1> e;
	std::array<StateVector, kMaxHorizon + 1> lambda;
	std::array<StateVector, kMaxHorizon + 1> x_saved;
	std::array<InputVector, kMaxHorizon> u_saved;
	double cost{0.0};
	double max_defect{0.0};
};

NmpcSolver::NmpcSolver() : _ws(std::make_unique<Workspace>())
{
	// Defined before the first initialise(): a caller holding "the last safe inputs" gets zeros,
	// never uninitialised memory.
	for (StateVector &x : _x) {
		x.setZero();
		x[idx::q] = 1.0;
	}

	for (InputVector &u : _u) {
		u.setZero();
	}
}
NmpcSolver::~NmpcSolver() = default;

NmpcSolver::NmpcSolver(const NmpcSolver &other) : _ws(std::make_unique<Workspace>())
{
	*this = other;
}

NmpcSolver &NmpcSolver::operator=(const NmpcSolver &other)
{
	if (this != &other) {
		_model = other._model;
		_settings = other._settings;
		_failed_rotor = other._failed_rotor;
		_initialised = other._initialised;
		_prepared = other._prepared;
		_x = other._x;
		_u = other._u;
		_reference = other._reference;
		*_ws = *other._ws;
	}

	return *this;
}

bool SolverSettings::valid(std::string *reason) const
{
	const auto fail = [reason](const char *why) {
		if (reason != nullptr) {
			*reason = why;
		}

		return false;
	};
	const auto weight = [](double v) { return std::isfinite(v) && v >= 0.0; };
	const CostWeights &w = weights;
	const double all[] = {w.position[0], w.position[1], w.position[2], w.attitude.tilt_x, w.attitude.tilt_y,
			      w.attitude.tilt_magnitude, w.attitude.yaw, w.velocity[0], w.velocity[1], w.velocity[2], w.rate[0],
			      w.rate[1], w.rate[2], w.thrust[0], w.thrust[1], w.thrust[2], w.thrust[3], w.rate_bound};

	if (!(horizon >= 2 && horizon <= kMaxHorizon)) {
		return fail("the horizon must have 2 to 20 nodes");
	}

	if (!(dt_s > 0.0 && std::isfinite(dt_s))) {
		return fail("the node interval must be positive");
	}

	if (!(substeps >= 1 && substeps <= 8)) {
		return fail("the RK4 substeps must be 1 to 8");
	}

	if (!(thrust_max_n > 0.0 && std::isfinite(thrust_max_n))) {
		return fail("the rotor thrust bound must be positive");
	}

	if (!(qp_max_iterations >= 1)) {
		return fail("the QP needs at least one iteration");
	}

	for (double limit : rate_max_rad_s) {
		if (!(limit > 0.0 && std::isfinite(limit))) {
			return fail("body-rate bounds must be positive");
		}
	}

	for (double v : all) {
		if (!weight(v)) {
			return fail("state weights must be finite and not negative");
		}
	}

	for (double v : w.input) {
		if (!(v > 0.0 && std::isfinite(v))) {
			return fail("input weights must be positive (they keep the QP strictly convex)");
		}
	}

	return true;
}

bool NmpcSolver::update_settings(const SolverSettings &settings, std::string *reason)
{
	if (!settings.valid(reason)) {
		return false;
	}

	if (settings.horizon != _settings.horizon || settings.dt_s != _settings.dt_s || settings.substeps != _settings.substeps
	    || settings.thrust_max_n != _settings.thrust_max_n) {
		if (reason != nullptr) {
			*reason = "horizon, node interval, substeps and thrust bound change only at configure (start)";
		}

		return false;
	}

	_settings = settings;
	_prepared = false;
	return true;
}

bool NmpcSolver::configure(const ModelParams &model, const SolverSettings &settings)
{
	if (!model.valid() || !settings.valid()) {
		return false;
	}

	_model = model;
	_settings = settings;
	_initialised = false;
	_prepared = false;
	_failed_rotor = -1;
	return true;
}

bool NmpcSolver::set_disturbance(const Eigen::Vector3d &force_n, const Eigen::Vector3d &torque_n_m)
{
	if (!force_n.allFinite() || !torque_n_m.allFinite()) {
		return false;
	}

	_model.force_disturbance_n = force_n;
	_model.torque_disturbance_n_m = torque_n_m;
	_prepared = false;
	return true;
}

bool NmpcSolver::set_rate_torque(const Eigen::Matrix2d &rate_torque_n_m_s)
{
	if (!rate_torque_n_m_s.allFinite()) {
		return false;
	}

	_model.rate_torque_n_m_s = rate_torque_n_m_s;
	_prepared = false;
	return true;
}

void NmpcSolver::initialise(const StateVector &x0, const InputVector &u)
{
	InputVector input = u;

	if (_failed_rotor >= 0) {
		input[_failed_rotor] = 0.0;
	}

	_x[0] = x0;

	if (_failed_rotor >= 0) {
		_x[0][idx::t + _failed_rotor] = 0.0;
	}

	for (int k = 0; k < _settings.horizon; k++) {
		_u[k] = input;
		_x[k + 1] = step(_x[k], input, _settings.dt_s, _settings.substeps, _model);
	}

	for (int k = _settings.horizon; k < kMaxHorizon; k++) {
		_u[k].setZero();
	}

	_initialised = true;
	_prepared = false;
}

void NmpcSolver::set_failed_rotor(int rotor, const StateVector &x0)
{
	_failed_rotor = rotor >= 0 && rotor < 4 ? rotor : -1;

	if (_initialised) {
		initialise(x0, _u[0]);
	}
}

void NmpcSolver::advance(double elapsed_s)
{
	if (!_initialised) {
		return;
	}

	const double alpha = std::clamp(elapsed_s / _settings.dt_s, 0.0, 1.0);
	const int n = _settings.horizon;
	const StateVector beyond = step(_x[n], _u[n - 1], _settings.dt_s, _settings.substeps, _model);

	for (int k = 0; k <= n; k++) {
		const StateVector &next = k < n ? _x[k + 1] : beyond;
		_x[k] += alpha * (next - _x[k]);
		_x[k].segment<4>(idx::q).normalize();
	}

	for (int k = 0; k + 1 < n; k++) {
		_u[k] += alpha * (_u[k + 1] - _u[k]);
	}

	_prepared = false;
}

Eigen::Matrix<double, kNy, 1> NmpcSolver::weights_diagonal() const
{
	const CostWeights &w = _settings.weights;
	Eigen::Matrix<double, kNy, 1> d;
	d << w.position[0], w.position[1], w.position[2], w.attitude.tilt_x, w.attitude.tilt_y, w.attitude.tilt_magnitude, w.attitude.yaw,
	  w.velocity[0], w.velocity[1], w.velocity[2], w.rate[0], w.rate[1], w.rate[2], w.thrust[0], w.thrust[1],
	  w.thrust[2], w.thrust[3], w.rate_bound, w.rate_bound, w.rate_bound;

	if (_failed_rotor >= 0) {
		d[6] = 0.0;   // yaw
		d[12] = 0.0;  // yaw rate
		d[19] = 0.0;  // yaw-rate bound: the spin is the point
	}

	return d;
}

void NmpcSolver::residual(int node, const StateVector &x, Eigen::Matrix<double, kNy, 1> &r,
			  Eigen::Matrix<double, kNy, kNx> *jacobian) const
{
	const StageReference &ref = _reference[node];
	r.segment<3>(0) = x.segment<3>(idx::p) - ref.position;
	r.segment<3>(7) = x.segment<3>(idx::v) - ref.velocity;
	r.segment<3>(10) = x.segment<3>(idx::w) - ref.rate;
	r.segment<4>(13) = x.segment<4>(idx::t) - ref.thrust;

	using D4 = Dual<4>;
	const std::array<D4, 4> q{D4(x[idx::q], 0), D4(x[idx::q + 1], 1), D4(x[idx::q + 2], 2), D4(x[idx::q + 3], 3)};
	const bool turned = ref.axis[0] != 1.0;
	const std::array<D4, 4> attitude = attitude_residual(turned ? compose(q, ref.axis) : q, ref.attitude);

	for (int i = 0; i < 4; i++) {
		r[3 + i] = attitude[i].v;
	}

	for (int i = 0; i < 3; i++) {
		// On three rotors the bound is on the rates beyond the relaxed hover's: its cone is no manoeuvre.
		const double rate = x[idx::w + i] - (_failed_rotor >= 0 ? ref.rate[i] : 0.0);
		const double limit = _settings.rate_max_rad_s[i];
		r[17 + i] = rate > limit ? rate - limit : (rate < -limit ? rate + limit : 0.0);
	}

	if (jacobian == nullptr) {
		return;
	}

	Eigen::Matrix<double, kNy, kNx> &C = *jacobian;
	C.setZero();

	for (int i = 0; i < 3; i++) {
		C(i, idx::p + i) = 1.0;
		C(7 + i, idx::v + i) = 1.0;
		C(10 + i, idx::w + i) = 1.0;
		C(17 + i, idx::w + i) = r[17 + i] != 0.0 ? 1.0 : 0.0;
	}

	for (int i = 0; i < 4; i++) {
		C(13 + i, idx::t + i) = 1.0;
		C.block<1, 4>(3 + i, idx::q) = attitude[i].d.transpose();
	}
}

void NmpcSolver::linearise()
{
	Workspace &ws = *_ws;
	const int n = _settings.horizon;
	ws.max_defect = 0.0;

	for (int k = 0; k < n; k++) {
		StateVector next;
		linearise_step(_x[k], _u[k], _settings.dt_s, _settings.substeps, _model, next, ws.A[k], ws.B[k]);
		ws.defect[k] = next - _x[k + 1];
		ws.max_defect = std::max(ws.max_defect, ws.defect[k].lpNorm<Eigen::Infinity>());
	}
}

void NmpcSolver::stage_costs()
{
	Workspace &ws = *_ws;
	const int n = _settings.horizon;
	const Eigen::Matrix<double, kNy, 1> w = weights_diagonal();
	Eigen::Matrix<double, kNy, 1> r;
	Eigen::Matrix<double, kNy, kNx> C;
	ws.cost = 0.0;

	for (int k = 1; k <= n; k++) {
		residual(k, _x[k], r, &C);
		const Eigen::Matrix<double, kNy, kNx> WC = w.asDiagonal() * C;
		// Small fixed sizes: coefficient-wise products beat Eigen's blocked GEMM and its packing.
		ws.Qt[k].noalias() = C.transpose().lazyProduct(WC);
		ws.qt[k].noalias() = WC.transpose().lazyProduct(r);
		ws.cost += r.dot(w.cwiseProduct(r));
	}

	const Eigen::Vector4d R(_settings.weights.input.data());

	for (int k = 0; k < n; k++) {
		const Eigen::Vector4d du = _u[k] - _reference[k].input;
		ws.cost += du.dot(R.cwiseProduct(du));
	}
}

void NmpcSolver::condense()
{
	Workspace &ws = *_ws;
	const int n = _settings.horizon;
	// Condensing: gamma[k] = [d x_k / d u_0 ... d x_k / d u_{k-1}] with d x_k / d u_j =
	// A_{k-1} ... A_{j+1} B_j, all columns of a node in one product. Nothing depends on the
	// position and the thrust states only on themselves: A = [I X; 0 A'] with a diagonal thrust
	// block (checked by the model tests).
	constexpr int kRest = kNx - 3;
	ws.gamma[1].leftCols<kNu>() = ws.B[0];

	for (int k = 1; k < n; k++) {
		const StateMatrix &A = ws.A[k];
		const Eigen::Vector4d thrust_decay = A.block<4, 4>(idx::t, idx::t).diagonal();

		for (int j = 0; j < k; j++) {
			// Fixed-size blocks, zero blocks of A left out: q and w do not depend on v, w not on q.
			const auto G = ws.gamma[k].middleCols<kNu>(kNu * j);
			auto next = ws.gamma[k + 1].middleCols<kNu>(kNu * j);
			const auto G_rest = G.bottomRows<kRest>();
			const auto G_wt = G.bottomRows<7>();  // w and t
			next.middleRows<3>(idx::p) = G.middleRows<3>(idx::p) + A.block<3, kRest>(idx::p, 3).lazyProduct(G_rest);
			next.middleRows<4>(idx::q) = A.block<4, 4>(idx::q, idx::q).lazyProduct(G.middleRows<4>(idx::q))
						     + A.block<4, 7>(idx::q, idx::w).lazyProduct(G_wt);
			next.middleRows<3>(idx::v) = A.block<3, kRest>(idx::v, 3).lazyProduct(G_rest);
			next.middleRows<3>(idx::w) = A.block<3, 7>(idx::w, idx::w).lazyProduct(G_wt);
			next.middleRows<4>(idx::t) = thrust_decay.asDiagonal() * G.middleRows<4>(idx::t);
		}

		ws.gamma[k + 1].middleCols<kNu>(kNu * k) = ws.B[k];
	}
}

void NmpcSolver::build_hessian()
{
	Workspace &ws = *_ws;
	const int n = _settings.horizon;
	const Eigen::Vector4d R(_settings.weights.input.data());
	// H_ij (i >= j) = B_i' V_{i+1,j} with V_kj = Qt_k gamma_kj + A_k' V_{k+1,j} from V_Nj = Qt_N gamma_Nj:
	// one backward sweep, a fixed-size 17 x 4 block per input column, Qt and A by their structure.
	auto weighted = [&ws](int k, int j) -> InputMatrix {
		const auto G = ws.gamma[k].middleCols<kNu>(kNu * j);
		InputMatrix out = ws.Qt[k].diagonal().asDiagonal() * G;
		out.middleRows<4>(idx::q).noalias() = ws.Qt[k].block<4, 4>(idx::q, idx::q).lazyProduct(G.middleRows<4>(idx::q));
		return out;
	};
	Sensitivities &V = ws.V;

	for (int j = 0; j < n; j++) {
		V.middleCols<kNu>(kNu * j) = weighted(n, j);
	}

	for (int k = n; k >= 1; k--) {
		const int c = kNu * k;
		auto row = ws.H.block(kNu * (k - 1), 0, kNu, c);
		row.noalias() = ws.B[k - 1].transpose().lazyProduct(V.leftCols(c));
		// The mirror image above the diagonal; the diagonal block itself stays as computed.
		ws.H.block(0, kNu * (k - 1), c - kNu, kNu) = row.leftCols(c - kNu).transpose();

		// V_{k-1,j} = Qt_{k-1} gamma_{k-1,j} + A_{k-1}' V_{k,j} for j < k - 1. A' by blocks: p feeds
		// only p; q and v feed p, q, v; w and t feed p, q, v, w (and t its own decay).
		const StateMatrix &A = ws.A[k - 1];
		const Eigen::Vector4d thrust_decay = A.block<4, 4>(idx::t, idx::t).diagonal();

		for (int j = 0; j + 1 < k; j++) {
			auto Vj = V.middleCols<kNu>(kNu * j);
			InputMatrix carried;
			carried.middleRows<3>(idx::p) = Vj.middleRows<3>(idx::p);
			carried.middleRows<7>(idx::q).noalias() = A.block<10, 7>(0, idx::q).transpose().lazyProduct(Vj.topRows<10>());
			carried.middleRows<7>(idx::w).noalias() = A.block<13, 7>(0, idx::w).transpose().lazyProduct(Vj.topRows<13>());
			carried.middleRows<4>(idx::t) += thrust_decay.asDiagonal() * Vj.middleRows<4>(idx::t);
			Vj = weighted(k - 1, j) + carried;
		}
	}

	for (int j = 0; j < n; j++) {
		ws.H.block<4, 4>(4 * j, 4 * j).diagonal() += R;
	}

	// Unused nodes beyond the horizon: decoupled, fixed at zero by their bounds.
	if (n < kMaxHorizon) {
		const int used = kNu * n, unused = kNz - kNu * n;
		ws.H.bottomRows(unused).setZero();
		ws.H.topRightCorner(used, unused).setZero();
		ws.H.bottomRightCorner(unused, unused).setIdentity();
	}
}

void NmpcSolver::prepare()
{
	if (!_initialised) {
		return;
	}

	// acados' habit: each phase timed on the injected host clock (none: no timing, as in tests).
	uint64_t t = _clock != nullptr ? _clock() : 0;
	const auto lap = [this, &t]() {
		if (_clock == nullptr) {
			return 0.0;
		}

		const uint64_t now = _clock();
		const double elapsed_us = static_cast<double>(now - t) * 1e-3;
		t = now;
		return elapsed_us;
	};

	linearise();
	_phase_times.linearise_us = lap();
	stage_costs();
	_phase_times.costs_us = lap();
	condense();
	_phase_times.condense_us = lap();
	build_hessian();
	_phase_times.hessian_us = lap();
	_prepared = true;
}

SolveStatus NmpcSolver::feedback(const StateVector &x0_measured)
{
	SolveStatus status;

	if (!_initialised) {
		return status;
	}

	if (!_prepared) {
		prepare();
	}

	Workspace &ws = *_ws;
	const int n = _settings.horizon;
	StateVector x0 = x0_measured;

	if (x0.segment<4>(idx::q).dot(_x[0].segment<4>(idx::q)) < 0.0) {
		x0.segment<4>(idx::q) *= -1.0;  // the same attitude, on the trajectory's side
	}

	if (_failed_rotor >= 0) {
		x0[idx::t + _failed_rotor] = 0.0;  // a failed rotor lifts nothing, whatever its rpm reads
	}

	status.cost = ws.cost;
	status.defect = ws.max_defect;
	status.times = _phase_times;

	if (!x0.allFinite()) {
		status.result = SolveResult::not_finite;
		return status;
	}

	// Gradient for this x0: forward sweep of the unperturbed deviations, adjoint sweep back.
	ws.e[0] = x0 - _x[0];

	for (int k = 0; k < n; k++) {
		ws.e[k + 1].noalias() = ws.A[k].lazyProduct(ws.e[k]);
		ws.e[k + 1] += ws.defect[k];
	}

	ws.lambda[n].noalias() = ws.Qt[n].lazyProduct(ws.e[n]);
	ws.lambda[n] += ws.qt[n];

	for (int k = n - 1; k >= 1; k--) {
		ws.lambda[k].noalias() = ws.Qt[k].lazyProduct(ws.e[k]);
		ws.lambda[k] += ws.qt[k];
		ws.lambda[k].noalias() += ws.A[k].transpose().lazyProduct(ws.lambda[k + 1]);
	}

	const Eigen::Vector4d R(_settings.weights.input.data());

	for (int j = 0; j < kMaxHorizon; j++) {
		if (j >= n) {
			ws.g.segment<4>(4 * j).setZero();
			ws.lb.segment<4>(4 * j).setZero();
			ws.ub.segment<4>(4 * j).setZero();
			continue;
		}

		ws.g.segment<4>(4 * j).noalias() = ws.B[j].transpose().lazyProduct(ws.lambda[j + 1]);
		ws.g.segment<4>(4 * j) += R.cwiseProduct(_u[j] - _reference[j].input);

		for (int i = 0; i < 4; i++) {
			const bool failed = i == _failed_rotor;
			ws.lb[4 * j + i] = -_u[j][i];  // inputs stay >= 0
			ws.ub[4 * j + i] = failed ? -_u[j][i] : _settings.thrust_max_n - _u[j][i];
		}
	}

	ws.z.setZero();
	const uint64_t qp_start = _clock != nullptr ? _clock() : 0;
	const auto qp = _qp.solve(ws.H, ws.g, ws.lb, ws.ub, ws.z, _settings.qp_max_iterations);
	status.times.qp_us = _clock != nullptr ? static_cast<double>(_clock() - qp_start) * 1e-3 : 0.0;
	status.qp_iterations = qp.iterations;
	status.active_bounds = qp.active;

	if (qp.result == BoxQp<kNz>::Result::not_convex || qp.result == BoxQp<kNz>::Result::invalid_input) {
		status.result = SolveResult::qp_failed;
		return status;
	}

	ws.x_saved = _x;
	ws.u_saved = _u;
	StateVector dx = x0 - _x[0];
	_x[0] = x0;

	for (int k = 0; k < n; k++) {
		const InputVector du = ws.z.segment<4>(4 * k);
		StateVector next_dx = ws.A[k].lazyProduct(dx) + ws.B[k].lazyProduct(du) + ws.defect[k];
		_u[k] += du;
		_x[k + 1] += next_dx;
		_x[k + 1].segment<4>(idx::q).normalize();
		dx = next_dx;
	}

	bool finite = true;

	for (int k = 0; k <= n && finite; k++) {
		finite = _x[k].allFinite() && (k == n || _u[k].allFinite());
	}

	if (!finite) {
		_x = ws.x_saved;
		_u = ws.u_saved;
		status.result = SolveResult::not_finite;
		return status;
	}

	_prepared = false;
	status.result = SolveResult::ok;
	return status;
}

double NmpcSolver::rollout_cost(const StateVector &x0, const std::array<InputVector, kMaxHorizon> &inputs) const
{
	const Eigen::Matrix<double, kNy, 1> w = weights_diagonal();
	const Eigen::Vector4d R(_settings.weights.input.data());
	Eigen::Matrix<double, kNy, 1> r;
	StateVector x = x0;
	double cost = 0.0;

	for (int k = 0; k < _settings.horizon; k++) {
		x = step(x, inputs[k], _settings.dt_s, _settings.substeps, _model);
		residual(k + 1, x, r, nullptr);
		cost += r.dot(w.cwiseProduct(r));
		const Eigen::Vector4d du = inputs[k] - _reference[k].input;
		cost += du.dot(R.cwiseProduct(du));
	}

	return cost;
}

SolveStatus NmpcSolver::solve_to_convergence(const StateVector &x0, int max_iterations, double tolerance)
{
	SolveStatus status;

	for (int i = 0; i < max_iterations; i++) {
		const std::array<InputVector, kMaxHorizon> before = _u;
		prepare();
		status = feedback(x0);

		if (status.result != SolveResult::ok) {
			return status;
		}

		double change = 0.0;

		for (int k = 0; k < _settings.horizon; k++) {
			change = std::max(change, (_u[k] - before[k]).lpNorm<Eigen::Infinity>());
		}

		if (change < tolerance) {
			break;
		}
	}

	return status;
}

}  // namespace rfa::nmpc
