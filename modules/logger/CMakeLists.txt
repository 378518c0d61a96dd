# SPDX-License-Identifier: MIT
# ULog logger (every board): message serialisation, the encoder and the buffered writer thread
# (plain library), and the logger module that feeds them from the bus.
add_library(ulog_writer STATIC ulog/LogWriter.cpp ulog/UlogEncoder.cpp)
target_include_directories(ulog_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(ulog_writer PUBLIC Threads::Threads)

# PX4's topics derived from ours for the log (plain library: message structs in, ULog records out).
add_library(px4_log_views STATIC px4/Px4Topics.cpp)
target_include_directories(px4_log_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(px4_log_views PUBLIC uorb_msgs trajectory_message)

# Module side: the profile, subscriptions and parameters handed to the encoder.
add_library(ulog_collector STATIC UlogCollector.cpp)
target_include_directories(ulog_collector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ulog_collector PUBLIC ulog_writer uorb_msgs rfa_param_store px4_log_views rfa_file)

rfa_add_params(logger_params.yaml)
rfa_add_module(NAME logger COMMAND logger REGISTER rfa_register_logger
	SRCS LoggerModule.cpp LogFile.cpp SystemIdentity.cpp DEPENDS ulog_collector rfa_build_info)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_ulog_writer SRCS ulog/test/test_log_writer.cpp ulog/test/test_ulog_encoder.cpp LIBS ulog_writer)

	rfa_add_test(NAME test_px4_log_views SRCS px4/test/test_px4_topics.cpp LIBS px4_log_views)

	rfa_add_test(NAME test_ulog_collector SRCS test/test_ulog_collector.cpp LIBS ulog_collector rfa_params)

	# Writes a log of known values for test/tools/test_ulog.py.
	add_executable(ulog_roundtrip_writer test/ulog_roundtrip_writer.cpp)
	target_link_libraries(ulog_roundtrip_writer PRIVATE ulog_collector rfa_params)
endif()
