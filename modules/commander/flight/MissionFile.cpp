// SPDX-License-Identifier: MIT
#include "MissionFile.hpp"

#include <cmath>

#include <text/DecimalNumber.hpp>

namespace rfa::commander
{

bool parse_mission(std::string_view text, std::vector<Eigen::Vector3d> &waypoints, std::string &error)
{
	waypoints.clear();
	size_t line_number = 0;

	while (!text.empty()) {
		const size_t end = text.find('\n');
		std::string_view line = text.substr(0, end);
		text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
		line_number++;
		line = line.substr(0, line.find('#'));

		std::vector<std::string> words;
		size_t at = 0;

		while (at < line.size()) {
			const size_t start = line.find_first_not_of(" \t\r", at);

			if (start == std::string_view::npos) {
				break;
			}

			const size_t stop = std::min(line.find_first_of(" \t\r", start), line.size());
			words.emplace_back(line.substr(start, stop - start));
			at = stop;
		}

		if (words.empty()) {
			continue;
		}

		Eigen::Vector3d p;
		const bool three = words.size() == 3 && parse_decimal(words[0], p.x()) && parse_decimal(words[1], p.y())
				   && parse_decimal(words[2], p.z()) && p.allFinite();

		if (!three) {
			error = "line " + std::to_string(line_number) + ": expected X Y Z (metres), got '" + std::string(line) + "'";
			waypoints.clear();
			return false;
		}

		if (waypoints.size() == kMaxMissionWaypoints) {
			error = "more than " + std::to_string(kMaxMissionWaypoints) + " waypoints";
			waypoints.clear();
			return false;
		}

		waypoints.push_back(p);
	}

	if (waypoints.empty()) {
		error = "no waypoint (one X Y Z per line)";
		return false;
	}

	return true;
}

}  // namespace rfa::commander
