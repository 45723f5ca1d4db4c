/*
 * test_plant_faults.c - the plant's faults: an engine's fault acts on its
 * engine only (its own events and outcome move, the others' do not), an
 * isolated receiver keeps its air through a start of every engine, a
 * leaking one loses it at the rate given with the books still closed, a
 * failed compressor delivers nothing while the other charges, the
 * triggers land on the plant's clock, an image carries the table (and a
 * damaged one is refused), and bad words are refused with what is
 * allowed.  Run from the project root (scenarios/ is read).
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/plant.h"
#include "airstart/plant_faults.h"
#include "sim/plant_impl.h"


static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("pfault");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

/* The fault in those words (an engine's for engine 'engine', or the
 * plant's own with engine -1) added: its id. */
static int
inject(as_plant *p, int engine, const char *text)
{
	as_plant_fault pf;
	char err[600];
	int id, rc = engine >= 0 ?
	         as_plant_engine_fault_parse(p, engine, text, &pf, err, sizeof err) :
	         as_plant_fault_parse(p, text, &pf, err, sizeof err);

	if (rc != 0)
		fail_msg("%s: %s", text, err);
	id = as_plant_fault_add(p, &pf, err, sizeof err);
	if (id < 0)
		fail_msg("%s: %s", text, err);
	return id;
}

static int
fault_events(const as_sim *s)
{
	int n = 0;
	for (int k = 0; k < as_sim_event_count(s); k++)
		n += as_sim_event_at(s, k)->kind == AS_EV_FAULT;
	return n;
}

/* The events' kinds in order, the same in both. */
static int
same_kinds(const as_sim *a, const as_sim *b)
{
	if (as_sim_event_count(a) != as_sim_event_count(b))
		return 0;
	for (int k = 0; k < as_sim_event_count(a); k++)
		if (as_sim_event_at(a, k)->kind != as_sim_event_at(b, k)->kind)
			return 0;
	return 1;
}

static double
mass(const as_plant *p, int r)
{
	double m;
	as_plant_receiver_state(p, r, NULL, NULL, &m);
	return m;
}

/* Four engines each on a receiver of its own: nothing couples them, so
 * a fault of G2 must leave G1, G3 and G4 as they were to the bit. */
static as_plant_desc *
separate_plant(void)
{
	char path[128], text[4 * PATH_MAX + 1200];
	size_t o = 0;
	FILE *fp;

	for (int k = 1; k <= 4; k++)
		o += (size_t)snprintf(text + o, sizeof text - o, "[receiver R%d]\n"
		                      "volume = 1 m3\npressure = 30 bar\n"
		                      "temperature = 318 K\n", k);
	for (int k = 1; k <= 4; k++)
		o += (size_t)snprintf(text + o, sizeof text - o, "[engine G%d]\n"
		                      "scenario = %s\nrole = genset\ndraws = R%d\n",
		                      k, c26, k);
	snprintf(path, sizeof path, "%s/separate.ini", tmpdir);
	fp = fopen(path, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
	return load_ok(path);
}

static void
engine_fault_acts_on_its_engine_only(void **state)
{
	(void)state;
	/* the shipped plant: G2's start has the fault and moves; the others
	 * have none, log none, and go through the same events to success */
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *a = new_ok(d), *b = new_ok(d);
	int id = inject(b, 1, "misfire 3");
	assert_true(id >= 1);
	assert_int_equal(as_sim_fault_count(as_plant_sim(b, 1)), 1);
	for (int i = 0; i < 4; i++)
		if (i != 1)
			assert_int_equal(as_sim_fault_count(as_plant_sim(b, i)), 0);
	start_all(a);
	start_all(b);
	const as_metrics *a2 = as_sim_metrics(as_plant_sim(a, 1));
	const as_metrics *b2 = as_sim_metrics(as_plant_sim(b, 1));
	assert_true(fault_events(as_plant_sim(b, 1)) == 1);
	assert_true(fault_events(as_plant_sim(a, 1)) == 0);
	assert_true(b2->t_end_s > a2->t_end_s + 0.01);
	for (int i = 0; i < 4; i++) {
		if (i == 1)
			continue;
		assert_int_equal(fault_events(as_plant_sim(b, i)), 0);
		assert_true(same_kinds(as_plant_sim(a, i), as_plant_sim(b, i)));
		assert_true(as_sim_metrics(as_plant_sim(b, i))->success);
		/* the same start but for what G2's other draw did to the
		 * receivers they share: 3e-8 of the air (measured) */
		const as_metrics *ma = as_sim_metrics(as_plant_sim(a, i));
		const as_metrics *mb = as_sim_metrics(as_plant_sim(b, i));
		assert_rel(mb->t_end_s, ma->t_end_s, 1e-9);
		assert_rel(mb->t_fuel_on_s, ma->t_fuel_on_s, 1e-9);
		assert_rel(mb->air_used_kg, ma->air_used_kg, 1e-6);
	}
	as_plant_free(a);
	as_plant_free(b);
	as_plant_desc_free(d);

	/* engines on receivers of their own: the others to the bit */
	d = separate_plant();
	a = new_ok(d);
	b = new_ok(d);
	inject(b, 1, "misfire 3");
	start_all(a);
	start_all(b);
	assert_memory_not_equal(as_sim_metrics(as_plant_sim(a, 1)),
	                        as_sim_metrics(as_plant_sim(b, 1)),
	                        sizeof(as_metrics));
	for (int i = 0; i < 4; i++) {
		if (i == 1)
			continue;
		assert_memory_equal(as_sim_metrics(as_plant_sim(a, i)),
		                    as_sim_metrics(as_plant_sim(b, i)),
		                    sizeof(as_metrics));
		assert_true(same_kinds(as_plant_sim(a, i), as_plant_sim(b, i)));
	}
	assert_memory_equal(&a->r[0], &b->r[0], sizeof a->r[0]);
	as_plant_free(a);
	as_plant_free(b);
	as_plant_desc_free(d);
}

/* An engine's fault goes with each later start of that engine: the
 * engine made afresh at its next button has it again. */
static void
engine_fault_in_every_start(void **state)
{
	char err[400];
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	/* the plant's clock runs first: G3's start is made afresh */
	assert_int_equal(as_plant_run(p, 1.0, err, sizeof err), AS_OK);
	int id = inject(p, 2, "friction all 1.5");
	assert_int_equal(as_sim_fault_count(as_plant_sim(p, 2)), 0);
	if (as_plant_start(p, 2, err, sizeof err) != 0)
		fail_msg("%s", err);
	as_fault_info fi;
	assert_int_equal(as_sim_fault_find(as_plant_sim(p, 2), id, &fi), 0);
	assert_int_equal(as_sim_fault_count(as_plant_sim(p, 0)), 0);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	assert_int_equal(fault_events(as_plant_sim(p, 2)), 1);
	/* cleared: out of its start and of the plant's table */
	assert_int_equal(as_plant_fault_clear(p, id, err, sizeof err), 1);
	assert_int_equal(as_sim_fault_count(as_plant_sim(p, 2)), 0);
	assert_int_equal(as_plant_fault_count(p), 0);
	assert_int_equal(as_plant_fault_clear(p, id, err, sizeof err), -1);
	assert_non_null(strstr(err, "no fault #"));
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* Books of the plant: what left the receivers, less what the compressors
 * put in, is what the starters drew and the leaks let out. */
static void
assert_books(const as_plant *p, double m0, double used)
{
	as_plant_books b;
	double m1 = mass(p, 0) + mass(p, 1);

	as_plant_books_get(p, &b);
	assert_rel(m0 - m1 + b.compressed, used + b.leaks, 1e-12);
	assert_rel(b.receivers_lost, b.starters + b.leaks, 1e-12);
}

static void
isolated_receiver_keeps_its_air(void **state)
{
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	double r1 = mass(p, 0), r2 = mass(p, 1), m0 = r1 + r2, used = 0;

	inject(p, -1, "receiver R1 isolated");
	assert_true(as_plant_receiver_isolated(p, 0));
	assert_false(as_plant_receiver_isolated(p, 1));
	start_all(p);
	/* not a gram out of it, nor into it (the compressors run: R2 fell
	 * below their cut-in) */
	assert_true(mass(p, 0) == r1);
	assert_true(mass(p, 1) < r2 - 10.0);
	assert_true(as_plant_compressor_running(p, 0));
	for (int i = 0; i < 4; i++) {
		assert_true(as_sim_metrics(as_plant_sim(p, i))->success);
		used += as_sim_metrics(as_plant_sim(p, i))->air_used_kg;
	}
	assert_books(p, m0, used);
	as_plant_books b;
	as_plant_books_get(p, &b);
	assert_near(b.leaks, 0.0, 1e-9);
	as_plant_free(p);
	/* cleared before the start: R1 is drawn on as R2 is */
	char err[200];
	p = new_ok(d);
	inject(p, -1, "receiver R1 isolated");
	assert_int_equal(as_plant_fault_clear(p, -1, err, sizeof err), 1);
	assert_false(as_plant_receiver_isolated(p, 0));
	start_all(p);
	assert_true(mass(p, 0) < r1 - 5.0);
	assert_true(mass(p, 0) == mass(p, 1));
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* An engine whose only receiver is shut mid-start sees the manifold at
 * the room's pressure: it stalls, its receiver keeps what was left at
 * the valve's closing, and the books still close. */
static void
engine_cut_off_from_its_air(void **state)
{
	as_plant_books b;
	(void)state;
	as_plant_desc *d = separate_plant();
	as_plant *p = new_ok(d);
	double m0 = 0, m1 = 0, used = 0, at2;
	char err[200];

	for (int r = 0; r < 4; r++)
		m0 += mass(p, r);
	inject(p, -1, "receiver R1 isolated at 2 s");
	for (int i = 0; i < 4; i++)
		assert_int_equal(as_plant_start(p, i, err, sizeof err), 0);
	assert_int_equal(as_plant_run(p, 2.0, err, sizeof err), AS_OK);
	assert_near(as_plant_time(p), 2.0, 1e-12);
	assert_true(as_plant_receiver_isolated(p, 0));
	at2 = mass(p, 0);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	assert_true(mass(p, 0) == at2);
	assert_false(as_sim_metrics(as_plant_sim(p, 0))->success);
	for (int i = 1; i < 4; i++)
		assert_true(as_sim_metrics(as_plant_sim(p, i))->success);
	for (int r = 0; r < 4; r++)
		m1 += mass(p, r);
	for (int i = 0; i < 4; i++)
		used += as_sim_metrics(as_plant_sim(p, i))->air_used_kg;
	as_plant_books_get(p, &b);
	assert_rel(b.receivers_lost, b.starters + b.leaks, 1e-12);
	assert_rel(m0 - m1, used, 1e-9);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* 0.05 kg/s for 60 s is 3 kg; from 20 s on, 2 kg; for 10 s, 0.5 kg: the
 * receivers stay above the compressors' cut-in, so nothing else moves. */
static void
leaking_receiver_loses_at_its_rate(void **state)
{
	char err[200];
	as_plant_books b;
	as_plant_fault_info fi;
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	const char *leaks[] = { "receiver R2 leak 0.05 kg/s",
	                        "receiver R2 leak 50 g/s at 20 s",
	                        "receiver R2 leak 180 kg/h after 5 s for 10 s" };
	const double lost[] = { 3.0, 2.0, 0.5 };

	for (int k = 0; k < 3; k++) {
		as_plant *p = new_ok(d);
		double r1 = mass(p, 0), r2 = mass(p, 1);
		inject(p, -1, leaks[k]);
		assert_int_equal(as_plant_run(p, 60.0, err, sizeof err), AS_OK);
		assert_rel(r2 - mass(p, 1), lost[k], 1e-12);
		assert_true(mass(p, 0) == r1);
		as_plant_books_get(p, &b);
		assert_rel(b.leaks, lost[k], 1e-12);
		assert_rel(b.receivers_lost, lost[k], 1e-12);
		assert_near(b.compressed, 0.0, 0.0);
		/* the one with a duration has expired and gone */
		assert_int_equal(as_plant_fault_count(p), k == 2 ? 0 : 1);
		if (k < 2) {
			as_plant_fault_at(p, 0, &fi);
			assert_rel(fi.leaked, lost[k], 1e-12);
			assert_near(fi.t_applied, k == 0 ? 0.0 : 20.0, 1e-9);
		}
		as_plant_free(p);
	}
	/* leaking through a start of all four: the books close */
	as_plant *p = new_ok(d);
	double m0 = mass(p, 0) + mass(p, 1), used = 0;
	inject(p, -1, "receiver R1 leak 0.2 kg/s");
	start_all(p);
	for (int i = 0; i < 4; i++)
		used += as_sim_metrics(as_plant_sim(p, i))->air_used_kg;
	as_plant_books_get(p, &b);
	assert_rel(b.leaks, 0.2 * as_plant_time(p), 1e-9);
	assert_books(p, m0, used);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* Both compressors below their cut-in after a start of all four: with C1
 * failed, C2 alone delivers its 60 m3/h of free air, 100 s of it
 * 60 / 3600 x rho_atm x 100 kg. */
static void
failed_compressor_delivers_nothing(void **state)
{
	char err[200];
	as_plant_books b0, b1;
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d), *q = new_ok(d);
	inject(p, -1, "compressor C1 failed");
	start_all(p);
	start_all(q);
	assert_false(as_plant_compressor_running(p, 0));
	assert_true(as_plant_compressor_running(p, 1));
	assert_true(as_plant_compressor_running(q, 0));
	assert_true(as_plant_compressor_failed(p, 0));
	as_plant_books_get(p, &b0);
	assert_int_equal(as_plant_run(p, 100.0, err, sizeof err), AS_OK);
	as_plant_books_get(p, &b1);
	double want = 60.0 / 3600.0 * p->rho_atm * 100.0;
	assert_rel(b1.compressed - b0.compressed, want, 1e-9);
	assert_false(as_plant_compressor_running(p, 0));
	/* the sound plant: both, twice the air */
	as_plant_books_get(q, &b0);
	assert_int_equal(as_plant_run(q, 100.0, err, sizeof err), AS_OK);
	as_plant_books_get(q, &b1);
	assert_rel(b1.compressed - b0.compressed, 2.0 * want, 1e-9);
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
}

/* The triggers inject has, on the plant's clock: on an engine's event,
 * when a receiver's pressure falls below a value. */
static void
triggers_on_the_plants_clock(void **state)
{
	as_plant_fault_info fi;
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	inject(p, -1, "receiver R1 isolated on fuel-on");
	inject(p, -1, "compressor C2 failed when bottle < 27 bar");
	assert_false(as_plant_receiver_isolated(p, 0));
	start_all(p);
	assert_true(as_plant_receiver_isolated(p, 0));
	as_plant_fault_at(p, 0, &fi);
	double fuel_on = as_sim_metrics(as_plant_sim(p, 0))->t_fuel_on_s;
	assert_true(fi.t_applied >= fuel_on - 1e-9);
	assert_true(fi.t_applied <= fuel_on + as_plant_desc_sync(d) + 1e-9);
	/* C2 failed once its receivers fell below 27 bar: it never ran */
	assert_true(as_plant_compressor_failed(p, 1));
	assert_false(as_plant_compressor_running(p, 1));
	as_plant_fault_at(p, 1, &fi);
	assert_int_equal(fi.state, AS_FAULT_ACTIVE);
	assert_true(fi.t_applied > 0.5);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* An image mid-start carries the table and goes on to the same bits; a
 * table damaged in the file is refused with why. */
static void
image_carries_the_faults(void **state)
{
	char err[400];
	size_t n;
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	inject(p, 1, "misfire 3");
	inject(p, -1, "receiver R2 leak 0.1 kg/s at 1 s");
	inject(p, -1, "receiver R1 isolated at 3 s");
	for (int i = 0; i < 4; i++)
		assert_int_equal(as_plant_start(p, i, err, sizeof err), 0);
	assert_int_equal(as_plant_run(p, 2.0, err, sizeof err), AS_OK);
	unsigned char *img = as_plant_image(p, &n);
	assert_non_null(img);
	as_plant *q = as_plant_from_image(d, img, n, err, sizeof err);
	if (q == NULL)
		fail_msg("%s", err);
	assert_int_equal(as_plant_fault_count(q), 3);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	assert_int_equal(as_plant_run_outcome(q, err, sizeof err), AS_OK);
	for (int i = 0; i < 4; i++)
		assert_memory_equal(as_sim_metrics(as_plant_sim(p, i)),
		                    as_sim_metrics(as_plant_sim(q, i)),
		                    sizeof(as_metrics));
	double a = mass(p, 1), b = mass(q, 1);
	assert_memory_equal(&a, &b, sizeof a);
	assert_true(as_plant_receiver_isolated(q, 0));
	/* damaged: a fault on receiver 9, a leak of 5 kg/s, a count of 99 */
	size_t at = 16 + offsetof(struct as_plant, faults);
	size_t slot = at + offsetof(plant_faults, slot);
	unsigned char *bad = malloc(n);
	assert_non_null(bad);
	int nine = 9, many = 99;
	double five = 5.0;
	memcpy(bad, img, n);
	memcpy(bad + slot + sizeof(plant_fslot) + offsetof(plant_fslot, pf) +
	       offsetof(as_plant_fault, index), &nine, sizeof nine);
	assert_null(as_plant_from_image(d, bad, n, err, sizeof err));
	assert_non_null(strstr(err, "fault 2: names no part"));
	memcpy(bad, img, n);
	memcpy(bad + slot + sizeof(plant_fslot) + offsetof(plant_fslot, pf) +
	       offsetof(as_plant_fault, f) + offsetof(as_fault, value), &five,
	       sizeof five);
	assert_null(as_plant_from_image(d, bad, n, err, sizeof err));
	assert_non_null(strstr(err, "leak rate out of range"));
	memcpy(bad, img, n);
	memcpy(bad + at + offsetof(plant_faults, n), &many, sizeof many);
	assert_null(as_plant_from_image(d, bad, n, err, sizeof err));
	assert_non_null(strstr(err, "99 faults"));
	/* more of G3's log read than it holds */
	memcpy(bad, img, n);
	memcpy(bad + at + offsetof(plant_faults, ev_seen) + 2 * sizeof(int),
	       &many, sizeof many);
	assert_null(as_plant_from_image(d, bad, n, err, sizeof err));
	assert_non_null(strstr(err, "engine G3: the faults read 99 events"));
	free(bad);
	free(img);
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
}

static void
refuse(as_plant *p, int engine, const char *text, const char *want)
{
	as_plant_fault pf;
	char err[600] = "";
	int rc = engine >= 0 ?
	         as_plant_engine_fault_parse(p, engine, text, &pf, err, sizeof err) :
	         as_plant_fault_parse(p, text, &pf, err, sizeof err);

	if (rc == 0)
		rc = as_plant_fault_add(p, &pf, err, sizeof err) < 0 ? -1 : 0;
	if (rc == 0)
		fail_msg("'%s' was taken", text);
	if (strstr(err, want) == NULL)
		fail_msg("'%s': %s (wanted '%s')", text, err, want);
}

static void
bad_words_are_refused(void **state)
{
	char path[128];
	(void)state;
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	refuse(p, -1, "receiver R3 isolated",
	       "no receiver 'R3' in plant gensets-4; did you mean 'R1'? (its "
	       "receivers: R1, R2)");
	refuse(p, -1, "compressor X failed", "no compressor 'X'");
	refuse(p, -1, "receiver R1 leak 2 kg/s",
	       "out of range; allowed 0.0001 .. 0.5 kg/s");
	refuse(p, -1, "receiver R1 leak", "how much?");
	refuse(p, -1, "receiver R1 broken", "a receiver's faults are: isolated");
	refuse(p, -1, "compressor C1 isolated", "a compressor's fault is: failed");
	refuse(p, -1, "receiver R1 isolated when speed > 100 rpm",
	       "speed belongs to an engine");
	refuse(p, -1, "receiver R1 isolated at 2 s soon", "unknown unit 's soon'");
	refuse(p, 1, "misfire 10", "no cylinder 10");
	char err[200];
	assert_int_equal(as_plant_run(p, 3.0, err, sizeof err), AS_OK);
	refuse(p, -1, "receiver R1 isolated at 2 s", "at 2 s is past");
	assert_int_equal(as_plant_fault_count(p), 0);
	as_plant_free(p);
	as_plant_desc_free(d);
	/* a plant of one engine runs the engine's own air plant */
	snprintf(path, sizeof path, "%s/one.ini", tmpdir);
	FILE *fp = fopen(path, "w");
	assert_non_null(fp);
	fprintf(fp, "[receiver R1]\nvolume = 0.5 m3\npressure = 24 bar\n"
	        "temperature = 318 K\n[engine G1]\nscenario = %s\nrole = "
	        "genset\ndraws = R1\n", c26);
	fclose(fp);
	d = load_ok(path);
	p = new_ok(d);
	refuse(p, -1, "receiver R1 isolated", "a plant of one engine");
	inject(p, 0, "misfire 2");
	assert_int_equal(as_sim_fault_count(as_plant_sim(p, 0)), 1);
	as_plant_free(p);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(engine_fault_acts_on_its_engine_only),
		cmocka_unit_test(engine_fault_in_every_start),
		cmocka_unit_test(isolated_receiver_keeps_its_air),
		cmocka_unit_test(engine_cut_off_from_its_air),
		cmocka_unit_test(leaking_receiver_loses_at_its_rate),
		cmocka_unit_test(failed_compressor_delivers_nothing),
		cmocka_unit_test(triggers_on_the_plants_clock),
		cmocka_unit_test(image_carries_the_faults),
		cmocka_unit_test(bad_words_are_refused),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
