# SPDX-License-Identifier: MIT
# Sensor processing (every board): IMU filters, angular acceleration, ESC telemetry decoding.
rfa_add_params(sensors_params.yaml)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(sensors_processing STATIC
	processing/EscTelemetryDecoder.cpp
	processing/ImuProcessor.cpp
)
target_include_directories(sensors_processing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sensors_processing PUBLIC dshot filters Eigen3::Eigen)

rfa_add_module(NAME sensors COMMAND sensors REGISTER rfa_register_sensors
	SRCS SensorsModule.cpp DEPENDS sensors_processing)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_sensors SRCS test/test_sensors.cpp LIBS sensors_processing)
endif()
