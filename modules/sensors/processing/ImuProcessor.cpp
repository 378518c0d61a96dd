// SPDX-License-Identifier: MIT
#include "ImuProcessor.hpp"

namespace rfa::sensors
{

void ImuProcessor::configure(const ImuProcessorParams &params)
{
	_params = params;
	_accel_filter.configure(params.sample_rate_hz, params.accel_cutoff_hz);
	_gyro_filter.configure(params.sample_rate_hz, params.gyro_cutoff_hz);
	_angular_acceleration_filter.configure(params.sample_rate_hz, params.angular_acceleration_cutoff_hz);
	_initialised = false;
}

bool ImuProcessor::set_params(const ImuProcessorParams &params, std::string *reason)
{
	if (!params.valid(reason)) {
		return false;
	}

	if (params.sample_rate_hz != _params.sample_rate_hz) {
		if (reason != nullptr) {
			*reason = "the IMU rate changes only at configure (start)";
		}

		return false;
	}

	_params = params;
	_accel_filter.change_cutoff(params.sample_rate_hz, params.accel_cutoff_hz);
	_gyro_filter.change_cutoff(params.sample_rate_hz, params.gyro_cutoff_hz);
	_angular_acceleration_filter.change_cutoff(params.sample_rate_hz, params.angular_acceleration_cutoff_hz);
	return true;
}

ImuReject ImuProcessor::update(uint64_t timestamp_sample_us, const Eigen::Vector3d &accel, const Eigen::Vector3d &gyro,
			       ImuOutput &out)
{
	ImuReject reject = ImuReject::none;

	if (!accel.allFinite() || !gyro.allFinite()) {
		reject = ImuReject::not_finite;

	} else if (accel.cwiseAbs().maxCoeff() > _params.accel_limit_m_s2 || gyro.cwiseAbs().maxCoeff() > _params.gyro_limit_rad_s) {
		reject = ImuReject::out_of_range;

	} else if (_initialised && timestamp_sample_us <= _last_sample_us) {
		reject = ImuReject::not_newer;
	}

	if (reject != ImuReject::none) {
		_rejected++;
		return reject;
	}

	const uint64_t gap_us = timestamp_sample_us - _last_sample_us;

	if (!_initialised || gap_us > _params.max_gap_us) {
		_accel_filter.reset(accel);
		_gyro_filter.reset(gyro);
		_angular_acceleration_filter.reset(Eigen::Vector3d::Zero());
		_previous_gyro = gyro;
		_last_sample_us = timestamp_sample_us;
		_initialised = true;
		out = {accel, gyro, Eigen::Vector3d::Zero(), 1.0 / _params.sample_rate_hz};
		return ImuReject::none;
	}

	const double dt_s = gap_us * 1e-6;
	out.accel_m_s2 = _accel_filter.apply(accel);
	out.gyro_rad_s = _gyro_filter.apply(gyro);
	out.angular_acceleration_rad_s2 = _angular_acceleration_filter.apply((out.gyro_rad_s - _previous_gyro) / dt_s);
	out.dt_s = dt_s;
	_previous_gyro = out.gyro_rad_s;
	_last_sample_us = timestamp_sample_us;
	return ImuReject::none;
}

}  // namespace rfa::sensors
