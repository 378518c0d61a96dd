// SPDX-License-Identifier: MIT
#pragma once

// What every fuzz target asserts with: a failed property aborts, so libFuzzer saves the input
// as a crash reproducer and the run fails. Not assert(): it must hold in every build type.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(condition)                                                                   \
	do {                                                                                    \
		if (!(condition)) {                                                             \
			std::fprintf(stderr, "%s:%d: property failed: %s\n", __FILE__, __LINE__, #condition); \
			std::abort();                                                           \
		}                                                                               \
	} while (0)

/// A fresh directory under $TMPDIR (run.sh points it at memory) for the files a target writes on
/// every input.
inline std::string fuzz_temp_dir(const char *name)
{
	const char *base = std::getenv("TMPDIR");
	std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/rfa-fuzz-" + name + "-XXXXXX";
	FUZZ_CHECK(mkdtemp(pattern.data()) != nullptr);
	return pattern;
}
