/*
 * test_plant_rules.c - the class rules checked on a plant by simulation
 * (plant_rules.h): the shipped plants' tables against hand calculations
 * (the starts each role needs, the multi-engine total clipped to 12..18,
 * the compressors' charge time from their rate and the receivers' air),
 * the simulated consecutive starts against an estimate from one start's
 * air and the receivers' usable mass, the emergency generator apart,
 * determinism, and size --plant: its volume passes every line and 2 %
 * less fails one; a plant no volume can fix says which line.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/plant_rules.h"

#define GENSETS "scenarios/plants/gensets-4.ini"
#define FERRY "scenarios/plants/ferry.ini"

/* The numbers of the shipped files (scenarios/c26-33l9.ini's [air], the
 * plants' receivers and compressors), written here by hand. */
#define R_AIR 287.058      /* J/(kg K), air.gas_constant */
#define RHO_FREE 1.2       /* kg/m3, air.density: the compressors' free air */
#define P_ATM 101325.0     /* Pa */
#define T_RECV 318.0       /* K, the receivers as filled */
#define P_FULL 30e5        /* Pa gauge */

static as_plant_desc *
load(const char *path)
{
	char err[900];
	as_plant_desc *d = as_plant_desc_load(path, err, sizeof err);

	if (d == NULL)
		fail_msg("%s: %s", path, err);
	return d;
}

static void
figures(const as_plant_desc *d, int decide, as_plant_figures *f,
        as_rules_table *t)
{
	char err[900];

	if (as_plant_figures_sim(d, decide, NULL, f, err, sizeof err) != 0 ||
	    as_plant_rules_table(d, f, t, err, sizeof err) != 0)
		fail_msg("%s", err);
}

static const as_rule_line *
line_of(const as_rules_table *t, as_rule_id rule, int engine)
{
	for (int i = 0; i < t->n; i++)
		if (t->line[i].rule == rule && t->line[i].engine == engine)
			return &t->line[i];
	fail_msg("no line of rule %d engine %d", (int)rule, engine);
	return NULL;
}

static const as_rule_line *
plant_line(const as_rules_table *t)
{
	for (int i = 0; i < t->n; i++)
		if (strcmp(t->line[i].what, "plant (worst order)") == 0)
			return &t->line[i];
	fail_msg("no plant line");
	return NULL;
}

/* Charge time by hand, min: the mass that fills the receivers from
 * atmospheric to full over the compressors' mass rate. */
static double
charge_min(double volume_all, double rate_m3h_all)
{
	double mass = volume_all * P_FULL / (R_AIR * T_RECV);
	return mass / (rate_m3h_all / 3600.0 * RHO_FREE) / 60.0;
}

static void test_gensets4_table(void **state)
{
	as_plant_desc *d = load(GENSETS);
	as_plant_figures f;
	as_rules_table t;

	(void)state;
	figures(d, 0, &f, &t);
	for (int i = 0; i < 4; i++) {  /* 3 starts a generator set */
		const as_rule_line *l = line_of(&t, AS_RULE_GENSET, i);
		assert_near(l->required, 3, 0);
		assert_int_equal(f.starts[i], f.starts[0]);  /* alike engines */
		assert_near(l->figure, f.starts[i], 0);
	}
	assert_near(plant_line(&t)->required, 4 * 3, 0);
	assert_near(plant_line(&t)->figure, f.plant_starts, 0);
	/* 2 x 2 m3 at 30 bar, 2 x 60 m3/h */
	assert_near(line_of(&t, AS_RULE_CHARGE_TIME, -1)->figure,
	            charge_min(4.0, 120.0), 1e-9);
	assert_int_equal(t.failed, 0);
	assert_int_equal(t.unknown, 0);
	/* identical engines: one order is every order */
	assert_int_equal(f.orders_tried, 1);
	as_plant_desc_free(d);
}

static void test_ferry_table(void **state)
{
	as_plant_desc *d = load(FERRY);
	as_plant_figures f;
	as_rules_table t;

	(void)state;
	figures(d, 0, &f, &t);
	/* two clutched propulsion engines: 3 each = 6, clipped up to 12 in
	 * all, 6 each; three generator sets 3 each besides */
	assert_near(line_of(&t, AS_RULE_MULTI_PER_ENGINE, 0)->required, 6, 0);
	assert_near(line_of(&t, AS_RULE_MULTI_PER_ENGINE, 1)->required, 6, 0);
	for (int i = 2; i < 5; i++)
		assert_near(line_of(&t, AS_RULE_GENSET, i)->required, 3, 0);
	assert_int_equal(t.need.prop_total, 12);
	assert_near(plant_line(&t)->required, 12 + 3 * 3, 0);
	assert_int_equal(plant_line(&t)->rule, AS_RULE_MULTI_MIN);
	/* 2 x 3 m3 at 30 bar, 2 x 90 m3/h */
	assert_near(line_of(&t, AS_RULE_CHARGE_TIME, -1)->figure,
	            charge_min(6.0, 180.0), 1e-9);
	/* three kinds (L6, L8, L9 x 3): every order of them */
	assert_int_equal(f.orders_tried, 6);
	assert_int_equal(f.n_order, 5);
	assert_int_equal(t.failed, 0);
	as_plant_desc_free(d);
}

/* Starts made, from m_full, while the mass before a start is at least
 * m_least: each start taking a (kg), or a share q of what is left. */
static int
made_linear(double m_full, double m_least, double a)
{
	return (int)floor((m_full - m_least) / a) + 1;
}

static int
made_share(double m_full, double m_least, double q)
{
	return (int)floor(log(m_full / m_least) / -log(1.0 - q)) + 1;
}

/* The mass of volume v at gauge pressure pg and temperature tk. */
static double
mass(double v, double pg, double tk)
{
	return (pg + P_ATM) * v / (R_AIR * tk);
}

/*
 * The consecutive starts alone against an estimate from one simulated
 * start: the receivers' usable mass, full down to the engine's least
 * starting pressure, over the air a start takes.  The receivers cool as
 * they empty (expansion; the rests between starts give back only part of
 * it), so the mass at the least pressure is taken at the temperature they
 * reach at the end, 297 K (L6, 6 m3) and 285 K (L9, 4 m3) as the
 * simulation shows them (the figure is not fitted: the count is the
 * estimate's own arithmetic).  The L6 propulsion engine (crank fuel
 * logic: the starter turns the engine through a fixed purge) takes about
 * the same air every start; the L9 generator set's air falls with the
 * receivers' pressure (its starter's flow does), so each start takes the
 * first one's share of what is left.  Either way: within one start.
 */
static void test_independent_estimate(void **state)
{
	as_plant_desc *g = load(GENSETS), *fy = load(FERRY);
	as_plant_figures f;
	as_rules_table t;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_figures_sim(fy, 0, NULL, &f, err, sizeof err), 0);
	double m0 = mass(6.0, P_FULL, T_RECV);
	int est = made_linear(m0, mass(6.0, f.p_least[0], 297.0),
	                      f.air_first[0]);
	assert_true(abs(f.starts[0] - est) <= 1);

	figures(g, 0, &f, &t);
	m0 = mass(4.0, P_FULL, T_RECV);
	est = made_share(m0, mass(4.0, f.p_least[0], 285.0),
	                 f.air_first[0] / m0);
	assert_true(abs(f.starts[0] - est) <= 1);
	/* the plain count, the first start's air every start, is short by
	 * what the later, smaller starts save: a bound from below */
	assert_true(f.starts[0] >= made_linear(m0, mass(4.0, f.p_least[0],
	            285.0), f.air_first[0]));
	as_plant_desc_free(g);
	as_plant_desc_free(fy);
}

static void test_deterministic(void **state)
{
	as_plant_desc *d = load(FERRY);
	as_plant_figures a, b;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_figures_sim(d, 0, NULL, &a, err, sizeof err), 0);
	assert_int_equal(as_plant_figures_sim(d, 0, NULL, &b, err, sizeof err), 0);
	assert_memory_equal(&a, &b, sizeof a);
	as_plant_desc_free(d);
}

static as_plant_desc *parse(const char *text);

#define FERRY_AIR \
	"[receiver R1]\nvolume = 3 m3\npressure = 30 bar\n" \
	"temperature = 318 K\n" \
	"[receiver R2]\nvolume = 3 m3\npressure = 30 bar\n" \
	"temperature = 318 K\n" \
	"[compressor C1]\nrate = 90 m3/h\ncut_in = 25 bar\n" \
	"cut_out = 30 bar\ncharges = R1 R2\n" \
	"[compressor C2]\nrate = 90 m3/h\ncut_in = 24 bar\n" \
	"cut_out = 30 bar\ncharges = R1 R2\n"
#define ENGINE(name, file, role) \
	"[engine " name "]\nscenario = ../" file "\nrole = " role "\n" \
	"draws = R1 R2\n"

/* The ferry with its engines listed in another order: every figure the
 * same, engine by engine (the plant sums by name, every order of the
 * kinds is tried). */
static void test_file_order(void **state)
{
	as_plant_desc *d = load(FERRY);
	as_plant_desc *r = parse(FERRY_AIR
	    ENGINE("G3", "c26-33l9.ini", "genset")
	    ENGINE("P2", "c26-33l8-prop.ini", "prop-clutched")
	    ENGINE("G1", "c26-33l9.ini", "genset")
	    ENGINE("P1", "c26-33l6-prop.ini", "prop-clutched")
	    ENGINE("G2", "c26-33l9.ini", "genset"));
	as_plant_figures a, b;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_figures_sim(d, 0, NULL, &a, err, sizeof err),
	                 0);
	assert_int_equal(as_plant_figures_sim(r, 0, NULL, &b, err, sizeof err),
	                 0);
	assert_int_equal(a.plant_starts, b.plant_starts);
	for (int i = 0; i < 5; i++) {
		int k = as_plant_desc_find(r, as_plant_desc_engine(d, i)->name);
		assert_true(k >= 0);
		assert_int_equal(a.starts[i], b.starts[k]);
		assert_true(a.p_least[i] == b.p_least[k]);
	}
	as_plant_desc_free(d);
	as_plant_desc_free(r);
}

/* A plant text beside the shipped ones (its scenarios resolve there). */
static as_plant_desc *
parse(const char *text)
{
	char err[900];
	as_plant_desc *d = as_plant_desc_parse(text,
	                                       "scenarios/plants/test.ini", err,
	                                       sizeof err);
	if (d == NULL)
		fail_msg("%s", err);
	return d;
}

#define TWO_GENSETS \
	"[receiver R1]\nvolume = 1.5 m3\npressure = 30 bar\n" \
	"temperature = 318 K\n" \
	"[receiver R2]\nvolume = 1.5 m3\npressure = 30 bar\n" \
	"temperature = 318 K\n" \
	"[engine G1]\nscenario = ../c26-33l9.ini\nrole = genset\n" \
	"draws = R1 R2\n" \
	"[engine G2]\nscenario = ../c26-33l9.ini\nrole = genset\n" \
	"draws = R1 R2\n"
#define COMPRESSOR(name, rate) \
	"[compressor " name "]\nrate = " rate "\ncut_in = 25 bar\n" \
	"cut_out = 30 bar\ncharges = R1 R2\n"

/* The emergency generator on a receiver of its own: its starts from that
 * receiver alone, the main receivers' figures untouched by it. */
static void test_emergency_apart(void **state)
{
	as_plant_desc *d = parse(TWO_GENSETS COMPRESSOR("C1", "60 m3/h")
	    COMPRESSOR("C2", "60 m3/h")
	    "[receiver E1]\nvolume = 0.5 m3\npressure = 30 bar\n"
	    "temperature = 318 K\n"
	    "[engine E]\nscenario = ../c26-33l9.ini\nrole = emergency\n"
	    "draws = E1\n");
	as_plant_desc *m = parse(TWO_GENSETS COMPRESSOR("C1", "60 m3/h")
	    COMPRESSOR("C2", "60 m3/h"));
	as_plant_figures f, fm;
	as_rules_table t, tm;
	const as_rule_line *l;

	(void)state;
	figures(d, 0, &f, &t);
	figures(m, 0, &fm, &tm);
	l = line_of(&t, AS_RULE_EMERGENCY, 2);
	assert_near(l->required, 3, 0);
	assert_true(f.starts[2] >= 1);
	assert_true(f.starts[2] < f.starts[0]);  /* 0.5 m3 against 3 m3 */
	assert_int_equal(f.plant_starts, fm.plant_starts);
	assert_int_equal(f.starts[0], fm.starts[0]);
	assert_near(plant_line(&t)->required, 6, 0);  /* not the emergency's */
	/* the charge time is the main receivers' */
	assert_near(line_of(&t, AS_RULE_CHARGE_TIME, -1)->figure,
	            charge_min(3.0, 120.0), 1e-9);
	as_plant_desc_free(d);
	as_plant_desc_free(m);
}

/* Another society's numbers from the plant file's [rules]: the lines
 * ask them and name their source; the figures are the plant's own. */
static void test_other_society(void **state)
{
	as_plant_desc *d = parse(TWO_GENSETS COMPRESSOR("C1", "60 m3/h")
	    COMPRESSOR("C2", "60 m3/h")
	    "[rules]\nname = Society X\nstarts.genset = 7 starts\n"
	    "starts.genset.source = Society X Pt.5 Ch.2\n"
	    "charge.time = 30 min\n");
	as_plant_figures f;
	as_rules_table t;
	const as_rule_line *l;

	(void)state;
	figures(d, 0, &f, &t);
	assert_string_equal(t.rules_name, "Society X");
	l = line_of(&t, AS_RULE_GENSET, 0);
	assert_near(l->required, 7, 0);
	assert_string_equal(l->source, "Society X Pt.5 Ch.2");
	assert_near(plant_line(&t)->required, 14, 0);
	/* two 1.5 m3 receivers start the pair 11 times, not 14 */
	assert_int_equal(plant_line(&t)->verdict,
	                 f.plant_starts >= 14 ? AS_RULE_PASS : AS_RULE_FAIL);
	assert_true(f.plant_starts < 14);
	l = line_of(&t, AS_RULE_CHARGE_TIME, -1);
	assert_near(l->required, 30, 0);
	assert_near(l->figure, charge_min(3.0, 120.0), 1e-9);  /* 41.1 min */
	assert_int_equal(l->verdict, AS_RULE_FAIL);
	assert_int_equal(t.failed, 2);
	as_plant_desc_free(d);
}

/* Every line passes at volume v: the figures to the first failure, and
 * the same verdicts from the sequences stopped at the need. */
static int
all_pass(const as_plant_desc *d, double v)
{
	as_plant_desc *c = as_plant_desc_with_volume(d, v);
	as_plant_figures f, fd;
	as_rules_table t, td;

	assert_non_null(c);
	figures(c, 0, &f, &t);
	figures(c, 1, &fd, &td);
	as_plant_desc_free(c);
	assert_int_equal(t.n, td.n);
	for (int i = 0; i < t.n; i++)
		assert_int_equal(t.line[i].verdict, td.line[i].verdict);
	assert_true(fd.sims < f.sims);
	return t.failed == 0;
}

static void test_size_gensets4(void **state)
{
	as_plant_desc *d = load(GENSETS);
	as_plant_size s;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_size_run(d, NULL, &s, err, sizeof err), 0);
	assert_int_equal(s.found, 1);
	assert_true(s.volume > s.v_lo);
	assert_true(s.volume - s.v_lo <= AS_PLANT_SIZE_TOL * s.volume);
	assert_true(all_pass(d, s.volume));
	assert_false(all_pass(d, 0.98 * s.volume));
	assert_string_equal(s.deciding, "plant (worst order)");
	/* the charge time's largest volume by hand: 60 min of 120 m3/h of
	 * free air into two receivers */
	double per_m3 = charge_min(1.0, 120.0);
	assert_near(s.v_charge_max, 60.0 / per_m3 / 2.0, 1e-9);
	as_plant_desc_free(d);
}

/* One compressor: no volume passes 'main compressors'. */
static void test_size_no_volume(void **state)
{
	as_plant_desc *d = parse(TWO_GENSETS COMPRESSOR("C1", "60 m3/h"));
	as_plant_desc *slow = parse(TWO_GENSETS COMPRESSOR("C1", "2 m3/h")
	                            COMPRESSOR("C2", "2 m3/h"));
	as_plant_size s;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_size_run(d, NULL, &s, err, sizeof err), 0);
	assert_int_equal(s.found, 0);
	assert_string_equal(s.deciding, "main compressors");
	/* 4 m3/h charge ~0.1 m3 in an hour: the starts need more */
	assert_int_equal(as_plant_size_run(slow, NULL, &s, err, sizeof err), 0);
	assert_int_equal(s.found, 0);
	assert_true(s.volume > s.v_charge_max);
	assert_non_null(strstr(s.why, "no volume meets both"));
	as_plant_desc_free(d);
	as_plant_desc_free(slow);
}

static void test_size_ensemble(void **state)
{
	as_plant_desc *d = load(GENSETS);
	as_ens_opts o;
	as_ens_size a, b;
	char err[900];

	(void)state;
	as_ens_opts_default(&o, 3);
	o.threads = 1;
	assert_int_equal(as_plant_size_ensemble(d, &o, &a, err, sizeof err), 0);
	o.threads = 2;
	assert_int_equal(as_plant_size_ensemble(d, &o, &b, err, sizeof err), 0);
	assert_int_equal(a.n, 3);
	assert_int_equal(a.found, 3);
	for (int i = 0; i < 3; i++) {
		assert_true(isfinite(a.volume[i]) && a.volume[i] > 0.0);
		assert_true(a.volume[i] == b.volume[i]);  /* threads: the same */
	}
	/* drawn catalogues and friction move the answer */
	assert_true(a.volume[0] != a.volume[1] || a.volume[1] != a.volume[2]);
	as_ens_size_free(&a);
	as_ens_size_free(&b);
	as_plant_desc_free(d);
}

/* Ctrl-C: a flag set before the first start stops the figures and the
 * sizing at once, said so, with nothing run. */
static void test_interrupt(void **state)
{
	as_plant_desc *d = load(GENSETS);
	as_interrupt_flag flag = 1;
	as_plant_figures f;
	as_plant_size s;
	char err[900];

	(void)state;
	assert_int_equal(as_plant_figures_sim(d, 0, &flag, &f, err,
	                 sizeof err), AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(f.sims, 0);
	assert_int_equal(as_plant_size_run(d, &flag, &s, err, sizeof err),
	                 AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(s.interrupted, 1);
	as_plant_desc_free(d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_gensets4_table),
		cmocka_unit_test(test_ferry_table),
		cmocka_unit_test(test_independent_estimate),
		cmocka_unit_test(test_deterministic),
		cmocka_unit_test(test_file_order),
		cmocka_unit_test(test_emergency_apart),
		cmocka_unit_test(test_other_society),
		cmocka_unit_test(test_size_gensets4),
		cmocka_unit_test(test_size_no_volume),
		cmocka_unit_test(test_size_ensemble),
		cmocka_unit_test(test_interrupt),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
