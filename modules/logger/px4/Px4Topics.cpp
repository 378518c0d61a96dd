// SPDX-License-Identifier: MIT
#include "Px4Topics.hpp"

#include <cmath>
#include <limits>

#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/nmpc_status.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>

#include <trajectory/TrajectoryMessage.hpp>

#include "Px4Frames.hpp"

namespace rfa::logger::px4
{

namespace
{

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// PX4's enumerations (vehicle_status.msg, esc_status.msg, actuator_motors.msg).
constexpr uint8_t kPx4NavAutoMission = 3;
constexpr uint8_t kPx4NavAutoLoiter = 4;
constexpr uint8_t kPx4NavOffboard = 14;
constexpr uint8_t kPx4NavAutoTakeoff = 17;
constexpr uint8_t kPx4NavAutoLand = 18;
constexpr uint8_t kPx4ArmingDisarmed = 1;
constexpr uint8_t kPx4ArmingArmed = 2;
constexpr uint8_t kPx4VehicleRotaryWing = 1;
constexpr uint8_t kMavTypeQuadrotor = 2;
constexpr uint8_t kEscConnectionDshot = 6;
constexpr uint8_t kActuatorFunctionMotor1 = 101;
constexpr int kPx4Motors = 12;

Eigen::Vector3d vec(const float v[3]) { return {v[0], v[1], v[2]}; }

void put3(RecordWriter &r, const char *names[3], const Eigen::Vector3d &v)
{
	for (int i = 0; i < 3; i++) {
		r.field(names[i], static_cast<float>(v[i]));
	}
}

bool odometry_valid(const vehicle_odometry_s &m) { return m.valid; }

bool vehicle_attitude(RecordWriter &r, const void *source, const ViewContext &)
{
	const auto &m = *static_cast<const vehicle_odometry_s *>(source);
	const Eigen::Quaterniond q = ned_frd_from_enu_flu(Eigen::Quaterniond(m.q[0], m.q[1], m.q[2], m.q[3]));
	const float q_px4[4] = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
				static_cast<float>(q.z())};
	const float no_reset[4] = {1.0f, 0.0f, 0.0f, 0.0f};
	r.field("timestamp", m.timestamp);
	r.field("timestamp_sample", m.timestamp_sample);
	r.array("q", q_px4);
	r.array("delta_q_reset", no_reset);
	r.field("quat_reset_counter", uint8_t{0});
	r.padding("_padding0", 7);
	return true;
}

bool vehicle_angular_velocity(RecordWriter &r, const void *source, const ViewContext &)
{
	const auto &m = *static_cast<const vehicle_odometry_s *>(source);
	const Eigen::Vector3d w = frd_from_flu(vec(m.angular_velocity_rad_s));
	const float xyz[3] = {static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())};
	r.field("timestamp", m.timestamp);
	r.field("timestamp_sample", m.timestamp_sample);
	r.array("xyz", xyz);
	return true;
}

bool vehicle_local_position(RecordWriter &r, const void *source, const ViewContext &)
{
	const auto &m = *static_cast<const vehicle_odometry_s *>(source);
	const Eigen::Vector3d p = ned_from_enu(vec(m.position_m));
	const Eigen::Vector3d v = ned_from_enu(vec(m.velocity_m_s));
	const Eigen::Quaterniond q = ned_frd_from_enu_flu(Eigen::Quaterniond(m.q[0], m.q[1], m.q[2], m.q[3]));
	const double heading = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
	const bool valid = odometry_valid(m);
	static const char *position_names[3] = {"x", "y", "z"};
	static const char *velocity_names[3] = {"vx", "vy", "vz"};
	r.field("timestamp", m.timestamp);
	r.field("timestamp_sample", m.timestamp_sample);
	r.field("xy_valid", valid);
	r.field("z_valid", valid);
	r.field("v_xy_valid", valid);
	r.field("v_z_valid", valid);
	put3(r, position_names, p);
	put3(r, velocity_names, v);
	r.field("heading", static_cast<float>(heading));
	r.field("heading_good_for_control", valid);
	r.field("xy_global", false);
	r.field("z_global", false);
	// One standard deviation of the estimate, horizontal and vertical [m], [m/s].
	r.field("eph", static_cast<float>(std::sqrt(std::max(0.0f, m.position_variance_m2[0] + m.position_variance_m2[1]))));
	r.field("epv", static_cast<float>(std::sqrt(std::max(0.0f, m.position_variance_m2[2]))));
	r.field("evh", static_cast<float>(std::sqrt(std::max(0.0f, m.velocity_variance_m2_s2[0] + m.velocity_variance_m2_s2[1]))));
	r.field("evv", static_cast<float>(std::sqrt(std::max(0.0f, m.velocity_variance_m2_s2[2]))));
	r.field("dead_reckoning", false);
	return true;
}

// At the control rate: one setpoint per NMPC tick, the trajectory it flew evaluated at that tick.
bool trajectory_setpoint(RecordWriter &r, const void *source, const ViewContext &context)
{
	const auto &m = *static_cast<const nmpc_status_s *>(source);
	trajectory::PolynomialTrajectory t;
	const bool known = context.trajectory != nullptr && trajectory::from_message(*context.trajectory, t);
	const trajectory::FlatState s = known ? t.evaluate(m.timestamp) : trajectory::FlatState{};
	const float unknown = known ? 1.0f : kNan;  // PX4: NaN for a setpoint not given
	auto put = [&](const char *name, const Eigen::Vector3d &enu) {
		const Eigen::Vector3d ned = ned_from_enu(enu);
		const float values[3] = {static_cast<float>(ned.x()) * unknown, static_cast<float>(ned.y()) * unknown,
					 static_cast<float>(ned.z()) * unknown};
		r.array(name, values);
	};
	r.field("timestamp", m.timestamp);
	put("position", s.position);
	put("velocity", s.velocity);
	put("acceleration", s.acceleration);
	put("jerk", s.jerk);
	r.field("yaw", known ? static_cast<float>(heading_from_enu_yaw(t.yaw_rad)) : kNan);
	r.field("yawspeed", known ? 0.0f : kNan);  // one yaw per trajectory
	return known || r.describing();
}

bool actuator_motors(RecordWriter &r, const void *source, const ViewContext &context)
{
	const auto &m = *static_cast<const actuator_motors_s *>(source);
	// PX4's control: each motor's thrust over its maximum, NaN for a motor not there.
	float control[kPx4Motors];

	for (int i = 0; i < kPx4Motors; i++) {
		control[i] = i < 4 ? static_cast<float>(m.thrust_setpoint_n[i] / context.rotor_thrust_max_n) : kNan;
	}

	r.field("timestamp", m.timestamp);
	r.field("timestamp_sample", m.timestamp_sample);
	r.field("reversible_flags", uint16_t{0});
	r.array("control", control);
	r.array("rpm_setpoint", m.rpm_setpoint);
	r.array("thrust_setpoint_n", m.thrust_setpoint_n);
	return true;
}

void esc_report(RecordWriter &r, const esc_status_s &m, size_t i)
{
	r.field("timestamp", m.timestamp_sample[i]);
	r.field("esc_errorcount", m.frame_error_count[i]);
	r.field("esc_rpm", static_cast<int32_t>(std::lround(m.rpm[i])));
	r.field("esc_address", static_cast<uint8_t>(i));
	r.field("actuator_function", static_cast<uint8_t>(kActuatorFunctionMotor1 + i));
	r.padding("_padding0", 2);
}

bool esc_status(RecordWriter &r, const void *source, const ViewContext &)
{
	const auto &m = *static_cast<const esc_status_s *>(source);
	r.field("timestamp", m.timestamp);
	r.field("esc_count", m.esc_count);
	r.field("esc_connectiontype", kEscConnectionDshot);
	r.field("esc_online_flags", m.online_mask);
	r.padding("_padding0", 5);
	r.nested("esc_report", "esc", 4, [&](RecordWriter &w, size_t i) { esc_report(w, m, i); });
	r.array("timestamp_sample", m.timestamp_sample);
	r.array("rpm", m.rpm);
	r.array("frame_error_count", m.frame_error_count);
	r.field("online_mask", m.online_mask);
	return true;
}

bool vehicle_status(RecordWriter &r, const void *source, const ViewContext &)
{
	const auto &m = *static_cast<const vehicle_status_s *>(source);
	r.field("timestamp", m.timestamp);
	r.field("armed_time", m.armed_time_us);
	r.field("nav_state", px4_nav_state(m.nav_state));
	r.field("arming_state", px4_arming_state(m.arming_state));
	r.field("failsafe", m.failsafe);
	r.field("vehicle_type", kPx4VehicleRotaryWing);
	r.field("system_type", kMavTypeQuadrotor);
	// Ours, where PX4's names mean something else.
	r.field("rfa_nav_state", m.nav_state);
	r.field("rfa_arming_state", m.arming_state);
	r.field("armed_time_us", m.armed_time_us);
	r.field("flight_phase", m.flight_phase);
	r.field("disarm_reason", m.disarm_reason);
	return true;
}

void describe_esc_report(RecordWriter &r)
{
	esc_report(r, esc_status_s{}, 0);
}

constexpr View kViews[] = {
	{"vehicle_odometry", "vehicle_attitude", false, vehicle_attitude},
	{"vehicle_odometry", "vehicle_angular_velocity", false, vehicle_angular_velocity},
	{"vehicle_odometry", "vehicle_local_position", false, vehicle_local_position},
	{"nmpc_status", "trajectory_setpoint", false, trajectory_setpoint},
	{"actuator_motors", "actuator_motors", true, actuator_motors},
	{"esc_status", "esc_status", true, esc_status},
	{"vehicle_status", "vehicle_status", true, vehicle_status},
};

constexpr NestedFormat kNested[] = {{"esc_report", describe_esc_report}};

}  // namespace

std::span<const View> views() { return kViews; }
std::span<const NestedFormat> nested_formats() { return kNested; }

uint8_t px4_nav_state(uint8_t nav_state)
{
	switch (nav_state) {
	case vehicle_status_s::NAV_STATE_TAKEOFF: return kPx4NavAutoTakeoff;

	case vehicle_status_s::NAV_STATE_LAND: return kPx4NavAutoLand;

	case vehicle_status_s::NAV_STATE_MISSION: return kPx4NavAutoMission;

	case vehicle_status_s::NAV_STATE_TRAJECTORY: return kPx4NavOffboard;  // a trajectory given from outside

	default: return kPx4NavAutoLoiter;  // idle, hold, goto: PX4 holds and repositions in loiter
	}
}

uint8_t px4_arming_state(uint8_t arming_state)
{
	return arming_state == vehicle_status_s::ARMING_STATE_ARMED ? kPx4ArmingArmed : kPx4ArmingDisarmed;
}

}  // namespace rfa::logger::px4
