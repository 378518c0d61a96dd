// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>

#include "Dual.hpp"

namespace rfa::nmpc
{

using std::sqrt;

/// Tilt-prioritised attitude residual (Brescianini & D'Andrea 2020, the paper's Eq. 13):
/// the body-frame error q_e = q^-1 (x) q_ref (made to have q_e,w >= 0) is split as
/// q_e = q_xy (x) q_z, a tilt about a horizontal axis followed by a turn about z. The residual is
/// [q_xy,x, q_xy,y, q_e,x^2 + q_e,y^2, q_z,z]: the first three see only the tilt, the last only
/// the yaw, so dropping its weight frees the yaw. Guarded at 180 deg of tilt, where the yaw part
/// is undefined (q_e,w = q_e,z = 0): there it is taken as no turn.
template<typename S>
std::array<S, 4> attitude_residual(const std::array<S, 4> &q, const std::array<double, 4> &q_ref)
{
	// q^-1 (x) q_ref for unit q: conjugate of q times q_ref.
	const S &w1 = q[0];
	const S x1 = -q[1], y1 = -q[2], z1 = -q[3];
	const double w2 = q_ref[0], x2 = q_ref[1], y2 = q_ref[2], z2 = q_ref[3];
	S w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
	S x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
	S y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
	S z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;

	if (value_of(w) < 0.0) {
		w = -w;
		x = -x;
		y = -y;
		z = -z;
	}

	const double a2 = value_of(w) * value_of(w) + value_of(z) * value_of(z);
	S d = S(1.0);
	S e = S(0.0);

	if (a2 > 1e-12) {
		const S a = sqrt(w * w + z * z);
		d = w / a;
		e = z / a;
	}

	// q_xy = (a, x d - y e, y d + x e, 0), q_z = (d, 0, 0, e)
	return {x * d - y * e, y * d + x * e, x * x + y * y, e};
}

/// q (x) r: the attitude of a body-fixed frame turned by r from the body (Hamilton, w x y z).
template<typename S>
std::array<S, 4> compose(const std::array<S, 4> &q, const std::array<double, 4> &r)
{
	return {q[0] * r[0] - q[1] * r[1] - q[2] * r[2] - q[3] * r[3], q[0] * r[1] + q[1] * r[0] + q[2] * r[3] - q[3] * r[2],
		q[0] * r[2] - q[1] * r[3] + q[2] * r[0] + q[3] * r[1], q[0] * r[3] + q[1] * r[2] - q[2] * r[1] + q[3] * r[0]};
}

}  // namespace rfa::nmpc
