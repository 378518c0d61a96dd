// SPDX-License-Identifier: MIT
#include "GuidePath.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::planner
{

bool segment_free(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double step_m, BlockedQuery blocked)
{
	const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));

	for (int i = 1; i <= n; i++) {
		if (blocked(a + (b - a) * (static_cast<double>(i) / n))) {
			return false;
		}
	}

	return true;
}

size_t shorten_to_edges(std::span<const Eigen::Vector3d> samples, double step_m, double max_edge_m, BlockedQuery blocked,
			std::span<size_t> out)
{
	if (samples.empty() || out.empty()) {
		return 0;
	}

	size_t written = 0;
	size_t anchor = 0;
	out[written++] = 0;

	while (anchor + 1 < samples.size() && written < out.size()) {
		size_t next = anchor + 1;

		// The samples are a collision-checked path: each one's neighbour is always reachable. The
		// farthest free chord, not the first blocked one, ends the edge: a path bending round an
		// obstacle's corner sees past it again.
		size_t last = anchor + 1;

		while (last + 1 < samples.size() && (samples[last + 1] - samples[anchor]).norm() <= max_edge_m) {
			last++;
		}

		// From the farthest in reach down: the first free chord is the one kept.
		for (size_t j = last; j >= anchor + 2; j--) {
			if (segment_free(samples[anchor], samples[j], step_m, blocked)) {
				next = j;
				break;
			}
		}

		out[written++] = next;
		anchor = next;
	}

	return written;
}

}  // namespace rfa::planner
