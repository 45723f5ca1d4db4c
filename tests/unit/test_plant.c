/*
 * test_plant.c - the plant: the shipped plant files load, a saved plant
 * loads back the same, bad files fail with FILE:LINE and what is allowed;
 * the plant's clock: a plant of one engine is the single start to the
 * byte, the air books close for a four-engine start, the engines' order
 * in the file changes nothing, and two runs give the same numbers.
 * Run from the project root (the shipped files are read from scenarios/).
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/plant.h"
#include "sim/plant_impl.h"

/* where receiver 1's mass sits in the plain part of an image */
static size_t
offsetof_r(void)
{
	return offsetof(struct as_plant, r);
}

#define FERRY "scenarios/plants/ferry.ini"

static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("plant");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

static void
shipped_plants_load(void **state)
{
	as_plant_desc *g = load_ok(GENSETS), *f = load_ok(FERRY);
	(void)state;

	assert_int_equal(as_plant_desc_engines(g), 4);
	assert_int_equal(as_plant_desc_receivers(g), 2);
	assert_int_equal(as_plant_desc_compressors(g), 2);
	for (int i = 0; i < 4; i++) {
		char name[8];
		snprintf(name, sizeof name, "G%d", i + 1);
		assert_string_equal(as_plant_desc_engine(g, i)->name, name);
		assert_int_equal(as_plant_desc_engine(g, i)->role, AS_ROLE_GENSET);
		assert_int_equal(as_plant_desc_engine(g, i)->draws, 3u);
	}
	assert_near(as_plant_desc_receiver(g, 0)->volume, 2.0, 0);
	assert_near(as_plant_desc_receiver(g, 1)->pressure, 30e5, 0);
	assert_near(as_plant_desc_compressor(g, 0)->rate, 60.0 / 3600.0, 1e-18);
	assert_near(as_plant_desc_sync(g), 0.05, 1e-18);

	assert_int_equal(as_plant_desc_engines(f), 5);
	assert_int_equal(as_plant_desc_engine(f, 0)->role, AS_ROLE_PROP_CLUTCHED);
	assert_int_equal(as_plant_desc_engine(f, 1)->role, AS_ROLE_PROP_CLUTCHED);
	assert_int_equal(as_plant_desc_engine(f, 4)->role, AS_ROLE_GENSET);
	/* the propulsion engines are Test 5.1's and 5.5's */
	char buf[64];
	as_scenario_format(as_plant_desc_scenario(f, 0), "engine.cylinders", buf,
	                   sizeof buf);
	assert_string_equal(buf, "6 cylinders");
	as_scenario_format(as_plant_desc_scenario(f, 1), "engine.cylinders", buf,
	                   sizeof buf);
	assert_string_equal(buf, "8 cylinders");
	assert_int_equal(as_plant_desc_find(f, "g2"), 3);
	assert_int_equal(as_plant_desc_find(f, "X9"), -1);
	as_plant_desc_free(g);
	as_plant_desc_free(f);
}

static void
save_loads_back(void **state)
{
	char path[128], err[800];
	(void)state;
	const char *files[] = { GENSETS, FERRY };

	for (int k = 0; k < 2; k++) {
		as_plant_desc *d = load_ok(files[k]), *c;
		snprintf(path, sizeof path, "%s/saved-%d.ini", tmpdir, k);
		assert_int_equal(as_plant_desc_save(d, path, err, sizeof err), 0);
		c = load_ok(path);
		assert_true(as_plant_desc_same(d, c));
		as_plant_desc *dd = as_plant_desc_dup(c);
		assert_true(as_plant_desc_same(dd, d));
		as_plant_desc_free(dd);
		as_plant_desc_free(c);
		as_plant_desc_free(d);
	}
}

/* text fails to load with a message that begins FILE:LINE and says want */
static void
fails(const char *text, int line, const char *want)
{
	char path[128], err[800], head[160];
	snprintf(path, sizeof path, "%s/bad.ini", tmpdir);
	write_file(path, text);
	as_plant_desc *d = as_plant_desc_load(path, err, sizeof err);
	if (d != NULL)
		fail_msg("loaded: %s", text);
	snprintf(head, sizeof head, "%s:%d: ", path, line);
	if (strncmp(err, head, strlen(head)) != 0 || strstr(err, want) == NULL)
		fail_msg("got '%s', want '%s...%s'", err, head, want);
}

static void
errors_name_the_line(void **state)
{
	char good[PATH_MAX + 200], text[2 * PATH_MAX + 400];
	(void)state;

	snprintf(good, sizeof good,
	         "[receiver R1]\nvolume = 1 m3\npressure = 30 bar\n"
	         "temperature = 318 K\n\n[engine G1]\nscenario = %s\n"
	         "role = genset\ndraws = R1\n", c26);
	fails("[receiver R1]\nvolum = 1 m3\n", 2, "did you mean 'volume'");
	fails("[receiver R1]\nvolume = 1 bar\n", 2, "m3");
	fails("[recever R1]\nvolume = 1 m3\n", 1, "did you mean [receiver]");
	snprintf(text, sizeof text, "%s[engine G2]\nscenario = %s\nrole = genset\n"
	         "draws = R1 R3\n", good, c26);
	fails(text, 13, "receiver 'R3', which does not exist");
	snprintf(text, sizeof text, "%s[engine G1]\nrole = genset\n", good);
	fails(text, 10, "duplicate name 'G1'");
	snprintf(text, sizeof text, "[receiver R1]\nvolume = 1 m3\npressure = 30 "
	         "bar\ntemperature = 318 K\n[engine G1]\nscenario = no-such.ini\n"
	         "role = genset\ndraws = R1\n");
	fails(text, 6, "engine G1: scenario no-such.ini");
	snprintf(text, sizeof text, "%s[engine G2]\nscenario = %s\nrole = gen\n",
	         good, c26);
	fails(text, 12, "did you mean 'genset'");
	snprintf(text, sizeof text, "%sset = fuel.logik crank\n", good);
	fails(text, 10, "fuel.logic");
	/* and the good one loads */
	char path[128];
	snprintf(path, sizeof path, "%s/good.ini", tmpdir);
	write_file(path, good);
	as_plant_desc_free(load_ok(path));
}

/* A [rules] section is the plant's class rules: read over the default
 * set with its own messages (FILE:LINE, did-you-mean), written back by
 * save only when it differs, and part of what makes two plants the same. */
static void
rules_section(void **state)
{
	char good[PATH_MAX + 200], text[2 * PATH_MAX + 400], path[128],
	     err[800];
	(void)state;

	snprintf(good, sizeof good,
	         "[receiver R1]\nvolume = 1 m3\npressure = 30 bar\n"
	         "temperature = 318 K\n\n[engine G1]\nscenario = %s\n"
	         "role = genset\ndraws = R1\n", c26);
	snprintf(path, sizeof path, "%s/plain.ini", tmpdir);
	write_file(path, good);
	as_plant_desc *plain = load_ok(path);
	const as_rules *r = as_plant_desc_rules(plain);
	assert_string_equal(r->name, "DNV/IACS");
	assert_true(r->value[AS_RULE_GENSET] == 3);
	/* a yard's numbers, the section anywhere in the file */
	snprintf(text, sizeof text, "[rules]\nname = yard\nstarts.genset = 4\n"
	         "\n%s", good);
	snprintf(path, sizeof path, "%s/yard.ini", tmpdir);
	write_file(path, text);
	as_plant_desc *yard = load_ok(path);
	r = as_plant_desc_rules(yard);
	assert_string_equal(r->name, "yard");
	assert_true(r->value[AS_RULE_GENSET] == 4);
	assert_false(as_plant_desc_same(plain, yard));
	/* saved and loaded back: the same rules; the default set adds no
	 * section to what save writes */
	snprintf(path, sizeof path, "%s/yard-saved.ini", tmpdir);
	assert_int_equal(as_plant_desc_save(yard, path, err, sizeof err), 0);
	as_plant_desc *back = load_ok(path);
	assert_true(as_plant_desc_same(yard, back));
	char *t = as_plant_desc_text(plain, NULL);
	assert_non_null(t);
	assert_null(strstr(t, "[rules]"));
	free(t);
	snprintf(text, sizeof text, "%s[rules]\nstarts.gensets = 4\n", good);
	fails(text, 11, "did you mean 'starts.genset'");
	snprintf(text, sizeof text, "%s[rules yard]\nstarts.genset = 4\n", good);
	fails(text, 10, "[rules] takes no name");
	as_plant_desc_free(back);
	as_plant_desc_free(yard);
	as_plant_desc_free(plain);
}

/* The single start of the nominal scenario, run to its outcome. */
static as_sim *
single_start(void)
{
	char err[400];
	as_scenario *sc = as_scenario_load("scenarios/c26-33l9.ini", err,
	                                   sizeof err);
	assert_non_null(sc);
	as_sim *s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_status st = as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err,
	                          sizeof err);
	assert_true(st == AS_OK || st == AS_STOPPED);
	as_scenario_free(sc);
	return s;
}

static void
one_engine_is_the_single_start(void **state)
{
	char path[128], text[PATH_MAX + 400], err[400];
	(void)state;

	snprintf(text, sizeof text, "[receiver R1]\nvolume = 0.5 m3\npressure = "
	         "24.9 bar\ntemperature = 318 K\n[engine G1]\nscenario = %s\n"
	         "role = genset\ndraws = R1\n", c26);
	snprintf(path, sizeof path, "%s/one.ini", tmpdir);
	write_file(path, text);
	as_plant_desc *d = load_ok(path);
	as_plant *p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	if (as_plant_start(p, 0, err, sizeof err) != 0 ||
	    as_plant_run_outcome(p, err, sizeof err) != AS_OK)
		fail_msg("%s", err);
	as_sim *s = single_start();
	const as_sim *e = as_plant_sim(p, 0);
	assert_memory_equal(as_sim_metrics(e), as_sim_metrics(s),
	                    sizeof(as_metrics));
	assert_int_equal(as_sim_event_count(e), as_sim_event_count(s));
	for (int i = 0; i < as_sim_event_count(s); i++)
		assert_memory_equal(as_sim_event_at(e, i), as_sim_event_at(s, i),
		                    sizeof(as_event));
	double pg;
	as_plant_receiver_state(p, 0, &pg, NULL, NULL);
	assert_near(pg / 1e5, as_sim_metrics(s)->bottle_end_bar, 1e-9);
	as_sim_free(s);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* A plant of one engine hands its compressor's switch to the engine's
 * scenario, which keeps cut-in below cut-out at every set: a pair above
 * the scenario's own (25/30 bar over its cut-out of 25 bar) and one below
 * its cut-in (10/15 bar) both make a plant. */
static void
one_engine_takes_any_switch_pair(void **state)
{
	char path[128], text[PATH_MAX + 600], err[400];
	static const char *const pairs[][2] = { { "25", "30" }, { "10", "15" } };
	(void)state;

	for (int k = 0; k < 2; k++) {
		snprintf(text, sizeof text, "[receiver R1]\nvolume = 2 m3\npressure "
		         "= 30 bar\ntemperature = 318 K\n[compressor C1]\nrate = 60 "
		         "m3/h\ncut_in = %s bar\ncut_out = %s bar\ncharges = R1\n"
		         "[engine G1]\nscenario = %s\nrole = genset\ndraws = R1\n",
		         pairs[k][0], pairs[k][1], c26);
		snprintf(path, sizeof path, "%s/switch-%d.ini", tmpdir, k);
		write_file(path, text);
		as_plant_desc *d = load_ok(path);
		as_plant *p = as_plant_new(d, err, sizeof err);
		if (p == NULL)
			fail_msg("cut-in %s, cut-out %s bar: %s", pairs[k][0],
			         pairs[k][1], err);
		as_plant_free(p);
		as_plant_desc_free(d);
	}
}

/* a plant of d made and every engine started to its outcome */
static as_plant *
started(const as_plant_desc *d)
{
	as_plant *p = new_ok(d);

	start_all(p);
	return p;
}

static void
air_books_close(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	char err[400];
	double m0 = 0, m1 = 0, used = 0, m;
	as_plant_books b;
	(void)state;

	as_plant *p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	for (int r = 0; r < 2; r++) {
		as_plant_receiver_state(p, r, NULL, NULL, &m);
		m0 += m;
	}
	as_plant_free(p);
	p = started(d);
	for (int r = 0; r < 2; r++) {
		as_plant_receiver_state(p, r, NULL, NULL, &m);
		m1 += m;
	}
	for (int i = 0; i < 4; i++) {
		const as_metrics *mt = as_sim_metrics(as_plant_sim(p, i));
		assert_true(mt->success);
		used += mt->air_used_kg;
	}
	as_plant_books_get(p, &b);
	/* four starts of some 5 kg each out of 2 x 68 kg */
	assert_true(used > 10.0 && used < 40.0);
	/* what left the receivers, less what the compressors put in, is what
	 * the starters drew (no leak in this plant) */
	assert_rel(m0 - m1 + b.compressed, used, 1e-12);
	assert_rel(b.receivers_lost, b.starters + b.leaks, 1e-12);
	assert_near(b.leaks, 0.0, 1e-9);
	/* sharing the receivers: each start drew from a receiver lower than
	 * a single start's, so the four are alike but not the one alone */
	assert_memory_equal(as_sim_metrics(as_plant_sim(p, 0)),
	                    as_sim_metrics(as_plant_sim(p, 3)), sizeof(as_metrics));
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
order_does_not_matter(void **state)
{
	char err[800];
	(void)state;
	as_plant_desc *d = load_ok(FERRY);
	/* the same plant with its engines listed backwards */
	char *text = as_plant_desc_text(d, NULL), *rev = calloc(1, 8192);
	assert_non_null(text);
	char *first = strstr(text, "\n[engine ");
	assert_non_null(first);
	strncat(rev, text, (size_t)(first - text) + 1);
	char *sec[AS_PLANT_MAX_ENGINES];
	int n = 0;
	for (char *q = first + 1; q; q = strstr(q + 1, "\n[engine ")) {
		sec[n++] = q[0] == '\n' ? q + 1 : q;
	}
	for (int k = n - 1; k >= 0; k--) {
		char *end = k + 1 < n ? sec[k + 1] : text + strlen(text);
		strncat(rev, sec[k], (size_t)(end - sec[k]));
		if (rev[strlen(rev) - 1] != '\n')
			strcat(rev, "\n");
	}
	as_plant_desc *b = as_plant_desc_parse(rev, FERRY, err, sizeof err);
	if (b == NULL)
		fail_msg("%s\n%s", err, rev);
	assert_string_equal(as_plant_desc_engine(b, 0)->name, "G3");
	as_plant *pa = started(d), *pb = started(b);
	for (int i = 0; i < 5; i++) {
		int j = as_plant_desc_find(b, as_plant_desc_engine(d, i)->name);
		assert_memory_equal(as_sim_metrics(as_plant_sim(pa, i)),
		                    as_sim_metrics(as_plant_sim(pb, j)),
		                    sizeof(as_metrics));
	}
	for (int r = 0; r < 2; r++) {
		double x, y;
		as_plant_receiver_state(pa, r, &x, NULL, NULL);
		as_plant_receiver_state(pb, r, &y, NULL, NULL);
		assert_memory_equal(&x, &y, sizeof x);
	}
	/* and a copy run on is the same again: deterministic */
	as_plant *pc = started(d);
	assert_memory_equal(as_sim_metrics(as_plant_sim(pa, 1)),
	                    as_sim_metrics(as_plant_sim(pc, 1)), sizeof(as_metrics));
	as_plant_free(pa);
	as_plant_free(pb);
	as_plant_free(pc);
	as_plant_desc_free(b);
	as_plant_desc_free(d);
	free(text);
	free(rev);
}

/* Two engines at rest, a compressor of 36 m3/h of free air charging a
 * receiver below its cut-in: 36 / 3600 m3/s x 1.2 kg/m3 = 0.012 kg/s,
 * 1.2 kg in 100 s, all of it in the receiver it charges; the other one,
 * not charged, holds what it held. */
static void
compressor_charges(void **state)
{
	char path[128], text[2 * PATH_MAX + 600], err[400];
	double m0, m1, o0, o1;
	as_plant_books b;
	(void)state;

	snprintf(text, sizeof text, "[receiver R1]\nvolume = 1 m3\npressure = "
	         "20 bar\ntemperature = 318 K\n[receiver R2]\nvolume = 1 m3\n"
	         "pressure = 20 bar\ntemperature = 318 K\n[compressor C1]\n"
	         "rate = 36 m3/h\ncut_in = 25 bar\ncut_out = 30 bar\n"
	         "charges = R1\n[engine G1]\nscenario = %s\nrole = genset\n"
	         "draws = R1 R2\n[engine G2]\nscenario = %s\nrole = genset\n"
	         "draws = R2\n", c26, c26);
	snprintf(path, sizeof path, "%s/comp.ini", tmpdir);
	write_file(path, text);
	as_plant_desc *d = load_ok(path);
	as_plant *p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	as_plant_receiver_state(p, 0, NULL, NULL, &m0);
	as_plant_receiver_state(p, 1, NULL, NULL, &o0);
	assert_int_equal(as_plant_run(p, 100.0, err, sizeof err), AS_OK);
	as_plant_receiver_state(p, 0, NULL, NULL, &m1);
	as_plant_receiver_state(p, 1, NULL, NULL, &o1);
	as_plant_books_get(p, &b);
	assert_near(as_plant_time(p), 100.0, 1e-9);
	assert_true(as_plant_compressor_running(p, 0));
	assert_rel(m1 - m0, 1.2, 1e-9);
	assert_rel(b.compressed, 1.2, 1e-9);
	assert_near(o1, o0, 1e-12);
	assert_near(b.receivers_lost, 0.0, 1e-12);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* A plant's image, mid-start, reads back and goes on to the same bits;
 * a damaged one is refused with why. */
static void
image_round_trip(void **state)
{
	char err[400];
	size_t n;
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	assert_int_equal(as_plant_start(p, 0, err, sizeof err), 0);
	assert_int_equal(as_plant_start(p, 2, err, sizeof err), 0);
	assert_int_equal(as_plant_run(p, 2.0, err, sizeof err), AS_OK);
	unsigned char *img = as_plant_image(p, &n);
	assert_non_null(img);
	as_plant *q = as_plant_from_image(d, img, n, err, sizeof err);
	if (q == NULL)
		fail_msg("%s", err);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	assert_int_equal(as_plant_run_outcome(q, err, sizeof err), AS_OK);
	for (int i = 0; i < 4; i++)
		assert_memory_equal(as_sim_metrics(as_plant_sim(p, i)),
		                    as_sim_metrics(as_plant_sim(q, i)),
		                    sizeof(as_metrics));
	double a, b;
	as_plant_receiver_state(p, 1, &a, NULL, NULL);
	as_plant_receiver_state(q, 1, &b, NULL, NULL);
	assert_memory_equal(&a, &b, sizeof a);
	/* damaged: cut short, another plant, a receiver's air made NaN */
	assert_null(as_plant_from_image(d, img, n - 1, err, sizeof err));
	assert_non_null(strstr(err, "plant image"));
	as_plant_desc *f = load_ok(FERRY);
	assert_null(as_plant_from_image(f, img, n, err, sizeof err));
	assert_non_null(strstr(err, "not of plant ferry"));
	double nan_ = NAN;
	memcpy(img + 16 + offsetof_r(), &nan_, sizeof nan_);
	assert_null(as_plant_from_image(d, img, n, err, sizeof err));
	assert_non_null(strstr(err, "receiver R1"));
	free(img);
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
	as_plant_desc_free(f);
}

/* An engine started after the plant's clock has run counts its start
 * from its own button, as the REPL's start does: G2 pressed once G1 has
 * run 6.9 s to its outcome takes fuel about when G1 did (from a receiver
 * a little lower), not 6.9 s later; and the plant's clock goes on. */
static void
later_start_counts_from_its_button(void **state)
{
	char err[400];
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	assert_int_equal(as_plant_start(p, 0, err, sizeof err), 0);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	double t1 = as_plant_time(p);
	const as_metrics *g1 = as_sim_metrics(as_plant_sim(p, 0));
	assert_true(t1 > 5.0);
	if (as_plant_start(p, 1, err, sizeof err) != 0 ||
	    as_plant_run_outcome(p, err, sizeof err) != AS_OK)
		fail_msg("%s", err);
	const as_metrics *g2 = as_sim_metrics(as_plant_sim(p, 1));
	assert_true(g2->success);
	assert_rel(g2->t_fuel_on_s, g1->t_fuel_on_s, 0.2);
	assert_true(as_plant_time(p) > t1 + g2->t_end_s - 1e-6);
	/* the bottle G2 began on is what G1 left (less than full) */
	assert_true(g2->bottle_start_bar < 30.0 - 1.0);
	as_plant_free(p);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(shipped_plants_load),
		cmocka_unit_test(save_loads_back),
		cmocka_unit_test(errors_name_the_line),
		cmocka_unit_test(rules_section),
		cmocka_unit_test(one_engine_is_the_single_start),
		cmocka_unit_test(one_engine_takes_any_switch_pair),
		cmocka_unit_test(air_books_close),
		cmocka_unit_test(order_does_not_matter),
		cmocka_unit_test(compressor_charges),
		cmocka_unit_test(image_round_trip),
		cmocka_unit_test(later_start_counts_from_its_button),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
