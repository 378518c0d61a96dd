// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ParamInfo.hpp"

namespace rfa
{

/// Outcome of a parameter operation; `message` says what was wrong, for the shell.
struct ParamResult {
	bool ok{true};
	std::string message{};

	static ParamResult failure(std::string text) { return {false, std::move(text)}; }
};

/// Current and default values of a table of parameters. Reads are lock-free from any thread;
/// changes come from one thread at a time (the shell). Every change is validated first: a rejected
/// set, set-default or load changes nothing. After each successful change the listener is told
/// how many values changed.
class ParamStore
{
public:
	using ChangeListener = std::function<void(uint32_t changed_count)>;

	explicit ParamStore(std::span<const ParamInfo> table);

	size_t size() const { return _table.size(); }
	const ParamInfo &info(size_t index) const { return _table[index]; }

	/// Index of `name`, or -1.
	int find(std::string_view name) const;

	int32_t get_int(size_t index) const { return value(index).as_int(); }
	float get_float(size_t index) const { return value(index).as_float(); }
	ParamValue value(size_t index) const { return {_values[index].load(std::memory_order_acquire)}; }
	ParamValue default_value(size_t index) const { return {_defaults[index].load(std::memory_order_acquire)}; }
	bool is_default(size_t index) const { return value(index).bits == default_value(index).bits; }
	uint32_t custom_count() const;

	/// Parses `text` as the parameter's type and checks its range.
	ParamResult parse(size_t index, std::string_view text, ParamValue &out) const;

	ParamResult set(std::string_view name, std::string_view text);
	ParamResult set_value(size_t index, ParamValue value);

	/// Sets the default; a value still at its old default follows it.
	ParamResult set_default(std::string_view name, std::string_view text);

	/// Resets one parameter (by name) or, with an empty name, all of them to their defaults.
	ParamResult reset(std::string_view name);

	/// Writes every value that differs from its default as "NAME VALUE" lines.
	ParamResult save(const std::string &path) const;

	/// Reads a file written by save(). Any bad line rejects the whole file (FILE:LINE in the message).
	ParamResult load(const std::string &path);

	/// Formats a value of parameter `index` (floats round-trip exactly).
	std::string format(size_t index, ParamValue value) const;

	void set_change_listener(ChangeListener listener) { _listener = std::move(listener); }

private:
	void notify(uint32_t changed_count) const;

	std::span<const ParamInfo> _table;
	std::unique_ptr<std::atomic<uint32_t>[]> _values;
	std::unique_ptr<std::atomic<uint32_t>[]> _defaults;
	ChangeListener _listener;
};

}  // namespace rfa
