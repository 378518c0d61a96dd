// SPDX-License-Identifier: MIT
#include "ParamStore.hpp"

#include <sys/stat.h>

#include <text/DecimalNumber.hpp>

#include <file/RegularFile.hpp>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace rfa
{

ParamStore::ParamStore(std::span<const ParamInfo> table) :
	_table(table),
	_values(new std::atomic<uint32_t>[table.size()]),
	_defaults(new std::atomic<uint32_t>[table.size()])
{
	for (size_t i = 0; i < table.size(); i++) {
		_values[i].store(table[i].default_value.bits, std::memory_order_relaxed);
		_defaults[i].store(table[i].default_value.bits, std::memory_order_relaxed);
	}
}

int ParamStore::find(std::string_view name) const
{
	// The table is sorted by name.
	size_t low = 0;
	size_t high = _table.size();

	while (low < high) {
		const size_t mid = (low + high) / 2;
		const int order = name.compare(_table[mid].name);

		if (order == 0) {
			return static_cast<int>(mid);
		}

		if (order < 0) {
			high = mid;

		} else {
			low = mid + 1;
		}
	}

	return -1;
}

uint32_t ParamStore::custom_count() const
{
	uint32_t count = 0;

	for (size_t i = 0; i < _table.size(); i++) {
		count += is_default(i) ? 0 : 1;
	}

	return count;
}

std::string ParamStore::format(size_t index, ParamValue value) const
{
	// Shortest text that parses back to the same value: 0.48, not 0.479999989.
	char buf[32];
	const auto [end, error] = _table[index].type == ParamType::int32
				  ? std::to_chars(buf, buf + sizeof(buf), value.as_int())
				  : std::to_chars(buf, buf + sizeof(buf), value.as_float());
	return error == std::errc() ? std::string(buf, end) : std::string("?");
}

ParamResult ParamStore::parse(size_t index, std::string_view text, ParamValue &out) const
{
	const ParamInfo &p = _table[index];
	const std::string value(text);

	if (value.empty()) {
		return ParamResult::failure(std::string(p.name) + ": empty value");
	}

	if (p.type == ParamType::int32) {
		int32_t parsed = 0;
		const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);

		if (error == std::errc::result_out_of_range) {
			return ParamResult::failure(std::string(p.name) + ": '" + value + "' does not fit an int32");
		}

		if (error != std::errc() || end != value.data() + value.size()) {
			return ParamResult::failure(std::string(p.name) + " is an int32: '" + value + "' is not an integer");
		}

		if (parsed < p.min.as_int() || parsed > p.max.as_int()) {
			return ParamResult::failure(std::string(p.name) + ": " + value + " outside [" + format(index, p.min) + ", "
						    + format(index, p.max) + "]");
		}

		out = ParamValue::of_int(parsed);
		return {};
	}

	double decimal = 0.0;

	if (!parse_decimal(value, decimal) || !std::isfinite(static_cast<float>(decimal))) {
		return ParamResult::failure(std::string(p.name) + " is a float: '" + value + "' is not a finite number (plain decimal)");
	}

	const float parsed = static_cast<float>(decimal);

	if (parsed < p.min.as_float() || parsed > p.max.as_float()) {
		return ParamResult::failure(std::string(p.name) + ": " + value + " outside [" + format(index, p.min) + ", "
					    + format(index, p.max) + "]");
	}

	out = ParamValue::of_float(parsed);
	return {};
}

ParamResult ParamStore::set(std::string_view name, std::string_view text)
{
	const int index = find(name);

	if (index < 0) {
		return ParamResult::failure("unknown parameter '" + std::string(name) + "'");
	}

	ParamValue parsed{};
	ParamResult result = parse(index, text, parsed);
	return result.ok ? set_value(index, parsed) : result;
}

ParamResult ParamStore::set_value(size_t index, ParamValue value)
{
	if (index >= _table.size()) {
		return ParamResult::failure("parameter index out of range");
	}

	if (_values[index].exchange(value.bits, std::memory_order_acq_rel) != value.bits) {
		notify(1);
	}

	return {};
}

ParamResult ParamStore::set_default(std::string_view name, std::string_view text)
{
	const int index = find(name);

	if (index < 0) {
		return ParamResult::failure("unknown parameter '" + std::string(name) + "'");
	}

	ParamValue parsed{};
	ParamResult result = parse(index, text, parsed);

	if (!result.ok) {
		return result;
	}

	const bool follows = is_default(index);
	_defaults[index].store(parsed.bits, std::memory_order_release);

	if (follows && _values[index].exchange(parsed.bits, std::memory_order_acq_rel) != parsed.bits) {
		notify(1);
	}

	return {};
}

ParamResult ParamStore::reset(std::string_view name)
{
	if (!name.empty()) {
		const int index = find(name);

		if (index < 0) {
			return ParamResult::failure("unknown parameter '" + std::string(name) + "'");
		}

		return set_value(index, default_value(index));
	}

	uint32_t changed = 0;

	for (size_t i = 0; i < _table.size(); i++) {
		changed += _values[i].exchange(_defaults[i].load(std::memory_order_acquire), std::memory_order_acq_rel)
			   != _defaults[i].load(std::memory_order_acquire) ? 1 : 0;
	}

	if (changed > 0) {
		notify(changed);
	}

	return {};
}

ParamResult ParamStore::save(const std::string &path) const
{
	// The file is replaced by a rename: over a device, FIFO or directory that would put a regular
	// file in its place (as root, /dev/full), so only a regular file or a new one is taken.
	struct stat existing {};

	if (lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
		return ParamResult::failure("cannot save to " + path + ": not a regular file");
	}

	const std::string temporary = path + ".tmp";

	if (lstat(temporary.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
		return ParamResult::failure("cannot save to " + path + ": " + temporary + " is not a regular file");
	}

	{
		std::ofstream file(temporary, std::ios::trunc);

		if (!file) {
			return ParamResult::failure("cannot write " + temporary);
		}

		file << "# rfa parameters that differ from their defaults: NAME VALUE\n";

		for (size_t i = 0; i < _table.size(); i++) {
			if (!is_default(i)) {
				file << _table[i].name << ' ' << format(i, value(i)) << '\n';
			}
		}

		if (!file.flush()) {
			return ParamResult::failure("cannot write " + temporary);
		}
	}

	// Rename so that a crash mid-write never leaves a truncated parameter file.
	if (std::rename(temporary.c_str(), path.c_str()) != 0) {
		return ParamResult::failure("cannot replace " + path);
	}

	return {};
}

ParamResult ParamStore::load(const std::string &path)
{
	std::string content;
	std::string error;

	if (!read_regular_file(path, kMaxShellFileBytes, content, error)) {
		return ParamResult::failure("cannot read " + error);
	}

	if (const size_t nul_line = nul_byte_line(content); nul_line > 0) {
		return ParamResult::failure(path + ":" + std::to_string(nul_line) + ": contains a NUL byte");
	}

	std::istringstream file(content);

	// One slot per parameter: a name given twice is one change, and the last line wins.
	std::vector<std::optional<ParamValue>> pending(_table.size());
	std::string line;
	int line_number = 0;

	while (std::getline(file, line)) {
		line_number++;
		std::istringstream words(line);
		std::string name;
		std::string text;
		std::string extra;

		if (!(words >> name) || name[0] == '#') {
			continue;
		}

		const std::string where = path + ":" + std::to_string(line_number) + ": ";

		if (!(words >> text) || (words >> extra)) {
			return ParamResult::failure(where + "expected 'NAME VALUE'");
		}

		const int index = find(name);

		if (index < 0) {
			return ParamResult::failure(where + "unknown parameter '" + name + "'");
		}

		ParamValue parsed{};
		ParamResult result = parse(index, text, parsed);

		if (!result.ok) {
			return ParamResult::failure(where + result.message);
		}

		pending[index] = parsed;
	}

	uint32_t changed = 0;

	for (size_t index = 0; index < pending.size(); index++) {
		if (pending[index]) {
			changed += _values[index].exchange(pending[index]->bits, std::memory_order_acq_rel) != pending[index]->bits ? 1 : 0;
		}
	}

	if (changed > 0) {
		notify(changed);
	}

	return {};
}

void ParamStore::notify(uint32_t changed_count) const
{
	if (_listener) {
		_listener(changed_count);
	}
}

}  // namespace rfa
