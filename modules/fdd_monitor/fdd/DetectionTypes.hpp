// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace rfa::fdd
{

enum class RotorState : uint8_t { ok, motor_failed, propeller_failed, degraded, esc_offline };
enum class Detector : uint8_t { none, motor_index, propeller_observer, takeoff, oracle, motor_response, fixed_time_observer };
enum class FlightPhase : uint8_t { landed, takeoff, flying, landing };

const char *to_string(RotorState state);
const char *to_string(Detector detector);

/// What the detector reads at each update (all from the bus; body frame FLU, world ENU).
struct DetectorInput {
	uint64_t time_us{0};         ///< this update's instant: detection times and confirmation windows
	uint64_t sample_time_us{0};  ///< the newest IMU sample's stamp, carried to the published result
	bool armed{false};
	FlightPhase phase{FlightPhase::landed};
	Eigen::Vector4d command_rpm{Eigen::Vector4d::Zero()};
	Eigen::Vector4d command_thrust_n{Eigen::Vector4d::Zero()};  ///< what the controller asked of each rotor
	Eigen::Vector4d measured_rpm{Eigen::Vector4d::Zero()};  ///< "stopped" telemetry arrives as 0
	uint8_t esc_online_mask{0x0F};
	Eigen::Vector3d specific_force_m_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d angular_acceleration_rad_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d angular_velocity_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector4d attitude{1.0, 0.0, 0.0, 0.0};  ///< body to world, w x y z
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};  ///< world frame
	double position_z_m{0.0};  ///< world frame, up
};

struct RotorReport {
	RotorState state{RotorState::ok};
	Detector detector{Detector::none};
	uint64_t detection_time_us{0};
	double motor_index{1.0};     ///< M_i: measured over expected speed (the command through the motor lag)
	double propeller_index{0.0}; ///< P_i
	double thrust_loss{0.0};     ///< estimated lost fraction, 0..1
};

/// What the fdd module runs: the composite detector, or a baseline for the FTC benchmark.
class RotorFailureDetector
{
public:
	virtual ~RotorFailureDetector() = default;

	virtual void reset() = 0;
	/// One sample at the configured rate. Returns false, counts it and changes nothing if an input
	/// is not finite.
	virtual bool update(const DetectorInput &input) = 0;
	virtual const std::array<RotorReport, 4> &rotors() const = 0;
	/// The first rotor found failed (motor or propeller), -1 for none.
	virtual int failed_rotor() const = 0;
	virtual uint32_t rejected_samples() const = 0;

	/// True once after an update that latched a new detection.
	bool take_new_detection()
	{
		const bool fresh = _new_detection;
		_new_detection = false;
		return fresh;
	}

protected:
	bool _new_detection{false};
};

}  // namespace rfa::fdd
