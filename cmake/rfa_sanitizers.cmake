# SPDX-License-Identifier: MIT
# RFA_SANITIZER=address: AddressSanitizer + UndefinedBehaviorSanitizer; thread: ThreadSanitizer.
set(RFA_SANITIZER "" CACHE STRING "address | thread | empty")

# A sanitizer's report needs file:line, not variables: line tables only (-g1) compile a third faster
# than full debug information.
set(RFA_SANITIZER_DEBUG_INFO -g1)

# The address tree leaves out UBSan's null and alignment checks: on every Eigen reference they make
# the numerical code compile 1.6 times slower, a null dereference is a SEGV that ASan reports with its
# stack, and the code that reads outside bytes (the parsers) is fuzzed below with all of UBSan.
if(RFA_SANITIZER STREQUAL "address")
	add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment -fno-sanitize-recover=all
		-fno-omit-frame-pointer ${RFA_SANITIZER_DEBUG_INFO})
	add_link_options(-fsanitize=address,undefined)
elseif(RFA_SANITIZER STREQUAL "thread")
	add_compile_options(-fsanitize=thread -fno-omit-frame-pointer ${RFA_SANITIZER_DEBUG_INFO})
	add_link_options(-fsanitize=thread)
elseif(NOT RFA_SANITIZER STREQUAL "")
	message(FATAL_ERROR "RFA_SANITIZER must be address, thread or empty, not '${RFA_SANITIZER}'")
endif()

# RFA_FUZZ=ON (clang only): the libFuzzer targets of test/fuzz. Every library gets coverage
# feedback and ASan + UBSan; only the targets link the fuzzer's main.
option(RFA_FUZZ "build the libFuzzer targets of test/fuzz (needs clang)" OFF)
if(RFA_FUZZ)
	if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT RFA_SANITIZER STREQUAL "")
		message(FATAL_ERROR "RFA_FUZZ needs -DCMAKE_CXX_COMPILER=clang++ and no RFA_SANITIZER")
	endif()
	add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer ${RFA_SANITIZER_DEBUG_INFO})
	add_link_options(-fsanitize=address,undefined)
endif()
