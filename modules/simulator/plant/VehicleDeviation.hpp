// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include <vehicle_model/RelaxedHover.hpp>
#include <vehicle_model/VehicleModel.hpp>

namespace rfa::sim
{

/// How the airframe that flies differs from the model the controller and detector hold (VEH_*):
/// scale factors (1 = as modelled) and offsets (0 = as modelled). The default is the model itself.
struct VehicleDeviation {
	double mass_scale{1.0};
	Eigen::Vector3d cog_offset_m{Eigen::Vector3d::Zero()};  ///< CoG from the rotors' centre, body frame FLU
	Eigen::Vector3d inertia_scale{Eigen::Vector3d::Ones()};
	std::array<double, 4> thrust_coefficient_scale{1.0, 1.0, 1.0, 1.0};  ///< k_n per rotor
	std::array<double, 4> yaw_torque_scale{1.0, 1.0, 1.0, 1.0};          ///< kappa_t per rotor
	std::array<double, 4> time_constant_scale{1.0, 1.0, 1.0, 1.0};       ///< sigma per rotor
	std::array<double, 4> rpm_max_scale{1.0, 1.0, 1.0, 1.0};
	Eigen::Vector3d drag_scale{Eigen::Vector3d::Ones()};
	double yaw_damping_scale{1.0};
	double rotor_inertia_scale{1.0};
	Eigen::Vector3d imu_misalignment_rad{Eigen::Vector3d::Zero()};  ///< rotation vector, body to sensor axes
	Eigen::Vector3d accel_scale{Eigen::Vector3d::Ones()};
	Eigen::Vector3d gyro_scale{Eigen::Vector3d::Ones()};

	/// True if nothing deviates: the plant is the model, bit for bit.
	bool exact() const;
	bool imu_exact() const;

	/// This deviation and then `other` on top: scales multiply, offsets add.
	VehicleDeviation combined(const VehicleDeviation &other) const;
};

/// Half-widths of the uniform spreads at SIM_UNCERTAINTY 1: a typical small quadrotor against its
/// identified model (relative unless the name says otherwise).
struct UncertaintySpread {
	double mass{0.05};
	/// CoG: a vehicle meant to fly on three rotors is balanced on its diagonals, which finds the
	/// centre within about 2 mm in the rotor plane (about 3 mm towards a lost rotor leaves no hover
	/// for any controller: RelaxedHover.hpp); the height of the CoG is not balanced that way.
	double cog_horizontal_m{0.002};
	double cog_vertical_m{0.005};
	/// Inertia: one error common to the three axes (how far the identification is off) and a
	/// smaller one per axis; independent 15 % per axis would make I_zz - I_xx, the gyroscopic
	/// coupling a spinning three-rotor flight lives on, anything from 0 to twice the model's.
	double inertia{0.15};
	double inertia_axis{0.05};
	double thrust_coefficient{0.08};
	double yaw_torque{0.20};
	double time_constant{0.30};
	double rpm_max{0.05};
	double drag{0.30};
	double yaw_damping{0.30};
	double rotor_inertia{0.20};
	double imu_misalignment_rad{0.0174533};  ///< 1 deg per axis
	double accel_scale{0.02};
	double gyro_scale{0.01};
};

/// Each quantity uniform in +-(uncertainty * spread), in a fixed order from `seed`: the same seed and
/// uncertainty draw the same vehicle on every platform. uncertainty 0 gives the exact model.
VehicleDeviation draw_deviation(double uncertainty, uint64_t seed, const UncertaintySpread &spread = {});

/// The flown vehicle in absolute terms, for the plant, `sim status` and the log.
struct RotorTruth {
	double thrust_coefficient_n_rpm2;
	double yaw_torque_coefficient_m;
	double time_constant_s;
	double rpm_max;
};

struct VehicleTruth {
	double mass_kg;
	Eigen::Vector3d cog_offset_m;
	Eigen::Vector3d inertia_kg_m2;  ///< principal moments about the CoG
	std::array<RotorTruth, 4> rotors;
	Eigen::Vector3d drag_kg_s;
	double yaw_damping_n_m_s;
	double rotor_inertia_kg_m2;
};

VehicleTruth flown_vehicle(const VehicleModel &model, double rotor_inertia_kg_m2, const VehicleDeviation &deviation);

/// The relaxed hover the flown airframe has with rotor `failed_rotor` lost (RelaxedHover.hpp): the
/// torque of its CoG offset under its weight, the pair's mean kappa_t and k_n, the weaker one's top
/// thrust. No controller holds an airframe that has none (`feasible` false): a CoG a few millimetres
/// towards the lost rotor, or a spin at which the rotors' momentum cancels the body's.
RelaxedHover three_rotor_hover(const VehicleTruth &truth, double rotor_distance_m, int failed_rotor, double gravity_m_s2);

}  // namespace rfa::sim
