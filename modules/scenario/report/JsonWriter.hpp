// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rfa::scenario
{

/// Builds one JSON text (RFC 8259) into a growing string: no fixed buffer, so no length limit.
///
/// Commas are placed by the writer; inside an object every value follows a key(). Numbers that
/// are not finite are written as null (JSON has no NaN or infinity). The caller keeps the nesting
/// balanced; the writer does not validate it.
class JsonWriter
{
public:
	JsonWriter &begin_object();
	JsonWriter &end_object();
	JsonWriter &begin_array();
	JsonWriter &end_array();
	JsonWriter &key(std::string_view name);

	/// The shortest text that reads back as the same double.
	JsonWriter &number(double value);
	/// `decimals` digits after the point, as printf's %.Nf.
	JsonWriter &fixed(double value, int decimals);
	JsonWriter &integer(int64_t value);
	JsonWriter &boolean(bool value);
	JsonWriter &string(std::string_view text);
	JsonWriter &null();

	const std::string &text() const { return _text; }

	/// `text` as the body of a JSON string: quote and backslash escaped, control characters as \u00XX.
	static void append_escaped(std::string &out, std::string_view text);

private:
	void before_value();

	std::string _text;
	std::vector<bool> _first;  ///< per open object or array: nothing written in it yet
	bool _after_key{false};
};

}  // namespace rfa::scenario
