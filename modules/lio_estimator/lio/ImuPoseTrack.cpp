// SPDX-License-Identifier: MIT
#include "ImuPoseTrack.hpp"

#include "So3.hpp"

namespace rfa::lio
{

bool ImuPoseTrack::add(const Segment &segment)
{
	if (_size == kCapacity || (_size > 0 && segment.time_us <= _segments[_size - 1].time_us)) {
		return false;
	}

	_segments[_size++] = segment;
	_cursor = 0;
	return true;
}

void ImuPoseTrack::set_end(uint64_t time_us, const Eigen::Matrix3d &attitude, const Eigen::Vector3d &position_m)
{
	_end_us = time_us;
	_end_attitude = attitude;
	_end_position_m = position_m;
}

Eigen::Vector3d ImuPoseTrack::to_end_frame(const Eigen::Vector3d &point, uint64_t time_us) const
{
	if (_size == 0 || time_us >= _end_us) {
		return point;
	}

	if (_cursor >= _size || _segments[_cursor].time_us > time_us) {
		_cursor = 0;
	}

	while (_cursor + 1 < _size && _segments[_cursor + 1].time_us <= time_us) {
		_cursor++;
	}

	const Segment &s = _segments[_cursor];
	const double tau = time_us >= s.time_us ? static_cast<double>(time_us - s.time_us) * 1e-6 : 0.0;
	const Eigen::Matrix3d attitude = s.attitude * so3_exp(s.rate_rad_s * tau);
	const Eigen::Vector3d position = s.position_m + s.velocity_m_s * tau + 0.5 * s.acceleration_m_s2 * tau * tau;
	return _end_attitude.transpose() * (attitude * point + position - _end_position_m);
}

}  // namespace rfa::lio
