# SPDX-License-Identifier: MIT
# Build functions of rfa: messages, parameters, modules, tests.

# rfa_add_msgs(FILES a.msg b.msg ...): generates structs, topic metadata and printers into the
# library `uorb_msgs` (include as <uORB/topics/name.hpp>).
function(rfa_add_msgs)
	cmake_parse_arguments(ARG "" "" "FILES" ${ARGN})
	set(generator ${PROJECT_SOURCE_DIR}/Tools/msg/generate_msgs.py)
	set(out ${PROJECT_BINARY_DIR}/msg)
	set(files)
	foreach(f IN LISTS ARG_FILES)
		list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
	endforeach()
	execute_process(COMMAND ${RFA_PYTHON} ${generator} --out ${out} --list-outputs ${files}
		OUTPUT_VARIABLE outputs OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE result)
	if(NOT result EQUAL 0)
		message(FATAL_ERROR "msg generator failed")
	endif()
	add_custom_command(OUTPUT ${outputs}
		COMMAND ${RFA_PYTHON} ${generator} --out ${out} ${files}
		DEPENDS ${generator} ${files}
		COMMENT "Generating uORB topics")
	add_library(uorb_msgs STATIC ${outputs})
	target_include_directories(uorb_msgs PUBLIC ${out})
	target_link_libraries(uorb_msgs PUBLIC rfa_uorb)
endfunction()

# rfa_add_params(FILE params.yaml): declares a module's parameters (collected into one table).
function(rfa_add_params file)
	set_property(GLOBAL APPEND PROPERTY RFA_PARAM_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${file})
endfunction()

# Generates <param/parameters.hpp> from every file given to rfa_add_params; library `rfa_params`.
function(rfa_generate_params)
	get_property(files GLOBAL PROPERTY RFA_PARAM_FILES)
	set(generator ${PROJECT_SOURCE_DIR}/Tools/params/generate_params.py)
	set(header ${PROJECT_BINARY_DIR}/params/param/parameters.hpp)
	add_custom_command(OUTPUT ${header}
		COMMAND ${RFA_PYTHON} ${generator} --out ${header} ${files}
		DEPENDS ${generator} ${files}
		COMMENT "Generating parameter table")
	add_library(rfa_params STATIC ${PROJECT_SOURCE_DIR}/platforms/common/param/param.cpp ${header})
	target_include_directories(rfa_params PUBLIC ${PROJECT_BINARY_DIR}/params)
	target_link_libraries(rfa_params PUBLIC rfa_param_store uorb_msgs)
endfunction()

# build_info.hpp: version, git revision (refreshed on every build), board, compiler.
function(rfa_generate_build_info)
	set(out ${PROJECT_BINARY_DIR}/build_info/build_info.hpp)
	add_custom_target(rfa_build_info_header
		COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
			-DVERSION=${PROJECT_VERSION} -DBOARD=${RFA_BOARD_NAME} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
			"-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DLOCKSTEP=${RFA_LOCKSTEP}
			-P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
		BYPRODUCTS ${out}
		COMMENT "")
	add_library(rfa_build_info INTERFACE)
	target_include_directories(rfa_build_info INTERFACE ${PROJECT_BINARY_DIR}/build_info)
	add_dependencies(rfa_build_info rfa_build_info_header)
endfunction()

# rfa_add_module(NAME <folder> [COMMAND <shell name>] REGISTER <function> SRCS ... [DEPENDS ...]):
# the module's glue library; REGISTER is `void <function>(rfa::ModuleRegistry &)`. Without COMMAND
# the module brings no shell command (e.g. only a program of the `rfa` binary).
function(rfa_add_module)
	cmake_parse_arguments(ARG "" "NAME;COMMAND;REGISTER" "SRCS;DEPENDS" ${ARGN})
	set(target modules__${ARG_NAME})
	add_library(${target} STATIC ${ARG_SRCS})
	target_link_libraries(${target} PUBLIC rfa_system_shell rfa_module rfa_params uorb_msgs ${ARG_DEPENDS})
	set_property(GLOBAL APPEND PROPERTY RFA_MODULE_TARGETS ${target})
	set_property(GLOBAL APPEND PROPERTY RFA_MODULE_REGISTRATIONS ${ARG_REGISTER})
	if(ARG_COMMAND)
		set_property(GLOBAL APPEND PROPERTY RFA_SHELL_COMMANDS ${ARG_COMMAND})
	endif()
endfunction()

# rfa_add_test(NAME n SRCS ... LIBS ... [LABELS unit|stress|shell] [ARGS ...]): one GoogleTest binary, one
# ctest (ARGS: its command-line arguments, e.g. a --gtest_filter).
function(rfa_add_test)
	cmake_parse_arguments(ARG "" "NAME" "SRCS;LIBS;LABELS;ARGS" ${ARGN})
	find_package(GTest REQUIRED)
	add_executable(${ARG_NAME} ${ARG_SRCS})
	target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
	add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME} ${ARG_ARGS})
	if(NOT ARG_LABELS)
		set(ARG_LABELS unit)
	endif()
	set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()
