# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)

# The board decides the toolchain, so it is read before project().
set(RFA_BOARD "rfa/sitl/default" CACHE STRING "board as <vendor>/<model>/<label>, see boards/")
set(RFA_BOARD_FILE "${CMAKE_CURRENT_SOURCE_DIR}/boards/${RFA_BOARD}.cmake")
if(NOT EXISTS "${RFA_BOARD_FILE}")
	message(FATAL_ERROR "unknown board '${RFA_BOARD}': no ${RFA_BOARD_FILE}")
endif()
include("${RFA_BOARD_FILE}")
if(RFA_TOOLCHAIN AND NOT CMAKE_TOOLCHAIN_FILE)
	set(CMAKE_TOOLCHAIN_FILE "${CMAKE_CURRENT_SOURCE_DIR}/Tools/toolchains/${RFA_TOOLCHAIN}.cmake")
endif()

project(rfa VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
	set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
string(REPLACE "/" "_" RFA_BOARD_NAME "${RFA_BOARD}")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(rfa_sanitizers)
include(rfa_functions)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(RFA_PYTHON /usr/bin/python3)
if(NOT EXISTS ${RFA_PYTHON})
	set(RFA_PYTHON ${Python3_EXECUTABLE})
endif()

# Our code only: system headers (Eigen, GoogleTest) come in as -isystem.
add_compile_options(-Wall -Wextra -Werror)

include(CTest)
# The sanitizer trees run the tests, never the benchmarks: they leave them out.
option(RFA_BENCHMARKS "build the benchmarks (make bench)" ON)

add_subdirectory(msg)
add_subdirectory(platforms/common)
if(RFA_MODULES)
	add_subdirectory(modules/lib)
endif()
foreach(module IN LISTS RFA_MODULES)
	add_subdirectory(modules/${module})
endforeach()
rfa_generate_params()
rfa_generate_build_info()
add_subdirectory(platforms/${RFA_PLATFORM})

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	add_subdirectory(test)
endif()
if(RFA_FUZZ)
	add_subdirectory(test/fuzz)
endif()
