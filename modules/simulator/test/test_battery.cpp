// SPDX-License-Identifier: MIT
// The battery model against its closed form: open-circuit curve, sag under load, charge drawn.
#include <gtest/gtest.h>

#include <plant/Battery.hpp>

namespace
{

using rfa::sim::Battery;
using rfa::sim::BatteryParams;

TEST(Battery, OpenCircuitCurveIsPiecewiseLinearFromEmptyToFull)
{
	EXPECT_DOUBLE_EQ(Battery::cell_open_circuit_voltage_v(1.0), 4.20);
	EXPECT_DOUBLE_EQ(Battery::cell_open_circuit_voltage_v(0.0), 3.30);
	EXPECT_DOUBLE_EQ(Battery::cell_open_circuit_voltage_v(0.5), 3.83);
	EXPECT_NEAR(Battery::cell_open_circuit_voltage_v(0.55), 0.5 * (3.83 + 3.87), 1e-12);
	EXPECT_DOUBLE_EQ(Battery::cell_open_circuit_voltage_v(1.5), 4.20) << "clamped";
	EXPECT_DOUBLE_EQ(Battery::cell_open_circuit_voltage_v(-0.5), 3.30) << "clamped";

	for (double soc = 0.0; soc < 1.0; soc += 0.01) {
		EXPECT_LT(Battery::cell_open_circuit_voltage_v(soc), Battery::cell_open_circuit_voltage_v(soc + 0.01)) << soc;
	}
}

TEST(Battery, TerminalVoltageSagsByTheCurrentTimesTheResistance)
{
	BatteryParams params;
	params.cells = 4;
	params.resistance_ohm = 0.04;
	params.initial_soc = 0.5;
	Battery battery(params);
	const double v_oc = 4 * 3.83;
	EXPECT_DOUBLE_EQ(battery.voltage_v(), v_oc) << "no load";

	// 20 A through 0.04 ohm: 0.8 V of sag, so the load draws (V_oc - 0.8 V) * 20 A at the terminals.
	const double current_a = 20.0;
	const double power_w = (v_oc - current_a * params.resistance_ohm) * current_a;
	const double dt_s = 0.01;
	battery.step(dt_s, power_w);
	EXPECT_NEAR(battery.current_a(), current_a, 1e-9);
	EXPECT_NEAR(battery.voltage_v(), v_oc - 0.8, 1e-9);
	EXPECT_NEAR(battery.state_of_charge(), 0.5 - current_a * dt_s / (params.capacity_ah * 3600.0), 1e-15);
}

TEST(Battery, IdealSupplyAndOverloadAreHandled)
{
	BatteryParams params;
	params.resistance_ohm = 0.0;
	Battery ideal(params);
	ideal.step(0.001, 168.0);
	EXPECT_DOUBLE_EQ(ideal.voltage_v(), 16.8);
	EXPECT_NEAR(ideal.current_a(), 10.0, 1e-12);

	// Past the maximum power V^2 / 4R the pack delivers V / 2R at half its voltage.
	EXPECT_DOUBLE_EQ(Battery::current_for_power_a(16.8, 0.04, 1e6), 16.8 / 0.08);
	EXPECT_DOUBLE_EQ(Battery::current_for_power_a(16.8, 0.04, -5.0), 0.0) << "no charging from the rotors";
}

TEST(Battery, ChargeRunsOutAtTheCapacity)
{
	BatteryParams params;
	params.resistance_ohm = 0.0;
	params.capacity_ah = 1.0;
	Battery battery(params);

	// 1 Ah at a constant 10 A lasts 360 s; the power follows the open-circuit voltage.
	double t_s = 0.0;

	while (battery.state_of_charge() > 0.0 && t_s < 400.0) {
		battery.step(0.01, 10.0 * battery.open_circuit_voltage_v());
		t_s += 0.01;
	}

	EXPECT_NEAR(t_s, 360.0, 0.05);
	EXPECT_DOUBLE_EQ(battery.state_of_charge(), 0.0);
	battery.reset();
	EXPECT_DOUBLE_EQ(battery.state_of_charge(), 1.0);
	EXPECT_FALSE(BatteryParams{.cells = 0}.valid());
	EXPECT_TRUE(BatteryParams{}.valid());
}

}  // namespace
