// SPDX-License-Identifier: MIT
#include "Wind.hpp"

#include <cmath>

namespace rfa::sim
{

void Wind::step(double dt_s)
{
	if (_params.gust_std_m_s <= 0.0) {
		return;
	}

	// Exact discretisation keeps the stationary standard deviation whatever the step.
	const double decay = std::exp(-dt_s / _params.gust_tau_s);
	const double drive = _params.gust_std_m_s * std::sqrt(1.0 - decay * decay);

	for (int axis = 0; axis < 3; axis++) {
		_gust_m_s[axis] = decay * _gust_m_s[axis] + drive * _random.normal();
	}
}

}  // namespace rfa::sim
