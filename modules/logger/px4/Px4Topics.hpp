// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <uORB/topics/trajectory.hpp>

#include "RecordWriter.hpp"

namespace rfa::logger::px4
{

/// What a conversion needs besides its source message.
struct ViewContext {
	double rotor_thrust_max_n{8.81};          ///< VEH_KN VEH_RPM_MAX^2: actuator_motors' control 1
	const trajectory_s *trajectory{nullptr};  ///< the latest trajectory, for trajectory_setpoint
};

/// One PX4 topic in our logs, derived from one of ours, so that tools made for PX4's logs (Flight
/// Review, PlotJuggler layouts, pyulog scripts) find what they look for: PX4's topic and field
/// names, frames (NED, FRD) and units. A view that `replaces_source` is logged under our topic's
/// own name in its place and holds our fields too (actuator_motors, esc_status and vehicle_status
/// are PX4's names as well); the others are logged beside their source, instance 0 only.
struct View {
	const char *source;  ///< our topic
	const char *name;    ///< the logged topic (PX4's name)
	bool replaces_source;
	/// Writes one sample's fields from `source` (a message of the source topic); false: this
	/// sample has none. Describing (RecordWriter on a field string) writes every field, true.
	bool (*write)(RecordWriter &record, const void *source, const ViewContext &context);
};

std::span<const View> views();

/// The nested formats the views use: esc_report (esc_status.esc[]).
struct NestedFormat {
	const char *name;
	void (*describe)(RecordWriter &record);
};
std::span<const NestedFormat> nested_formats();

/// PX4's vehicle_status.nav_state and arming_state for ours.
uint8_t px4_nav_state(uint8_t nav_state);
uint8_t px4_arming_state(uint8_t arming_state);

}  // namespace rfa::logger::px4
