// SPDX-License-Identifier: MIT
#include "BandedSystem.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::planner
{

BandedSystem::BandedSystem(int max_size, int lower, int upper)
	: _max_size(std::max(1, max_size)), _lower(std::max(0, lower)), _upper(std::max(0, upper)), _width(_lower + _upper + 1)
{
	_band.resize(static_cast<size_t>(_max_size) * static_cast<size_t>(_width));
}

void BandedSystem::reset(int size)
{
	_size = std::clamp(size, 0, _max_size);
	std::fill(_band.begin(), _band.begin() + static_cast<std::ptrdiff_t>(_size) * _width, 0.0);
}

bool BandedSystem::factorise()
{
	const int n = _size;

	for (int k = 0; k < n; k++) {
		const double pivot = (*this)(k, k);

		if (pivot == 0.0 || !std::isfinite(pivot)) {
			return false;
		}

		for (int i = k + 1; i <= std::min(n - 1, k + _lower); i++) {
			double &l = (*this)(i, k);

			if (l == 0.0) {
				continue;
			}

			l /= pivot;

			for (int j = k + 1; j <= std::min(n - 1, k + _upper); j++) {
				(*this)(i, j) -= l * (*this)(k, j);
			}
		}
	}

	return true;
}

}  // namespace rfa::planner
