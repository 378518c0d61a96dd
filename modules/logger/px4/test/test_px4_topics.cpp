// SPDX-License-Identifier: MIT
// PX4's topics from ours: the frame turns against their rotation matrices, and every view's
// field string against the bytes it writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/nmpc_status.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>

#include <px4/Px4Frames.hpp>
#include <px4/Px4Topics.hpp>
#include <trajectory/TrajectoryMessage.hpp>

namespace
{

using namespace rfa::logger::px4;

const View &view(const char *name)
{
	for (const View &v : views()) {
		if (std::string(v.name) == name) {
			return v;
		}
	}

	throw std::runtime_error(name);
}

// Bytes per ULog type, to size a field string.
size_t field_bytes(const std::string &fields)
{
	size_t total = 0;
	size_t start = 0;

	while (start < fields.size()) {
		const size_t end = fields.find(';', start);
		const std::string field = fields.substr(start, end - start);
		const std::string type = field.substr(0, field.find_first_of("[ "));
		size_t count = 1;

		if (field.find('[') < field.find(' ')) {
			count = std::stoul(field.substr(field.find('[') + 1));
		}

		size_t each = 0;

		if (type == "uint64_t" || type == "double") {
			each = 8;

		} else if (type == "uint32_t" || type == "int32_t" || type == "float") {
			each = 4;

		} else if (type == "uint16_t") {
			each = 2;

		} else if (type == "uint8_t" || type == "int8_t" || type == "bool") {
			each = 1;

		} else {
			std::string nested_fields;
			RecordWriter nested(nested_fields);

			for (const NestedFormat &n : nested_formats()) {
				if (type == n.name) {
					n.describe(nested);
				}
			}

			each = field_bytes(nested_fields);
			EXPECT_GT(each, 0u) << "unknown type " << type;
		}

		total += each * count;
		start = end + 1;
	}

	return total;
}

// Offset of a top-level field in a described format (nested types sized as above).
size_t offset_of(const std::string &fields, const std::string &name)
{
	const size_t at = fields.find(" " + name + ";");
	const size_t begin = fields.rfind(';', at);
	return field_bytes(fields.substr(0, begin == std::string::npos ? 0 : begin + 1));
}

template<typename T>
T read(const uint8_t *bytes, size_t offset)
{
	T value;
	std::memcpy(&value, bytes + offset, sizeof(T));
	return value;
}

TEST(Px4Frames, TurnsMatchTheirRotationMatrices)
{
	Eigen::Matrix3d ned_enu;
	ned_enu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
	const Eigen::Matrix3d frd_flu = Eigen::Vector3d(1, -1, -1).asDiagonal();
	const Eigen::Vector3d v(1.0, 2.0, 3.0);
	EXPECT_TRUE(ned_from_enu(v).isApprox(ned_enu * v));
	EXPECT_TRUE(frd_from_flu(v).isApprox(frd_flu * v));

	for (const Eigen::Quaterniond &q : {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized())),
					 Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()))}) {
		const Eigen::Matrix3d expected = ned_enu * q.toRotationMatrix() * frd_flu.transpose();
		EXPECT_TRUE(ned_frd_from_enu_flu(q).toRotationMatrix().isApprox(expected, 1e-12));
	}
}

TEST(Px4Frames, FacingEastIsAHeadingOfAQuarterTurn)
{
	EXPECT_NEAR(heading_from_enu_yaw(0.0), M_PI_2, 1e-12);           // x east
	EXPECT_NEAR(heading_from_enu_yaw(M_PI_2), 0.0, 1e-12);           // north
	EXPECT_NEAR(std::abs(heading_from_enu_yaw(-M_PI_2)), M_PI, 1e-12);  // south
}

TEST(Px4Topics, EveryFieldStringDescribesTheBytesWritten)
{
	alignas(8) uint8_t source[4096] = {};
	alignas(8) uint8_t out[4096];
	const trajectory_s none{};

	for (const View &v : views()) {
		std::string fields;
		RecordWriter described(fields);
		ViewContext context;
		context.trajectory = &none;
		ASSERT_TRUE(v.write(described, source, context)) << v.name;
		EXPECT_EQ(field_bytes(fields), described.size()) << v.name << ": " << fields;
		EXPECT_EQ(fields.rfind("uint64_t timestamp;", 0), 0u) << v.name << ": timestamp first, as PX4's readers expect";

		RecordWriter written(out, sizeof(out));
		v.write(written, source, context);
		EXPECT_TRUE(written.fits());
		EXPECT_LE(written.size(), described.size()) << v.name;
	}
}

TEST(Px4Topics, LocalPositionIsNedAndAttitudeFrdToNed)
{
	vehicle_odometry_s m{};
	m.timestamp = 123;
	m.valid = true;
	m.position_m[0] = 1.0f;   // east
	m.position_m[1] = 2.0f;   // north
	m.position_m[2] = 3.0f;   // up
	m.velocity_m_s[2] = 0.5f;  // climbing
	const Eigen::Quaterniond facing_north(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()));
	m.q[0] = static_cast<float>(facing_north.w());
	m.q[3] = static_cast<float>(facing_north.z());
	const ViewContext context;

	std::string fields;
	RecordWriter describe(fields);
	view("vehicle_local_position").write(describe, &m, context);
	uint8_t out[512];
	RecordWriter record(out, sizeof(out));
	ASSERT_TRUE(view("vehicle_local_position").write(record, &m, context));
	EXPECT_FLOAT_EQ(read<float>(out, offset_of(fields, "x")), 2.0f);
	EXPECT_FLOAT_EQ(read<float>(out, offset_of(fields, "y")), 1.0f);
	EXPECT_FLOAT_EQ(read<float>(out, offset_of(fields, "z")), -3.0f);
	EXPECT_FLOAT_EQ(read<float>(out, offset_of(fields, "vz")), -0.5f);
	EXPECT_NEAR(read<float>(out, offset_of(fields, "heading")), 0.0f, 1e-6) << "facing north";
	EXPECT_TRUE(read<bool>(out, offset_of(fields, "xy_valid")));

	std::string attitude_fields;
	RecordWriter describe_attitude(attitude_fields);
	view("vehicle_attitude").write(describe_attitude, &m, context);
	RecordWriter attitude(out, sizeof(out));
	ASSERT_TRUE(view("vehicle_attitude").write(attitude, &m, context));
	const size_t q = offset_of(attitude_fields, "q");
	EXPECT_NEAR(std::abs(read<float>(out, q)), 1.0f, 1e-6) << "facing north, level: PX4's identity";
}

TEST(Px4Topics, EscStatusHoldsPx4sReportsAndOurFields)
{
	esc_status_s m{};
	m.timestamp = 1000;
	m.esc_count = 4;
	m.online_mask = 0xF;

	for (int i = 0; i < 4; i++) {
		m.rpm[i] = 20000.4f + 1000.0f * static_cast<float>(i);
		m.timestamp_sample[i] = 990 + static_cast<uint64_t>(i);
	}

	std::string fields;
	RecordWriter describe(fields);
	view("esc_status").write(describe, &m, ViewContext{});
	EXPECT_NE(fields.find("esc_report[4] esc;"), std::string::npos);
	EXPECT_NE(fields.find("float[4] rpm;"), std::string::npos) << "ours stay";
	std::string report;
	RecordWriter report_fields(report);
	nested_formats()[0].describe(report_fields);
	EXPECT_EQ(report.rfind("uint64_t timestamp;uint32_t esc_errorcount;int32_t esc_rpm;", 0), 0u) << report;

	uint8_t out[512];
	RecordWriter record(out, sizeof(out));
	view("esc_status").write(record, &m, ViewContext{});
	const size_t esc = offset_of(fields, "esc");
	const size_t each = field_bytes(report);
	const size_t rpm = offset_of(report, "esc_rpm");

	for (size_t i = 0; i < 4; i++) {
		EXPECT_EQ(read<int32_t>(out, esc + i * each + rpm), 20000 + 1000 * static_cast<int32_t>(i));
	}
}

TEST(Px4Topics, StatusInPx4sEnumerations)
{
	EXPECT_EQ(px4_arming_state(vehicle_status_s::ARMING_STATE_ARMED), 2);
	EXPECT_EQ(px4_arming_state(vehicle_status_s::ARMING_STATE_DISARMED), 1);
	EXPECT_EQ(px4_nav_state(vehicle_status_s::NAV_STATE_TAKEOFF), 17);
	EXPECT_EQ(px4_nav_state(vehicle_status_s::NAV_STATE_LAND), 18);
	EXPECT_EQ(px4_nav_state(vehicle_status_s::NAV_STATE_HOLD), 4);
	EXPECT_EQ(px4_nav_state(vehicle_status_s::NAV_STATE_MISSION), 3);
	EXPECT_EQ(px4_nav_state(vehicle_status_s::NAV_STATE_TRAJECTORY), 14);
}

TEST(Px4Topics, TrajectorySetpointEvaluatesTheTrajectoryAtTheTick)
{
	rfa::trajectory::PolynomialTrajectory t;
	t.start_us = 1000000;
	t.piece_count = 1;
	t.duration_s[0] = 10.0;
	t.coefficients[0][0][0] = 1.0;  // east 1 m + 2 m/s
	t.coefficients[0][0][1] = 2.0;
	t.coefficients[0][2][0] = 1.5;  // 1.5 m up
	t.yaw_rad = 0.0;
	const trajectory_s message = rfa::trajectory::to_message(t, 0);
	ViewContext context;
	context.trajectory = &message;
	nmpc_status_s tick{};
	tick.timestamp = 1500000;  // 0.5 s in

	std::string fields;
	RecordWriter describe(fields);
	view("trajectory_setpoint").write(describe, &tick, context);
	uint8_t out[256];
	RecordWriter record(out, sizeof(out));
	ASSERT_TRUE(view("trajectory_setpoint").write(record, &tick, context));
	const size_t position = offset_of(fields, "position");
	EXPECT_FLOAT_EQ(read<float>(out, position + 4), 2.0f) << "east, NED y";
	EXPECT_FLOAT_EQ(read<float>(out, position + 8), -1.5f) << "down";
	EXPECT_FLOAT_EQ(read<float>(out, offset_of(fields, "velocity") + 4), 2.0f);
	EXPECT_NEAR(read<float>(out, offset_of(fields, "yaw")), M_PI_2, 1e-6);

	const trajectory_s none{};
	context.trajectory = &none;
	RecordWriter nothing(out, sizeof(out));
	EXPECT_FALSE(view("trajectory_setpoint").write(nothing, &tick, context)) << "no setpoint without a trajectory";
}

}  // namespace
