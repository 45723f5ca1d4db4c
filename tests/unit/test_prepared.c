/*
 * test_prepared.c - prepared faults: part of the scenario, armed at their
 * triggers in every simulation made from it (campaign, compare, sweep,
 * sizing, each start of its own), written to and read back from a
 * scenario file's [faults] section in the words `inject' takes.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/campaign.h"
#include "airstart/sim.h"
#include "sim/campaign_impl.h"

static as_fault
parse(const as_scenario *sc, const char *text)
{
	char err[512], n[16];
	as_fault f;

	as_scenario_format(sc, "engine.cylinders", n, sizeof n);
	if (as_fault_parse(text, atoi(n), 0.0, &f, err, sizeof err) != 0)
		fail_msg("parse '%s': %s", text, err);
	return f;
}

static int
prepare(as_scenario *sc, const char *text)
{
	char err[512];
	as_fault f = parse(sc, text);
	int id = as_scenario_fault_add(sc, &f, err, sizeof err);

	if (id < 0)
		fail_msg("prepare '%s': %s", text, err);
	return id;
}

static void
campaign(const as_scenario *sc, int max, as_campaign *c)
{
	as_campaign_opts o;
	char err[256];

	as_campaign_opts_default(&o);
	o.max_starts = max;
	if (as_campaign_run(sc, &o, c, err, sizeof err) != 0)
		fail_msg("campaign: %s", err);
}

/* With every cylinder misfiring nothing burns: the engine cannot run on
 * its own, so the one start fails; the same scenario without the fault
 * starts. */
static void
test_campaign_misfire_all(void **state)
{
	as_scenario *sc = tu_nominal(), *clean = tu_nominal();
	as_campaign c, c0;

	(void)state;
	prepare(sc, "misfire all");
	campaign(sc, 1, &c);
	campaign(clean, 1, &c0);
	assert_int_equal(c.n, 1);
	assert_false(c.starts[0].m.success);
	assert_true(isnan(c.starts[0].m.t_ignition_s));
	assert_true(c0.starts[0].m.success);
	as_campaign_free(&c);
	as_campaign_free(&c0);
	as_scenario_free(sc);
	as_scenario_free(clean);
}

/* A fault `at 2 s' takes effect 2 s after the button of every start of a
 * campaign: each start, made again by hand from the pressure the
 * campaign gave it, logs the fault at 2 s and reports the same air. */
static void
test_campaign_rearms_at_trigger(void **state)
{
	as_scenario *sc = tu_nominal();
	as_campaign c;
	char err[256];
	int k, i, seen;

	(void)state;
	/* the second start, from below the low-air interlock's level, is
	 * made: the fault's timing is the point here */
	assert_int_equal(as_scenario_set(sc, "interlock.low_air", "off", err,
	                                 sizeof err), 0);
	prepare(sc, "leak 0.02 kg/s at 2 s");
	campaign(sc, 2, &c);
	assert_int_equal(c.n, 2);
	for (k = 0; k < 2; k++) {
		as_scenario *one = as_scenario_dup(sc);
		as_sim *s;

		/* the bottle where the campaign's last start left it */
		if (k > 0)
			assert_int_equal(campaign_set_number(one, "tank.pressure",
			                 c.starts[k - 1].p_end, err, sizeof err), 0);
		s = as_sim_new(one, err, sizeof err);
		assert_non_null(s);
		assert_int_equal(as_sim_start(s, err, sizeof err), 0);
		as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err);
		for (i = seen = 0; i < as_sim_event_count(s); i++) {
			const as_event *ev = as_sim_event_at(s, i);

			if (ev->kind == AS_EV_FAULT) {
				assert_near(ev->t, 2.0, 1e-12);
				seen++;
			}
		}
		assert_int_equal(seen, 1);
		assert_true(as_sim_metrics(s)->air_used_kg ==
		            c.starts[k].m.air_used_kg);
		as_sim_free(s);
		as_scenario_free(one);
	}
	/* the leak costs bottle pressure: start 2 begins lower than in a
	 * campaign without it */
	{
		as_scenario *clean = tu_nominal();
		as_campaign c0;

		assert_int_equal(as_scenario_set(clean, "interlock.low_air",
		                                 "off", err, sizeof err), 0);
		campaign(clean, 2, &c0);
		assert_true(c.starts[1].p_start < c0.starts[1].p_start);
		as_campaign_free(&c0);
		as_scenario_free(clean);
	}
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* Clearing every prepared fault (what --no-faults does to its copy) gives
 * the numbers of a scenario that never had one, bit for bit. */
static void
test_cleared_is_fault_free(void **state)
{
	as_scenario *sc = tu_nominal(), *clean = tu_nominal();
	as_campaign c, c0;

	(void)state;
	prepare(sc, "friction all 1.8");
	prepare(sc, "misfire 2 on fuel-on");
	assert_int_equal(as_scenario_fault_clear(sc, -1, NULL, 0), 2);
	campaign(sc, 3, &c);
	campaign(clean, 3, &c0);
	assert_int_equal(c.n, c0.n);
	for (int k = 0; k < c.n; k++)
		assert_true(c.starts[k].m.air_used_kg ==
		            c0.starts[k].m.air_used_kg);
	as_campaign_free(&c);
	as_campaign_free(&c0);
	as_scenario_free(sc);
	as_scenario_free(clean);
}

/* More friction: the on/off valve already gives the starter all the
 * pressure there is, so the purge runs slower (and, the air motor drawing
 * with its speed, a time-based purge takes no more air); the PID holds the
 * speed and pays for the friction with more air. */
static void
test_compare_friction(void **state)
{
	const char *modes[] = { "onoff", "pid" };
	as_scenario *sc = tu_nominal(), *clean = tu_nominal();
	as_compare c, c0;
	char err[256];

	(void)state;
	prepare(sc, "friction all 1.8");
	assert_int_equal(as_compare_run(sc, 2, modes, 400, NULL, &c, err,
	                                sizeof err), 0);
	assert_int_equal(as_compare_run(clean, 2, modes, 400, NULL, &c0, err,
	                                sizeof err), 0);
	for (int m = 0; m < 2; m++)
		assert_true(c0.metrics[m].ended && c.metrics[m].ended);
	assert_true(c.metrics[0].max_purge_rpm <
	            c0.metrics[0].max_purge_rpm - 5.0);
	assert_true(c.metrics[1].air_used_kg > c0.metrics[1].air_used_kg);
	as_compare_free(&c);
	as_compare_free(&c0);
	as_scenario_free(sc);
	as_scenario_free(clean);
}

/* Sizing for one start with 1.5 times the friction needs a bigger bottle
 * than without. */
static void
test_size_friction(void **state)
{
	as_scenario *sc = tu_nominal(), *clean = tu_nominal();
	as_size_opts o;
	as_size_result r, r0;
	char err[256];

	(void)state;
	prepare(sc, "friction all 1.5");
	as_size_opts_default(&o, 1);
	o.tol = 0.01;
	assert_int_equal(as_size_run(clean, &o, &r0, err, sizeof err), 0);
	assert_int_equal(as_size_run(sc, &o, &r, err, sizeof err), 0);
	assert_true(r0.found && r.found);
	assert_true(r.volume > r0.volume + o.tol);
	as_scenario_free(sc);
	as_scenario_free(clean);
}

/* Every row of a sweep runs with the prepared faults: with no cylinder
 * firing, none of them starts. */
static void
test_sweep_misfire(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *sw;
	as_sweep_summary s;
	char err[256];

	(void)state;
	prepare(sc, "misfire all");
	sw = as_sweep_new(sc);
	assert_non_null(sw);
	assert_int_equal(as_sweep_add(sw, "tank.pressure=20,25,30", err,
	                              sizeof err), 0);
	as_sweep_set_threads(sw, 1);
	assert_int_equal(as_sweep_run(sw, NULL, NULL, err, sizeof err), 0);
	as_sweep_summarize(sw, &s);
	assert_int_equal(s.runs, 3);
	assert_int_equal(s.ok, 0);
	as_sweep_free(sw);
	as_scenario_free(sc);
}

/* Every kind and every trigger form, written to a scenario file and read
 * back: the same faults, field by field, under the same ids. */
static void
test_save_load_round_trip(void **state)
{
	static const char *const faults[] = {
		"misfire 1,3,5 on fuel-on for 6 s",
		"misfire all",
		"friction static 1.5 at 1 s for 0.5 s",
		"friction coulomb 1.1 on breakaway",
		"friction viscous 2 at 0.3 s",
		"friction stribeck 0.7",
		"starter-wear 0.9 after 0.3 s",
		"valve stuck 30 %",
		"valve stuck open on disengage + 0.25 s",
		"leak 0.05 kg/s on fuel-on + 0.2 s",
		"ignition-delay 2.5 s on fuel-on",
		"sensor noise 3 rpm at 0.1 s",
		"sensor dropout on fuel-on-speed for 1 s",
		"sensor bias -7.3 rpm",
		"allocation 1.25 for 2 s",
		/* numbers that need all 17 digits, and a speed whose rpm text
		 * would not read back exactly */
		"friction 1.2345678901234567 at 0.30000000000000004 s",
		"sensor bias 0.33333333333333331 rpm",
	};
	enum { N = sizeof faults / sizeof faults[0] };
	char path[] = "/tmp/airstart-faults-XXXXXX", err[512];
	as_scenario *sc = tu_nominal(), *back;
	int fd, i, id[N];
	as_fault f, g;

	(void)state;
	for (i = 0; i < N; i++) {
		id[i] = prepare(sc, faults[i]);
		if (i == 1)   /* ids keep their gaps */
			as_scenario_fault_clear(sc, id[1], NULL, 0);
	}
	fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	assert_int_equal(as_scenario_save(sc, path, err, sizeof err), 0);
	back = as_scenario_load(path, err, sizeof err);
	if (back == NULL)
		fail_msg("load: %s", err);
	assert_int_equal(as_scenario_fault_count(back), N - 1);
	for (i = 0; i < N - 1; i++) {
		assert_int_equal(as_scenario_fault_at(back, i, &g),
		                 as_scenario_fault_at(sc, i, &f));
		assert_int_equal(g.kind, f.kind);
		assert_int_equal(g.cylinders, f.cylinders);
		assert_int_equal(g.term, f.term);
		assert_true(g.value == f.value);
		assert_int_equal(g.trigger, f.trigger);
		assert_true(g.at == f.at);
		assert_int_equal(g.on, f.on);
		assert_true(g.duration == f.duration);
	}
	/* a fault added after the load takes the next id, not a gap (the
	 * table is full: one out first) */
	assert_int_equal(as_scenario_fault_clear(back, id[0], NULL, 0), 1);
	assert_int_equal(prepare(back, "misfire 2"), id[N - 1] + 1);
	unlink(path);
	as_scenario_free(back);
	as_scenario_free(sc);
}

static void
write_file(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");

	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

/* A file's fault replaces its base's fault of the same id; the base's
 * others stay, and the list is in id order. */
static void
test_faults_over_base(void **state)
{
	char dir[] = "/tmp/airstart-base-XXXXXX", base[64], top[64], err[512];
	as_scenario *sc;
	as_fault f;

	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(base, sizeof base, "%s/base.ini", dir);
	snprintf(top, sizeof top, "%s/top.ini", dir);
	write_file(base, "[faults]\n2 = leak 0.1 kg/s\n1 = misfire 2\n");
	write_file(top, "base = base.ini\n[faults]\n2 = misfire 3 at 1 s\n");
	sc = as_scenario_load(top, err, sizeof err);
	if (sc == NULL)
		fail_msg("load: %s", err);
	assert_int_equal(as_scenario_fault_count(sc), 2);
	assert_int_equal(as_scenario_fault_at(sc, 0, &f), 1);
	assert_int_equal(f.kind, AS_FAULT_MISFIRE);
	assert_int_equal(f.cylinders, 2u);
	assert_int_equal(as_scenario_fault_at(sc, 1, &f), 2);
	assert_int_equal(f.kind, AS_FAULT_MISFIRE);
	assert_int_equal(f.cylinders, 4u);
	assert_near(f.at, 1.0, 0.0);
	as_scenario_free(sc);
	unlink(base);
	unlink(top);
	rmdir(dir);
}

/* What the words say, against numbers worked out by hand. */
static void
test_parse_values(void **state)
{
	as_scenario *sc = tu_nominal();
	as_fault f;

	(void)state;
	f = parse(sc, "misfire 1,3,5 on fuel-on + 2 s for 6 s");
	assert_int_equal(f.cylinders, 1u | 4u | 16u);
	assert_int_equal(f.trigger, AS_TRIG_ON);
	assert_int_equal(f.on, AS_EV_FUEL_ON);
	assert_near(f.at, 2.0, 0.0);
	assert_near(f.duration, 6.0, 0.0);
	f = parse(sc, "misfire all");
	assert_int_equal(f.cylinders, (1u << 9) - 1u);   /* nine cylinders */
	f = parse(sc, "sensor noise 60 rpm");
	assert_near(f.value, 2.0 * M_PI, 1e-12);          /* 1 rev/s */
	f = parse(sc, "valve stuck 30 %");
	assert_near(f.value, 0.3, 1e-15);
	f = parse(sc, "leak 36 kg/h at 500 ms");
	assert_near(f.value, 0.01, 1e-15);
	assert_near(f.at, 0.5, 1e-15);
	as_scenario_free(sc);
}

static void
load_fails(const char *text, const char *says)
{
	char path[] = "/tmp/airstart-faults-XXXXXX", err[700], want[600];
	FILE *fp;
	int fd = mkstemp(path);
	as_scenario *sc;

	assert_true(fd >= 0);
	fp = fdopen(fd, "w");
	fputs(text, fp);
	fclose(fp);
	sc = as_scenario_load(path, err, sizeof err);
	unlink(path);
	if (sc != NULL)
		fail_msg("'%s' loaded", text);
	snprintf(want, sizeof want, "%s:%s", path, says);
	if (strncmp(err, want, strlen(want)) != 0)
		fail_msg("got '%s', want it to begin '%s'", err, want);
}

/* A bad [faults] line is FILE:LINE and what is allowed. */
static void
test_bad_faults_line(void **state)
{
	(void)state;
	load_fails("[engine]\ncylinders = 9\n\n[faults]\n1 = misfire 12\n",
	           "5: [faults] 1: misfire: no cylinder 12; this engine has "
	           "cylinders 1..9");
	load_fails("[faults]\none = misfire 2\n", "2: [faults] key 'one'");
	load_fails("[faults]\n1 = misfire 2\n1 = leak 0.1\n",
	           "3: fault 1 given twice");
	load_fails("[faults]\n3 = leek 0.1\n", "2: [faults] 3: unknown fault "
	           "'leek'; did you mean 'leak'?");
	load_fails("[faults]\n2 = leak 0.1 kg/s on lunch\n",
	           "2: [faults] 2: unknown event 'lunch'");
}

/* A prepared fault the engine no longer fits (fewer cylinders now) makes
 * no simulation, and says which fault. */
static void
test_fault_misfits_engine(void **state)
{
	as_scenario *sc = tu_nominal();
	char err[512];

	(void)state;
	prepare(sc, "misfire 9");
	assert_int_equal(as_scenario_set(sc, "engine.cylinders", "6", err,
	                                 sizeof err), 0);
	assert_null(as_sim_new(sc, err, sizeof err));
	assert_non_null(strstr(err, "prepared fault #1 (misfire 9)"));
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_campaign_misfire_all),
		cmocka_unit_test(test_campaign_rearms_at_trigger),
		cmocka_unit_test(test_cleared_is_fault_free),
		cmocka_unit_test(test_compare_friction),
		cmocka_unit_test(test_size_friction),
		cmocka_unit_test(test_sweep_misfire),
		cmocka_unit_test(test_save_load_round_trip),
		cmocka_unit_test(test_faults_over_base),
		cmocka_unit_test(test_parse_values),
		cmocka_unit_test(test_bad_faults_line),
		cmocka_unit_test(test_fault_misfits_engine),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
