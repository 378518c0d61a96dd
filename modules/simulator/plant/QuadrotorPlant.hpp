// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vehicle_model/RotorGeometry.hpp>
#include <vehicle_model/VehicleModel.hpp>

#include "Motor.hpp"
#include "VehicleDeviation.hpp"
#include "Wind.hpp"

namespace rfa::sim
{

/// Rigid-body state: world frame ENU (z up), body frame FLU, q body -> world.
struct RigidBodyState {
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
	Eigen::Vector3d angular_velocity_rad_s{Eigen::Vector3d::Zero()};
};

enum class ContactState { airborne, on_ground, crashed };

/// Why the vehicle crashed (DESIGN.md section 11).
enum class CrashReason { none, impact_speed, tilt, obstacle };

const char *to_string(CrashReason reason);

struct PlantParams {
	VehicleModel vehicle{};    ///< the airframe's model, what the controller and detector believe
	VehicleDeviation deviation{};  ///< how the flown airframe differs from it (default: not at all)
	MotorParams motor{};       ///< time constant, limits, k_n, kappa_t are taken from `vehicle`
	bool gyroscopic_effects{true};
	bool ground{true};
	double crash_speed_m_s{1.5};
	double crash_tilt_rad{70.0 * 3.14159265358979323846 / 180.0};
	double body_radius_m{0.15};   ///< sphere around the CoG used for obstacle contact
	double gravity_m_s2{9.80665};
};

/// The quadrotor of the paper's Eqs. (1)-(6) plus what the controller does not model: rotor
/// gyroscopic and reaction torques, ground contact, wind, rotor failures, and an airframe that
/// may differ from the model (VehicleDeviation: mass, CoG, inertia, per-rotor coefficients).
///
/// Integration: motors advance exactly over the step with the held setpoints, then the rigid
/// body takes one RK4 step with those rotor thrusts (quaternion renormalised).
class QuadrotorPlant
{
public:
	/// Obstacle test: true if a sphere (centre, radius) touches an obstacle at sim time t.
	using ObstacleContact = std::function<bool(const Eigen::Vector3d &centre_m, double radius_m, double time_s)>;

	explicit QuadrotorPlant(const PlantParams &params = {});

	void set_params(const PlantParams &params);
	const PlantParams &params() const { return _params; }
	/// The vehicle that flies: `vehicle` with `deviation` applied.
	const VehicleTruth &truth() const { return _truth; }

	void set_wind(const WindParams &wind, uint64_t seed) { _wind = Wind(wind, seed); }
	void set_obstacle_contact(ObstacleContact contact) { _obstacle_contact = std::move(contact); }

	/// Places the vehicle (e.g. resting on the ground at `state.position_m`).
	void reset(const RigidBodyState &state, bool on_ground);

	/// Advances by dt_s with rotor speed setpoints [rpm]; nothing moves once crashed.
	void step(double dt_s, const std::array<double, 4> &rpm_setpoints);

	const RigidBodyState &state() const { return _state; }
	/// World-frame acceleration of the CoG over the last step [m/s^2].
	const Eigen::Vector3d &acceleration_m_s2() const { return _acceleration_m_s2; }
	/// Body-frame angular acceleration over the last step [rad/s^2].
	const Eigen::Vector3d &angular_acceleration_rad_s2() const { return _angular_acceleration_rad_s2; }

	Motor &motor(int rotor) { return _motors[rotor]; }
	const Motor &motor(int rotor) const { return _motors[rotor]; }

	ContactState contact() const { return _contact; }
	CrashReason crash_reason() const { return _crash_reason; }
	double impact_speed_m_s() const { return _impact_speed_m_s; }
	/// What the last contact (touchdown, crash) did within one step, which the step's acceleration
	/// and rates do not show: what an IMU feels as the impact. `count` moves with each contact.
	struct ContactImpulse {
		uint32_t count{0};
		Eigen::Vector3d velocity_change_m_s{Eigen::Vector3d::Zero()};  ///< world frame
		Eigen::Vector3d rotation_rad{Eigen::Vector3d::Zero()};         ///< body frame, before to after
	};
	const ContactImpulse &last_contact() const { return _last_contact; }
	double time_s() const { return _time_s; }
	Eigen::Vector3d wind_m_s() const { return _wind.velocity_m_s(); }

	/// Time derivative for RK4 with fixed rotor thrusts; public for the derivative tests.
	struct Derivative {
		Eigen::Vector3d velocity;
		Eigen::Vector3d acceleration;
		Eigen::Vector4d attitude_rate;  // w, x, y, z
		Eigen::Vector3d angular_acceleration;
	};
	Derivative derivative(const RigidBodyState &state, const Eigen::Vector4d &thrusts_n,
			      const Eigen::Vector3d &rotor_momentum_body, const Eigen::Vector3d &reaction_torque_body) const;

private:
	void update_contact(const RigidBodyState &before);
	void rest_on_ground();
	/// Records the velocity and attitude change of a contact, from `velocity_m_s` and `attitude`.
	void record_contact(const Eigen::Vector3d &velocity_m_s, const Eigen::Quaterniond &attitude);

	PlantParams _params;
	VehicleTruth _truth{};
	RotorGeometry _geometry;
	Eigen::Matrix4d _effectiveness;
	Eigen::Vector3d _inertia_diag;
	std::array<Motor, 4> _motors;
	Wind _wind;
	ObstacleContact _obstacle_contact;

	RigidBodyState _state;
	Eigen::Vector3d _acceleration_m_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _angular_acceleration_rad_s2{Eigen::Vector3d::Zero()};
	ContactState _contact{ContactState::on_ground};
	CrashReason _crash_reason{CrashReason::none};
	double _impact_speed_m_s{0.0};
	ContactImpulse _last_contact{};
	double _time_s{0.0};
};

}  // namespace rfa::sim
