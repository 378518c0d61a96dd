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

	Dual() = default;
	Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals
	Dual(double value, int seed) : v(value) { d[seed] = 1.0; }

	Dual &operator+=(const Dual &o) { v += o.v; d += o.d; return *this; }
	Dual &operator-=(const Dual &o) { v -= o.v; d -= o.d; return *this; }
	Dual &operator*=(const Dual &o) { d = d * o.v + o.d * v; v *= o.v; return *this; }
	Dual &operator/=(const Dual &o) { const double inv = 1.0 / o.v; d = (d - o.d * (v * inv)) * inv; v *= inv; return *this; }
};

template<int N> Dual<N> operator+(Dual<N> a, const Dual<N> &b) { return a += b; }
template<int N> Dual<N> operator-(Dual<N> a, const Dual<N> &b) { return a -= b; }
template<int N> Dual<N> operator*(Dual<N> a, const Dual<N> &b) { return a *= b; }
template<int N> Dual<N> operator/(Dual<N> a, const Dual<N> &b) { return a /= b; }
template<int N> Dual<N> operator+(Dual<N> a, double b) { a.v += b; return a; }
template<int N> Dual<N> operator+(double b, Dual<N> a) { a.v += b; return a; }
template<int N> Dual<N> operator-(Dual<N> a, double b) { a.v -= b; return a; }
template<int N> Dual<N> operator-(double b, const Dual<N> &a) { Dual<N> r; r.v = b - a.v; r.d = -a.d; return r; }
template<int N> Dual<N> operator*(Dual<N> a, double b) { a.v *= b; a.d *= b; return a; }
template<int N> Dual<N> operator*(double b, Dual<N> a) { a.v *= b; a.d *= b; return a; }
template<int N> Dual<N> operator/(Dual<N> a, double b) { a.v /= b; a.d /= b; return a; }
template<int N> Dual<N> operator-(const Dual<N> &a) { Dual<N> r; r.v = -a.v; r.d = -a.d; return r; }

template<int N>
Dual<N> sqrt(const Dual<N> &a)
{
	Dual<N> r;
	r.v = std::sqrt(a.v);
	r.d = a.d * (0.5 / r.v);
	return r;
}

inline double value_of(double x) { return x; }
template<int N> double value_of(const Dual<N> &x) { return x.v; }

}  // namespace rfa::nmpc
