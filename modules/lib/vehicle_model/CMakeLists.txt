# SPDX-License-Identifier: MIT
# The airframe's physical description (DESIGN.md section 5) and rotor geometry, used by the
# simulator, the controllers and failure detection. `vehicle_model_params` reads VEH_* (modules only).
add_library(vehicle_model STATIC RotorGeometry.cpp VehicleModel.cpp RelaxedHover.cpp)
target_include_directories(vehicle_model PUBLIC ${RFA_LIB_INCLUDE})
target_link_libraries(vehicle_model PUBLIC Eigen3::Eigen)

rfa_add_params(params/vehicle_params.yaml)
add_library(vehicle_model_params STATIC params/VehicleParams.cpp)
target_link_libraries(vehicle_model_params PUBLIC vehicle_model rfa_params)

if(BUILD_TESTING AND NOT CMAKE_CROSSCOMPILING)
	rfa_add_test(NAME test_vehicle_model SRCS test/test_vehicle_model.cpp LIBS vehicle_model)
endif()
