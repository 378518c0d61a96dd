// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

/// Everything the bus, the logger and `listener` know about one topic. Generated from msg/*.msg.
struct orb_metadata {
	const char *o_name;             ///< topic name, e.g. "vehicle_odometry"
	const char *o_type;             ///< message type, e.g. "vehicle_odometry" for vehicle_odometry_groundtruth too
	const char *o_fields;           ///< ULog field string, "uint64_t timestamp;float[3] x;..."
	uint16_t o_size;                ///< sizeof the struct, a multiple of 8
	uint16_t o_size_no_padding;     ///< bytes without the trailing _padding field
	uint8_t o_queue;                ///< ring length, a power of two
	uint16_t o_id;                  ///< dense id, index into uORB::all_topics()
	void (*o_print)(const void *data, std::string &out);  ///< one "name: value" line per field
};

namespace uORB
{

/// Instances per topic (PublicationMulti): sensors of the same kind, e.g. four IMUs.
inline constexpr uint8_t kMaxInstances = 4;

/// Upper bound on the number of topics in one build (node table size).
inline constexpr uint16_t kMaxTopics = 256;

/// A topic bound to its message type, so that publishing the wrong struct does not compile.
template<typename T>
struct Topic {
	const orb_metadata *meta;
};

}  // namespace uORB
