# SPDX-License-Identifier: MIT
# The airframe's physical parameters (DESIGN.md section 5), read by simulator, controller and
# failure detection. A plain struct library plus the parameter group; no module runs here.
rfa_add_params(vehicle_params.yaml)

add_library(vehicle_model STATIC VehicleModel.cpp vehicle_model_params.cpp)
target_include_directories(vehicle_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vehicle_model PUBLIC rfa_params)
