// SPDX-License-Identifier: MIT
#include "TrajectoryObjective.hpp"

#include <limits>

#include "TimeMap.hpp"

namespace rfa::planner
{

TrajectoryObjective::TrajectoryObjective(int max_pieces)
	: _max_pieces(std::max(1, max_pieces)), _minco(_max_pieces), _planes(_max_pieces)
{
	_waypoints.setZero(3, _max_pieces);
	_grad_waypoints.setZero(3, _max_pieces);
	_grad_coefficients.setZero(MincoJerk::kCoefficients * _max_pieces, 3);
	_durations_s.resize(static_cast<size_t>(_max_pieces));
	_grad_durations.resize(static_cast<size_t>(_max_pieces));
}

bool TrajectoryObjective::set_problem(const BoundaryState &head, const BoundaryState &tail, int pieces, const TrajectoryCostSettings &settings)
{
	_planes.clear();

	if (pieces < 1 || pieces > _max_pieces || !settings.valid()) {
		_pieces = 0;
		return false;
	}

	for (const BoundaryState *s : {&head, &tail}) {
		if (!s->position_m.allFinite() || !s->velocity_m_s.allFinite() || !s->acceleration_m_s2.allFinite()) {
			_pieces = 0;
			return false;
		}
	}

	_head = head;
	_tail = tail;
	_pieces = pieces;
	_settings = settings;
	return true;
}

void TrajectoryObjective::pack(const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints, std::span<const double> durations_s, std::span<double> x) const
{
	const int m = _pieces;

	for (int i = 0; i < m - 1; i++) {
		for (int k = 0; k < 3; k++) {
			x[static_cast<size_t>(3 * i + k)] = waypoints(k, i);
		}
	}

	for (int i = 0; i < m; i++) {
		x[static_cast<size_t>(3 * (m - 1) + i)] = real_from_duration(durations_s[static_cast<size_t>(i)]);
	}
}

void TrajectoryObjective::unpack(std::span<const double> x, Eigen::Ref<Eigen::Matrix3Xd> waypoints, std::span<double> durations_s) const
{
	const int m = _pieces;

	for (int i = 0; i < m - 1; i++) {
		for (int k = 0; k < 3; k++) {
			waypoints(k, i) = x[static_cast<size_t>(3 * i + k)];
		}
	}

	for (int i = 0; i < m; i++) {
		durations_s[static_cast<size_t>(i)] = duration_from_real(x[static_cast<size_t>(3 * (m - 1) + i)]);
	}
}

double TrajectoryObjective::evaluate(std::span<const double> x, std::span<double> gradient)
{
	const int m = _pieces;

	if (m < 1 || static_cast<int>(x.size()) != dimension() || gradient.size() != x.size()) {
		return std::numeric_limits<double>::quiet_NaN();
	}

	auto waypoints = _waypoints.leftCols(m - 1);
	const std::span<double> durations{_durations_s.data(), static_cast<size_t>(m)};
	const std::span<double> grad_durations{_grad_durations.data(), static_cast<size_t>(m)};
	unpack(x, waypoints, durations);

	if (!_minco.generate(_head, _tail, waypoints, durations)) {
		return std::numeric_limits<double>::quiet_NaN();
	}

	const TrajectoryWeights &w = _settings.weights;
	auto grad_c = _grad_coefficients.topRows(MincoJerk::kCoefficients * m);
	grad_c.setZero();
	std::fill(grad_durations.begin(), grad_durations.end(), 0.0);
	_minco.add_jerk_energy_gradient(grad_c, grad_durations);
	grad_c *= w.smoothness;

	for (double &g : grad_durations) {
		g = w.smoothness * g + w.time;  // and d(lambda_t sum T)/dT
	}

	_breakdown.time = w.time * _minco.total_duration_s();
	_breakdown.smoothness = w.smoothness * _minco.jerk_energy();
	_penalties = add_sampled_penalties(_minco, _settings.samples_per_piece, _settings.limits, _planes, _settings.clearance_m,
					   {w.dynamics, w.collision}, grad_c, grad_durations);
	_breakdown.dynamics = w.dynamics * _penalties.dynamics();
	_breakdown.collision = w.collision * _penalties.collision;
	_breakdown.total = _breakdown.time + _breakdown.smoothness + _breakdown.dynamics + _breakdown.collision;

	auto grad_waypoints = _grad_waypoints.leftCols(m - 1);
	_minco.propagate_gradient(grad_c, grad_durations, grad_waypoints);

	for (int i = 0; i < m - 1; i++) {
		for (int k = 0; k < 3; k++) {
			gradient[static_cast<size_t>(3 * i + k)] = grad_waypoints(k, i);
		}
	}

	for (int i = 0; i < m; i++) {
		const size_t at = static_cast<size_t>(3 * (m - 1) + i);
		gradient[at] = grad_durations[static_cast<size_t>(i)] * duration_derivative(x[at]);
	}

	return _breakdown.total;
}

}  // namespace rfa::planner
