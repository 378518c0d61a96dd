// SPDX-License-Identifier: MIT
#pragma once

// The simulated LiDAR and worlds for estimator and planner tests that run without a bus: the
// plant library's LiDAR model and world files, reached through this helper. Link `rfa_test_plant`;
// RFA_TEST_WORLDS_DIR is the folder of the shipped worlds.

#include <plant/Lidar.hpp>
#include <world/World.hpp>
#include <world/WorldFile.hpp>
