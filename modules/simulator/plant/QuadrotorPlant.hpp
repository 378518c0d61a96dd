// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vehicle_model/RotorGeometry.hpp>
#include <vehicle_model/VehicleModel.hpp>

#include "Battery.hpp"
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

/// What a real 5-inch quadrotor does that the controller's model (Eqs. 1-6) leaves out. Nothing
/// of it acts unless `enabled` (SIM_UNCERTAINTY > 0): otherwise the plant is the model, exactly.
struct UnmodelledEffects {
	bool enabled{false};
	/// Rotor drag / blade flapping, F_i = -k_rd w_i v_inplane_i [N/(rad/s * m/s)]: four rotors at
	/// hover speed (1480 rad/s) add 0.2 kg/s of horizontal drag.
	double rotor_drag_n_s2_m{3.4e-5};
	/// Thrust lost to axial inflow, T_i = k_n w_i^2 - k_in w_i v_axial_i [N/(rad/s * m/s)]: a 2 m/s
	/// climb at hover speed loses 8 % of the thrust.
	double inflow_n_s2_m{7.6e-5};
	bool ground_effect{true};           ///< only where the plant has a ground
	double propeller_radius_m{0.0635};  ///< 5-inch propeller
	double gear_height_m{0.04};         ///< rotor plane above the ground when resting
	BatteryParams battery{};            ///< resistance 0: ideal supply, no top-speed limit
	double drive_efficiency{0.7};       ///< shaft power / battery power of motor and ESC
	double battery_reference_v{15.2};   ///< terminal voltage at which the vehicle's rpm_max holds

	bool valid() const
	{
		return rotor_drag_n_s2_m >= 0.0 && inflow_n_s2_m >= 0.0 && propeller_radius_m > 0.0 && gear_height_m >= 0.0
		       && battery.valid() && drive_efficiency > 0.0 && drive_efficiency <= 1.0 && battery_reference_v > 0.0;
	}
};

/// Cheeseman & Bennett 1955: T_IGE / T_OGE = 1 / (1 - (R / 4h)^2) at rotor height h above the
/// ground, h clamped at R / 2 (ratio 4/3) to stay off the singularity at h = R / 4.
double ground_effect_ratio(double height_m, double radius_m);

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
	UnmodelledEffects effects{};
};

/// The quadrotor of the paper's Eqs. (1)-(6) plus what the controller does not model: rotor
/// gyroscopic and reaction torques, ground contact, wind, rotor failures, an airframe that may
/// differ from the model (VehicleDeviation: mass, CoG, inertia, per-rotor coefficients) and, when
/// enabled, the UnmodelledEffects (rotor drag, inflow, ground effect, battery sag).
///
/// Integration: motors advance exactly over the step with the held setpoints, then the rigid
/// body takes one RK4 step with those rotor thrusts (quaternion renormalised); with the effects
/// enabled, each RK4 stage turns them into the rotor loads at its own state.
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

	/// The battery is stepped only with the effects enabled and a resistance > 0.
	bool battery_modelled() const { return _params.effects.enabled && _params.effects.battery.resistance_ohm > 0.0; }
	const Battery &battery() const { return _battery; }

	/// Per-rotor thrusts and the rotor drag in the body frame at `state`, from thrusts k_n w^2 and
	/// the motors' current speeds: what the UnmodelledEffects make of them (public for the tests).
	struct RotorLoads {
		Eigen::Vector4d thrusts_n;
		Eigen::Vector3d force_n;       ///< rotor drag, body frame
		Eigen::Vector3d torque_n_m;    ///< r_i x F_i, body frame
	};
	RotorLoads rotor_loads(const RigidBodyState &state, const Eigen::Vector4d &thrusts_n) const;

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
	Battery _battery;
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
