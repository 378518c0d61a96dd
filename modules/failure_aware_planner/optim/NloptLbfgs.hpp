// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "Minimizer.hpp"

namespace rfa::planner
{

/// NLopt's L-BFGS (`NLOPT_LD_LBFGS`, Debian's libnlopt) behind the same interface, with the same
/// stopping rules: the gradient test is applied in the objective (NLopt has none) and ends the run
/// with a forced stop. NLopt allocates its own work space on each run (its object is sized by the
/// dimension); the planner runs it on its own queue, never in the control path. NLopt counts
/// evaluations, not iterations: `iterations` stays 0.
class NloptLbfgs final : public Minimizer
{
public:
	NloptLbfgs(int max_dimension, const LbfgsSettings &settings = {});

	MinimizeReport minimize(CostFunction &cost, std::span<double> x) override;

private:
	struct Run;
	static double objective(unsigned n, const double *x, double *gradient, void *data);

	int _max_dimension;
	LbfgsSettings _settings;
	std::vector<double> _best_x;
	std::vector<double> _scratch_gradient;
};

}  // namespace rfa::planner
