// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace rfa::nmpc
{

/// Forward-mode automatic differentiation: a value and its gradient with respect to N inputs,
/// fixed size (no allocation). Running the discrete dynamics on Dual<21> gives the exact
/// sensitivities of the integrator with respect to the 17 states and 4 inputs in one pass.
template<int N>
struct Dual {
	/// Gradient storage rounded up to an even length: Eigen vectorises fixed-size vectors only when
	/// their bytes are a multiple of 16, and 21 doubles are not (the padding stays 0).
	static constexpr int kStorage = (N + 1) / 2 * 2;

	double v{0.0};
	Eigen::Matrix<double, kStorage, 1> d{Eigen::Matrix<double, kStorage, 1>::Zero()};

	using Gradient = Eigen::Matrix<double, kStorage, 1>;

	Dual() = default;
	Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals
	Dual(double value, int seed) : v(value) { d[seed] = 1.0; }
	/// From a value and a gradient expression, evaluated straight into the member.
	template<typename Expression>
	Dual(double value, const Eigen::MatrixBase<Expression> &gradient) : v(value), d(gradient) {}

	Dual &operator+=(const Dual &o) { v += o.v; d += o.d; return *this; }
	Dual &operator-=(const Dual &o) { v -= o.v; d -= o.d; return *this; }
	Dual &operator*=(const Dual &o) { d = d * o.v + o.d * v; v *= o.v; return *this; }
	Dual &operator/=(const Dual &o) { const double inv = 1.0 / o.v; d = (d - o.d * (v * inv)) * inv; v *= inv; return *this; }
};

// Binary operations build their result in one pass (no copy of an operand, no zeroed gradient).
template<int N> Dual<N> operator+(const Dual<N> &a, const Dual<N> &b) { return {a.v + b.v, a.d + b.d}; }
template<int N> Dual<N> operator-(const Dual<N> &a, const Dual<N> &b) { return {a.v - b.v, a.d - b.d}; }
template<int N> Dual<N> operator*(const Dual<N> &a, const Dual<N> &b) { return {a.v * b.v, a.d * b.v + b.d * a.v}; }
template<int N> Dual<N> operator/(const Dual<N> &a, const Dual<N> &b)
{
	const double inv = 1.0 / b.v;
	const double q = a.v * inv;
	return {q, (a.d - b.d * q) * inv};
}
template<int N> Dual<N> operator+(const Dual<N> &a, double b) { return {a.v + b, a.d}; }
template<int N> Dual<N> operator+(double b, const Dual<N> &a) { return {a.v + b, a.d}; }
template<int N> Dual<N> operator-(const Dual<N> &a, double b) { return {a.v - b, a.d}; }
template<int N> Dual<N> operator-(double b, const Dual<N> &a) { return {b - a.v, -a.d}; }
template<int N> Dual<N> operator*(const Dual<N> &a, double b) { return {a.v * b, a.d * b}; }
template<int N> Dual<N> operator*(double b, const Dual<N> &a) { return {a.v * b, a.d * b}; }
template<int N> Dual<N> operator/(const Dual<N> &a, double b) { return {a.v / b, a.d / b}; }
template<int N> Dual<N> operator-(const Dual<N> &a) { return {-a.v, -a.d}; }

template<int N>
Dual<N> sqrt(const Dual<N> &a)
{
	const double root = std::sqrt(a.v);
	return {root, a.d * (0.5 / root)};
}

inline double value_of(double x) { return x; }
template<int N> double value_of(const Dual<N> &x) { return x.v; }

}  // namespace rfa::nmpc
