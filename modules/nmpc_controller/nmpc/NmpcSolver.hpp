// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "BoxQp.hpp"
#include "QuadrotorModel.hpp"

namespace rfa::nmpc
{

inline constexpr int kMaxHorizon = 20;
inline constexpr int kNy = 20;  ///< residual rows: p 3, attitude 4, v 3, w 3, t 4, body-rate bound 3
inline constexpr int kNz = kNu * kMaxHorizon;

/// Weights of the paper's Eqs. (12)-(15) (defaults: paper_results.md), Q_N = Q.
struct CostWeights {
	std::array<double, 3> position{100, 100, 600};
	/// The tilt-prioritised attitude residual (AttitudeError.hpp): its four rows by name.
	struct Attitude {
		double tilt_x{60};
		double tilt_y{60};
		double tilt_magnitude{60};
		double yaw{60};  ///< dropped after a failure
	} attitude{};
	std::array<double, 3> velocity{5, 5, 5};
	std::array<double, 3> rate{1, 1, 1};
	std::array<double, 4> thrust{1, 1, 1, 1};
	std::array<double, 4> input{1, 1, 1, 1};
	double rate_bound{100};  ///< soft body-rate bound: weight on the excess over rate_max
};

struct SolverSettings {
	int horizon{20};
	double dt_s{0.05};
	int substeps{1};
	double thrust_max_n{8.81};
	std::array<double, 3> rate_max_rad_s{6.0, 6.0, 20.0};
	int qp_max_iterations{30};
	CostWeights weights{};

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const;
};

/// Reference of one shooting node.
struct StageReference {
	Eigen::Vector3d position{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
	std::array<double, 4> attitude{1, 0, 0, 0};  ///< w x y z
	/// The body-fixed frame whose attitude the cost compares with `attitude`, as a turn from the
	/// body (w x y z): none, or on three rotors the one whose z is the relaxed hover's spin axis.
	std::array<double, 4> axis{1, 0, 0, 0};
	Eigen::Vector3d rate{Eigen::Vector3d::Zero()};
	Eigen::Vector4d thrust{Eigen::Vector4d::Zero()};
	Eigen::Vector4d input{Eigen::Vector4d::Zero()};
};

enum class SolveResult { ok, qp_failed, not_finite, not_initialised };
const char *to_string(SolveResult result);

/// Host time of each phase of one tick [us] (0 without a clock): prepare() = linearise + costs +
/// condense + hessian, feedback() = the x0-dependent gradient and the QP.
struct PhaseTimes {
	double linearise_us{0.0};  ///< RK4 sensitivities of every node
	double costs_us{0.0};      ///< residuals, their Jacobians and the Gauss-Newton stage Hessians
	double condense_us{0.0};   ///< state sensitivities to the inputs (gamma)
	double hessian_us{0.0};    ///< the condensed Hessian by one backward sweep
	double qp_us{0.0};         ///< the box QP
};

struct SolveStatus {
	SolveResult result{SolveResult::not_initialised};
	PhaseTimes times{};
	int qp_iterations{0};
	int active_bounds{0};
	double cost{0.0};       ///< Gauss-Newton cost at the linearisation point
	double defect{0.0};     ///< largest multiple-shooting gap before the step
};

/// Real-time-iteration SQP (Gauss-Newton, multiple shooting) for the quadrotor OCP with rotor
/// thrusts as inputs. Per control tick: advance() (warm start), set the references, prepare()
/// (linearise every node with exact AD sensitivities and condense to a dense QP in the 4N inputs:
/// everything that does not depend on the measured state) and feedback(x0) (the x0-dependent
/// gradient by one forward and one adjoint sweep, then a box QP). Workspace fixed at configure();
/// nothing allocates afterwards. A QP failure or a non-finite result restores the previous
/// trajectory and is reported: the caller keeps flying the last safe inputs.
class NmpcSolver
{
public:
	NmpcSolver();
	~NmpcSolver();
	NmpcSolver(const NmpcSolver &other);
	NmpcSolver &operator=(const NmpcSolver &other);

	bool configure(const ModelParams &model, const SolverSettings &settings);

	/// New weights, rate bounds and QP iteration limit from the next prepare() on, keeping the
	/// trajectory and the failure configuration: for parameter changes in flight. Refused,
	/// changing nothing, when invalid or when the problem's shape (horizon, node interval,
	/// substeps, thrust bound) differs: that needs configure().
	bool update_settings(const SolverSettings &settings, std::string *reason = nullptr);

	/// Trajectory by rolling out constant `u` from `x0` (start-up, and after a failure).
	void initialise(const StateVector &x0, const InputVector &u);

	/// Rotor `rotor` failed (-1: none): its input bounds become 0, yaw and yaw-rate weights 0,
	/// and the trajectory is re-initialised by rollout from x0 with the other inputs kept.
	void set_failed_rotor(int rotor, const StateVector &x0);
	int failed_rotor() const { return _failed_rotor; }

	/// The disturbance the prediction carries over the whole horizon from the next prepare() on
	/// (force world frame [N], torque body frame [N m]); refused, changing nothing, if not finite.
	bool set_disturbance(const Eigen::Vector3d &force_n, const Eigen::Vector3d &torque_n_m);
	/// The learnt roll and pitch torque per body rate (ModelParams::rate_torque_n_m_s) from the next
	/// prepare() on; refused, changing nothing, if not finite.
	bool set_rate_torque(const Eigen::Matrix2d &rate_torque_n_m_s);
	/// The prediction model, with its current disturbance.
	const ModelParams &model() const { return _model; }

	/// Moves the trajectory forward by `elapsed_s` (a fraction of a node) for the warm start.
	void advance(double elapsed_s);

	StageReference &reference(int node) { return _reference[node]; }

	/// Everything that does not depend on the measured state, in its phases (see PhaseTimes).
	void prepare();
	SolveStatus feedback(const StateVector &x0);

	/// Host clock in nanoseconds for the phase times (e.g. perf_counter_ns); nullptr: untimed.
	using PhaseClock = uint64_t (*)();
	void set_phase_clock(PhaseClock clock) { _clock = clock; }

	/// The first input of the current (last successful) solution [N].
	InputVector first_input() const { return _u[0]; }
	const StateVector &predicted_state(int node) const { return _x[node]; }
	const InputVector &planned_input(int node) const { return _u[node]; }
	const SolverSettings &settings() const { return _settings; }
	int horizon() const { return _settings.horizon; }

	/// Nonlinear cost of rolling out `inputs` from x0 against the current references.
	double rollout_cost(const StateVector &x0, const std::array<InputVector, kMaxHorizon> &inputs) const;

	/// Full SQP: repeats prepare/feedback until the step is below `tolerance` (for benchmarks and tests).
	SolveStatus solve_to_convergence(const StateVector &x0, int max_iterations = 50, double tolerance = 1e-8);

private:
	struct Workspace;

	// The phases of prepare(), in order.
	void linearise();      ///< A_k, B_k and the shooting gaps
	void stage_costs();    ///< Qt_k, qt_k and the cost at the linearisation point
	void condense();       ///< gamma_k: d x_k / d u_j
	void build_hessian();  ///< H of the condensed QP

	void residual(int node, const StateVector &x, Eigen::Matrix<double, kNy, 1> &r,
		      Eigen::Matrix<double, kNy, kNx> *jacobian) const;
	Eigen::Matrix<double, kNy, 1> weights_diagonal() const;

	ModelParams _model;
	SolverSettings _settings;
	int _failed_rotor{-1};
	bool _initialised{false};
	bool _prepared{false};
	PhaseClock _clock{nullptr};
	PhaseTimes _phase_times{};

	std::array<StateVector, kMaxHorizon + 1> _x;
	std::array<InputVector, kMaxHorizon> _u;
	std::array<StageReference, kMaxHorizon + 1> _reference;
	std::unique_ptr<Workspace> _ws;
	BoxQp<kNz> _qp;
};

}  // namespace rfa::nmpc
