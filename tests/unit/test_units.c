/*
 * test_units.c - unit conversions against hand values, rejection of bad
 * values, and the consistency of the one parameter table.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/params.h"
#include "sim/param_table.h"
#include "sim/units.h"

/* cmocka's float comparison is single precision: compare doubles here. */
#define assert_near(a, b, tol) near_((a), (b), (tol), #a, __LINE__)

static void near_(double a, double b, double tol, const char *what, int line)
{
	if (!(fabs(a - b) <= tol))
		fail_msg("line %d: %s = %.17g, expected %.17g +- %g", line, what, a,
		         b, tol);
}

static double parse_ok(as_quantity q, const char *unit, const char *text)
{
	char err[256] = "";
	double v = -12345;

	if (as_unit_parse(q, unit, text, &v, err, sizeof err) != 0)
		fail_msg("'%s' rejected: %s", text, err);
	return v;
}

static void parse_bad(as_quantity q, const char *unit, const char *text,
                      const char *needle)
{
	char err[256] = "";
	double v = -12345;

	assert_int_equal(as_unit_parse(q, unit, text, &v, err, sizeof err), -1);
	assert_true(v == -12345); /* untouched */
	if (needle && !strstr(err, needle))
		fail_msg("'%s': message '%s' lacks '%s'", text, err, needle);
}

static void test_hand_values(void **state)
{
	(void)state;
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "30 bar") == 3e6);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "30") == 3e6);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "30 barg") == 3e6);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "3 MPa") == 3e6);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "3000 kPa") == 3e6);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "250 mbar") == 25000);
	/* 1 psi = 0.45359237 kg * 9.80665 m/s^2 / (0.0254 m)^2 */
	assert_near(parse_ok(AS_QTY_PRESSURE, "bar", "435 psi"),
	                    435 * 0.45359237 * 9.80665 / (0.0254 * 0.0254), 1e-6);
	assert_near(parse_ok(AS_QTY_PRESSURE, "bar", "435 psi"),
	                    2999219.42, 0.01);
	assert_true(parse_ok(AS_QTY_PRESSURE_ABS, "bar", "1.01325 bara") ==
	            1.01325 * 1e5);
	assert_true(parse_ok(AS_QTY_PRESSURE_ABS, "bar", "101325 Pa") == 101325);
	assert_true(parse_ok(AS_QTY_PRESSURE_RATE, "bar/s", "50") == 5e6);
	assert_near(parse_ok(AS_QTY_SPEED, "rad/s", "80 rpm"),
	                    8.37758041, 1e-8);
	assert_near(parse_ok(AS_QTY_SPEED, "rad/s", "80rpm"),
	                    8.37758041, 1e-8);
	assert_near(parse_ok(AS_QTY_SPEED, "rad/s", "80 r/min"),
	                    8.37758041, 1e-8);
	assert_true(parse_ok(AS_QTY_SPEED, "rpm", "8.38 rad/s") == 8.38);
	assert_true(parse_ok(AS_QTY_VOLUME, "m3", "1500 l") == 1.5);
	assert_true(parse_ok(AS_QTY_VOLUME, "m3", "1500 L") == 1.5);
	assert_true(parse_ok(AS_QTY_VOLUME, "m3", "1500 dm3") == 1.5);
	assert_true(parse_ok(AS_QTY_VOLUME, "m3", "0.5 m^3") == 0.5);
	assert_near(parse_ok(AS_QTY_TEMPERATURE, "K", "20 degC"),
	                    293.15, 1e-12);
	assert_near(parse_ok(AS_QTY_TEMPERATURE, "K", "-40 C"),
	                    233.15, 1e-12);
	assert_near(parse_ok(AS_QTY_ANGLE, "deg", "499.3"),
	                    8.714429, 1e-6);
	assert_near(parse_ok(AS_QTY_ANGLE, "rad", "499.3 deg"),
	                    499.3 / 180 * 3.14159265358979, 1e-12);
	assert_near(parse_ok(AS_QTY_ANGLE, "deg", "1 rev"),
	                    2 * 3.14159265358979, 1e-12);
	assert_true(parse_ok(AS_QTY_TIME, "s", "1 h") == 3600);
	assert_true(parse_ok(AS_QTY_TIME, "s", "2 min") == 120);
	assert_true(parse_ok(AS_QTY_TIME, "s", "250 ms") == 0.25);
	assert_true(parse_ok(AS_QTY_TORQUE, "Nm", "1.4 kNm") == 1400);
	assert_true(parse_ok(AS_QTY_TORQUE, "Nm", "155 N*m") == 155);
	assert_true(parse_ok(AS_QTY_INERTIA, "kgm2", "390 kg*m^2") == 390);
	assert_true(parse_ok(AS_QTY_DAMPING, "Nms/rad", "116 Nm/(rad/s)") == 116);
	assert_true(parse_ok(AS_QTY_LENGTH, "mm", "36") == 0.036);
	assert_near(parse_ok(AS_QTY_LENGTH, "m", "3.6 cm"), 0.036, 1e-17);
	assert_true(parse_ok(AS_QTY_MASS, "kg", "70000 g") == 70);
	assert_true(parse_ok(AS_QTY_MASS_FLOW, "kg/s", "3600 kg/h") == 1);
	assert_near(parse_ok(AS_QTY_MASS_FLOW, "kg/s", "3.4 g/s"), 0.0034, 1e-18);
	assert_true(parse_ok(AS_QTY_SPECIFIC_ENERGY, "MJ/kg", "47.5") == 47.5e6);
	assert_true(parse_ok(AS_QTY_SPECIFIC_ENERGY, "MJ/kg", "47500 kJ/kg") ==
	            47.5e6);
	assert_true(parse_ok(AS_QTY_DENSITY, "kg/m3", "1.2") == 1.2);
	assert_near(parse_ok(AS_QTY_VISCOSITY, "Pa*s", "19.83 mPa*s"), 0.01983, 1e-17);
	assert_true(parse_ok(AS_QTY_GAS_CONSTANT, "J/(kg*K)", "287 J/kgK") == 287);
	assert_near(parse_ok(AS_QTY_RACK_GAIN_SPEED, "s/rad", "1 1/rpm"),
	                    60 / (2 * 3.14159265358979), 1e-12);
	assert_true(parse_ok(AS_QTY_RACK_GAIN_ANGLE, "1/rad", "0.5") == 0.5);
	assert_near(parse_ok(AS_QTY_FRACTION, "%", "4.4"), 0.044, 1e-17);
	assert_true(parse_ok(AS_QTY_FRACTION, "%", "50 %") == 0.5);
	assert_true(parse_ok(AS_QTY_FRACTION, "%", "0.5 -") == 0.5);
	assert_true(parse_ok(AS_QTY_NONE, "-", " 13 ") == 13);
	assert_true(parse_ok(AS_QTY_NONE, "-", "13 -") == 13);
	assert_true(parse_ok(AS_QTY_NONE, "-", "1e-6") == 1e-6);
	assert_true(parse_ok(AS_QTY_COUNT, "cylinders", "9") == 9);
	assert_true(parse_ok(AS_QTY_PRESSURE, "bar", "30 BAR") == 3e6);
	assert_near(parse_ok(AS_QTY_SPEED, "rad/s", "80 RPM"),
	                    8.37758041, 1e-8);
}

static void test_from_si(void **state)
{
	double x;

	(void)state;
	assert_int_equal(as_unit_from_si(AS_QTY_PRESSURE, "bar", 3e6, &x), 0);
	assert_true(x == 30);
	assert_int_equal(as_unit_from_si(AS_QTY_TEMPERATURE, "degC", 293.15, &x),
	                 0);
	assert_near(x, 20, 1e-12);
	assert_int_equal(as_unit_from_si(AS_QTY_SPEED, "rpm", 15.7, &x), 0);
	assert_near(x, 149.92395, 1e-5);
	assert_int_equal(as_unit_from_si(AS_QTY_VOLUME, "bar", 1, &x), -1);
	assert_int_equal(as_unit_from_si(AS_QTY_CHOICE, "-", 1, &x), -1);
}

static void test_rejects(void **state)
{
	char err[256];
	double v = -1;

	(void)state;
	parse_bad(AS_QTY_VOLUME, "m3", "30 bar", "30 bar is a pressure");
	parse_bad(AS_QTY_VOLUME, "m3", "30 bar", "use m3, l, L, dm3");
	parse_bad(AS_QTY_PRESSURE, "bar", "80 rpm", "is a speed");
	parse_bad(AS_QTY_TIME, "s", "3 deg", "is an angle");
	parse_bad(AS_QTY_PRESSURE, "bar", "30 bar x", "unknown unit");
	parse_bad(AS_QTY_PRESSURE, "bar", "30 furlongs", "use bar, psi");
	parse_bad(AS_QTY_PRESSURE, "bar", "", "empty");
	parse_bad(AS_QTY_PRESSURE, "bar", "   ", "empty");
	parse_bad(AS_QTY_PRESSURE, "bar", "nan", "not a number");
	parse_bad(AS_QTY_PRESSURE, "bar", "inf", "not a number");
	parse_bad(AS_QTY_PRESSURE, "bar", "-infinity", "not a number");
	parse_bad(AS_QTY_PRESSURE, "bar", "1e999", "not a number");
	parse_bad(AS_QTY_PRESSURE, "bar", "0x10", NULL);
	parse_bad(AS_QTY_PRESSURE, "bar", "abc", "not a number");
	parse_bad(AS_QTY_PRESSURE, "bar", "30,5", NULL);
	parse_bad(AS_QTY_PRESSURE, "bar", "30 bara", "absolute pressure");
	parse_bad(AS_QTY_COUNT, "cylinders", "9.5", "whole number");
	parse_bad(AS_QTY_COUNT, "cylinders", "9 bar", "pressure");
	parse_bad(AS_QTY_SPECIFIC_ENERGY, "MJ/kg", "1e307", "too large");
	parse_bad(AS_QTY_CHOICE, "", "1", NULL);
	parse_bad(AS_QTY_FILE, "", "1", NULL);

	assert_int_equal(unit_parse_named(AS_QTY_VOLUME, "m3", "tank.volume",
	                                  "30 bar", &v, err, sizeof err), -1);
	assert_string_equal(err, "30 bar is a pressure; tank.volume is a volume: "
	                    "use m3, l, L, dm3, m^3");
	assert_int_equal(unit_parse_named(AS_QTY_VOLUME, "m3", "tank.volume",
	                                  "lots", &v, err, sizeof err), -1);
	assert_non_null(strstr(err, "tank.volume: 'lots' is not a number"));
	assert_true(v == -1);
}

/* Every unit as_unit_list names is accepted, and converts back to 1. */
static void test_unit_lists(void **state)
{
	(void)state;
	for (int q = AS_QTY_NONE; q < AS_QTY_COUNT_; q++) {
		char list[200], *save = NULL;
		snprintf(list, sizeof list, "%s", as_unit_list((as_quantity)q));
		assert_non_null(as_quantity_name((as_quantity)q));
		for (char *u = strtok_r(list, " ", &save); u;
		     u = strtok_r(NULL, " ", &save)) {
			char text[64], err[256];
			double si, back;
			snprintf(text, sizeof text, "1 %s", u);
			if (as_unit_parse((as_quantity)q, u, text, &si, err,
			                  sizeof err) != 0)
				fail_msg("%s: %s", text, err);
			assert_int_equal(as_unit_from_si((as_quantity)q, u, si, &back),
			                 0);
			assert_near(back, 1, 1e-12);
		}
	}
}

static void test_table_entries(void **state)
{
	(void)state;
	assert_true(as_param_count() > 60);
	assert_null(as_param_at(-1));
	assert_null(as_param_at(as_param_count()));
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		double x;
		assert_non_null(pi->name);
		assert_non_null(strchr(pi->name, '.'));
		assert_null(strchr(strchr(pi->name, '.') + 1, '.'));
		assert_non_null(pi->unit);
		assert_true(pi->help && pi->help[0]);
		assert_ptr_equal(as_param_find(pi->name), pi);
		for (int j = 0; j < i; j++)
			if (strcmp(as_param_at(j)->name, pi->name) == 0)
				fail_msg("%s twice", pi->name);
		if (pi->qty == AS_QTY_FILE) {
			assert_non_null(pi->def_text);
			continue;
		}
		if (!(pi->def >= pi->min && pi->def <= pi->max && pi->min <= pi->max))
			fail_msg("%s default %g outside %g .. %g", pi->name, pi->def,
			         pi->min, pi->max);
		if (pi->qty == AS_QTY_CHOICE) {
			assert_string_equal(pi->choices[(int)pi->def], pi->def_text);
			continue;
		}
		if (as_unit_from_si(pi->qty, pi->unit, pi->def, &x) != 0)
			fail_msg("%s: display unit '%s' is not a %s", pi->name, pi->unit,
			         as_quantity_name(pi->qty));
	}
	assert_null(as_param_find("tank.nothing"));
	assert_null(as_param_find(NULL));
	assert_ptr_equal(as_param_find("air.p_atm_abs"), as_param_find("air.p_atm"));
}

/* The names DESIGN.md promises scripts. */
static void test_stable_names(void **state)
{
	static const char *const names[] = {
		"tank.volume", "tank.pressure", "tank.temperature",
		"engine.cylinders", "engine.inertia", "engine.crank_angle",
		"friction.static", "friction.coulomb", "friction.viscous",
		"friction.stribeck", "friction.scale", "control.mode",
		"control.setpoint", "fuel.logic", "fuel.on_speed",
		"fuel.purge_time", "load.torque", "starter.catalogue",
	};
	(void)state;
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (!as_param_find(names[i]))
			fail_msg("%s missing", names[i]);
	const as_param_info *m = as_param_find("control.mode");
	const char *modes[] = { "onoff", "fixed", "dual", "pid", "pid-aw", "smc" };
	for (int i = 0; i < 6; i++)
		assert_string_equal(m->choices[i], modes[i]);
}

static void test_suggest(void **state)
{
	(void)state;
	assert_string_equal(as_param_suggest("tank.volum"), "tank.volume");
	assert_string_equal(as_param_suggest("frction.static"), "friction.static");
	assert_string_equal(as_param_suggest("control.mod"), "control.mode");
	assert_string_equal(as_param_suggest("tank.presure"), "tank.pressure");
	assert_non_null(as_param_suggest(""));
	assert_non_null(as_param_suggest(NULL));
}

static void test_set_and_format(void **state)
{
	as_params p, before;
	char err[256], buf[128];
	const as_param_info *vol = as_param_find("tank.volume");

	(void)state;
	params_defaults(&p);
	before = p;
	assert_int_equal(param_set_text(&p, vol, "300 m3", err, sizeof err), -1);
	assert_string_equal(err, "tank.volume = 300 m3 is out of range; allowed "
	                    "0.001 .. 100 m3");
	assert_int_equal(param_set_text(&p, vol, "30 bar", err, sizeof err), -1);
	assert_string_equal(err, "30 bar is a pressure; tank.volume is a volume: "
	                    "use m3, l, L, dm3, m^3");
	assert_true(memcmp(&p, &before, sizeof p) == 0);

	assert_int_equal(param_set_text(&p, vol, "1500 l", err, sizeof err), 0);
	assert_true(p.tank_volume == 1.5);
	param_format(&p, vol, buf, sizeof buf);
	assert_string_equal(buf, "1.5 m3");
	param_format(&p, as_param_find("tank.pressure"), buf, sizeof buf);
	assert_string_equal(buf, "24.9 bar");
	param_format(&p, as_param_find("engine.ivc"), buf, sizeof buf);
	assert_string_equal(buf, "499.3 deg");
	param_format(&p, as_param_find("engine.cylinders"), buf, sizeof buf);
	assert_string_equal(buf, "9 cylinders");
	param_format(&p, as_param_find("fuel.lel"), buf, sizeof buf);
	assert_string_equal(buf, "4.4 %");
	param_format(&p, as_param_find("control.mode"), buf, sizeof buf);
	assert_string_equal(buf, "onoff");
	param_format(&p, as_param_find("engine.compression_ratio"), buf,
	             sizeof buf);
	assert_string_equal(buf, "13");
	param_format(&p, as_param_find("air.p_atm"), buf, sizeof buf);
	assert_string_equal(buf, "1.01325 bar");
	char num[40];
	unit_shortest(300, num, sizeof num);
	assert_string_equal(num, "300");
	unit_shortest(1e-6, num, sizeof num);
	assert_string_equal(num, "1e-06");
	unit_shortest(2490000, num, sizeof num);
	assert_string_equal(num, "2490000");
	unit_shortest(0.1 + 0.2, num, sizeof num);
	assert_string_equal(num, "0.30000000000000004");

	const as_param_info *mode = as_param_find("control.mode");
	assert_int_equal(param_set_text(&p, mode, "pid-aw", err, sizeof err), 0);
	assert_int_equal(p.control_mode, 4);
	assert_int_equal(param_set_text(&p, mode, "fuzzy", err, sizeof err), -1);
	assert_non_null(strstr(err, "onoff, fixed, dual, pid, pid-aw, smc"));
	const as_param_info *cyl = as_param_find("engine.cylinders");
	assert_int_equal(param_set_text(&p, cyl, "21", err, sizeof err), -1);
	assert_int_equal(param_set_text(&p, cyl, "6", err, sizeof err), 0);
	assert_int_equal(p.cylinders, 6);
	assert_true(param_get(&p, cyl) == 6);
	assert_int_equal(param_set_text(&p, as_param_find("tank.temperature"),
	                                "45 degC", err, sizeof err), 0);
	assert_near(p.tank_temperature, 318.15, 1e-12);
}

/* The text written for a value reads back as exactly that value, also
 * for values no display-unit number converts to exactly. */
static void test_exact_text(void **state)
{
	(void)state;
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		if (pi->qty == AS_QTY_FILE || pi->qty == AS_QTY_CHOICE)
			continue;
		double lo = pi->min, hi = pi->max;
		double tries[5] = { pi->def, lo, hi, lo + (hi - lo) / 3,
		                    nextafter(lo + (hi - lo) * 0.7071, hi) };
		for (int k = 0; k < 5; k++) {
			char buf[80], err[256];
			as_params p;
			double v = tries[k];
			if (pi->qty == AS_QTY_COUNT)
				v = floor(v);
			params_defaults(&p);
			assert_int_equal(param_format_exact(pi, v, buf, sizeof buf), 0);
			if (param_set_text(&p, pi, buf, err, sizeof err) != 0)
				fail_msg("%s '%s': %s", pi->name, buf, err);
			if (param_get(&p, pi) != v)
				fail_msg("%s: %.17g written as '%s' reads %.17g", pi->name, v,
				         buf, param_get(&p, pi));
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hand_values),
		cmocka_unit_test(test_from_si),
		cmocka_unit_test(test_rejects),
		cmocka_unit_test(test_unit_lists),
		cmocka_unit_test(test_table_entries),
		cmocka_unit_test(test_stable_names),
		cmocka_unit_test(test_suggest),
		cmocka_unit_test(test_set_and_format),
		cmocka_unit_test(test_exact_text),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
