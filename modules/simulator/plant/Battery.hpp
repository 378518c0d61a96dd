// SPDX-License-Identifier: MIT
#pragma once

namespace rfa::sim
{

/// A LiPo pack as an open-circuit voltage behind an internal resistance (the Rint model, e.g.
/// Chen & Rincon-Mora 2006, IEEE Trans. Energy Conversion 21(2)).
struct BatteryParams {
	int cells{4};
	double capacity_ah{1.5};
	double resistance_ohm{0.04};  ///< whole pack; 0: no sag under load
	double initial_soc{1.0};      ///< state of charge at reset, 0..1

	bool valid() const
	{
		return cells >= 1 && capacity_ah > 0.0 && resistance_ohm >= 0.0 && initial_soc >= 0.0 && initial_soc <= 1.0;
	}
};

/// Terminal voltage V = V_oc(soc) - I R for a load that draws a given power; the state of charge
/// integrates the current. Standalone (no plant types): the ESC model reuses it.
class Battery
{
public:
	explicit Battery(const BatteryParams &params = {});

	void set_params(const BatteryParams &params);
	const BatteryParams &params() const { return _params; }

	/// Back to the initial state of charge, no load.
	void reset();

	/// Draws `power_w` at the terminals for dt_s: I from P = (V_oc - I R) I, then soc -= I dt / C.
	void step(double dt_s, double power_w);

	double voltage_v() const { return _voltage_v; }
	double current_a() const { return _current_a; }
	double state_of_charge() const { return _soc; }
	double open_circuit_voltage_v() const { return _params.cells * cell_open_circuit_voltage_v(_soc); }

	/// Open-circuit voltage of one LiPo cell at a state of charge (clamped to 0..1): piecewise
	/// linear through a typical low-rate discharge curve, 4.20 V full, 3.30 V empty [V].
	static double cell_open_circuit_voltage_v(double soc);

	/// The smaller root of R I^2 - V_oc I + P = 0 (the stable operating point); beyond the pack's
	/// maximum power V_oc^2 / (4 R) the current stays at V_oc / (2 R) [A].
	static double current_for_power_a(double open_circuit_v, double resistance_ohm, double power_w);

private:
	BatteryParams _params;
	double _soc{1.0};
	double _current_a{0.0};
	double _voltage_v{0.0};
};

}  // namespace rfa::sim
