// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "Random.hpp"

namespace rfa::sim
{

/// Wind in the world frame: a constant mean plus gusts, each axis a first-order Gauss-Markov
/// process with standard deviation gust_std_m_s and correlation time gust_tau_s. Off by default.
struct WindParams {
	Eigen::Vector3d mean_m_s{0.0, 0.0, 0.0};
	double gust_std_m_s{0.0};
	double gust_tau_s{2.0};
};

class Wind
{
public:
	explicit Wind(const WindParams &params = {}, uint64_t seed = 1) : _params(params), _random(seed) {}

	void step(double dt_s);
	Eigen::Vector3d velocity_m_s() const { return _params.mean_m_s + _gust_m_s; }

private:
	WindParams _params;
	Random _random;
	Eigen::Vector3d _gust_m_s{0.0, 0.0, 0.0};
};

}  // namespace rfa::sim
