// SPDX-License-Identifier: MIT
#pragma once

// What every fuzz target asserts with: a failed property aborts, so libFuzzer saves the input
// as a crash reproducer and the run fails. Not assert(): it must hold in every build type.

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition)                                                                   \
	do {                                                                                    \
		if (!(condition)) {                                                             \
			std::fprintf(stderr, "%s:%d: property failed: %s\n", __FILE__, __LINE__, #condition); \
			std::abort();                                                           \
		}                                                                               \
	} while (0)
