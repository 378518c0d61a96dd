// SPDX-License-Identifier: MIT
#include "NloptLbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlopt.h>

namespace rfa::planner
{

struct NloptLbfgs::Run {
	CostFunction &cost;
	const LbfgsSettings &settings;
	std::vector<double> &best_x;
	std::vector<double> &scratch_gradient;
	nlopt_opt opt;
	double scale{1.0};  ///< NLopt sees cost / scale
	double best_cost{std::numeric_limits<double>::infinity()};
	int evaluations{0};
	bool gradient_test_passed{false};
};

NloptLbfgs::NloptLbfgs(int max_dimension, const LbfgsSettings &settings)
	: _max_dimension(std::max(1, max_dimension)), _settings(settings)
{
	_best_x.resize(static_cast<size_t>(_max_dimension));
	_scratch_gradient.resize(static_cast<size_t>(_max_dimension));
}

double NloptLbfgs::objective(unsigned n, const double *x, double *gradient, void *data)
{
	Run &run = *static_cast<Run *>(data);
	run.evaluations++;
	// NLopt asks without a gradient only in derivative-free methods; answered all the same.
	double *g = gradient != nullptr ? gradient : run.scratch_gradient.data();

	const double value = run.cost.evaluate({x, n}, {g, n});
	bool finite = std::isfinite(value);
	double g_inf = 0.0;
	double x_inf = 1.0;

	for (unsigned i = 0; i < n; i++) {
		finite = finite && std::isfinite(g[i]);
		g_inf = std::max(g_inf, std::abs(g[i]));
		x_inf = std::max(x_inf, std::abs(x[i]));
	}

	if (!finite) {
		return std::numeric_limits<double>::infinity();  // NLopt's line search backs off from it
	}

	if (value < run.best_cost) {
		run.best_cost = value;
		std::copy(x, x + n, run.best_x.begin());
	}

	if (g_inf <= run.settings.gradient_tolerance * x_inf) {
		run.gradient_test_passed = true;
		nlopt_force_stop(run.opt);
	}

	for (unsigned i = 0; i < n; i++) {
		g[i] /= run.scale;
	}

	return value / run.scale;
}

MinimizeReport NloptLbfgs::minimize(CostFunction &cost, std::span<double> x)
{
	MinimizeReport report;
	const int n = static_cast<int>(x.size());

	if (n < 1 || n > _max_dimension || !_settings.valid()
	    || !std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
		return report;
	}

	nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(n));

	if (opt == nullptr) {
		return report;
	}

	Run run{cost, _settings, _best_x, _scratch_gradient, opt};
	// NLopt's first step is the raw gradient, halved at most ten times until the cost falls: with
	// penalty weights of 1e4 that is a step of 1e5. The cost is divided by a hundredth of the start's
	// gradient size, which makes the first trial step 100 long (0.1 after ten halvings) and moves no
	// minimum. (Unit length stalled NLopt in its own convergence test on the tests' problems.)
	run.scale = 1.0;
	const double start_cost = objective(static_cast<unsigned>(n), x.data(), _scratch_gradient.data(), &run);

	if (!std::isfinite(start_cost)) {
		nlopt_destroy(opt);
		report.evaluations = run.evaluations;
		return report;
	}

	double g_inf = 0.0;

	for (int i = 0; i < n; i++) {
		g_inf = std::max(g_inf, std::abs(_scratch_gradient[static_cast<size_t>(i)]));
	}

	run.scale = std::max(1.0, 0.01 * g_inf);
	nlopt_set_min_objective(opt, &NloptLbfgs::objective, &run);
	nlopt_set_vector_storage(opt, static_cast<unsigned>(_settings.memory));
	nlopt_set_maxeval(opt, _settings.max_evaluations);
	// NLopt tests the decrease of one iteration; the settings mean the decrease over `past`.
	nlopt_set_ftol_rel(opt, _settings.relative_decrease / _settings.past);
	double final_cost = 0.0;
	const nlopt_result status = nlopt_optimize(opt, x.data(), &final_cost);
	nlopt_destroy(opt);

	report.evaluations = run.evaluations;

	if (!std::isfinite(run.best_cost)) {
		return report;  // not one usable point: invalid_input
	}

	std::copy(_best_x.begin(), _best_x.begin() + n, x.begin());
	report.cost = run.best_cost;

	if (run.gradient_test_passed) {
		report.result = MinimizeResult::converged;
	} else if (status == NLOPT_MAXEVAL_REACHED || status == NLOPT_MAXTIME_REACHED) {
		report.result = MinimizeResult::max_iterations;
	} else if (status == NLOPT_SUCCESS || status == NLOPT_FTOL_REACHED || status == NLOPT_XTOL_REACHED
		   || status == NLOPT_STOPVAL_REACHED) {
		report.result = MinimizeResult::stopped_decreasing;
	} else {
		report.result = MinimizeResult::line_search_failed;  // NLOPT_ROUNDOFF_LIMITED and failures after a usable point
	}

	return report;
}

}  // namespace rfa::planner
