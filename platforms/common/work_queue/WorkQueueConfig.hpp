// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

/// A named work queue. On a real-time board each queue is one thread with this priority
/// (higher runs first); in lockstep the same priority orders the queues (see Scheduler).
struct wq_config_t {
	const char *name;
	int8_t priority;
};

namespace wq_configurations
{
inline constexpr wq_config_t rate_ctrl{"wq:rate_ctrl", 60};                    // 200 Hz NMPC, ESC output
inline constexpr wq_config_t hp_default{"wq:hp_default", 50};                  // sensors, failure detection
inline constexpr wq_config_t nav_and_controllers{"wq:nav_and_controllers", 40}; // commander, trajectory
inline constexpr wq_config_t lio{"wq:lio", 30};                                // LiDAR-inertial odometry
inline constexpr wq_config_t planner{"wq:planner", 20};                        // mapping and planning
inline constexpr wq_config_t logger{"wq:logger", 10};
inline constexpr wq_config_t lp_default{"wq:lp_default", 0};
}  // namespace wq_configurations
