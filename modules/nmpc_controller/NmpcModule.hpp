// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <mutex>
#include <string>

#include <module/ModuleBase.hpp>
#include <module/SettingsRejection.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/nmpc_status.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include <nmpc/DisturbanceObserver.hpp>
#include <nmpc/NmpcSolver.hpp>
#include <nmpc/SpinGainEstimator.hpp>
#include <trajectory/PolynomialTrajectory.hpp>
#include <vehicle_model/VehicleModel.hpp>

namespace rfa::nmpc
{

/// `nmpc`: the 200 Hz NMPC on rate_ctrl. Reads odometry, measured rotor speeds, the trajectory,
/// failure status and flight phase; publishes rotor speed setpoints and nmpc_status. After a
/// detected failure the solver is reconfigured in the same tick. Without fresh odometry it flies
/// on vehicle_odometry_inertial (the IMU dead reckoning), and only without both on its last inputs.
class NmpcModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	NmpcModule();
	~NmpcModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;

private:
	void Run() override;
	static SolverSettings settings_from_params(const VehicleModel &vehicle);
	static DisturbanceObserverParams observer_params_from_params();
	/// On parameter_update: the new weights and limits from the next tick, or the old ones and a warning.
	void apply_parameter_changes(uint64_t now_us);
	/// The odometry to fly on at `now_us`: vehicle_odometry if fresh and valid, else the inertial
	/// dead reckoning if fresh and valid, else none.
	const vehicle_odometry_s *select_odometry(uint64_t now_us, uint8_t &source) const;
	/// `thrust_measured`: every thrust state from fresh rotor telemetry (not from the last plan).
	bool build_state(const vehicle_odometry_s &odometry, StateVector &x0, bool &thrust_measured);
	/// The disturbance estimate from this tick's state and the thrusts `commanded` since the last
	/// tick, into the solver's prediction; returns the nmpc_status DISTURBANCE_* state.
	uint8_t update_disturbance(const vehicle_odometry_s &odometry, uint8_t source, const StateVector &x0,
				   const InputVector &commanded, bool thrust_measured);
	void update_references(uint64_t now_us, const vehicle_odometry_s &odometry);
	/// The spin gain for `failed_rotor` (-1: none) from scratch: K = 0 in the solver and the observer.
	void restart_spin_gain(int failed_rotor);
	void publish_motors(uint64_t now_us, uint64_t sample_us, const InputVector &thrust, bool armed_idle);

	static constexpr int kTimingSamples = 2000;

	NmpcSolver _solver;
	ModelParams _model;
	double _thrust_coefficient{1.41e-8};
	double _rpm_idle{1500.0};
	double _rpm_max{25000.0};
	uint64_t _odometry_timeout_us{100000};
	VehicleModel _vehicle{};
	SettingsRejection _rejection{"nmpc"};
	bool _active{false};
	DisturbanceObserver _observer;
	bool _observer_enabled{true};
	SpinGainEstimator _spin_gain;
	bool _spin_gain_enabled{true};
	uint64_t _spin_sample_us{0};  ///< the observer's last accepted sample on three rotors
	bool _spin_wait_for_stop{false};  ///< a motor failure: the fit waits until the rotor has stopped
	static constexpr double kCoastingThrust_n = 0.3;
	bool _was_armed{false};
	double _ground_z_m{0.0};  ///< odometry altitude while landed: where the ground is
	uint8_t _last_source{nmpc_status_s::ODOMETRY_NONE};
	uint64_t _last_tick_us{0};
	trajectory::PolynomialTrajectory _trajectory{};
	bool _have_trajectory{false};
	// Read by `nmpc status` on the shell thread while Run() writes them.
	std::atomic<uint8_t> _mode{nmpc_status_s::MODE_NOMINAL};
	std::atomic<uint8_t> _odometry_source{nmpc_status_s::ODOMETRY_NONE};
	std::atomic<int> _failed_rotor{-1};
	std::atomic<uint64_t> _failed_solves{0};
	std::atomic<uint64_t> _solves{0};
	std::array<std::atomic<uint32_t>, kTimingSamples> _solve_ns{};  ///< ring of recent solve times
	std::atomic<size_t> _timing_count{0};
	std::array<std::atomic<float>, 6> _disturbance{};  ///< force [N] world, torque [N m] body
	std::atomic<uint8_t> _disturbance_state{nmpc_status_s::DISTURBANCE_OFF};
	std::atomic<float> _cone_rad{0.0f};        ///< the relaxed hover's cone at the first node
	std::atomic<float> _spin_gain_n_m_s{0.0f};  ///< the learnt gain flown

	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<vehicle_odometry_s> _inertial_sub{topic::vehicle_odometry_inertial};
	uORB::Subscription<esc_status_s> _esc_sub{topic::esc_status};
	uORB::Subscription<trajectory_s> _trajectory_sub{topic::trajectory};
	uORB::Subscription<rotor_failure_status_s> _failure_sub{topic::rotor_failure_status};
	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};
	uORB::Publication<actuator_motors_s> _motors_pub{topic::actuator_motors};
	uORB::Publication<nmpc_status_s> _nmpc_status_pub{topic::nmpc_status};
	uORB::Subscription<parameter_update_s> _parameter_update_sub{topic::parameter_update};
	vehicle_odometry_s _odometry{};
	vehicle_odometry_s _inertial{};
	esc_status_s _esc{};
	vehicle_status_s _vehicle_status{};
};

}  // namespace rfa::nmpc
