/*
 * test_plant_pms.c - the blackout sequence (pms.h): a staggered and a
 * simultaneous start's events in order, a failing engine retried after
 * its blow-through and handed over, the engines' order in the file
 * changing nothing, two runs the same, the recoveries in a row against a
 * hand estimate, the [pms] section's errors and its save round trip.
 * Run from the project root (the shipped files are read from scenarios/).
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/campaign.h"
#include "airstart/pms.h"
#include "airstart/plant.h"


static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("pms");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

/* Four C26 generator sets on two 2 m3 receivers at 30 bar, no
 * compressor; engine G2 runs scenario g2 (NULL: the C26's), the engines
 * listed in reverse when reverse, then the [pms] lines given. */
static as_plant_desc *
plant_text(const char *g2, int reverse, const char *pms)
{
	char text[4 * (PATH_MAX + 128) + 1024], err[800], path[128];
	char eng[4][PATH_MAX + 128];
	int n;
	as_plant_desc *d;

	for (int i = 0; i < 4; i++)
		snprintf(eng[i], sizeof eng[i], "[engine G%d]\nscenario = %s\n"
		         "role = genset\ndraws = R1 R2\n\n", i + 1,
		         i == 1 && g2 ? g2 : c26);
	n = snprintf(text, sizeof text, "[plant]\nname = t\n\n[receiver R1]\n"
	             "volume = 2 m3\npressure = 30 bar\ntemperature = 318 K\n\n"
	             "[receiver R2]\nvolume = 2 m3\npressure = 30 bar\n"
	             "temperature = 318 K\n\n");
	for (int i = 0; i < 4; i++)
		n += snprintf(text + n, sizeof text - (size_t)n, "%s",
		              eng[reverse ? 3 - i : i]);
	snprintf(text + n, sizeof text - (size_t)n, "[pms]\n%s", pms);
	snprintf(path, sizeof path, "%s/plant.ini", tmpdir);
	d = as_plant_desc_parse(text, path, err, sizeof err);
	if (d == NULL)
		fail_msg("%s", err);
	return d;
}

/* A C26 that never fires: every start a failed ignition. */
static const char *
misfiring(void)
{
	static char path[160];
	char text[PATH_MAX + 64];

	snprintf(path, sizeof path, "%s/misfire.ini", tmpdir);
	snprintf(text, sizeof text, "base = %s\n[faults]\n1 = misfire all\n", c26);
	write_file(path, text);
	return path;
}

static void
blackout_ok(const as_plant_desc *d, as_pms_outcome *o)
{
	char err[600];
	as_plant *p = as_plant_new(d, err, sizeof err);

	if (p == NULL)
		fail_msg("%s", err);
	if (as_plant_blackout(p, as_plant_desc_pms(d), o, err, sizeof err) != 0)
		fail_msg("%s", err);
	as_plant_free(p);
}

/* The k-th event of engine i of kind (k from 0), or NULL. */
static const as_pms_event *
nth_event(const as_pms_outcome *o, int i, as_event_kind kind, int k)
{
	for (int j = 0; j < o->nev; j++)
		if (o->ev[j].engine == i && o->ev[j].kind == (int)kind && k-- == 0)
			return &o->ev[j];
	return NULL;
}

/* The events in time order, each engine's own in their order. */
static void
assert_in_order(const as_pms_outcome *o)
{
	for (int j = 1; j < o->nev; j++)
		assert_true(o->ev[j].t >= o->ev[j - 1].t);
	for (int i = 0; i < o->nengines; i++) {
		const as_pms_event *s = nth_event(o, i, AS_EV_START, 0);
		const as_pms_event *v = nth_event(o, i, AS_EV_VALVE_OPEN, 0);
		const as_pms_event *w = nth_event(o, i, AS_EV_SUCCESS, 0);
		if (s == NULL || w == NULL)
			continue;
		assert_true(s < v && v < w);
	}
}

static void
staggered_events_in_order(void **state)
{
	as_plant_desc *d = plant_text(NULL, 0, "mode = staggered\n"
	                              "delay = 3 s\n");
	as_pms_outcome o;
	(void)state;

	blackout_ok(d, &o);
	assert_int_equal(o.running, 4);
	assert_int_equal(o.failed, 0);
	assert_true(o.recovered);
	assert_in_order(&o);
	/* a press every delay, in the order of the names */
	for (int i = 0; i < 4; i++) {
		const as_pms_event *s = nth_event(&o, i, AS_EV_START, 0);
		assert_non_null(s);
		assert_near(s->t, 3.0 * i, 1e-9);
		assert_int_equal(o.eng[i].attempts, 1);
		assert_true(o.eng[i].t_run > s->t);
	}
	/* the first to run is the first pressed, the last the last */
	assert_near(o.t_first, o.eng[0].t_run, 0);
	assert_near(o.t_last, o.eng[3].t_run, 0);
	assert_true(o.t_last > o.t_first + 8.0);
	as_pms_outcome_free(&o);
	as_plant_desc_free(d);
}

static void
simultaneous_events_in_order(void **state)
{
	as_plant_desc *d = plant_text(NULL, 0, "mode = simultaneous\n");
	as_pms_outcome o;
	int first_start = -1;
	(void)state;

	blackout_ok(d, &o);
	assert_int_equal(o.running, 4);
	assert_in_order(&o);
	for (int j = 0; j < o.nev && first_start < 0; j++)
		if (o.ev[j].kind == AS_EV_START)
			first_start = j;
	/* the four presses at once, the PMS's words first, then the start
	 * events in the order of the names */
	assert_true(first_start >= 4);
	for (int i = 0; i < 4; i++) {
		assert_int_equal(o.ev[first_start + i].engine, i);
		assert_int_equal(o.ev[first_start + i].kind, AS_EV_START);
		assert_near(o.ev[first_start + i].t, 0.0, 0);
		assert_int_equal(o.ev[first_start - 4 + i].engine, -1);
	}
	/* one receiver group, the same engines: they run together */
	assert_near(o.t_first, o.t_last, 1e-9);
	/* four starts at once from 4 m3 take a starter's air each */
	assert_true(o.air_used_kg > 4 * 4.0 && o.air_used_kg < 4 * 8.0);
	as_pms_outcome_free(&o);
	as_plant_desc_free(d);
}

static void
failing_engine_retried(void **state)
{
	as_plant_desc *d = plant_text(misfiring(), 0, "on_failure = retry\n"
	                              "attempts = 2\n");
	as_pms_outcome o;
	const as_pms_event *s1, *s2, *blow;
	(void)state;

	blackout_ok(d, &o);
	assert_int_equal(o.running, 3);
	assert_int_equal(o.failed, 1);
	assert_false(o.recovered);
	assert_int_equal(o.eng[1].attempts, 2);
	assert_int_equal(o.eng[1].blow_throughs, 1);
	assert_false(o.eng[1].ran);
	assert_true(isnan(o.eng[1].t_run));
	assert_non_null(strstr(o.eng[1].why, "failed ignition"));
	/* the blow-through its re-purge interlock asked for comes between
	 * its two presses */
	s1 = nth_event(&o, 1, AS_EV_START, 0);
	s2 = nth_event(&o, 1, AS_EV_START, 1);
	blow = nth_event(&o, 1, AS_EV_BLOW_START, 0);
	assert_non_null(s1);
	assert_non_null(s2);
	assert_non_null(blow);
	assert_true(s1->t < blow->t && blow->t < s2->t);
	assert_null(nth_event(&o, 1, AS_EV_START, 2));
	assert_in_order(&o);
	as_pms_outcome_free(&o);
	as_plant_desc_free(d);
}

static void
failing_engine_handed_over(void **state)
{
	as_plant_desc *d = plant_text(misfiring(), 0, "standby = G1 G2 G3 G4\n"
	                              "needed = 3\non_failure = next\n");
	as_pms_outcome o;
	(void)state;

	blackout_ok(d, &o);
	assert_int_equal(o.running, 3);
	assert_true(o.recovered);
	assert_int_equal(o.eng[1].attempts, 1);
	assert_int_equal(o.eng[1].blow_throughs, 0);
	assert_false(o.eng[1].ran);
	/* G4 was asked only once G2 had failed */
	assert_true(o.eng[3].asked && o.eng[3].ran);
	assert_true(nth_event(&o, 3, AS_EV_START, 0)->t >
	            nth_event(&o, 1, AS_EV_FAILURE, 0)->t);
	assert_near(o.t_last, o.eng[3].t_run, 0);
	as_pms_outcome_free(&o);

	/* needed 3 of G1 G2 G3 alone, no retry: short of one */
	as_plant_desc_free(d);
	d = plant_text(misfiring(), 0, "standby = G1 G2 G3\non_failure = next\n");
	blackout_ok(d, &o);
	assert_int_equal(o.running, 2);
	assert_false(o.recovered);
	assert_false(o.eng[3].asked);
	as_pms_outcome_free(&o);
	as_plant_desc_free(d);
}

/* The engines listed the other way round: the same sequence, engine by
 * engine (their indices are reversed), to the bit. */
static void
order_does_not_matter(void **state)
{
	const char *pms = "mode = staggered\ndelay = 1.5 s\nattempts = 2\n";
	as_plant_desc *a = plant_text(misfiring(), 0, pms);
	as_plant_desc *b = plant_text(misfiring(), 1, pms);
	as_pms_outcome x, y;
	(void)state;

	blackout_ok(a, &x);
	blackout_ok(b, &y);
	assert_int_equal(x.nev, y.nev);
	for (int i = 0; i < 4; i++) {
		const as_pms_engine *e = &x.eng[i], *f = &y.eng[3 - i];
		assert_int_equal(e->attempts, f->attempts);
		assert_int_equal(e->ran, f->ran);
		assert_memory_equal(&e->t_run, &f->t_run, sizeof e->t_run);
		assert_memory_equal(&e->air_used_kg, &f->air_used_kg,
		                    sizeof e->air_used_kg);
	}
	for (int j = 0; j < x.nev; j++) {
		assert_memory_equal(&x.ev[j].t, &y.ev[j].t, sizeof x.ev[j].t);
		assert_int_equal(x.ev[j].kind, y.ev[j].kind);
		assert_int_equal(x.ev[j].engine < 0 ? -1 : x.ev[j].engine,
		                 y.ev[j].engine < 0 ? -1 : 3 - y.ev[j].engine);
		assert_string_equal(x.ev[j].text, y.ev[j].text);
	}
	assert_memory_equal(x.receiver_bar, y.receiver_bar,
	                    sizeof x.receiver_bar);
	as_pms_outcome_free(&x);
	as_pms_outcome_free(&y);
	as_plant_desc_free(a);
	as_plant_desc_free(b);
}

/* The same plant twice, once on a copy: the same numbers. */
static void
two_runs_the_same(void **state)
{
	as_plant_desc *d = as_plant_desc_load(GENSETS, NULL, 0);
	char err[600];
	as_plant *p, *q;
	as_pms_outcome x, y;
	(void)state;

	assert_non_null(d);
	p = as_plant_new(d, err, sizeof err);
	assert_non_null(p);
	q = as_plant_dup(p);
	assert_int_equal(as_plant_blackout(p, as_plant_desc_pms(d), &x, err,
	                                   sizeof err), 0);
	assert_int_equal(as_plant_blackout(q, as_plant_desc_pms(d), &y, err,
	                                   sizeof err), 0);
	assert_int_equal(x.running, 4);
	assert_memory_equal(&x.t_first, &y.t_first, sizeof x.t_first);
	assert_memory_equal(&x.air_used_kg, &y.air_used_kg, sizeof x.air_used_kg);
	assert_int_equal(x.nev, y.nev);
	/* the plant is left as the blackout left it: the engines run */
	assert_int_equal(as_sim_state(as_plant_sim(p, 0)), AS_SEQ_RUNNING);
	as_pms_outcome_free(&x);
	as_pms_outcome_free(&y);
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
}

/* A blackout while the generator sets run: each is tripped at once and
 * pressed again only once its shaft is at rest. */
static void
running_engines_tripped_first(void **state)
{
	as_plant_desc *d = plant_text(NULL, 0, "standby = G1 G2 G3\n");
	char err[600];
	as_plant *p = as_plant_new(d, err, sizeof err);
	as_pms_outcome o;
	(void)state;

	assert_non_null(p);
	assert_int_equal(as_plant_blackout(p, as_plant_desc_pms(d), &o, err,
	                                   sizeof err), 0);
	assert_int_equal(o.running, 3);
	as_pms_outcome_free(&o);
	assert_int_equal(as_plant_blackout(p, as_plant_desc_pms(d), &o, err,
	                                   sizeof err), 0);
	assert_int_equal(o.running, 3);
	for (int i = 0; i < 3; i++) {
		const as_pms_event *stop = nth_event(&o, i, AS_EV_STOP, 0);
		const as_pms_event *rest = nth_event(&o, i, AS_EV_AT_REST, 0);
		const as_pms_event *start = nth_event(&o, i, AS_EV_START, 0);
		assert_non_null(stop);
		assert_non_null(rest);
		assert_non_null(start);
		assert_near(stop->t, 0.0, 0);
		assert_true(rest->t > 1.0 && start->t >= rest->t);
		assert_int_equal(o.eng[i].attempts, 1);
	}
	/* G4 is no standby engine: not asked, never pressed */
	assert_false(o.eng[3].asked);
	assert_null(nth_event(&o, 3, AS_EV_START, 0));
	assert_in_order(&o);
	as_pms_outcome_free(&o);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/*
 * The recoveries in a row, compressors off, against a hand estimate: a
 * start's air goes as the receivers' pressure (the starter's flow is
 * choked), so each blackout takes the same share c of the pressure the
 * first one took, and a blackout recovers while it begins at or above
 * the pressure an engine needs, the least starting pressure of one C26 on
 * its share of the receivers (1 m3 of the 4).  The count is the k with
 * p0 (1 - c)^k above that: one either way for the rounding of a share
 * that is not quite constant.
 */
static void
recoveries_against_hand_estimate(void **state)
{
	as_plant_desc *d = plant_text(NULL, 0, "interval = 30 s\n");
	as_pms_table t, tc;
	as_pms_outcome o;
	as_scenario *one = as_scenario_dup(as_plant_desc_scenario(d, 0));
	char err[600];
	double least, c, pk = 30.0;
	int est = 0;
	(void)state;

	blackout_ok(d, &o);
	c = 1.0 - o.receiver_min_bar / 30.0;
	as_pms_outcome_free(&o);
	assert_int_equal(as_scenario_set(one, "tank.volume", "1 m3", err,
	                                 sizeof err), 0);
	assert_int_equal(as_least_start_pressure(one, &least, err, sizeof err),
	                 0);
	as_scenario_free(one);
	for (; pk >= least / 1e5; pk *= 1.0 - c)
		est++;
	assert_int_equal(as_plant_recoveries(d, as_plant_desc_pms(d), 0, 20, &t,
	                                     err, sizeof err), 0);
	print_message("recoveries %d, estimate %d (share %.3f, least %.2f "
	              "bar)\n", t.recoveries, est, c, least / 1e5);
	assert_true(abs(t.recoveries - est) <= 1);
	assert_true(t.recoveries >= 2);
	assert_int_equal(t.nrows, t.recoveries + 1);
	assert_false(t.capped);
	assert_true(t.row[t.nrows - 1].running < 4);
	/* each from the receivers the one before left */
	for (int k = 1; k < t.nrows; k++)
		assert_true(t.row[k].receiver_min_bar <
		            t.row[k - 1].receiver_min_bar);
	/* this plant has no compressor: charging changes nothing */
	assert_int_equal(as_plant_recoveries(d, as_plant_desc_pms(d), 1, 20, &tc,
	                                     err, sizeof err), 0);
	assert_int_equal(tc.recoveries, t.recoveries);
	as_plant_desc_free(d);
}

/* The compressors running between recoveries give at least as many. */
static void
recoveries_charging(void **state)
{
	as_plant_desc *d = as_plant_desc_load(GENSETS, NULL, 0);
	as_pms_table off, on;
	char err[600];
	(void)state;

	assert_non_null(d);
	assert_int_equal(as_plant_recoveries(d, as_plant_desc_pms(d), 0, 30,
	                                     &off, err, sizeof err), 0);
	assert_int_equal(as_plant_recoveries(d, as_plant_desc_pms(d), 1, 30,
	                                     &on, err, sizeof err), 0);
	assert_true(off.recoveries >= 2);
	assert_true(on.recoveries >= off.recoveries);
	assert_true(on.row[1].receiver_min_bar > off.row[1].receiver_min_bar);
	as_plant_desc_free(d);
}

/* text fails to load with a message that begins FILE:LINE and says want */
static void
fails(const char *pms, int line, const char *want)
{
	char path[128], err[800], head[160], text[2 * PATH_MAX + 1024];

	snprintf(text, sizeof text, "[receiver R1]\nvolume = 2 m3\n"
	         "pressure = 30 bar\ntemperature = 318 K\n[engine G1]\n"
	         "scenario = %s\nrole = genset\ndraws = R1\n[engine G2]\n"
	         "scenario = %s\nrole = genset\ndraws = R1\n%s", c26, c26, pms);
	snprintf(path, sizeof path, "%s/bad.ini", tmpdir);
	write_file(path, text);
	as_plant_desc *d = as_plant_desc_load(path, err, sizeof err);
	if (d != NULL)
		fail_msg("loaded: %s", pms);
	snprintf(head, sizeof head, "%s:%d: ", path, line);
	if (strncmp(err, head, strlen(head)) != 0 || strstr(err, want) == NULL)
		fail_msg("'%s': want %s...%s", err, head, want);
}

static void
pms_errors_name_the_line(void **state)
{
	(void)state;
	/* the [pms] section begins on line 13 */
	fails("[pms]\nstanby = G1\n", 14, "did you mean 'standby'");
	fails("[pms]\nmode = stagered\n", 14, "did you mean 'staggered'");
	fails("[pms]\non_failure = nxt\n", 14, "did you mean 'next'");
	fails("[pms]\nstandby = G1 G5\n", 14, "engine 'G5', which does not "
	      "exist; did you mean 'G1'");
	fails("[pms]\nstandby = G1 g1\n", 14, "twice");
	fails("[pms]\nstandby = G1\nneeded = 2\n", 15, "1 standby engine");
	fails("[pms]\nattempts = 0\n", 14, "from 1 to 20");
	fails("[pms]\nattempts = 2x\n", 14, "whole number");
	fails("[pms]\ndelay = 5 bar\n", 14, "pms.delay");
	fails("[pms]\ndelay = -1 s\n", 14, "at least 0");
	fails("[pms X]\nmode = staggered\n", 13, "takes no name");
	fails("[pm]\nmode = staggered\n", 13, "did you mean [pms]");
}

static void
pms_defaults_and_round_trip(void **state)
{
	as_plant_desc *g = as_plant_desc_load(GENSETS, NULL, 0);
	as_plant_desc *d = plant_text(NULL, 1, "standby = G3 G1 G4\n"
	                              "needed = 2\nmode = staggered\n"
	                              "delay = 2500 ms\non_failure = next\n"
	                              "attempts = 4\ninterval = 2 min\n");
	as_plant_desc *e = plant_text(NULL, 1, "");
	const as_pms *m = as_plant_desc_pms(d), *n = as_plant_desc_pms(e);
	char *text, err[800], path[128];
	as_plant_desc *back;
	(void)state;

	assert_non_null(g);
	assert_int_equal(as_plant_desc_pms(g)->nstandby, 4);
	assert_int_equal(as_plant_desc_pms(g)->needed, 4);
	/* given: in the order given (engines listed G4 G3 G2 G1) */
	assert_int_equal(m->nstandby, 3);
	assert_int_equal(m->standby[0], as_plant_desc_find(d, "G3"));
	assert_int_equal(m->standby[1], as_plant_desc_find(d, "G1"));
	assert_int_equal(m->standby[2], as_plant_desc_find(d, "G4"));
	assert_int_equal(m->mode, AS_PMS_STAGGERED);
	assert_near(m->delay, 2.5, 1e-12);
	assert_int_equal(m->on_failure, AS_PMS_NEXT);
	assert_int_equal(m->attempts, 4);
	assert_int_equal(m->needed, 2);
	assert_near(m->interval, 120.0, 1e-12);
	/* the defaults: every generator set by name, whatever the listing */
	assert_int_equal(n->nstandby, 4);
	for (int k = 0; k < 4; k++) {
		char name[4];
		snprintf(name, sizeof name, "G%d", k + 1);
		assert_int_equal(n->standby[k], as_plant_desc_find(e, name));
	}
	assert_int_equal(n->mode, AS_PMS_SIMULTANEOUS);
	assert_int_equal(n->on_failure, AS_PMS_RETRY);
	assert_int_equal(n->attempts, 3);
	assert_int_equal(n->needed, 4);
	/* saved and read back: the same plant, [pms] and all */
	text = as_plant_desc_text(d, NULL);
	assert_non_null(strstr(text, "[pms]"));
	assert_non_null(strstr(text, "standby = G3 G1 G4"));
	snprintf(path, sizeof path, "%s/plant.ini", tmpdir);
	back = as_plant_desc_parse(text, path, err, sizeof err);
	if (back == NULL)
		fail_msg("%s", err);
	assert_true(as_plant_desc_same(d, back));
	assert_false(as_plant_desc_same(d, e));
	free(text);
	/* the defaults write no [pms] */
	text = as_plant_desc_text(e, NULL);
	assert_null(strstr(text, "[pms]"));
	free(text);
	as_plant_desc_free(back);
	as_plant_desc_free(d);
	as_plant_desc_free(e);
	as_plant_desc_free(g);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(staggered_events_in_order),
		cmocka_unit_test(simultaneous_events_in_order),
		cmocka_unit_test(failing_engine_retried),
		cmocka_unit_test(failing_engine_handed_over),
		cmocka_unit_test(order_does_not_matter),
		cmocka_unit_test(two_runs_the_same),
		cmocka_unit_test(running_engines_tripped_first),
		cmocka_unit_test(recoveries_against_hand_estimate),
		cmocka_unit_test(recoveries_charging),
		cmocka_unit_test(pms_errors_name_the_line),
		cmocka_unit_test(pms_defaults_and_round_trip),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
