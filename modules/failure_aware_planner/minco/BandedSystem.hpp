// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>

namespace rfa::planner
{

/// A square banded matrix with `lower` sub- and `upper` super-diagonals, factorised in place by LU
/// without pivoting: O(n) work and no fill-in outside the band. Enough for MINCO's system, whose
/// ordering keeps every pivot away from zero for positive durations; not a general-purpose solver.
class BandedSystem
{
public:
	/// Storage for up to `max_size` unknowns, allocated here once.
	BandedSystem(int max_size, int lower, int upper);

	/// Zeroes the first `size` rows (size <= max_size) and makes them the current matrix.
	void reset(int size);
	int size() const { return _size; }

	/// Element (row, column); only inside the band.
	double &operator()(int row, int column) { return _band[index(row, column)]; }
	double operator()(int row, int column) const { return _band[index(row, column)]; }

	/// L U = A in place. False when a pivot is zero or not finite (the matrix is unusable).
	bool factorise();

	/// Solves A X = B (after factorise), B with size() rows, overwritten with X.
	template<typename Derived>
	void solve(Eigen::MatrixBase<Derived> &b) const;

	/// Solves A' X = B (after factorise): the adjoint solve for gradients.
	template<typename Derived>
	void solve_transposed(Eigen::MatrixBase<Derived> &b) const;

	int lower() const { return _lower; }
	int upper() const { return _upper; }

private:
	int index(int row, int column) const { return row * _width + (column - row + _lower); }

	int _max_size;
	int _lower;
	int _upper;
	int _width;
	int _size{0};
	std::vector<double> _band;  ///< row-major, `_width` entries per row, diagonal at offset `_lower`
};

template<typename Derived>
void BandedSystem::solve(Eigen::MatrixBase<Derived> &b) const
{
	const int n = _size;

	for (int i = 0; i < n; i++) {  // L y = b, unit diagonal
		for (int k = std::max(0, i - _lower); k < i; k++) {
			b.row(i) -= (*this)(i, k) * b.row(k);
		}
	}

	for (int i = n - 1; i >= 0; i--) {  // U x = y
		for (int k = i + 1; k <= std::min(n - 1, i + _upper); k++) {
			b.row(i) -= (*this)(i, k) * b.row(k);
		}

		b.row(i) /= (*this)(i, i);
	}
}

template<typename Derived>
void BandedSystem::solve_transposed(Eigen::MatrixBase<Derived> &b) const
{
	const int n = _size;

	for (int i = 0; i < n; i++) {  // U' y = b
		for (int k = std::max(0, i - _upper); k < i; k++) {
			b.row(i) -= (*this)(k, i) * b.row(k);
		}

		b.row(i) /= (*this)(i, i);
	}

	for (int i = n - 1; i >= 0; i--) {  // L' x = y, unit diagonal
		for (int k = i + 1; k <= std::min(n - 1, i + _lower); k++) {
			b.row(i) -= (*this)(k, i) * b.row(k);
		}
	}
}

}  // namespace rfa::planner
