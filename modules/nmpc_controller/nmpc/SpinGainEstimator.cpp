// SPDX-License-Identifier: MIT
#include "SpinGainEstimator.hpp"

#include <algorithm>
#include <cmath>

#include <vehicle_model/RelaxedHover.hpp>

namespace rfa::nmpc
{

bool SpinGainSettings::valid(std::string *reason) const
{
	const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };

	if (!positive(forgetting_time_s) || !positive(slope_max_n_m_s) || !positive(prior_std_n_m_s) || !positive(apply_std_n_m_s)
	    || !positive(noise_std_n_m)) {
		if (reason != nullptr) {
			*reason = "the spin-gain time, bound, deviations and noise must be positive";
		}

		return false;
	}

	return true;
}

bool SpinGainEstimator::configure(const SpinGainSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	start(_failed_rotor);
	return true;
}

void SpinGainEstimator::start(int failed_rotor)
{
	_failed_rotor = failed_rotor >= 0 && failed_rotor < 4 ? failed_rotor : -1;
	_axis = _failed_rotor >= 0 ? rfa::unheld_torque_axis(_failed_rotor) : Eigen::Vector2d::Zero();
	_theta.setZero();
	// In units of the sample noise: the constant is free (a CoG offset's torque, up to 0.06 N m),
	// the gain starts at the model's with its prior spread.
	const double noise2 = _settings.noise_std_n_m * _settings.noise_std_n_m;
	_covariance = Eigen::Vector2d(0.1 * 0.1 / noise2, _settings.prior_std_n_m_s * _settings.prior_std_n_m_s / noise2).asDiagonal();
	_applied = 0.0;
}

double SpinGainEstimator::gain_std_n_m_s() const
{
	return _settings.noise_std_n_m * std::sqrt(std::max(_covariance(1, 1), 0.0));
}

Eigen::Matrix2d SpinGainEstimator::rate_torque_n_m_s() const
{
	// torque += s b w_perp, w_perp = [-b_y, b_x] w_xy
	return _applied * _axis * Eigen::RowVector2d(-_axis.y(), _axis.x());
}

void SpinGainEstimator::update(double dt_s, const Eigen::Vector3d &raw_torque_n_m, const Eigen::Vector3d &rate_rad_s)
{
	if (_failed_rotor < 0 || !(dt_s > 0.0) || !raw_torque_n_m.allFinite() || !rate_rad_s.allFinite()) {
		return;
	}

	const Eigen::Vector2d rate_xy = rate_rad_s.head<2>();
	const double w_perp = _axis.x() * rate_xy.y() - _axis.y() * rate_xy.x();
	// The sample as the model without a learnt gain would have seen it.
	const double y = _axis.dot(raw_torque_n_m.head<2>()) + _applied * w_perp;
	const Eigen::Vector2d phi(1.0, w_perp);
	const double lambda = std::exp(-dt_s / _settings.forgetting_time_s);
	const Eigen::Vector2d k = _covariance * phi / (lambda + phi.dot(_covariance * phi));
	_theta += k * (y - phi.dot(_theta));
	Eigen::Matrix2d updated = _covariance - k * phi.transpose() * _covariance;
	updated = 0.5 * (updated + updated.transpose());

	// Without excitation the forgetting would inflate the covariance without end: it forgets only
	// while the gain is more certain than the prior.
	const double noise2 = _settings.noise_std_n_m * _settings.noise_std_n_m;
	const double prior_gain = _settings.prior_std_n_m_s * _settings.prior_std_n_m_s / noise2;
	_covariance = updated(1, 1) / lambda <= prior_gain ? Eigen::Matrix2d(updated / lambda) : updated;

	_theta[1] = std::clamp(_theta[1], -_settings.slope_max_n_m_s, _settings.slope_max_n_m_s);

	if (gain_std_n_m_s() < _settings.apply_std_n_m_s) {
		_applied = _theta[1];
	}
}

}  // namespace rfa::nmpc
