/*
 * param_table.c - the one parameter table: every model and controller
 * parameter's name, quantity, display unit, range, default and help, and the
 * helpers that read and write as_params fields through it.
 *
 * Defaults are SI and written with the factors of sim/units.h, so a value
 * read from scenarios/c26-33l9.ini in its display unit gives the same double
 * (a unit test loads the built-in scenario and compares every field).
 */
#include "sim/param_table.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "airstart/words.h"
#include "control/modes.h"
#include "sim/units.h"

#define OFF(field) offsetof(as_params, field)
#define NUM(name, q, unit, lo, hi, def, field, help) \
	{ name, q, unit, lo, hi, def, NULL, NULL, help, OFF(field) }

static const char *const fuel_logics[] = { "time", "crank", NULL };
/* Order is enum as_engine_fuel. */
static const char *const engine_fuels[] = { "gas", "diesel", "dual-fuel",
                                            NULL };
/* Order is the value: 0 off, 1 on. */
static const char *const off_on[] = { "off", "on", NULL };
/* Order is enum as_speed_filter and enum as_pid_unit. */
static const char *const speed_filters[] = { "none", "notch", "kalman", NULL };
static const char *const pid_units[] = { "rad/s", "rpm", NULL };
static const char *const on_off[] = { "off", "on", NULL };
/* Order is the value: receiver 1, 2, both in parallel. */
static const char *const selectors[] = { "1", "2", "both", NULL };
/* Order is enum as_compressor_mode. */
static const char *const comp_modes[] = { "off", "on", "auto", NULL };

static const as_param_info table[] = {
	/* [engine] Table B.3 */
	NUM("engine.cylinders", AS_QTY_COUNT, "cylinders", 1, AS_MAX_CYLINDERS, 9,
	    cylinders, "number of cylinders n, in line (Table B.3)"),
	NUM("engine.bore", AS_QTY_LENGTH, "m", 0.05, 1.5, 0.26, bore,
	    "cylinder bore B (Table B.3)"),
	NUM("engine.stroke", AS_QTY_LENGTH, "m", 0.05, 2, 0.33, stroke,
	    "piston stroke S = 2r (Table B.3)"),
	NUM("engine.compression_ratio", AS_QTY_NONE, "-", 2, 40, 13,
	    compression_ratio, "compression ratio cr = (Vc+Vd)/Vc (Table B.3)"),
	NUM("engine.rod_ratio", AS_QTY_NONE, "-", 0.05, 0.5, 0.25, rod_ratio,
	    "crank radius over rod length lambda = r/l (Eq. 3.3; not in the thesis)"),
	NUM("engine.piston_mass", AS_QTY_MASS, "kg", 0, 2000, 70, piston_mass,
	    "reciprocating mass per cylinder m_p (Table B.3, Eq. 3.25)"),
	NUM("engine.inertia", AS_QTY_INERTIA, "kgm2", 1, 1e6, 390, inertia,
	    "shaft-line moment of inertia I (Table B.2, Eq. 3.1)"),
	NUM("engine.crank_angle", AS_QTY_ANGLE, "deg", 0, U_DEG(720.0),
	    U_DEG(0.0), crank_angle,
	    "initial crank angle of cylinder 1 from its firing TDC (Table B.3)"),
	NUM("engine.ivc", AS_QTY_ANGLE, "deg", U_DEG(360.0), U_DEG(720.0),
	    U_DEG(499.3), ivc, "air (intake) valve closes, phi_a (Table B.3)"),
	NUM("engine.evo", AS_QTY_ANGLE, "deg", 0, U_DEG(360.0), U_DEG(151.0),
	    evo, "exhaust valve opens, phi_e (Table B.3)"),
	{ "engine.fuel", AS_QTY_CHOICE, "", 0, 2, AS_ENGINE_GAS, engine_fuels,
	  "gas", "the engine's fuel: gas (purge, then gas), diesel (fuel at the "
	  "fuel-on speed) or dual-fuel (diesel start, then gas)",
	  OFF(engine_fuel) },
	NUM("engine.changeover_delay", AS_QTY_TIME, "s", 0, 3600, 30,
	    changeover_delay, "dual-fuel: the start's success to the changeover "
	    "to gas, at the least"),

	/* [combustion] Table B.4, Eq. 3.18 */
	NUM("combustion.start", AS_QTY_ANGLE, "deg", 0, U_DEG(720.0),
	    U_DEG(710.0), comb_start,
	    "start of combustion phi_s, 10 deg before firing TDC (Eq. 3.18)"),
	NUM("combustion.duration", AS_QTY_ANGLE, "deg", U_DEG(1.0),
	    U_DEG(180.0), U_DEG(33.0), comb_duration,
	    "duration of combustion (Table B.4, Eq. 3.18)"),
	NUM("combustion.wiebe_a", AS_QTY_NONE, "-", 0.1, 20, 5, wiebe_a,
	    "Wiebe coefficient a (Table B.4, Eq. 3.18)"),
	NUM("combustion.wiebe_m", AS_QTY_NONE, "-", 0, 10, 3, wiebe_m,
	    "Wiebe coefficient m (Table B.4, Eq. 3.18)"),
	NUM("combustion.efficiency", AS_QTY_NONE, "-", 0, 1, 0.85,
	    comb_efficiency, "combustion efficiency eta_c (Table B.3, Eq. 3.32)"),
	NUM("combustion.ignition_delay", AS_QTY_TIME, "s", 0, 30, 0,
	    ignition_delay, "fuel-on to a live ignition (0: live at fuel-on)"),
	NUM("combustion.slip", AS_QTY_FRACTION, "%", 0, 1, 0, slip,
	    "share of each charge's gas leaving unburned while slip lasts"),
	NUM("combustion.slip_cycles", AS_QTY_NONE, "-", 0, 1000, 3, slip_cycles,
	    "engine cycles from gas admission during which slip applies"),

	/* [fuel] Table B.5 */
	NUM("fuel.heating_value", AS_QTY_SPECIFIC_ENERGY, "MJ/kg", 1e6, 1e8,
	    U_MJKG(47.5), heating_value,
	    "lower heating value of the gas H_LV (Table B.5, Eq. 3.32)"),
	NUM("fuel.k", AS_QTY_MASS_FLOW, "kg/s", 0, 1, 0.0034, fuel_k,
	    "gas mass flow per unit of rack, m_f = k z (Table B.5, Eq. 3.23)"),
	NUM("fuel.rack_max", AS_QTY_NONE, "-", 0, 100, 1.5, rack_max,
	    "upper stop of the fuel rack z, rack units"),
	NUM("fuel.rack_delay", AS_QTY_TIME, "s", 0, 30, 1.6, rack_delay,
	    "fuel-on to gas at the admission valves t_d,f (Table B.5)"),
	NUM("fuel.on_speed", AS_QTY_SPEED, "rpm", 0, U_RPM(500.0), 8.38, on_speed,
	    "fuel-on speed omega_fo (Table B.5, Eq. 2.1)"),
	NUM("fuel.purge_time", AS_QTY_TIME, "s", 0, 600, 3, purge_time,
	    "purge time t_p of the time-based fuel-on logic (Table B.5, Eq. 6.1)"),
	NUM("fuel.purge_factor", AS_QTY_NONE, "-", 0, 100, 6, purge_factor,
	    "manifold volumes to purge before fuel-on, a (Eq. 6.2)"),
	{ "fuel.logic", AS_QTY_CHOICE, "", 0, 1, AS_FUEL_TIME, fuel_logics,
	  "time", "fuel-on logic: time (purge time, Eq. 6.1) or crank (Eq. 6.2)",
	  OFF(fuel_logic) },
	NUM("fuel.gas_density", AS_QTY_DENSITY, "kg/m3", 0.1, 10, 0.68,
	    gas_density, "density of the fuel gas in the exhaust manifold"),
	NUM("fuel.lel", AS_QTY_FRACTION, "%", 0.001, 1, U_PCT(4.4), lel,
	    "lower explosive limit of the gas in air, volume fraction"),

	/* [governor] */
	NUM("governor.speed", AS_QTY_SPEED, "rpm", U_RPM(10.0), U_RPM(1000.0),
	    U_RPM(200.0),
	    gov_speed, "speed reference of the governor after fuel-on"),
	NUM("governor.kp", AS_QTY_RACK_GAIN_SPEED, "s/rad", 0, 1000, 0.2, gov_kp,
	    "governor proportional gain, rack units per rad/s"),
	NUM("governor.ki", AS_QTY_RACK_GAIN_ANGLE, "1/rad", 0, 1000, 0.5, gov_ki,
	    "governor integral gain, rack units per rad of speed error"),

	/* [friction] Table B.1, Eq. 3.42 */
	NUM("friction.static", AS_QTY_TORQUE, "Nm", 0, 1e6, 1400, f_static,
	    "break-away (static) friction torque tau_s (Table B.1, Eq. 3.42)"),
	NUM("friction.coulomb", AS_QTY_TORQUE, "Nm", 0, 1e6, 155, f_coulomb,
	    "Coulomb friction torque tau_c (Table B.1, Eq. 3.42)"),
	NUM("friction.viscous", AS_QTY_DAMPING, "Nms/rad", 0, 1e6, 116,
	    f_viscous, "viscous friction coefficient f_v (Table B.1, Eq. 3.42)"),
	NUM("friction.stribeck", AS_QTY_SPEED, "rad/s", 0.001, 100, 1,
	    f_stribeck, "Stribeck speed omega_s (Table B.1, Eq. 3.42)"),
	NUM("friction.delta", AS_QTY_NONE, "-", 0.1, 10, 2, f_delta,
	    "Stribeck exponent delta (Eq. 3.39; 2 gives Eq. 3.42)"),
	NUM("friction.scale", AS_QTY_NONE, "-", 0, 10, 1, f_scale,
	    "multiplies the whole friction torque (tau_f of the test cases)"),
	NUM("friction.static_scale", AS_QTY_NONE, "-", 0, 10, 1, f_static_scale,
	    "multiplies the static friction tau_s"),
	NUM("friction.coulomb_scale", AS_QTY_NONE, "-", 0, 10, 1,
	    f_coulomb_scale, "multiplies the Coulomb friction tau_c"),
	NUM("friction.viscous_scale", AS_QTY_NONE, "-", 0, 10, 1,
	    f_viscous_scale, "multiplies the viscous coefficient f_v"),
	NUM("friction.stribeck_scale", AS_QTY_NONE, "-", 0, 10, 1,
	    f_stribeck_scale, "multiplies the Stribeck speed omega_s"),

	/* [load] */
	NUM("load.torque", AS_QTY_TORQUE, "Nm", 0, 1e6, 0, load_torque,
	    "water-brake torque opposing motion (Eq. 5.1)"),

	/* [tank] Table B.6, Eqs. 4.1-4.3 */
	NUM("tank.volume", AS_QTY_VOLUME, "m3", 0.001, 100, 0.5, tank_volume,
	    "starting-air bottle volume V_t (Table B.6)"),
	NUM("tank.pressure", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(24.9), tank_pressure,
	    "initial bottle pressure, gauge (Section 5.2, Figure 5.2)"),
	NUM("tank.temperature", AS_QTY_TEMPERATURE, "K", 150, 500, 318,
	    tank_temperature, "initial bottle temperature T_0,t (Table B.6)"),
	/* the class rules' two receivers (airplant.c); 1 is the thesis */
	NUM("tank.count", AS_QTY_COUNT, "-", 1, 2, 1, tank_count,
	    "starting-air receivers: 1, or 2 (receiver 2 is tank2.*)"),
	NUM("tank2.volume", AS_QTY_VOLUME, "m3", 0.001, 100, 0.5, tank2_volume,
	    "receiver 2's volume"),
	NUM("tank2.pressure", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(24.9), tank2_pressure, "receiver 2's initial pressure, gauge"),
	{ "tank.selector", AS_QTY_CHOICE, "", 0, 2, 0, selectors, "1",
	  "the receiver the starter draws on: 1, 2, or both in parallel",
	  OFF(tank_selector) },
	/* the least starting pressure (14.4 bar nominal) plus the low-air
	 * margin: the one in use hands over before it can no longer start */
	NUM("tank.switch_over", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(15.0), tank_switch_over,
	    "two receivers: below this the one in use hands over to the other"),
	/* natural convection inside a 0.5 m3 receiver, the steel wall at
	 * the room's temperature (README, "The receiver and the room") */
	NUM("tank.heat_tau", AS_QTY_TIME, "s", 0, 1e6, 90, tank_heat_tau,
	    "time constant of each receiver's warming toward the room at "
	    "constant mass; not while a start draws air (0: adiabatic)"),
	/* tau = m c_v / (h A) with h as Ra^(1/3): at one shape it grows as
	 * the diameter, V^(1/3) (README, "The receiver and the room") */
	NUM("tank.heat_volume", AS_QTY_VOLUME, "m3", 0, 100, 0.5,
	    tank_heat_volume,
	    "the volume tank.heat_tau holds for: a receiver of volume V "
	    "warms with tank.heat_tau (V / this)^(1/3) (0: tank.heat_tau "
	    "for every volume)"),

	/* [pipe] Table B.6, Eqs. 4.9-4.12 */
	NUM("pipe.diameter", AS_QTY_LENGTH, "mm", 0.001, 1, U_MM(36.0),
	    pipe_diameter, "pipe inner diameter D (Table B.6)"),
	NUM("pipe.length", AS_QTY_LENGTH, "m", 0, 10000, 35, pipe_length,
	    "equivalent pipe length L_e (Table B.6)"),
	NUM("pipe.roughness", AS_QTY_LENGTH, "mm", 0, 0.01, U_MM(0.045),
	    pipe_roughness, "absolute pipe roughness, steel (Table B.6, Eq. 4.12)"),

	/* [valve] Eqs. 4.13, 4.16 */
	/* at most 2 s: the controller's valve holds ACT_MAX_PENDING - 1
	 * samples of delay (checked with control.sample_time) */
	NUM("valve.delay", AS_QTY_TIME, "s", 0, 2, 0.2, valve_delay,
	    "starting-valve delay from command to motion t_d,v (Table B.6)"),
	NUM("valve.open_time", AS_QTY_TIME, "s", 0.001, 60, 0.4,
	    valve_open_time, "valve full stroke, closed to open"),
	NUM("valve.close_time", AS_QTY_TIME, "s", 0.001, 60, 0.4,
	    valve_close_time, "valve full stroke, open to closed"),

	/* [control] Chapter 6 */
	{ "control.mode", AS_QTY_CHOICE, "", 0, AS_MODE_COUNT - 1, AS_MODE_ONOFF,
	  mode_names, "onoff",
	  "starting-air control: onoff, fixed, dual, pid, pid-aw, smc (Ch. 6)",
	  OFF(control_mode) },
	NUM("control.setpoint", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(14.2), setpoint,
	    "pressure set point of the control valve, gauge (Section 6.4)"),
	NUM("control.setpoint_rate", AS_QTY_PRESSURE_RATE, "bar/s",
	    U_BAR(0.01), U_BAR(1e4), U_BAR(50.0), setpoint_rate,
	    "slew limit of the pressure set point"),
	NUM("control.ripple", AS_QTY_SPEED, "rpm", 0, U_RPM(100.0),
	    U_RPM(5.0), ripple,
	    "A_w,max of Eq. 6.17 (reference = on_speed + this); 0: the model's piston ripple at on_speed"),
	NUM("control.sample_time", AS_QTY_TIME, "ms", 0.001, 1, 0.01,
	    sample_time, "sample time of the speed sensor and the controller"),
	{ "control.filter", AS_QTY_CHOICE, "", 0, 2, AS_FILTER_NOTCH,
	  speed_filters, "notch",
	  "speed feedback filter: none, notch (Eq. 6.15, 3 centres), kalman",
	  OFF(speed_filter) },
	NUM("control.sensor_noise", AS_QTY_SPEED, "rpm", 0, U_RPM(100.0), 0,
	    sensor_noise, "standard deviation of the speed sensor's noise"),
	NUM("control.seed", AS_QTY_COUNT, "-", 0, 2147483647.0, 1, seed,
	    "seed of the speed sensor's noise"),
	NUM("control.kalman_bandwidth", AS_QTY_SPEED, "rad/s", 0.1, 100, 3,
	    kalman_bandwidth, "bandwidth of the speed Kalman filter "
	    "(sets its process noise)"),
	NUM("control.notch_zn", AS_QTY_NONE, "-", 0, 1, 0.03, notch_zn,
	    "notch numerator damping zeta_n of Eq. 6.15 (depth zeta_n/zeta_d)"),
	NUM("control.notch_zd_mid", AS_QTY_NONE, "-", 0.01, 2, 0.5, notch_zd_mid,
	    "notch denominator damping zeta_d, middle centre (Eq. 6.15)"),
	NUM("control.notch_zd_outer", AS_QTY_NONE, "-", 0.01, 2, 0.3,
	    notch_zd_outer, "notch denominator damping zeta_d, outer centres "
	    "(lower: steeper edges, Section 6.5)"),
	NUM("control.allocation_q", AS_QTY_NONE, "-", 0.1, 10, 1, allocation_q,
	    "allocation error factor q: set point = q P_d(tau, w) (Eq. 7.1)"),
	NUM("control.setpoint_high", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(14.2), setpoint_high,
	    "dual: set point until the speed reference is reached (Section 6.7)"),
	NUM("control.setpoint_low", AS_QTY_PRESSURE, "bar", 0, U_BAR(400.0),
	    U_BAR(0.0), setpoint_low,
	    "dual: set point after the reference; 0: u1 of Eq. 6.20 on the catalogue (the pressure giving 1.2 x friction at the reference speed)"),
	{ "control.pid_error_unit", AS_QTY_CHOICE, "", 0, 1, AS_PID_RPM,
	  pid_units, "rpm",
	  "unit of the PID error e = w_ref - w, output N m; rpm (NOTES 6: "
	  "with rad/s the engine never reaches fuel-on)",
	  OFF(pid_error_unit) },
	NUM("control.pid_kp", AS_QTY_NONE, "-", -1e6, 1e6, -105, pid_kp,
	    "Kp, N m per error unit; torque = -(Kp e + Kd de/dt + KI int e)"),
	NUM("control.pid_kd", AS_QTY_NONE, "-", -1e6, 1e6, -20, pid_kd,
	    "Kd, N m s per error unit, limited derivative (Eq. 6.31)"),
	NUM("control.pid_ki", AS_QTY_NONE, "-", -1e6, 1e6, -16, pid_ki,
	    "KI, N m per error unit and second (Eq. 6.31)"),
	NUM("control.pid_alpha", AS_QTY_TIME, "s", 0.001, 10, 0.1, pid_alpha,
	    "alpha, time constant limiting the derivative (Eq. 6.31)"),
	NUM("control.smc_k", AS_QTY_NONE, "-", 0, 1000, 0.3, smc_k,
	    "K of Eq. 6.35, rad/s^2"),
	NUM("control.smc_l", AS_QTY_NONE, "-", 0, 1000, 0.2, smc_l,
	    "L of Eq. 6.35, 1/s"),
	NUM("control.smc_eps1", AS_QTY_NONE, "-", 0, 10, 0.1, smc_eps1,
	    "eps1 of the smoothed switch (Eq. 6.45)"),
	NUM("control.smc_eps2", AS_QTY_SPEED, "rad/s", 1e-6, 1000, 0.3,
	    smc_eps2, "eps2 of the smoothed switch (Eq. 6.45)"),
	NUM("control.smc_inertia", AS_QTY_INERTIA, "kgm2", 1, 1e6, 390,
	    smc_inertia, "the controller's estimate of the inertia I^ (Eq. 6.35)"),
	NUM("control.smc_piston_amp", AS_QTY_TORQUE, "Nm", 0, 1e7, 4900,
	    smc_piston_amp, "piston torque amplitude tau_p,a (Eq. 6.13)"),
	NUM("control.smc_comb_amp", AS_QTY_TORQUE, "Nm", 0, 1e7, 23000,
	    smc_comb_amp, "combustion torque bound tau_c,a (Eq. 6.13)"),

	/* [starter] Table B.6, Eqs. 4.17-4.18 */
	NUM("starter.gear_ratio", AS_QTY_NONE, "-", 1, 1000, 260.0 / 11.0,
	    gear_ratio, "flywheel teeth over pinion teeth i (Table B.6)"),
	NUM("starter.disengage_speed", AS_QTY_SPEED, "rpm", 0, U_RPM(1000.0),
	    15.7,
	    disengage_speed, "starter disengagement speed omega_d (Table B.6)"),
	{ "starter.catalogue", AS_QTY_FILE, "", 0, 0, 0, NULL,
	  "starter-catalogue.csv",
	  "CSV of starter torque and air flow (Eqs. 4.17-4.18)",
	  OFF(catalogue) },

	/* [exhaust] */
	NUM("exhaust.volume", AS_QTY_VOLUME, "m3", 0.001, 100, 0.175,
	    exhaust_volume, "exhaust manifold volume V_ex (Eq. 6.2)"),
	NUM("exhaust.initial_lel", AS_QTY_FRACTION, "%", 0, 10, 0, exhaust_gas,
	    "unburned gas in the manifold at the start, fraction of the LEL"),
	NUM("exhaust.gas_warning", AS_QTY_FRACTION, "%", 0.01, 1, U_PCT(20),
	    gas_warning, "gas warning level of the manifold's detector, of LEL"),
	NUM("exhaust.gas_alarm", AS_QTY_FRACTION, "%", 0.01, 1, U_PCT(40),
	    gas_alarm, "gas alarm level of the manifold's detector, of LEL"),
	{ "exhaust.gas_trip", AS_QTY_CHOICE, "", 0, 1, 1, off_on, "on",
	  "on: the gas alarm shuts the gas off and latches a shutdown, "
	  "aborting a start or stopping a running engine (IGC); off for "
	  "controller studies", OFF(gas_trip) },

	/* [alarm] deadbands: an alarm clears only a margin past the level
	 * that raised it (README, "Alarms") */
	NUM("alarm.gas_deadband", AS_QTY_FRACTION, "%", 0, 0.9, U_PCT(40),
	    gas_deadband, "a gas warning or alarm clears below its level less "
	    "this share of it (40 %: the gas alarm at 40 %LEL clears below "
	    "24 %LEL)"),
	NUM("alarm.low_air_deadband", AS_QTY_FRACTION, "%", 0, 1, U_PCT(5),
	    low_air_deadband, "low air clears at its level plus this share "
	    "of it"),

	/* [air] Table B.7 */
	NUM("air.p_atm", AS_QTY_PRESSURE_ABS, "bar", 50000, 200000, 101325,
	    p_atm_abs, "atmospheric pressure, absolute"),
	NUM("air.kappa", AS_QTY_NONE, "-", 1.01, 2, 1.4, kappa,
	    "heat capacity ratio kappa (Table B.7)"),
	NUM("air.gas_constant", AS_QTY_GAS_CONSTANT, "J/(kg*K)", 1, 10000,
	    287.058, gas_constant, "specific gas constant of air R (Table B.7)"),
	NUM("air.viscosity", AS_QTY_VISCOSITY, "Pa*s", 1e-7, 1, 1.983e-5,
	    viscosity, "dynamic viscosity of air mu_a (Table B.7, Eq. 4.4)"),
	NUM("air.density", AS_QTY_DENSITY, "kg/m3", 0.1, 10, 1.2, density_atm,
	    "atmospheric air density, for air used in m3 (Table B.7)"),
	/* the class rules' consecutive starts without recharging: 6 for a
	 * non-reversible propulsion engine (12 reversible), 3 for a
	 * generator set's engine; shown beside "starts remaining" */
	NUM("air.starts_required", AS_QTY_COUNT, "-", 1, 100, 6,
	    starts_required, "consecutive starts the receivers must hold (6: "
	    "non-reversible propulsion engine; 3: generator set)"),

	/* [sequence] */
	NUM("sequence.time_limit", AS_QTY_TIME, "s", 0.1, 3600, 30, time_limit,
	    "a start that has not ended by this time fails"),
	NUM("sequence.fuel_on_timeout", AS_QTY_TIME, "s", 0.1, 3600, 20,
	    fuel_on_timeout, "fuel-on must come within this time of the start"),
	NUM("sequence.success_fraction", AS_QTY_NONE, "-", 0.1, 1, 0.9,
	    success_fraction, "success: speed at least this times governor.speed"),
	NUM("sequence.ignition_timeout", AS_QTY_TIME, "s", 0.1, 600, 0.5,
	    ignition_timeout, "failed ignition: no combustion this long after "
	    "the first charge of gas meets its ignition shuts the gas off and "
	    "ends the start"),

	/* [interlock] what refuses a start (interlock.c) */
	{ "interlock.low_air", AS_QTY_CHOICE, "", 0, 1, 1, on_off, "on",
	  "refuse a start with the bottle below the least starting pressure "
	  "plus the margin", OFF(il_low_air) },
	NUM("interlock.low_air_margin", AS_QTY_PRESSURE, "bar", 0, 1e7,
	    U_BAR(0.5), il_low_air_margin,
	    "margin above the least starting pressure of the low-air interlock"),
	{ "interlock.turning_gear", AS_QTY_CHOICE, "", 0, 1, 1, on_off, "on",
	  "refuse a start while the turning gear is engaged",
	  OFF(il_turning_gear) },
	{ "interlock.repurge", AS_QTY_CHOICE, "", 0, 1, 1, on_off, "on",
	  "refuse a start while a blow-through is pending after a failed "
	  "ignition or a gas trip", OFF(il_repurge) },
	{ "interlock.shutdown", AS_QTY_CHOICE, "", 0, 1, 1, on_off, "on",
	  "refuse a start while a shutdown (the gas trip, 'shutdown') is "
	  "latched and not reset", OFF(il_shutdown) },
	NUM("interlock.max_attempts", AS_QTY_COUNT, "-", 0, 100, 3,
	    il_max_attempts, "refuse a start after this many consecutive "
	    "failed starts on the bottle (0: off)"),

	/* [purge] the blow-through */
	NUM("purge.revolutions", AS_QTY_ANGLE, "rev", 0, 1000.0 * 2.0 * AS_PI,
	    3.0 * 2.0 * AS_PI, purge_revs,
	    "a blow-through turns the engine on air at least this many "
	    "revolutions"),
	NUM("purge.until_lel", AS_QTY_FRACTION, "%", 0, 1, U_PCT(1),
	    purge_until_lel, "and until the manifold gas is below this, of LEL"),

	/* [compressor] recharges the receiver while the simulation runs
	 * (airplant.c); off by default, so nothing else changes */
	{ "compressor.mode", AS_QTY_CHOICE, "", 0, 2, AS_COMP_OFF, comp_modes,
	  "off", "on: runs now, stops at the cut-out; auto: also starts "
	  "below the cut-in", OFF(comp_mode) },
	/* 30 m3/h fills the 0.5 m3 receiver from empty to 25 bar in about
	 * 25 min: class rules ask for the receivers charged from empty in
	 * an hour, which two such receivers on one compressor just meet */
	NUM("compressor.rate", AS_QTY_VOLUME_FLOW, "m3/h", 1e-6, 1.0,
	    30.0 / 3600.0, comp_rate,
	    "free air delivered (at air.density), entering at tank.temperature"),
	/* cut-out at the 25 bar working pressure the scenario's full
	 * receiver (24.9 bar) stands at, below its 30 bar design pressure;
	 * cut-in 4 bar lower, a usual switch differential: a full receiver
	 * does not start it, one start (down to about 15 bar) does */
	/* ranges so that each end leaves room for the other (cut-in below
	 * cut-out, param_check.c) */
	NUM("compressor.cut_in", AS_QTY_PRESSURE, "bar", 0, U_BAR(399.0),
	    U_BAR(21.0), comp_cut_in,
	    "auto: the compressor starts when the receiver falls below this"),
	NUM("compressor.cut_out", AS_QTY_PRESSURE, "bar", U_BAR(1.0),
	    U_BAR(400.0),
	    U_BAR(25.0), comp_cut_out,
	    "the compressor stops when the receiver reaches this (at most "
	    "the receiver's design pressure)"),

	/* [solver] */
	NUM("solver.rtol", AS_QTY_NONE, "-", 1e-12, 1e-2, 1e-6, rtol,
	    "relative tolerance of the integrator"),
	/* at least 0.5 deg (the bench's fine run): 0.01 deg made a start
	 * take seconds of CPU for no accuracy the tolerance does not give */
	NUM("solver.max_step", AS_QTY_ANGLE, "deg", U_DEG(0.5), U_DEG(90.0),
	    U_DEG(15.0), max_step_angle, "largest crank travel per integrator step"),
};

#define N_PARAMS ((int)(sizeof table / sizeof table[0]))

/* Other spellings scripts may use; each maps to a name in the table. */
static const struct { const char *alias, *name; } aliases[] = {
	{ "air.p_atm_abs", "air.p_atm" },
	{ "engine.initial_angle", "engine.crank_angle" },
	{ "exhaust.gas", "exhaust.initial_lel" },
	{ "exhaust.gas_lel", "exhaust.initial_lel" },
	{ "friction.breakaway", "friction.static" },
	/* the rack delay's name before the ignition became live at fuel-on */
	{ "fuel.ignition_delay", "fuel.rack_delay" },
	{ "starter.ratio", "starter.gear_ratio" },
};

#define N_ALIASES ((int)(sizeof aliases / sizeof aliases[0]))

static double *dbl_field(as_params *p, const as_param_info *pi)
{
	return (double *)(void *)((char *)p + pi->offset);
}

static int *int_field(as_params *p, const as_param_info *pi)
{
	return (int *)(void *)((char *)p + pi->offset);
}

static int is_int_qty(as_quantity q)
{
	return q == AS_QTY_COUNT || q == AS_QTY_CHOICE;
}

/* Store without a range check: for defaults, which the tests keep in
 * range. */
static void store(as_params *p, const as_param_info *pi, double si)
{
	if (pi->qty == AS_QTY_FILE)
		return;
	if (is_int_qty(pi->qty))
		*int_field(p, pi) = (int)si;
	else
		*dbl_field(p, pi) = si;
}

static void choices_list(const as_param_info *pi, char *buf, size_t len)
{
	size_t o = 0;

	buf[0] = '\0';
	for (int i = 0; pi->choices[i]; i++) {
		int n = snprintf(buf + o, len - o, "%s%s", i ? ", " : "",
		                 pi->choices[i]);
		if (n < 0 || (size_t)n >= len - o)
			break;
		o += (size_t)n;
	}
}

int as_param_count(void)
{
	return N_PARAMS;
}

const as_param_info *as_param_at(int i)
{
	return i >= 0 && i < N_PARAMS ? &table[i] : NULL;
}

const as_param_info *as_param_find(const char *name)
{
	if (!name)
		return NULL;
	for (int i = 0; i < N_PARAMS; i++)
		if (strcmp(table[i].name, name) == 0)
			return &table[i];
	for (int i = 0; i < N_ALIASES; i++)
		if (strcmp(aliases[i].alias, name) == 0)
			return as_param_find(aliases[i].name);
	return NULL;
}

const char *as_param_suggest(const char *name)
{
	int best = 0, best_d = -1;

	for (int i = 0; i < N_PARAMS; i++) {
		int d = as_edit_distance(name ? name : "", table[i].name);
		if (best_d < 0 || d < best_d) {
			best = i;
			best_d = d;
		}
	}
	return table[best].name;
}

void params_defaults(as_params *p)
{
	memset(p, 0, sizeof *p);
	for (int i = 0; i < N_PARAMS; i++)
		store(p, &table[i], table[i].def);
	snprintf(p->catalogue, sizeof p->catalogue, "%s",
	         as_param_find("starter.catalogue")->def_text);
}

double param_get(const as_params *p, const as_param_info *pi)
{
	const char *base = (const char *)p + pi->offset;

	if (pi->qty == AS_QTY_FILE)
		return 0;
	if (is_int_qty(pi->qty))
		return *(const int *)(const void *)base;
	return *(const double *)(const void *)base;
}

int param_set(as_params *p, const as_param_info *pi, double si,
              char *err, size_t errlen)
{
	char v[40], lo[40], hi[40];

	if (pi->qty == AS_QTY_FILE) {
		snprintf(err, errlen, "%s takes a file name, not a number", pi->name);
		return -1;
	}
	if (!isfinite(si) || si < pi->min || si > pi->max ||
	    (is_int_qty(pi->qty) && si != floor(si))) {
		/* 12 digits hide the round-off of "99 deg" -> rad -> deg */
		double x = si, xlo = pi->min, xhi = pi->max;
		if (pi->qty != AS_QTY_CHOICE) {
			as_unit_from_si(pi->qty, pi->unit, si, &x);
			as_unit_from_si(pi->qty, pi->unit, pi->min, &xlo);
			as_unit_from_si(pi->qty, pi->unit, pi->max, &xhi);
		}
		unit_locale l;
		unit_locale_push(&l);
		snprintf(v, sizeof v, "%.12g", x);
		snprintf(lo, sizeof lo, "%.6g", xlo);
		snprintf(hi, sizeof hi, "%.6g", xhi);
		unit_locale_pop(&l);
		const char *sp = strcmp(pi->unit, "-") && pi->unit[0] ? " " : "";
		const char *u = sp[0] ? pi->unit : "";
		snprintf(err, errlen, "%s = %s%s%s is out of range; allowed %s .. %s%s%s",
		         pi->name, v, sp, u, lo, hi, sp, u);
		return -1;
	}
	store(p, pi, si);
	return 0;
}

static void trim_copy(const char *text, char *out, size_t len)
{
	const char *s = text ? text : "";

	while (*s == ' ' || *s == '\t')
		s++;
	size_t n = strlen(s);
	while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' ||
	                 s[n - 1] == '\r' || s[n - 1] == '\n'))
		n--;
	if (n >= len)
		n = len - 1;
	memcpy(out, s, n);
	out[n] = '\0';
}

static int set_choice(as_params *p, const as_param_info *pi, const char *text,
                      char *err, size_t errlen)
{
	char want[64], list[160];

	trim_copy(text, want, sizeof want);
	for (int i = 0; pi->choices[i]; i++) {
		const char *c = pi->choices[i];
		size_t k = 0;
		while (c[k] && want[k] && (c[k] | 0x20) == (want[k] | 0x20))
			k++;
		if (c[k] == '\0' && want[k] == '\0') {
			*int_field(p, pi) = i;
			return 0;
		}
	}
	choices_list(pi, list, sizeof list);
	snprintf(err, errlen, "%s: '%s' is not a choice; use %s", pi->name, want,
	         list);
	return -1;
}

static int set_file(as_params *p, const as_param_info *pi, const char *text,
                    char *err, size_t errlen)
{
	char path[AS_PATH_MAX + 1];

	trim_copy(text, path, sizeof path);
	if (path[0] == '\0') {
		snprintf(err, errlen, "%s: empty file name; give a path", pi->name);
		return -1;
	}
	if (strlen(path) >= AS_PATH_MAX) {
		snprintf(err, errlen, "%s: file name too long; at most %d characters",
		         pi->name, AS_PATH_MAX - 1);
		return -1;
	}
	memcpy((char *)p + pi->offset, path, strlen(path) + 1);
	return 0;
}

int param_set_text(as_params *p, const as_param_info *pi, const char *text,
                   char *err, size_t errlen)
{
	double si;

	if (pi->qty == AS_QTY_CHOICE)
		return set_choice(p, pi, text, err, errlen);
	if (pi->qty == AS_QTY_FILE)
		return set_file(p, pi, text, err, errlen);
	if (unit_parse_named(pi->qty, pi->unit, pi->name, text, &si,
	                     err, errlen) < 0)
		return -1;
	return param_set(p, pi, si, err, errlen);
}

/*
 * A number for people: six significant digits in the display unit, so
 * that 8.38 rad/s reads "80.0231" rpm rather than every digit of the
 * double, while what was typed in that unit ("80", "24.9", "1.01325")
 * comes back as typed; whole numbers keep all their digits (a seed of
 * 2147483647).  Files and programs that read a value back use
 * param_format (shortest exact text) or param_format_exact instead.
 */
static void param_display_number(double v, char *buf, size_t len)
{
	unit_locale l;

	unit_locale_push(&l);
	if (v == floor(v) && fabs(v) < 1e15)
		snprintf(buf, len, "%.0f", v == 0 ? 0.0 : v);
	else
		snprintf(buf, len, "%.6g", v);
	unit_locale_pop(&l);
}

void param_format_si(const as_param_info *pi, double si, char *buf, size_t len)
{
	double x;

	if (pi->qty == AS_QTY_CHOICE) {
		int n = 0;
		while (pi->choices[n])
			n++;
		if (si >= 0 && si < n && si == floor(si))
			snprintf(buf, len, "%s", pi->choices[(int)si]);
		else
			unit_shortest(si, buf, len);
		return;
	}
	if (unit_shortest_si(pi->qty, pi->unit, si, buf, len) == 0)
		return;
	if (as_unit_from_si(pi->qty, pi->unit, si, &x) == 0)
		unit_shortest(x, buf, len);
	else
		unit_shortest(si, buf, len);
}

void param_show_si(const as_param_info *pi, double si, char *buf, size_t len)
{
	double x;

	if (pi->qty == AS_QTY_CHOICE || pi->qty == AS_QTY_FILE) {
		param_format_si(pi, si, buf, len);
		return;
	}
	if (unit_display_exact(pi->qty, pi->unit, si, &x) == 0 ||
	    as_unit_from_si(pi->qty, pi->unit, si, &x) == 0)
		param_display_number(x, buf, len);
	else
		param_display_number(si, buf, len);
}

void as_param_show_si(const as_param_info *pi, double si, char *buf,
                      size_t len)
{
	param_show_si(pi, si, buf, len);
}

void param_format(const as_params *p, const as_param_info *pi,
                  char *buf, size_t len)
{
	if (pi->qty == AS_QTY_FILE) {
		snprintf(buf, len, "%s", (const char *)p + pi->offset);
		return;
	}
	param_format_si(pi, param_get(p, pi), buf, len);
	if (pi->unit[0] && strcmp(pi->unit, "-") != 0) {
		size_t n = strlen(buf);
		snprintf(buf + n, len - n, " %s", pi->unit);
	}
}

void param_show(const as_params *p, const as_param_info *pi, char *buf,
                size_t len)
{
	if (pi->qty == AS_QTY_FILE) {
		snprintf(buf, len, "%s", (const char *)p + pi->offset);
		return;
	}
	param_show_si(pi, param_get(p, pi), buf, len);
	if (pi->unit[0] && strcmp(pi->unit, "-") != 0) {
		size_t n = strlen(buf);
		snprintf(buf + n, len - n, " %s", pi->unit);
	}
}

int param_format_exact(const as_param_info *pi, double si, char *buf,
                       size_t len)
{
	double x;
	const char *si_unit = unit_si_name(pi->qty);

	if (pi->qty == AS_QTY_CHOICE || pi->qty == AS_QTY_FILE || !si_unit)
		return -1;
	if (unit_display_exact(pi->qty, pi->unit, si, &x) == 0) {
		unit_shortest(x, buf, len);
		return 0;
	}
	unit_shortest(si, buf, len);
	size_t n = strlen(buf);
	snprintf(buf + n, len - n, " %s", si_unit);
	return 0;
}
