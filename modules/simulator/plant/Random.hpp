// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdint>

namespace rfa::sim
{

/// xoshiro256** seeded by SplitMix64, with Box-Muller normals: the same sequence for a seed on
/// every platform and standard library (std::normal_distribution is implementation-defined).
class Random
{
public:
	explicit Random(uint64_t seed = 1) { reseed(seed); }

	void reseed(uint64_t seed)
	{
		for (uint64_t &s : _state) {
			seed += 0x9E3779B97F4A7C15ull;
			uint64_t z = seed;
			z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
			z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
			s = z ^ (z >> 31);
		}

		_has_spare = false;
	}

	uint64_t next()
	{
		const uint64_t result = rotl(_state[1] * 5, 7) * 9;
		const uint64_t t = _state[1] << 17;
		_state[2] ^= _state[0];
		_state[3] ^= _state[1];
		_state[1] ^= _state[2];
		_state[0] ^= _state[3];
		_state[2] ^= t;
		_state[3] = rotl(_state[3], 45);
		return result;
	}

	/// Uniform in [0, 1).
	double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

	double uniform(double low, double high) { return low + (high - low) * uniform(); }

	/// Standard normal.
	double normal()
	{
		if (_has_spare) {
			_has_spare = false;
			return _spare;
		}

		double u = 0.0;

		while (u <= 0.0) {
			u = uniform();
		}

		const double radius = std::sqrt(-2.0 * std::log(u));
		const double angle = 2.0 * M_PI * uniform();
		_spare = radius * std::sin(angle);
		_has_spare = true;
		return radius * std::cos(angle);
	}

private:
	static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

	uint64_t _state[4] {};
	double _spare{0.0};
	bool _has_spare{false};
};

}  // namespace rfa::sim
