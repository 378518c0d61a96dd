// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace rfa::logger::px4
{

template<typename T> constexpr const char *ulog_type_name();
template<> constexpr const char *ulog_type_name<uint64_t>() { return "uint64_t"; }
template<> constexpr const char *ulog_type_name<uint32_t>() { return "uint32_t"; }
template<> constexpr const char *ulog_type_name<int32_t>() { return "int32_t"; }
template<> constexpr const char *ulog_type_name<uint16_t>() { return "uint16_t"; }
template<> constexpr const char *ulog_type_name<uint8_t>() { return "uint8_t"; }
template<> constexpr const char *ulog_type_name<int8_t>() { return "int8_t"; }
template<> constexpr const char *ulog_type_name<float>() { return "float"; }
template<> constexpr const char *ulog_type_name<double>() { return "double"; }
template<> constexpr const char *ulog_type_name<bool>() { return "bool"; }

/// One record's fields, written by the same code in two passes so that the ULog field string and
/// the bytes cannot disagree: describing (the field string and the size, once, may allocate) and
/// writing (the bytes of one sample into a fixed buffer, never allocates).
class RecordWriter
{
public:
	/// Describing: appends "type name;" to `fields`.
	explicit RecordWriter(std::string &fields) : _fields(&fields) {}
	/// Writing: into `out`, at most `capacity` bytes.
	RecordWriter(uint8_t *out, size_t capacity) : _out(out), _capacity(capacity) {}

	template<typename T>
	void field(const char *name, T value)
	{
		static_assert(std::is_arithmetic_v<T>);

		if (_fields != nullptr) {
			_fields->append(ulog_type_name<T>()).append(" ").append(name).append(";");
		}

		put(&value, sizeof(T));
	}

	template<typename T, size_t N>
	void array(const char *name, const T (&values)[N]) { array(name, values, N); }

	template<typename T>
	void array(const char *name, const T *values, size_t count)
	{
		if (_fields != nullptr) {
			_fields->append(ulog_type_name<T>()).append("[").append(std::to_string(count)).append("] ").append(name).append(";");
		}

		for (size_t i = 0; i < count; i++) {
			put(&values[i], sizeof(T));
		}
	}

	/// `count` elements of a nested format `type`, each written by `element(writer, i)` (which
	/// writes the element's fields; while describing, only the first element's size counts once
	/// per element and its fields are not added here).
	template<typename Element>
	void nested(const char *type, const char *name, size_t count, Element element)
	{
		if (_fields != nullptr) {
			_fields->append(type).append("[").append(std::to_string(count)).append("] ").append(name).append(";");
			std::string ignored;
			RecordWriter inner(ignored);
			element(inner, size_t{0});
			_size += inner.size() * count;
			return;
		}

		for (size_t i = 0; i < count; i++) {
			element(*this, i);
		}
	}

	void padding(const char *name, size_t bytes)
	{
		if (_fields != nullptr) {
			_fields->append("uint8_t[").append(std::to_string(bytes)).append("] ").append(name).append(";");
		}

		for (size_t i = 0; i < bytes; i++) {
			const uint8_t zero = 0;
			put(&zero, 1);
		}
	}

	bool describing() const { return _fields != nullptr; }
	/// Bytes described or written so far; false once a write did not fit.
	size_t size() const { return _size; }
	bool fits() const { return _fits; }

private:
	void put(const void *value, size_t bytes)
	{
		if (_out != nullptr) {
			if (_size + bytes > _capacity) {
				_fits = false;
				return;
			}

			std::memcpy(_out + _size, value, bytes);
		}

		_size += bytes;
	}

	std::string *_fields{nullptr};
	uint8_t *_out{nullptr};
	size_t _capacity{0};
	size_t _size{0};
	bool _fits{true};
};

}  // namespace rfa::logger::px4
