/*
 * test_rules.c - the class rules' arithmetic against hand calculations:
 * starts required per engine and in all for the plants of issue 19, the
 * compressors' charge time from the free air of the receivers, the
 * receivers' likeness, the table's verdicts and margins, and the count of
 * consecutive starts in a simulated sequence.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/rules.h"

#define G AS_ROLE_GENSET
#define R AS_ROLE_PROP_REVERSIBLE
#define C AS_ROLE_PROP_CLUTCHED
#define E AS_ROLE_EMERGENCY
#define M3H (1.0 / 3600.0)   /* m3/h in m3/s */

#define assert_near(a, b, tol) near_((a), (b), (tol), #a, __LINE__)

static void near_(double a, double b, double tol, const char *what, int line)
{
	if (!(fabs(a - b) <= tol))
		fail_msg("line %d: %s = %.17g, expected %.17g +- %g", line, what, a,
		         b, tol);
}

static as_rules_need need_of(const as_plant_role *roles, int n, int *per)
{
	as_rules r;
	as_rules_need nd;

	as_rules_default(&r);
	assert_int_equal(as_rules_starts_needed(&r, roles, n, per, &nd), 0);
	return nd;
}

/* gensets-4: four generator sets, 3 each: 12 on the main receivers. */
static void test_gensets4(void **state)
{
	const as_plant_role roles[] = { G, G, G, G };
	int per[4];
	as_rules_need nd = need_of(roles, 4, per);

	(void)state;
	assert_int_equal(nd.main_total, 12);
	assert_int_equal(nd.prop_total, 0);
	assert_int_equal(nd.genset_total, 12);
	for (int i = 0; i < 4; i++)
		assert_int_equal(per[i], 3);
}

/* The ferry: two clutched propulsion engines are a multi-engine plant,
 * 3 x 2 = 6 clipped up to 12 (the same as 6 each by the single-engine
 * rule); three generator sets add 3 x 3 = 9 besides: 21 in all, each
 * propulsion engine 12 / 2 = 6 alone. */
static void test_ferry(void **state)
{
	const as_plant_role roles[] = { C, C, G, G, G };
	int per[5];
	as_rules_need nd = need_of(roles, 5, per);

	(void)state;
	assert_int_equal(nd.multi, 1);
	assert_int_equal(nd.prop_total, 12);
	assert_int_equal(nd.genset_total, 9);
	assert_int_equal(nd.main_total, 21);
	assert_int_equal(per[0], 6);
	assert_int_equal(per[1], 6);
	assert_int_equal(per[2], 3);
}

static void test_single_engines(void **state)
{
	const as_plant_role rev[] = { R }, clu[] = { C };
	int per[1];

	(void)state;
	assert_int_equal(need_of(rev, 1, per).main_total, 12);
	assert_int_equal(per[0], 12);
	assert_int_equal(need_of(clu, 1, per).main_total, 6);
	assert_int_equal(per[0], 6);
	assert_int_equal(need_of(clu, 1, per).multi, 0);
}

/* Four propulsion engines: 3 x 4 = 12, inside [12, 18]; five: 15;
 * seven: 21 clipped to 18, each engine's share 18 / 7 = 2.57 rounded
 * up to 3. */
static void test_multi_clip(void **state)
{
	const as_plant_role four[] = { R, C, R, C }, five[] = { C, C, C, C, C };
	const as_plant_role seven[] = { C, C, C, C, C, C, C };
	int per[7];

	(void)state;
	assert_int_equal(need_of(four, 4, per).prop_total, 12);
	assert_int_equal(per[0], 3);
	assert_int_equal(need_of(five, 5, per).prop_total, 15);
	assert_int_equal(need_of(seven, 7, per).prop_total, 18);
	assert_int_equal(per[6], 3);
}

/* The emergency generator is on its own air: not in the total. */
static void test_emergency_apart(void **state)
{
	const as_plant_role roles[] = { G, G, E };
	int per[3];
	as_rules_need nd = need_of(roles, 3, per);

	(void)state;
	assert_int_equal(nd.main_total, 6);
	assert_int_equal(nd.n_emergency, 1);
	assert_int_equal(per[2], 3);
}

static void test_bad_roles(void **state)
{
	as_rules r;
	as_plant_role bad[] = { (as_plant_role)7 };

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_starts_needed(&r, bad, 1, NULL, NULL), -1);
	assert_int_equal(as_rules_starts_needed(&r, bad, -1, NULL, NULL), -1);
}

/* Another society's numbers change the arithmetic: 4 per engine with
 * the clip at [10, 14] makes two engines 10 and five 14. */
static void test_other_numbers(void **state)
{
	const as_plant_role two[] = { C, C }, five[] = { C, C, C, C, C };
	char err[200];
	as_rules r;
	as_rules_need nd;

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_set(&r, "starts.multi_per_engine", "4", err,
	                              sizeof err), 0);
	assert_int_equal(as_rules_set(&r, "starts.multi_min", "10 starts", err,
	                              sizeof err), 0);
	assert_int_equal(as_rules_set(&r, "starts.multi_max", "14", err,
	                              sizeof err), 0);
	as_rules_starts_needed(&r, two, 2, NULL, &nd);
	assert_int_equal(nd.prop_total, 10);
	as_rules_starts_needed(&r, five, 5, NULL, &nd);
	assert_int_equal(nd.prop_total, 14);
}

/* Two 1.0 m3 receivers charged to 30 bar gauge, the atmosphere 101325
 * Pa, isothermal: each holds 1.0 x 30e5 / 101325 = 29.6077 m3 of free
 * air, 59.2154 m3 both; two compressors of 60 m3/h give 120 m3/h, so
 * 59.2154 / 120 = 0.49346 h = 29.6077 min = 1776.46 s. */
static void test_charge_time(void **state)
{
	const as_rules_receiver rc[] = { { 1.0, 30e5, 0, 0 },
	                                 { 1.0, 30e5, 0, 0 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 }, { 60 * M3H, 0 } };
	as_rules_plant p = { .n_receivers = 2, .receivers = rc,
	                     .n_compressors = 2, .compressors = cp,
	                     .p_atm = 101325.0, .t_free = 293.15 };

	(void)state;
	assert_near(as_rules_free_air(1.0, 30e5, 101325.0, 293.15, 293.15),
	            29.6077, 1e-4);
	assert_near(as_rules_charge_time(&p), 1776.46, 0.01);
	/* one compressor: twice as long, 59.2154 min */
	p.n_compressors = 1;
	assert_near(as_rules_charge_time(&p) / 60.0, 59.2154, 1e-4);
	p.n_compressors = 0;
	assert_true(as_rules_charge_time(&p) < 0);
}

/* The air 20 K warmer when full than the free air is counted at (313.15
 * against 293.15 K) is less mass: 29.6077 x 293.15 / 313.15 = 27.7168
 * m3; the emergency receiver and its compressor are not counted. */
static void test_charge_time_warm(void **state)
{
	const as_rules_receiver rc[] = { { 1.0, 30e5, 313.15, 0 },
	                                 { 0.25, 30e5, 0, 1 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 }, { 30 * M3H, 1 } };
	as_rules_plant p = { .n_receivers = 2, .receivers = rc,
	                     .n_compressors = 2, .compressors = cp,
	                     .p_atm = 101325.0, .t_free = 293.15 };

	(void)state;
	assert_near(as_rules_charge_time(&p) / 60.0, 27.7168, 1e-4);
}

/* (1.05 - 1.0) / 1.05 = 4.76 %: alike within 10 %; 1.0 and 2.0: 50 %. */
static void test_receivers_alike(void **state)
{
	const double a[] = { 1.0, 1.05 }, b[] = { 2.0, 1.0 }, c[] = { 1.0, 0 };

	(void)state;
	assert_near(as_rules_size_spread(a, 2), 0.047619, 1e-6);
	assert_true(as_rules_size_spread(a, 2) <= 0.10);
	assert_near(as_rules_size_spread(b, 2), 0.5, 1e-12);
	assert_near(as_rules_size_spread(a, 1), 0.0, 0);
	assert_true(as_rules_size_spread(c, 2) < 0);
}

static const as_rule_line *find_line(const as_rules_table *t,
                                     as_rule_id id, int engine)
{
	for (int i = 0; i < t->n; i++)
		if (t->line[i].rule == id && t->line[i].engine == engine)
			return &t->line[i];
	fail_msg("no line for rule %d engine %d", id, engine);
	return NULL;
}

/* gensets-4 on two 1.0 m3 receivers (30 bar) with two 60 m3/h
 * compressors: each set alone makes 7 starts (required 3: +4 starts),
 * the plant 10 in the worst order (required 12: -2 starts, fail); the
 * receivers alike (0 %), the charge 29.6 min of 60 (+30.4 min). */
static void test_table_gensets4(void **state)
{
	const as_plant_role roles[] = { G, G, G, G };
	const char *const names[] = { "G1", "G2", "G3", "G4" };
	const as_rules_receiver rc[] = { { 1.0, 30e5, 0, 0 },
	                                 { 1.0, 30e5, 0, 0 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 }, { 60 * M3H, 0 } };
	const as_rules_plant p = { 4, roles, names, 2, rc, 2, cp, 101325.0,
	                           293.15 };
	const int starts[] = { 7, 7, 7, 7 };
	const as_rules_figures f = { starts, 10 };
	as_rules r;
	static as_rules_table t;
	char err[200];
	const as_rule_line *l;

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, &p, &f, &t, err, sizeof err), 0);
	assert_string_equal(t.rules_name, "DNV/IACS");
	l = find_line(&t, AS_RULE_GENSET, 1);
	assert_string_equal(l->what, "G2 (generator set)");
	assert_near(l->required, 3, 0);
	assert_near(l->margin, 4, 0);
	assert_int_equal(l->verdict, AS_RULE_PASS);
	assert_string_equal(l->unit, "starts");
	l = find_line(&t, AS_RULE_GENSET, -1);
	assert_near(l->required, 12, 0);
	assert_near(l->margin, -2, 0);
	assert_int_equal(l->verdict, AS_RULE_FAIL);
	l = find_line(&t, AS_RULE_RECEIVERS_TOL, -1);
	assert_near(l->figure, 0, 0);
	assert_near(l->required, 10, 1e-12);
	assert_string_equal(l->unit, "%");
	l = find_line(&t, AS_RULE_CHARGE_TIME, -1);
	assert_near(l->figure, 29.6077, 1e-4);
	assert_near(l->margin, 60 - 29.6077, 1e-4);
	assert_string_equal(l->unit, "min");
	assert_int_equal(l->verdict, AS_RULE_PASS);
	assert_int_equal(t.failed, 1);
	assert_int_equal(t.unknown, 0);
	assert_string_equal(as_rule_verdict_name(AS_RULE_FAIL), "fail");
	assert_string_equal(as_rule_verdict_name(AS_RULE_UNKNOWN), "n/a");
	assert_null(as_rule_verdict_name((as_rule_verdict)3));
	assert_int_equal(t.passed, t.n - 1);
}

/* One receiver of 1.0 m3 and one of 2.0 m3 (50 % apart), one
 * compressor, figures not simulated: the likeness and the compressor
 * count fail, the starts are unknown. */
static void test_table_unlike(void **state)
{
	const as_plant_role roles[] = { R };
	const as_rules_receiver rc[] = { { 1.0, 30e5, 0, 0 },
	                                 { 2.0, 30e5, 0, 0 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 } };
	const as_rules_plant p = { 1, roles, NULL, 2, rc, 1, cp, 0, 0 };
	as_rules r;
	static as_rules_table t;
	char err[200];
	const as_rule_line *l;

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, &p, NULL, &t, err, sizeof err), 0);
	l = find_line(&t, AS_RULE_REVERSIBLE, 0);
	assert_string_equal(l->what, "engine 1 (reversible prop.)");
	assert_int_equal(l->verdict, AS_RULE_UNKNOWN);
	assert_near(l->required, 12, 0);
	l = find_line(&t, AS_RULE_RECEIVERS_TOL, -1);
	assert_near(l->figure, 50, 1e-12);
	assert_near(l->margin, -40, 1e-12);
	assert_int_equal(l->verdict, AS_RULE_FAIL);
	l = find_line(&t, AS_RULE_COMPRESSORS_MIN, -1);
	assert_int_equal(l->verdict, AS_RULE_FAIL);
	/* 3.0 m3 x 30e5 / 101325 = 88.823 m3 at 60 m3/h: 88.823 min */
	l = find_line(&t, AS_RULE_CHARGE_TIME, -1);
	assert_near(l->figure, 88.8231, 1e-4);
	assert_int_equal(l->verdict, AS_RULE_FAIL);
	assert_int_equal(t.failed, 3);
	assert_int_equal(t.unknown, 2);
}

/* An emergency generator with no receiver of its own fails its line. */
static void test_table_emergency(void **state)
{
	const as_plant_role roles[] = { G, G, E };
	const as_rules_receiver rc[] = { { 1.0, 30e5, 0, 0 },
	                                 { 1.0, 30e5, 0, 0 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 }, { 60 * M3H, 0 } };
	as_rules_plant p = { 3, roles, NULL, 2, rc, 2, cp, 0, 0 };
	const int starts[] = { 5, 5, 4 };
	const as_rules_figures f = { starts, 8 };
	as_rules r;
	static as_rules_table t;
	char err[200];
	const as_rule_line *l;

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, &p, &f, &t, err, sizeof err), 0);
	l = find_line(&t, AS_RULE_EMERGENCY, 2);
	assert_string_equal(l->what, "engine 3 (emergency gen.)");
	assert_near(l->margin, 1, 0);
	for (int i = 0; i < t.n; i++)
		if (t.line[i].rule == AS_RULE_EMERGENCY && t.line[i].engine < 0)
			assert_int_equal(t.line[i].verdict, AS_RULE_FAIL);
	/* the plant total: 2 x 3 = 6 from the main receivers, 8 made */
	l = find_line(&t, AS_RULE_GENSET, -1);
	assert_near(l->required, 6, 0);
	assert_int_equal(l->verdict, AS_RULE_PASS);
	assert_int_equal(t.failed, 1);
}

/* Three main receivers of 1.0, 1.02 and 0.95 m3 and an emergency one of
 * 0.1 m3 (not compared): (1.02 - 0.95) / 1.02 = 6.86 %, alike. */
static void test_table_three_receivers(void **state)
{
	const as_plant_role roles[] = { G, G, E };
	const as_rules_receiver rc[] = { { 1.0, 30e5, 0, 0 },
	                                 { 1.02, 30e5, 0, 0 },
	                                 { 0.1, 30e5, 0, 1 },
	                                 { 0.95, 30e5, 0, 0 } };
	const as_rules_compressor cp[] = { { 60 * M3H, 0 }, { 60 * M3H, 0 } };
	const as_rules_plant p = { 3, roles, NULL, 4, rc, 2, cp, 0, 0 };
	as_rules r;
	static as_rules_table t;
	char err[200];
	const as_rule_line *l;

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, &p, NULL, &t, err, sizeof err), 0);
	l = find_line(&t, AS_RULE_RECEIVERS_TOL, -1);
	assert_near(l->figure, 6.8627, 1e-4);
	assert_int_equal(l->verdict, AS_RULE_PASS);
	assert_string_equal(l->what, "receiver sizes 0.95-1.02 m3");
	l = find_line(&t, AS_RULE_RECEIVERS_MIN, -1);
	assert_near(l->figure, 3, 0);
	l = find_line(&t, AS_RULE_EMERGENCY, -1);
	assert_int_equal(l->verdict, AS_RULE_PASS);
}

static void test_table_bad_plant(void **state)
{
	const as_plant_role roles[] = { G };
	const as_rules_receiver rc[] = { { 0.0, 30e5, 0, 0 } };
	as_rules_plant p = { 1, roles, NULL, 1, rc, 0, NULL, 0, 0 };
	as_rules r;
	static as_rules_table t;
	char err[200] = "";

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, &p, NULL, &t, err, sizeof err), -1);
	assert_non_null(strstr(err, "receiver 1"));
	p.n_engines = AS_RULES_ENGINES_MAX + 1;
	assert_int_equal(as_rules_check(&r, &p, NULL, &t, err, sizeof err), -1);
}

/* Starts G1 G2 G1 G2 from 30 bar, the least starting pressure 10 bar:
 * the third leaves 9 bar, so the fourth is refused: 3 in a row (G1 2,
 * G2 1); a failed start ends the count at once. */
static void test_consecutive(void **state)
{
	const as_rules_start seq[] = { { 0, 1, 22e5 }, { 1, 1, 15e5 },
	                               { 0, 1, 9e5 }, { 1, 1, 4e5 } };
	const as_rules_start bad[] = { { 0, 1, 22e5 }, { 1, 0, 20e5 },
	                               { 0, 1, 15e5 } };
	const as_rules_start out[] = { { 2, 1, 22e5 } };
	int per[2];

	(void)state;
	assert_int_equal(as_rules_consecutive(seq, 4, 30e5, 10e5, 2, per), 3);
	assert_int_equal(per[0], 2);
	assert_int_equal(per[1], 1);
	assert_int_equal(as_rules_consecutive(bad, 3, 30e5, 10e5, 2, per), 1);
	assert_int_equal(as_rules_consecutive(seq, 4, 8e5, 10e5, 2, NULL), 0);
	assert_int_equal(as_rules_consecutive(out, 1, 30e5, 10e5, 2, per), -1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_gensets4),
		cmocka_unit_test(test_ferry),
		cmocka_unit_test(test_single_engines),
		cmocka_unit_test(test_multi_clip),
		cmocka_unit_test(test_emergency_apart),
		cmocka_unit_test(test_bad_roles),
		cmocka_unit_test(test_other_numbers),
		cmocka_unit_test(test_charge_time),
		cmocka_unit_test(test_charge_time_warm),
		cmocka_unit_test(test_receivers_alike),
		cmocka_unit_test(test_table_gensets4),
		cmocka_unit_test(test_table_unlike),
		cmocka_unit_test(test_table_emergency),
		cmocka_unit_test(test_table_three_receivers),
		cmocka_unit_test(test_table_bad_plant),
		cmocka_unit_test(test_consecutive),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
