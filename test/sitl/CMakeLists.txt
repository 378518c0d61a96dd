# SPDX-License-Identifier: MIT
# SITL scenarios (label sitl): each passes when `rfa scenario` exits 0.
set(scenarios ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)

function(rfa_add_scenario name file)
	add_test(NAME ${name} COMMAND $<TARGET_FILE:rfa> scenario ${scenarios}/${file} ${ARGN})
	set_tests_properties(${name} PROPERTIES LABELS sitl TIMEOUT 900)
endfunction()

rfa_add_scenario(sitl_hover hover.rfa)
rfa_add_scenario(sitl_lemniscate_1ms lemniscate.rfa)
rfa_add_scenario(sitl_lemniscate_2ms lemniscate.rfa)
set_tests_properties(sitl_lemniscate_2ms PROPERTIES ENVIRONMENT "RFA_SPEED=2.0;RFA_RMSE=0.10")
rfa_add_scenario(sitl_modes modes.rfa)
# The hover and the 1 m/s figure-eight are flown again before the failures of
# sitl_failure_hover_rotor0 and sitl_failure_lemniscate_rotor0: long (the ASan tree keeps those).
set_tests_properties(sitl_hover sitl_lemniscate_1ms PROPERTIES LABELS "sitl;long")
rfa_add_scenario(sitl_flight_critical_modules flight_critical_modules.rfa)

# Odometry lost: the landing on the IMU dead reckoning, from 1 m and 3 m, while moving, spinning.
rfa_add_scenario(sitl_odometry_loss_1m odometry_loss.rfa)
rfa_add_scenario(sitl_odometry_loss_3m odometry_loss.rfa)
set_tests_properties(sitl_odometry_loss_3m PROPERTIES ENVIRONMENT "RFA_ALT=3.0")
rfa_add_scenario(sitl_odometry_loss_moving odometry_loss_moving.rfa --seed 4)
rfa_add_scenario(sitl_odometry_loss_failure_rotor2 odometry_loss_failure.rfa --seed 5)
set_tests_properties(sitl_odometry_loss_failure_rotor2 PROPERTIES ENVIRONMENT "RFA_ROTOR=2")

foreach(rotor 0 1 2 3)
	rfa_add_scenario(sitl_failure_hover_rotor${rotor} failure_hover.rfa)
	set_tests_properties(sitl_failure_hover_rotor${rotor} PROPERTIES ENVIRONMENT "RFA_ROTOR=${rotor}")
	rfa_add_scenario(sitl_failure_lemniscate_rotor${rotor} failure_lemniscate.rfa)
	set_tests_properties(sitl_failure_lemniscate_rotor${rotor} PROPERTIES ENVIRONMENT "RFA_ROTOR=${rotor}")
endforeach()

# Failure detection (no oracle): each phase x failure, the composite detector's goals.
function(rfa_add_fdd_scenario name file unit mode state max_s)
	rfa_add_scenario(${name} ${file})
	set_tests_properties(${name} PROPERTIES ENVIRONMENT
		"RFA_UNIT=${unit};RFA_MODE=${mode};RFA_STATE=${state};RFA_FDD_MAX_S=${max_s};RFA_ROTOR=0")
endfunction()

foreach(phase hover tracking takeoff)
	rfa_add_fdd_scenario(sitl_fdd_${phase}_motor fdd_${phase}.rfa motor off 1 0.03)
	rfa_add_fdd_scenario(sitl_fdd_${phase}_freewheel fdd_${phase}.rfa motor freewheel 1 0.2)
endforeach()

rfa_add_fdd_scenario(sitl_fdd_hover_propeller fdd_hover.rfa propeller off 2 0.12)
rfa_add_fdd_scenario(sitl_fdd_tracking_propeller fdd_tracking.rfa propeller off 2 0.18)
rfa_add_fdd_scenario(sitl_fdd_takeoff_propeller fdd_takeoff.rfa propeller off 2 0.02)
rfa_add_scenario(sitl_fdd_no_failure fdd_no_failure.rfa --seed 3)
set_tests_properties(sitl_fdd_no_failure PROPERTIES ENVIRONMENT "RFA_SPEED=2.5")

# Against a typical real airframe (SIM_UNCERTAINTY 1: a vehicle drawn per seed, the unmodelled
# effects on), with the exact plant's assertions where they still hold: hover and the figure-eight
# keep their RMSE goals (the NMPC's disturbance estimate takes the offsets), the detector its time
# goals, the headline its whole script. Seeds are fixed: the FTC benchmark gives the rates over 20
# seeds per row (three-rotor flights and the fast no-failure rows do not yet hold for every draw).
rfa_add_scenario(sitl_hover_uncertain hover.rfa --seed 3 --set SIM_UNCERTAINTY=1)
rfa_add_scenario(sitl_lemniscate_1ms_uncertain lemniscate.rfa --seed 3 --set SIM_UNCERTAINTY=1)
rfa_add_scenario(sitl_headline_uncertain headline.rfa --seed 1 --set SIM_UNCERTAINTY=1)
rfa_add_scenario(sitl_fdd_hover_motor_uncertain fdd_hover.rfa --seed 3 --set SIM_UNCERTAINTY=1)
set_tests_properties(sitl_fdd_hover_motor_uncertain PROPERTIES ENVIRONMENT
	"RFA_UNIT=motor;RFA_MODE=off;RFA_STATE=1;RFA_FDD_MAX_S=0.03;RFA_ROTOR=0")
rfa_add_scenario(sitl_fdd_hover_propeller_uncertain fdd_hover.rfa --seed 3 --set SIM_UNCERTAINTY=1)
set_tests_properties(sitl_fdd_hover_propeller_uncertain PROPERTIES ENVIRONMENT
	"RFA_UNIT=propeller;RFA_MODE=off;RFA_STATE=2;RFA_FDD_MAX_S=0.12;RFA_ROTOR=0")

# The centre of gravity 2 mm towards the rotor that is lost (the exact plant otherwise): the two
# rotors beside it cannot hold that torque and its opposite pushes the wrong way, so the relaxed
# hover spins on a cone (the NMPC's reference, vehicle_model/RelaxedHover.hpp); a level spin crashed here.
rfa_add_scenario(sitl_fdd_hover_cog_towards_lost_rotor fdd_hover.rfa --seed 4
	--set SIM_COG_X=0.001414 --set SIM_COG_Y=0.001414)
set_tests_properties(sitl_fdd_hover_cog_towards_lost_rotor PROPERTIES ENVIRONMENT
	"RFA_UNIT=propeller;RFA_MODE=off;RFA_STATE=2;RFA_FDD_MAX_S=0.12;RFA_ROTOR=2")

add_test(NAME sitl_determinism COMMAND ${RFA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_determinism.py $<TARGET_FILE:rfa>
	${scenarios}/failure_hover.rfa)
set_tests_properties(sitl_determinism PROPERTIES LABELS sitl TIMEOUT 900)

# No failure, manoeuvres that drive the rotors hard against each other (yaw steps, gotos with heading
# changes): the detector must stay silent.
rfa_add_scenario(sitl_fdd_yaw_manoeuvres fdd_yaw_manoeuvres.rfa --seed 2)
# The same on an airframe off its model: the 180 deg step spins a pair to idle, which read as a lost
# propeller before FDD_PROP_MIN_T.
rfa_add_scenario(sitl_fdd_yaw_manoeuvres_uncertain fdd_yaw_manoeuvres.rfa --seed 1 --set SIM_UNCERTAINTY=1)
set_tests_properties(sitl_fdd_yaw_manoeuvres_uncertain PROPERTIES ENVIRONMENT "RFA_WIND_M_S=0.5;RFA_GUST_M_S=0.5")

# Long flights that repeat the code paths of shorter ones: the ASan tree leaves them out (Makefile).
set_tests_properties(sitl_fdd_yaw_manoeuvres sitl_fdd_yaw_manoeuvres_uncertain sitl_fdd_no_failure sitl_determinism sitl_headline_uncertain
	sitl_lemniscate_1ms_uncertain sitl_hover_uncertain sitl_fdd_hover_motor_uncertain sitl_fdd_hover_propeller_uncertain
	sitl_failure_hover_rotor1 sitl_failure_hover_rotor2 sitl_failure_hover_rotor3
	sitl_failure_lemniscate_rotor1 sitl_failure_lemniscate_rotor2 sitl_failure_lemniscate_rotor3
	sitl_odometry_loss_1m sitl_odometry_loss_3m sitl_odometry_loss_moving sitl_fdd_hover_cog_towards_lost_rotor sitl_fdd_takeoff_propeller
	sitl_lemniscate_2ms sitl_fdd_tracking_motor sitl_fdd_tracking_freewheel sitl_fdd_takeoff_freewheel
	PROPERTIES LABELS "sitl;long")

# Sensor filters cut above the failure detector's Nyquist frequency: fdd still starts and detects.
rfa_add_scenario(sitl_fdd_hover_propeller_fast_filters fdd_hover.rfa --set SENS_ACC_CUTOFF=150 --set SENS_AACC_CUTOFF=120)
set_tests_properties(sitl_fdd_hover_propeller_fast_filters PROPERTIES LABELS "sitl;long" ENVIRONMENT
	"RFA_UNIT=propeller;RFA_MODE=off;RFA_STATE=2;RFA_FDD_MAX_S=0.12;RFA_ROTOR=1")

# The LiDAR-inertial odometry in the loop (LIO_EN 1, no stand-in odometry) in the room: a hover and
# the figure-eight, and a propeller loss followed by 25 s of spinning flight. Long: the LiDAR is
# cast and matched 200 000 points a second; the ASan tree has the estimator's code from test_lio.
rfa_add_scenario(sitl_lio_room lio_room.rfa --seed 1)
rfa_add_scenario(sitl_lio_room_failure_rotor2 lio_room_failure.rfa --seed 2)
set_tests_properties(sitl_lio_room_failure_rotor2 PROPERTIES ENVIRONMENT "RFA_ROTOR=2")
rfa_add_scenario(sitl_lio_room_failure_eight_rotor1 lio_room_failure_eight.rfa --seed 4)
set_tests_properties(sitl_lio_room_failure_eight_rotor1 PROPERTIES ENVIRONMENT "RFA_ROTOR=1")
# The LiDAR dark for 2 s: the estimate says invalid and the vehicle lands on the IMU.
rfa_add_scenario(sitl_lio_blackout lio_blackout.rfa --seed 3)
# 25 m along the forest's edge with a propeller lost half way: drift per distance flown.
rfa_add_scenario(sitl_lio_forest_rotor3 lio_forest.rfa --seed 23)
set_tests_properties(sitl_lio_forest_rotor3 PROPERTIES ENVIRONMENT "RFA_ROTOR=3")
set_tests_properties(sitl_lio_room sitl_lio_room_failure_rotor2 sitl_lio_room_failure_eight_rotor1 sitl_lio_blackout
	sitl_lio_forest_rotor3 PROPERTIES LABELS "sitl;long")

# The planner's missions in the room (stand-in odometry): six waypoints past the furniture and the
# walking person, on four rotors and with a propeller lost before the third waypoint.
rfa_add_scenario(sitl_planner_room planner_room.rfa --seed 1)
rfa_add_scenario(sitl_planner_room_failure_rotor2 planner_room_failure.rfa --seed 2)
set_tests_properties(sitl_planner_room_failure_rotor2 PROPERTIES ENVIRONMENT "RFA_ROTOR=2")
# Through the forest to its far end (33 m, beyond the local map) at 0.8 m/s, and with a propeller lost half way.
rfa_add_scenario(sitl_planner_forest planner_forest.rfa --seed 1)
rfa_add_scenario(sitl_planner_forest_failure_rotor1 planner_forest_failure.rfa --seed 2)
set_tests_properties(sitl_planner_forest_failure_rotor1 PROPERTIES ENVIRONMENT "RFA_ROTOR=1")
set_tests_properties(sitl_planner_room sitl_planner_room_failure_rotor2 sitl_planner_forest sitl_planner_forest_failure_rotor1
	PROPERTIES LABELS "sitl;long")
