// SPDX-License-Identifier: MIT
// ParamStore::load on any file: a rejected file changes nothing and names FILE:LINE; an accepted
// one leaves every value in range, each value formats to text that parses to the same bits, and
// save() then load() into a fresh store reproduces every value.
#include <cfloat>
#include <cstdint>
#include <fstream>
#include <string>

#include <param/ParamStore.hpp>

#include "fuzz_check.hpp"

namespace
{

// Sorted by name; the full ranges reach the edges of int32 and float.
constexpr ParamInfo kTable[] = {
	{"F_FULL", ParamType::float32, ParamValue::of_float(0.f), ParamValue::of_float(-FLT_MAX), ParamValue::of_float(FLT_MAX), "", "F", "", false},
	{"F_UNIT", ParamType::float32, ParamValue::of_float(0.5f), ParamValue::of_float(0.f), ParamValue::of_float(1.f), "", "F", "", false},
	{"I_FULL", ParamType::int32, ParamValue::of_int(0), ParamValue::of_int(INT32_MIN), ParamValue::of_int(INT32_MAX), "", "F", "", false},
	{"I_SMALL", ParamType::int32, ParamValue::of_int(3), ParamValue::of_int(-5), ParamValue::of_int(10), "", "F", "", false},
};

std::string g_loaded;
std::string g_saved;

bool in_range(const rfa::ParamStore &store, size_t i)
{
	const ParamInfo &p = store.info(i);

	if (p.type == ParamType::int32) {
		return store.get_int(i) >= p.min.as_int() && store.get_int(i) <= p.max.as_int();
	}

	return store.get_float(i) >= p.min.as_float() && store.get_float(i) <= p.max.as_float();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
	const std::string directory = fuzz_temp_dir("param");
	g_loaded = directory + "/loaded.txt";
	g_saved = directory + "/saved.txt";
	return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	std::ofstream(g_loaded, std::ios::binary | std::ios::trunc) << std::string(reinterpret_cast<const char *>(data), size);

	rfa::ParamStore store(kTable);
	uint32_t notified = 0;
	store.set_change_listener([&notified](uint32_t count) { notified += count; });
	const rfa::ParamResult result = store.load(g_loaded);

	if (!result.ok) {
		FUZZ_CHECK(result.message.rfind(g_loaded + ":", 0) == 0);
		FUZZ_CHECK(store.custom_count() == 0 && notified == 0);
		return 0;
	}

	// From the defaults, the values that changed are the ones now away from their default.
	FUZZ_CHECK(notified == store.custom_count());
	rfa::ParamStore copy(kTable);

	for (size_t i = 0; i < store.size(); i++) {
		FUZZ_CHECK(in_range(store, i));
		ParamValue parsed{};
		FUZZ_CHECK(store.parse(i, store.format(i, store.value(i)), parsed).ok);
		FUZZ_CHECK(parsed.bits == store.value(i).bits);
	}

	FUZZ_CHECK(store.save(g_saved).ok);
	FUZZ_CHECK(copy.load(g_saved).ok);

	for (size_t i = 0; i < store.size(); i++) {
		FUZZ_CHECK(copy.value(i).bits == store.value(i).bits);
	}

	return 0;
}
