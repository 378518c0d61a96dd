// SPDX-License-Identifier: MIT
#include "Battery.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rfa::sim
{

namespace
{

/// Open-circuit voltage of a LiPo cell every 10 % of charge, from empty to full [V]: steep at both
/// ends, a flat plateau around 3.8 V in between.
constexpr std::array<double, 11> kCellVoltage_v{3.30, 3.60, 3.70, 3.75, 3.79, 3.83, 3.87, 3.92, 3.97, 4.07, 4.20};

}  // namespace

Battery::Battery(const BatteryParams &params)
{
	set_params(params);
}

void Battery::set_params(const BatteryParams &params)
{
	_params = params;
	reset();
}

void Battery::reset()
{
	_soc = std::clamp(_params.initial_soc, 0.0, 1.0);
	_current_a = 0.0;
	_voltage_v = open_circuit_voltage_v();
}

double Battery::cell_open_circuit_voltage_v(double soc)
{
	const double x = std::clamp(soc, 0.0, 1.0) * 10.0;
	const size_t i = std::min(static_cast<size_t>(x), kCellVoltage_v.size() - 2);
	const double f = x - static_cast<double>(i);
	return kCellVoltage_v[i] + f * (kCellVoltage_v[i + 1] - kCellVoltage_v[i]);
}

double Battery::current_for_power_a(double open_circuit_v, double resistance_ohm, double power_w)
{
	const double p = std::max(power_w, 0.0);
	const double discriminant = open_circuit_v * open_circuit_v - 4.0 * resistance_ohm * p;

	if (discriminant < 0.0) {
		return open_circuit_v / (2.0 * resistance_ohm);
	}

	// 2P / (V + sqrt(V^2 - 4RP)): the smaller root without cancellation, and P / V at R = 0.
	return 2.0 * p / (open_circuit_v + std::sqrt(discriminant));
}

void Battery::step(double dt_s, double power_w)
{
	const double v_oc = open_circuit_voltage_v();
	_current_a = current_for_power_a(v_oc, _params.resistance_ohm, power_w);
	_voltage_v = v_oc - _current_a * _params.resistance_ohm;
	_soc = std::max(0.0, _soc - _current_a * dt_s / (_params.capacity_ah * 3600.0));
}

}  // namespace rfa::sim
