// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace rfa::nmpc
{

/// min 1/2 z'Hz + g'z  s.t.  lb <= z <= ub, H symmetric positive definite, n <= N.
///
/// Projected Newton (Bertsekas 1982): variables at a bound whose gradient pushes outwards are
/// fixed, a Newton step is taken on the others (Cholesky of H restricted to them), and the step
/// is projected back onto the box with an Armijo backtracking. The condensed MPC QP has 80
/// variables with few active bounds, where this converges in a handful of factorisations; the
/// factorisation is reused while the active set does not change. Fixed-size workspace.
template<int N>
class BoxQp
{
public:
	using Matrix = Eigen::Matrix<double, N, N>;
	using Vector = Eigen::Matrix<double, N, 1>;

	enum class Result { optimal, max_iterations, not_convex, invalid_input };

	struct Status {
		Result result{Result::optimal};
		int iterations{0};
		int active{0};
	};

	/// Solves in place: z holds the warm start on entry (clamped into the box) and the solution.
	Status solve(const Matrix &H, const Vector &g, const Vector &lb, const Vector &ub, Vector &z, int max_iterations = 30);

private:
	double objective(const Matrix &H, const Vector &g, const Vector &z) const { return 0.5 * z.dot(H * z) + g.dot(z); }

	Matrix _reduced;
	Eigen::LLT<Matrix> _llt;
	Eigen::Matrix<bool, N, 1> _fixed;
	Eigen::Matrix<bool, N, 1> _factored_fixed;
	bool _factored{false};
};

template<int N>
typename BoxQp<N>::Status BoxQp<N>::solve(const Matrix &H, const Vector &g, const Vector &lb, const Vector &ub, Vector &z,
		int max_iterations)
{
	Status status;

	if (!H.allFinite() || !g.allFinite() || (lb.array() > ub.array()).any()) {
		status.result = Result::invalid_input;
		return status;
	}

	z = z.cwiseMax(lb).cwiseMin(ub);
	_factored = false;
	constexpr double kTolerance = 1e-9;

	for (status.iterations = 1; status.iterations <= max_iterations; status.iterations++) {
		const Vector gradient = H * z + g;
		int active = 0;

		for (int i = 0; i < N; i++) {
			const bool at_lower = z[i] <= lb[i] + 1e-12 && gradient[i] > 0.0;
			const bool at_upper = z[i] >= ub[i] - 1e-12 && gradient[i] < 0.0;
			_fixed[i] = at_lower || at_upper || lb[i] == ub[i];
			active += _fixed[i] ? 1 : 0;
		}

		status.active = active;

		if (!_factored || _fixed != _factored_fixed) {
			_reduced = H;

			for (int i = 0; i < N; i++) {
				if (_fixed[i]) {
					_reduced.row(i).setZero();
					_reduced.col(i).setZero();
					_reduced(i, i) = 1.0;
				}
			}

			_llt.compute(_reduced);

			if (_llt.info() != Eigen::Success) {
				status.result = Result::not_convex;
				return status;
			}

			_factored_fixed = _fixed;
			_factored = true;
		}

		Vector rhs = -gradient;

		for (int i = 0; i < N; i++) {
			if (_fixed[i]) {
				rhs[i] = 0.0;
			}
		}

		const Vector step = _llt.solve(rhs);
		const double decrease = -gradient.dot(step);

		if (decrease <= kTolerance * (1.0 + std::abs(objective(H, g, z)))) {
			status.result = Result::optimal;
			return status;
		}

		const double f0 = objective(H, g, z);
		double alpha = 1.0;
		Vector candidate = z;

		for (int k = 0; k < 30; k++) {
			candidate = (z + alpha * step).cwiseMax(lb).cwiseMin(ub);

			if (objective(H, g, candidate) <= f0 + 1e-4 * gradient.dot(candidate - z) + 1e-15 || alpha < 1e-6) {
				break;
			}

			alpha *= 0.5;
		}

		const bool moved = (candidate - z).cwiseAbs().maxCoeff() > 1e-12;
		z = candidate;

		if (!moved) {
			status.result = Result::optimal;
			return status;
		}
	}

	status.result = Result::max_iterations;
	return status;
}

}  // namespace rfa::nmpc
