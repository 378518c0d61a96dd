// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include <string>

#include <filters/LowPassFilter2p.hpp>

namespace rfa::sensors
{

using filters::LowPassFilter2p;

struct ImuProcessorParams {
	double sample_rate_hz{333.333};
	double accel_cutoff_hz{60.0};
	double gyro_cutoff_hz{80.0};
	double angular_acceleration_cutoff_hz{30.0};
	double accel_limit_m_s2{16.0 * 9.80665};   ///< range of the sensor
	double gyro_limit_rad_s{35.0};             ///< 2000 deg/s
	uint64_t max_gap_us{50000};                ///< longer gaps restart the filters

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const
	{
		const auto fail = [reason](const char *why) {
			if (reason != nullptr) {
				*reason = why;
			}

			return false;
		};

		if (!LowPassFilter2p::valid(sample_rate_hz, accel_cutoff_hz) || !LowPassFilter2p::valid(sample_rate_hz, gyro_cutoff_hz)
		    || !LowPassFilter2p::valid(sample_rate_hz, angular_acceleration_cutoff_hz)) {
			return fail("every filter cutoff must be positive and below half the IMU rate");
		}

		if (!(accel_limit_m_s2 > 0 && gyro_limit_rad_s > 0)) {
			return fail("sensor ranges must be positive");
		}

		return true;
	}
};

/// Why a raw sample was refused.
enum class ImuReject { none, not_finite, out_of_range, not_newer };

struct ImuOutput {
	Eigen::Vector3d accel_m_s2;
	Eigen::Vector3d gyro_rad_s;
	Eigen::Vector3d angular_acceleration_rad_s2;
	double dt_s;
};

/// Raw IMU -> filtered accel and gyro, and the angular acceleration from the derivative of the
/// filtered gyro, low-passed again. Refused samples never reach the filters.
class ImuProcessor
{
public:
	explicit ImuProcessor(const ImuProcessorParams &params = {}) { configure(params); }

	/// Requires params.valid().
	void configure(const ImuProcessorParams &params);

	/// New cutoffs from the next sample on, the filters' state kept (no restart transient): for
	/// parameter changes in flight. Refused, changing nothing, when invalid or when the sample
	/// rate differs (the filters' history belongs to the old rate).
	bool set_params(const ImuProcessorParams &params, std::string *reason = nullptr);
	const ImuProcessorParams &params() const { return _params; }

	/// Processes one raw sample; on refusal returns the reason and leaves `out` and the state alone.
	ImuReject update(uint64_t timestamp_sample_us, const Eigen::Vector3d &accel_m_s2, const Eigen::Vector3d &gyro_rad_s,
			 ImuOutput &out);

	uint32_t rejected_count() const { return _rejected; }

private:
	ImuProcessorParams _params;
	LowPassFilter2p _accel_filter, _gyro_filter, _angular_acceleration_filter;
	Eigen::Vector3d _previous_gyro{Eigen::Vector3d::Zero()};
	uint64_t _last_sample_us{0};
	bool _initialised{false};
	uint32_t _rejected{0};
};

}  // namespace rfa::sensors
