# SPDX-License-Identifier: MIT
# The airframe's physical parameters (DESIGN.md section 5) and rotor geometry, read by simulator,
# controller and failure detection. Plain libraries plus the parameter group; no module runs here.
rfa_add_params(vehicle_params.yaml)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(vehicle_model STATIC RotorGeometry.cpp VehicleModel.cpp vehicle_model_params.cpp)
target_include_directories(vehicle_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vehicle_model PUBLIC rfa_params Eigen3::Eigen)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_vehicle_model SRCS test/test_rotor_geometry.cpp LIBS vehicle_model)
endif()
