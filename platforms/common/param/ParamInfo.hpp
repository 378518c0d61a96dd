// SPDX-License-Identifier: MIT
#pragma once

#include <bit>
#include <cstdint>

enum class ParamType : uint8_t { int32, float32 };

/// A parameter value as 32 raw bits; its type comes from the ParamInfo it belongs to.
struct ParamValue {
	uint32_t bits;

	static constexpr ParamValue of_int(int32_t value) { return {std::bit_cast<uint32_t>(value)}; }
	static constexpr ParamValue of_float(float value) { return {std::bit_cast<uint32_t>(value)}; }
	constexpr int32_t as_int() const { return std::bit_cast<int32_t>(bits); }
	constexpr float as_float() const { return std::bit_cast<float>(bits); }
};

/// Declaration of one parameter, generated from a module's YAML file.
struct ParamInfo {
	const char *name;
	ParamType type;
	ParamValue default_value;
	ParamValue min;
	ParamValue max;
	const char *unit;
	const char *group;
	const char *description;
	bool reboot_required;
};
