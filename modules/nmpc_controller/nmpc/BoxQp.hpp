// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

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
/// The Cholesky factorisation is a left-looking one written here: at n = 80 it takes 60 % of the
/// time of Eigen's blocked LLT, whose blocking pays off only for larger matrices.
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

	/// The leading n x n of _factor becomes L with L L' = it (lower triangle, in place); false if
	/// not positive definite.
	bool factorise(int n);
	/// Solves L L' x = rhs in place for the leading n entries.
	void solve_factored(int n, Vector &rhs) const;

	Matrix _factor;
	Eigen::Matrix<int, N, 1> _free;  ///< indices of the free variables, _free_count of them
	int _free_count{0};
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
			// H restricted to the free variables, packed into the leading corner: after a rotor
			// failure a quarter of the inputs or more are fixed, and the factorisation shrinks
			// with the cube of what is left.
			_free_count = 0;

			for (int i = 0; i < N; i++) {
				if (!_fixed[i]) {
					_free[_free_count++] = i;
				}
			}

			if (_free_count == N) {
				_factor = H;
			} else {
				for (int b = 0; b < _free_count; b++) {
					for (int a = b; a < _free_count; a++) {
						_factor(a, b) = H(_free[a], _free[b]);
					}
				}
			}

			if (!factorise(_free_count)) {
				status.result = Result::not_convex;
				return status;
			}

			_factored_fixed = _fixed;
			_factored = true;
		}

		Vector step = Vector::Zero();
		Vector packed;

		for (int a = 0; a < _free_count; a++) {
			packed[a] = -gradient[_free[a]];
		}

		solve_factored(_free_count, packed);

		for (int a = 0; a < _free_count; a++) {
			step[_free[a]] = packed[a];
		}

		const double decrease = -gradient.dot(step);
		const double f0 = 0.5 * z.dot(gradient + g);  // 1/2 z'Hz + g'z from the gradient Hz + g

		if (decrease <= kTolerance * (1.0 + std::abs(f0))) {
			status.result = Result::optimal;
			return status;
		}

		// A full step inside the box is the exact minimiser on the free subspace: it decreases the
		// objective by decrease / 2 and needs no line search.
		Vector candidate = z + step;

		if ((candidate.array() >= lb.array()).all() && (candidate.array() <= ub.array()).all()) {
			z = candidate;
			continue;
		}

		double alpha = 1.0;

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

template<int N>
bool BoxQp<N>::factorise(int n)
{
	for (int j = 0; j < n; j++) {
		// Column j of L: a(j:, j) - L(j:, 0:j) L(j, 0:j)', then scaled by the pivot's root.
		if (j > 0) {
			_factor.col(j).segment(j, n - j).noalias() -= _factor.block(j, 0, n - j, j) * _factor.row(j).head(j).transpose();
		}

		const double pivot = _factor(j, j);

		if (!(pivot > 0.0) || !std::isfinite(pivot)) {
			return false;
		}

		_factor.col(j).segment(j, n - j) /= std::sqrt(pivot);
	}

	return true;
}

template<int N>
void BoxQp<N>::solve_factored(int n, Vector &rhs) const
{
	if (n == 0) {
		return;
	}

	const auto L = _factor.topLeftCorner(n, n).template triangularView<Eigen::Lower>();
	auto x = rhs.head(n);
	L.solveInPlace(x);
	L.transpose().solveInPlace(x);
}

}  // namespace rfa::nmpc
