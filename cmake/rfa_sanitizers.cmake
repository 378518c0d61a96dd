# SPDX-License-Identifier: MIT
# RFA_SANITIZER=address: AddressSanitizer + UndefinedBehaviorSanitizer; thread: ThreadSanitizer.
set(RFA_SANITIZER "" CACHE STRING "address | thread | empty")

if(RFA_SANITIZER STREQUAL "address")
	add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
	add_link_options(-fsanitize=address,undefined)
elseif(RFA_SANITIZER STREQUAL "thread")
	add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
	add_link_options(-fsanitize=thread)
elseif(NOT RFA_SANITIZER STREQUAL "")
	message(FATAL_ERROR "RFA_SANITIZER must be address, thread or empty, not '${RFA_SANITIZER}'")
endif()
