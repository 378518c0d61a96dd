// SPDX-License-Identifier: MIT
#include "LewisOvertonLbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfa::planner
{

LewisOvertonLbfgs::LewisOvertonLbfgs(int max_dimension, const LbfgsSettings &settings)
	: _max_dimension(std::max(1, max_dimension)), _settings(settings)
{
	const int m = std::clamp(_settings.memory, 1, 64);
	for (Vector *v : {&_x, &_g, &_trial_x, &_trial_g, &_d}) {
		v->resize(_max_dimension);
	}

	_alpha.resize(m);
	_rho.resize(m);
	_s.resize(_max_dimension, m);
	_y.resize(_max_dimension, m);
	_history.resize(static_cast<size_t>(std::max(1, _settings.past)));
}

void LewisOvertonLbfgs::direction(int n, int pairs, int newest)
{
	const int m = static_cast<int>(_rho.size());
	auto d = _d.head(n);
	d = -_g.head(n);

	for (int k = 0, j = newest; k < pairs; k++, j = (j + m - 1) % m) {
		_alpha[j] = _rho[j] * _s.col(j).head(n).dot(d);
		d -= _alpha[j] * _y.col(j).head(n);
	}

	if (pairs > 0) {
		// The initial Hessian scale of Nocedal and Wright (7.20): s'y / y'y of the newest pair.
		d *= _s.col(newest).head(n).dot(_y.col(newest).head(n)) / _y.col(newest).head(n).squaredNorm();
	}

	for (int k = 0, j = (newest + m - pairs + 1) % m; k < pairs; k++, j = (j + 1) % m) {
		const double beta = _rho[j] * _y.col(j).head(n).dot(d);
		d += (_alpha[j] - beta) * _s.col(j).head(n);
	}
}

MinimizeReport LewisOvertonLbfgs::minimize(CostFunction &cost, std::span<double> x_io)
{
	MinimizeReport report;
	const int n = static_cast<int>(x_io.size());

	if (n < 1 || n > _max_dimension || !_settings.valid()) {
		return report;
	}

	const int m = static_cast<int>(_rho.size());
	Eigen::Map<Vector> x_out(x_io.data(), n);

	if (!x_out.allFinite()) {
		return report;
	}

	// The preallocated vectors are used through head(n).
	Vector &x = _x, &g = _g;
	x.head(n) = x_out;

	auto eval = [&](Vector &point, Vector &gradient) {
		report.evaluations++;
		const double value = cost.evaluate({point.data(), static_cast<size_t>(n)}, {gradient.data(), static_cast<size_t>(n)});
		return std::isfinite(value) && gradient.head(n).allFinite() ? value : std::numeric_limits<double>::infinity();
	};

	double f = eval(x, g);

	if (!std::isfinite(f)) {
		return report;
	}

	report.cost = f;
	int pairs = 0;
	int newest = m - 1;
	std::fill(_history.begin(), _history.end(), f);
	const size_t history = _history.size();
	report.result = MinimizeResult::max_iterations;

	for (int iteration = 0; iteration < _settings.max_iterations; iteration++) {
		const double x_scale = std::max(1.0, x.head(n).lpNorm<Eigen::Infinity>());

		if (g.head(n).lpNorm<Eigen::Infinity>() <= _settings.gradient_tolerance * x_scale) {
			report.result = MinimizeResult::converged;
			break;
		}

		direction(n, pairs, newest);
		double slope = g.head(n).dot(_d.head(n));

		if (!(slope < 0.0)) {
			// Not a descent direction (a poor curvature model): restart from steepest descent.
			pairs = 0;
			_d.head(n) = -g.head(n);
			slope = -g.head(n).squaredNorm();
		}

		// The first step is scaled to unit length; later ones start from the quasi-Newton step.
		double step = pairs == 0 ? std::min(1.0, 1.0 / _d.head(n).norm()) : 1.0;
		double low = 0.0;
		double high = std::numeric_limits<double>::infinity();
		bool accepted = false;
		double f_trial = f;

		for (int k = 0; k < kMaxLineSearchSteps && report.evaluations < _settings.max_evaluations; k++) {
			_trial_x.head(n) = x.head(n) + step * _d.head(n);
			f_trial = eval(_trial_x, _trial_g);

			if (!(f_trial <= f + kArmijo * step * slope)) {
				high = step;  // too far (or unusable): the cost did not fall enough
			} else if (_trial_g.head(n).dot(_d.head(n)) < kCurvature * slope) {
				low = step;  // still steeply downhill: go further
			} else {
				accepted = true;
				break;
			}

			step = std::isfinite(high) ? 0.5 * (low + high) : 2.0 * low;

			if (std::isfinite(high) && high - low <= 1e-14 * std::max(1.0, high)) {
				break;
			}
		}

		if (!accepted) {
			// A step that satisfied Armijo is still progress: take it, then stop.
			if (low > 0.0) {
				_trial_x.head(n) = x.head(n) + low * _d.head(n);
				f_trial = eval(_trial_x, _trial_g);

				if (f_trial < f) {
					x.head(n) = _trial_x.head(n);
					g.head(n) = _trial_g.head(n);
					f = f_trial;
				}
			}

			report.result = report.evaluations >= _settings.max_evaluations ? MinimizeResult::max_iterations
											 : MinimizeResult::line_search_failed;
			report.iterations = iteration + 1;
			break;
		}

		newest = (newest + 1) % m;
		_s.col(newest).head(n) = _trial_x.head(n) - x.head(n);
		_y.col(newest).head(n) = _trial_g.head(n) - g.head(n);
		const double sy = _s.col(newest).head(n).dot(_y.col(newest).head(n));

		if (sy > 1e-16 * _y.col(newest).head(n).squaredNorm() && sy > 0.0) {
			_rho[newest] = 1.0 / sy;
			pairs = std::min(pairs + 1, m);
		} else {
			newest = (newest + m - 1) % m;  // no curvature information in this step: keep the old pairs
		}

		x.head(n) = _trial_x.head(n);
		g.head(n) = _trial_g.head(n);
		f = f_trial;
		report.iterations = iteration + 1;

		const double oldest = _history[static_cast<size_t>(iteration + 1) % history];
		_history[static_cast<size_t>(iteration + 1) % history] = f;

		if (iteration + 1 >= _settings.past && (oldest - f) <= _settings.relative_decrease * std::max(1.0, std::abs(f))) {
			report.result = MinimizeResult::stopped_decreasing;
			break;
		}

		if (report.evaluations >= _settings.max_evaluations) {
			report.result = MinimizeResult::max_iterations;
			break;
		}
	}

	x_out = x.head(n);
	report.cost = f;
	return report;
}

}  // namespace rfa::planner
