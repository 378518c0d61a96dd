# SPDX-License-Identifier: MIT
# ULog logger (every board): message serialisation and the buffered writer thread (plain library),
# and the logger module that feeds them from the bus.
add_library(ulog_writer STATIC ulog/LogWriter.cpp)
target_include_directories(ulog_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(ulog_writer PUBLIC Threads::Threads)

rfa_add_params(logger_params.yaml)
rfa_add_module(NAME logger COMMAND logger REGISTER rfa_register_logger
	SRCS LoggerModule.cpp DEPENDS ulog_writer rfa_build_info)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_ulog_writer SRCS ulog/test/test_log_writer.cpp LIBS ulog_writer)
endif()
