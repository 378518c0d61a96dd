// SPDX-License-Identifier: MIT
#include "PoseHistory.hpp"

namespace rfa::planner
{

bool PoseHistory::add(const Pose &pose)
{
	if (!pose.position_m.allFinite() || !pose.attitude.coeffs().allFinite() || pose.attitude.norm() < 0.5
	    || (_count > 0 && pose.time_us < get(_count - 1).time_us)) {
		return false;
	}

	if (_count == kCapacity) {
		_first = (_first + 1) % kCapacity;
		_count--;
	}

	Pose &slot = _poses[(_first + _count) % kCapacity];
	slot = pose;
	slot.attitude.normalize();
	_count++;
	return true;
}

bool PoseHistory::at(uint64_t time_us, Pose &out, uint64_t max_extrapolation_us) const
{
	if (_count == 0) {
		return false;
	}

	const Pose &oldest = get(0);
	const Pose &newest = get(_count - 1);

	if (time_us >= newest.time_us || time_us <= oldest.time_us) {
		const Pose &end = time_us >= newest.time_us ? newest : oldest;
		const uint64_t gap = time_us >= end.time_us ? time_us - end.time_us : end.time_us - time_us;
		out = end;
		out.time_us = time_us;
		return gap <= max_extrapolation_us;
	}

	// Binary search for the first pose after time_us.
	size_t lo = 0, hi = _count - 1;

	while (hi - lo > 1) {
		const size_t mid = (lo + hi) / 2;
		(get(mid).time_us <= time_us ? lo : hi) = mid;
	}

	const Pose &a = get(lo);
	const Pose &b = get(hi);
	const double s = static_cast<double>(time_us - a.time_us) / static_cast<double>(b.time_us - a.time_us);
	out.time_us = time_us;
	out.position_m = a.position_m + s * (b.position_m - a.position_m);
	out.attitude = a.attitude.slerp(s, b.attitude);
	return true;
}

}  // namespace rfa::planner
